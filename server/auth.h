#pragma once
// Bearer-token check shared by the services of dcquad-server (Remesher, TaskService): with a
// token configured, a call needs the metadata "authorization: Bearer <token>" (compared in
// constant time), else UNAUTHENTICATED. Health checks never reach it. Thread-safety: re-entrant.

#include <optional>
#include <string>

#include <grpcpp/server_context.h>
#include <grpcpp/support/status.h>

namespace dcquad::server {

grpc::Status check_bearer_token(const grpc::ServerContext& context, const std::optional<std::string>& token);

}  // namespace dcquad::server
