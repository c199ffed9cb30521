# dcquad::server_lib — the gRPC service over the pipeline: conversion (convert), error mapping
# (status_mapping), jobs and spool (job_store), the service (service) and its start-up (server);
# issue 10: submesh tasks on the wire (task_convert), the worker's TaskService (task_service), the
# coordinator's fan-out (task_dispatch), Prometheus metrics (metrics, metrics_http), auth (auth).
# build/bin/dcquad-server — the executable (main.cpp).
find_package(OpenSSL REQUIRED)  # SHA-256 of payloads (libcrypto; gRPC already depends on it)
add_library(dcquad_server_lib STATIC
  auth.cpp
  convert.cpp
  job_store.cpp
  metrics.cpp
  metrics_http.cpp
  server.cpp
  service.cpp
  status_mapping.cpp
  task_convert.cpp
  task_dispatch.cpp
  task_service.cpp
  upload.cpp
)
add_library(dcquad::server_lib ALIAS dcquad_server_lib)
target_include_directories(dcquad_server_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dcquad_server_lib
  PUBLIC dcquad::proto dcquad::pipeline gRPC::grpc++
  PRIVATE dcquad_previous_run_wire gRPC::grpc++_reflection OpenSSL::Crypto TBB::tbb spdlog::spdlog nlohmann_json::nlohmann_json dcquad_warnings)

add_executable(dcquad-server main.cpp)
target_link_libraries(dcquad-server PRIVATE dcquad_server_lib dcquad::remote_client CLI11::CLI11 spdlog::spdlog dcquad_warnings)
target_compile_definitions(dcquad-server PRIVATE DCQUAD_VERSION="${PROJECT_VERSION}")

# dcquad::server_process — starts dcquad-server as a child process (reliability tests, load test,
# soak). No gRPC in it.
add_library(dcquad_server_process STATIC server_process.cpp)
add_library(dcquad::server_process ALIAS dcquad_server_process)
target_include_directories(dcquad_server_process PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dcquad_server_process PRIVATE dcquad_warnings)
