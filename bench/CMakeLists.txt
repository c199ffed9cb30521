# build/bin/dcquad-load-test — N concurrent clients against an in-process dcquad-server on
# loopback (bounded count and time); see README "Service".
add_executable(dcquad-load-test load_test.cpp)
target_link_libraries(dcquad-load-test PRIVATE dcquad_server_lib dcquad::remote_client CLI11::CLI11 spdlog::spdlog
  dcquad_warnings)
target_compile_definitions(dcquad-load-test PRIVATE DCQUAD_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")
