# dcquad::remote_client — the client side of dcquad-server, used by build/bin/dcquad's remote
# subcommands, tests/service_test.cpp and bench/load_test.cpp.
find_package(OpenSSL REQUIRED)
# dcquad_previous_run_wire — a previous run in its wire form (JobSpec.reuse_run), for the client
# and the server alike.
add_library(dcquad_previous_run_wire STATIC previous_run_wire.cpp)
target_include_directories(dcquad_previous_run_wire PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dcquad_previous_run_wire PUBLIC dcquad::pipeline dcquad::proto PRIVATE dcquad_warnings)
add_library(dcquad_remote_client STATIC remote_client.cpp)
add_library(dcquad::remote_client ALIAS dcquad_remote_client)
target_include_directories(dcquad_remote_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dcquad_remote_client
  PUBLIC dcquad::pipeline
  PRIVATE dcquad::proto dcquad_previous_run_wire gRPC::grpc++ OpenSSL::Crypto dcquad_warnings)

# dcquad::remote_cli — the CLI's remote subcommands (remesh --server, jobs, attach, cancel).
add_library(dcquad_remote_cli STATIC cli_commands.cpp)
add_library(dcquad::remote_cli ALIAS dcquad_remote_cli)
target_link_libraries(dcquad_remote_cli
  PUBLIC dcquad_remote_client
  PRIVATE dcquad::html_report CLI11::CLI11 nlohmann_json::nlohmann_json dcquad_warnings)
