#pragma once
// The one place that maps dcquad's error vocabulary (core/error.h) to gRPC status codes.
//   kInvalidInput, kTopology -> INVALID_ARGUMENT (the validation message is passed through)
//   kResourceExhausted       -> RESOURCE_EXHAUSTED
//   kCancelled               -> CANCELLED
//   kSolver, kIo, kInternal  -> INTERNAL, with a fresh correlation id in the message; the caller
//                               logs the same id with the full error (see internal_status()).
// Thread-safety: re-entrant.

#include <string>

#include <grpcpp/support/status.h>

#include "core/error.h"

namespace dcquad::server {

// The gRPC code of an error kind.
grpc::StatusCode status_code(ErrorKind kind);

// A random 16-hex-digit id that ties an INTERNAL status to a server log line.
std::string make_correlation_id();

// INTERNAL "internal error (correlation id <id>)"; logs `detail` with the id at error level.
grpc::Status internal_status(const std::string& detail);

// The status of a dcquad::Error: its message for client-side kinds, internal_status() otherwise.
grpc::Status to_status(ErrorKind kind, const std::string& message);

}  // namespace dcquad::server
