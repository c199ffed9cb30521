# build/bin/dcquad-load-test — N concurrent clients against an in-process dcquad-server on
# loopback (bounded count and time); see README "Service".
add_executable(dcquad-load-test load_test.cpp)
target_link_libraries(dcquad-load-test PRIVATE dcquad_server_lib dcquad::remote_client CLI11::CLI11 spdlog::spdlog
  dcquad_warnings)
target_compile_definitions(dcquad-load-test PRIVATE DCQUAD_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")

# build/bin/dcquad-make-large-input IN OUT --levels L — deterministic Lucy-sized inputs from the
# real meshes (1:4 midpoint subdivision); build/bin/dcquad-remesh-bench MESH... — end-to-end timer.
add_executable(dcquad-make-large-input make_large_input.cpp)
target_link_libraries(dcquad-make-large-input PRIVATE dcquad::core CLI11::CLI11 dcquad_warnings)
add_executable(dcquad-remesh-bench remesh_bench.cpp)
target_link_libraries(dcquad-remesh-bench PRIVATE dcquad::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json
  dcquad_warnings)
