#include "core/error.h"

namespace dcquad {

const char* error_kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kInvalidInput: return "invalid_input";
    case ErrorKind::kTopology: return "topology";
    case ErrorKind::kResourceExhausted: return "resource_exhausted";
    case ErrorKind::kSolver: return "solver";
    case ErrorKind::kCancelled: return "cancelled";
    case ErrorKind::kIo: return "io";
    case ErrorKind::kInternal: return "internal";
  }
  return "unknown";
}

}  // namespace dcquad
