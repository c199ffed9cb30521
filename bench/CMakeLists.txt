# build/bin/dcquad-load-test — N concurrent clients against an in-process dcquad-server on
# loopback (bounded count and time); see README "Service".
if(TARGET dcquad_server_lib)
  add_executable(dcquad-load-test load_test.cpp)
  target_link_libraries(dcquad-load-test PRIVATE dcquad_server_lib dcquad::server_process dcquad::remote_client CLI11::CLI11 spdlog::spdlog
    dcquad_warnings)
  target_compile_definitions(dcquad-load-test PRIVATE DCQUAD_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")
endif()

# build/bin/dcquad-make-large-input IN OUT --levels L — deterministic Lucy-sized inputs from the
# real meshes (1:4 midpoint subdivision); build/bin/dcquad-remesh-bench MESH... — end-to-end timer.
add_executable(dcquad-make-large-input make_large_input.cpp)
target_link_libraries(dcquad-make-large-input PRIVATE dcquad::core CLI11::CLI11 dcquad_warnings)
add_executable(dcquad-remesh-bench remesh_bench.cpp)
target_link_libraries(dcquad-remesh-bench PRIVATE dcquad::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json
  dcquad_warnings)
# Both share the generator of refined inputs (bench/large_input.h); the bench's --scaling mode uses it.
target_sources(dcquad-make-large-input PRIVATE large_input.cpp)
target_sources(dcquad-remesh-bench PRIVATE large_input.cpp)

# build/bin/dcquad-segment-bench MESH... [--method auto|features|sdf] — segmentation steps timed (issue 3).
add_executable(dcquad-segment-bench segment_bench.cpp)
target_link_libraries(dcquad-segment-bench PRIVATE dcquad::segmentation dcquad::core CLI11::CLI11 nlohmann_json::nlohmann_json
  dcquad_warnings)

# build/bin/dcquad-stitching-bench [MESH] — the stitching program (eq. 14): Cbc vs the Bonmin
# reference on the largest shared mesh and on >= 1,500-variable synthetic instances.
add_executable(dcquad-stitching-bench stitching_bench.cpp)
target_link_libraries(dcquad-stitching-bench PRIVATE dcquad::pipeline dcquad::segmentation dcquad::core dcquad_warnings)
target_compile_definitions(dcquad-stitching-bench PRIVATE DCQUAD_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")

# build/bin/dcquad-incremental-bench [--threads T] [--repeats R] [MESH...] — issue 13: full vs
# incremental (--reuse) time after a local edit of each CAD mesh, and the fraction of submeshes reused.
add_executable(dcquad-incremental-bench incremental_bench.cpp)
target_link_libraries(dcquad-incremental-bench PRIVATE dcquad::pipeline nlohmann_json::nlohmann_json dcquad_warnings)
target_compile_definitions(dcquad-incremental-bench PRIVATE DCQUAD_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")

# build/bin/dcquad-kernels-bench — Google Benchmark micro-benchmarks of the hot kernels.
find_package(benchmark CONFIG REQUIRED)
add_executable(dcquad-kernels-bench kernels_bench.cpp)
target_link_libraries(dcquad-kernels-bench PRIVATE dcquad::segmentation dcquad::core benchmark::benchmark dcquad_warnings)

# build/bin/dcquad-template-bench [--repeats R] — issue 5: template path vs general path, time per
# quad and quality on the same procedural submeshes.
add_executable(dcquad-template-bench template_bench.cpp)
target_link_libraries(dcquad-template-bench PRIVATE dcquad::pipeline dcquad::core dcquad_warnings)

# build/bin/dcquad-hex-bench [MESH] [--vertices N] [--threads T] — issue 11: hex-dominant meshing of a
# ~130K-vertex volume (default fandisk), the slides' columns and the time per stage.
add_executable(dcquad-hex-bench hex_bench.cpp)
target_link_libraries(dcquad-hex-bench PRIVATE dcquad::pipeline nlohmann_json::nlohmann_json dcquad_warnings)  # --surface remesh: remesh()
target_compile_definitions(dcquad-hex-bench PRIVATE DCQUAD_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")

# build/bin/dcquad-soak [--seconds S] — bounded soak of dcquad-server (issue 14): several clients
# sending valid, invalid, cancelled and deadline-exceeded jobs; prints jobs accepted / completed /
# failed by reason / lost, RSS over time and open descriptors at start and end. See README "Reliability".
if(TARGET dcquad-server)
  add_executable(dcquad-soak soak.cpp)
  target_link_libraries(dcquad-soak PRIVATE dcquad::server_process dcquad::remote_client CLI11::CLI11 dcquad_warnings)
  target_compile_definitions(dcquad-soak PRIVATE DCQUAD_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes"
    DCQUAD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  add_dependencies(dcquad-soak dcquad-server)
endif()

# build/bin/dcquad-distributed-bench — coordinator + 0/1/2/4 worker processes on loopback (issue 10):
# jobs/s, latency, tasks remote/local; see deploy/README.md "Throughput".
if(TARGET dcquad-server)
  add_executable(dcquad-distributed-bench distributed_bench.cpp)
  target_link_libraries(dcquad-distributed-bench PRIVATE dcquad::server_process dcquad::remote_client CLI11::CLI11
    nlohmann_json::nlohmann_json dcquad_warnings)
  target_compile_definitions(dcquad-distributed-bench PRIVATE DCQUAD_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes"
    DCQUAD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  add_dependencies(dcquad-distributed-bench dcquad-server)
endif()

# build/bin/dcquad-wave-bench [--threads T] MESH... — issue 6: wave vs Blossom on the same unmatched
# submeshes (success rate, refusal reasons, quads, singularities, angle RSD, min scaled Jacobian).
add_executable(dcquad-wave-bench wave_bench.cpp)
target_link_libraries(dcquad-wave-bench PRIVATE dcquad::pipeline dcquad::core dcquad_warnings)
