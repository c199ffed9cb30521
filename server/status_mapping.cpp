#include "server/status_mapping.h"

#include <cstdio>
#include <random>

#include <spdlog/spdlog.h>

namespace dcquad::server {

grpc::StatusCode status_code(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kInvalidInput:
    case ErrorKind::kTopology: return grpc::StatusCode::INVALID_ARGUMENT;
    case ErrorKind::kResourceExhausted: return grpc::StatusCode::RESOURCE_EXHAUSTED;
    case ErrorKind::kCancelled: return grpc::StatusCode::CANCELLED;
    case ErrorKind::kSolver:
    case ErrorKind::kIo:
    case ErrorKind::kInternal: return grpc::StatusCode::INTERNAL;
  }
  return grpc::StatusCode::INTERNAL;
}

std::string make_correlation_id() {
  thread_local std::mt19937_64 rng{std::random_device{}()};
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(rng()));
  return buf;
}

grpc::Status internal_status(const std::string& detail) {
  const std::string id = make_correlation_id();
  spdlog::error("event=internal_error correlation_id={} detail=\"{}\"", id, detail);
  return {grpc::StatusCode::INTERNAL, "internal error (correlation id " + id + ")"};
}

grpc::Status to_status(ErrorKind kind, const std::string& message) {
  const grpc::StatusCode code = status_code(kind);
  if (code == grpc::StatusCode::INTERNAL)
    return internal_status(std::string(error_kind_name(kind)) + ": " + message);
  return {code, message};
}

}  // namespace dcquad::server
