# build/bin/dcquad-server — a placeholder until the service issue: prints its version and the gRPC
# services it will serve (read from the generated descriptors), then exits.
add_executable(dcquad-server main.cpp)
target_link_libraries(dcquad-server PRIVATE dcquad::proto dcquad_warnings)
target_compile_definitions(dcquad-server PRIVATE DCQUAD_VERSION="${PROJECT_VERSION}")
