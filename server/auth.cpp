#include "server/auth.h"

#include <openssl/crypto.h>
#include <spdlog/spdlog.h>

namespace dcquad::server {

grpc::Status check_bearer_token(const grpc::ServerContext& context, const std::optional<std::string>& token) {
  if (!token) return grpc::Status::OK;
  const auto& md = context.client_metadata();
  const auto it = md.find("authorization");
  if (it == md.end()) return {grpc::StatusCode::UNAUTHENTICATED, "missing bearer token (authorization metadata)"};
  const std::string expected = "Bearer " + *token;
  const std::string got(it->second.data(), it->second.size());
  if (got.size() != expected.size() || CRYPTO_memcmp(got.data(), expected.data(), got.size()) != 0) {
    spdlog::warn("event=auth_refused peer={}", context.peer());
    return {grpc::StatusCode::UNAUTHENTICATED, "invalid bearer token"};
  }
  return grpc::Status::OK;
}

}  // namespace dcquad::server
