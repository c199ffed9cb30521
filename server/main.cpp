// dcquad-server — placeholder until the service issue implements proto/dcquad/v1/remesh.proto.
//   dcquad-server [--version]   prints the version and the gRPC services it will serve, exits 0
//   dcquad-server --help        prints the usage, exits 0
// Any other argument prints the usage on stderr and exits 1. It opens no port yet.

#include <iostream>
#include <string_view>

#include <google/protobuf/descriptor.h>

#include "proto/dcquad/v1/remesh.grpc.pb.h"

namespace {

constexpr const char* kUsage = "usage: dcquad-server [--version | --help]\n";

const char* streaming_kind(const google::protobuf::MethodDescriptor& method) {
  if (method.client_streaming() && method.server_streaming()) return "bidirectional streaming";
  if (method.client_streaming()) return "client streaming";
  if (method.server_streaming()) return "server streaming";
  return "unary";
}

// Prints the version and every method of the services the server will serve, as the generated
// descriptor pool has them. Returns the process exit code.
int print_version() {
  std::cout << "dcquad-server " << DCQUAD_VERSION << " (placeholder: serves nothing until the service issue)\n";
  // Asking for a message's descriptor links remesh.pb.cc in and registers its file with the pool
  // (service_full_name() alone is an inline string in the .grpc.pb.h).
  const google::protobuf::FileDescriptor* file = dcquad::v1::UploadRequest::descriptor()->file();
  const char* services[] = {dcquad::v1::Remesher::service_full_name()};
  for (const char* name : services) {
    const google::protobuf::ServiceDescriptor* service = file->pool()->FindServiceByName(name);
    if (service == nullptr) {
      std::cerr << "dcquad-server: internal error: service " << name << " missing from the descriptor pool\n";
      return 5;
    }
    std::cout << "service " << service->full_name() << " (" << service->file()->name() << ")\n";
    for (int m = 0; m < service->method_count(); ++m) {
      const google::protobuf::MethodDescriptor& method = *service->method(m);
      std::cout << "  rpc " << method.name() << '(' << method.input_type()->full_name() << ") returns ("
                << method.output_type()->full_name() << "), " << streaming_kind(method) << '\n';
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 1) return print_version();
  if (argc == 2) {
    const std::string_view arg = argv[1];
    if (arg == "--version") return print_version();
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    }
  }
  std::cerr << kUsage;
  return 1;
}
