# build/bin/dcquad — the command-line client: runs the pipeline locally (remesh, metrics).
add_executable(dcquad main.cpp)
target_link_libraries(dcquad PRIVATE dcquad::pipeline CLI11::CLI11 spdlog::spdlog dcquad_warnings)
target_compile_definitions(dcquad PRIVATE DCQUAD_VERSION="${PROJECT_VERSION}")
if(DCQUAD_BUILD_SERVICE)  # remote mode: remesh --server, jobs, attach, cancel
  target_link_libraries(dcquad PRIVATE dcquad::remote_cli)
  target_compile_definitions(dcquad PRIVATE DCQUAD_REMOTE=1)
endif()
