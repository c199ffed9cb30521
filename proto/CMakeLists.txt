# dcquad::proto — the generated protobuf and gRPC code of proto/dcquad/v1/remesh.proto (the public
# service) and proto/dcquad/v1/task.proto (internal coordinator -> worker tasks), nothing else.
# The proto root is this folder (the .proto's name is "dcquad/v1/remesh.proto"); the generated files
# land in ${CMAKE_CURRENT_BINARY_DIR}/dcquad/v1/. Project sources include them by full path:
#   #include "proto/dcquad/v1/remesh.grpc.pb.h"
# No warning flags here: the code is generated.
add_library(dcquad_proto STATIC dcquad/v1/remesh.proto
  dcquad/v1/task.proto)  # internal coordinator -> worker tasks (issue 10)
add_library(dcquad::proto ALIAS dcquad_proto)
target_link_libraries(dcquad_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_include_directories(dcquad_proto SYSTEM PUBLIC
  ${CMAKE_CURRENT_BINARY_DIR}  # what the generated code itself includes: "dcquad/v1/remesh.pb.h"
  ${PROJECT_BINARY_DIR})       # what project sources include: "proto/dcquad/v1/remesh.grpc.pb.h"
protobuf_generate(TARGET dcquad_proto LANGUAGE cpp)
protobuf_generate(TARGET dcquad_proto LANGUAGE grpc
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>")
