#pragma once
// The one error vocabulary of dcquad's library. Every stage throws dcquad::Error with a kind;
// server/ maps kinds to gRPC status codes in exactly one function, the CLI maps them to exit codes.
// Checks that raise these stay on in Release builds: the server reads untrusted meshes.

#include <stdexcept>
#include <string>

namespace dcquad {

enum class ErrorKind {
  kInvalidInput,       // malformed, truncated, unknown format, NaN coordinates, empty mesh
  kTopology,           // non-manifold or non-orientable input that cannot be repaired safely
  kResourceExhausted,  // input over a documented limit
  kSolver,             // a numerical or combinatorial solver failed
  kCancelled,          // the run context asked to stop
  kIo,                 // the file system refused (cannot open, cannot write)
  kInternal,           // a broken invariant inside dcquad: a bug
};

// A stable lower-case name for the kind ("invalid_input", "topology", ...).
const char* error_kind_name(ErrorKind kind);

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

}  // namespace dcquad
