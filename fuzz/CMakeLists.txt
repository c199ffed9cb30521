# libFuzzer targets (clang only; -DDCQUAD_BUILD_FUZZ=ON with CC=clang-14 CXX=clang++-14), built
# into build/bin/: fuzz_obj, fuzz_off, fuzz_ply, fuzz_stl (one per reader, both encodings),
# fuzz_repair (validation and repair), fuzz_upload (the chunked-upload decoder), fuzz_options
# (options parsing). scripts/fuzz.sh TARGET SECONDS runs one with its seeds and dictionary.
#
# The code under test is compiled here again, from the same sources, with coverage
# instrumentation and ASan+UBSan (only what the targets need; the rest of the project builds as
# usual and is linked uninstrumented: protobuf/gRPC-generated code, OpenMesh, ...).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DCQUAD_BUILD_FUZZ needs clang (CC=clang-14 CXX=clang++-14)")
endif()

set(DCQUAD_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g -O1)

# The mesh core the readers and repair need (no solver, no OpenMesh code).
add_library(dcquad_fuzz_mesh STATIC
  ${PROJECT_SOURCE_DIR}/core/error.cpp
  ${PROJECT_SOURCE_DIR}/core/mesh/io.cpp
  ${PROJECT_SOURCE_DIR}/core/mesh/io_obj.cpp
  ${PROJECT_SOURCE_DIR}/core/mesh/io_off.cpp
  ${PROJECT_SOURCE_DIR}/core/mesh/io_ply.cpp
  ${PROJECT_SOURCE_DIR}/core/mesh/io_stl.cpp
  ${PROJECT_SOURCE_DIR}/core/mesh/io_msh.cpp
  ${PROJECT_SOURCE_DIR}/core/mesh/limits.cpp
  ${PROJECT_SOURCE_DIR}/core/mesh/repair.cpp
)
target_include_directories(dcquad_fuzz_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(dcquad_fuzz_mesh PUBLIC ${DCQUAD_FUZZ_FLAGS})
target_link_options(dcquad_fuzz_mesh PUBLIC -fsanitize=address,undefined)
target_link_libraries(dcquad_fuzz_mesh PUBLIC Eigen3::Eigen PRIVATE dcquad_warnings)

function(dcquad_add_fuzzer name source lib)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${lib} dcquad_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(DCQUAD_FUZZERS ${DCQUAD_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

foreach(format obj off ply stl)
  string(TOUPPER ${format} upper)
  string(SUBSTRING ${upper} 0 1 first)
  string(SUBSTRING ${format} 1 -1 rest)
  dcquad_add_fuzzer(fuzz_${format} fuzz_reader.cpp dcquad_fuzz_mesh)
  target_compile_definitions(fuzz_${format} PRIVATE DCQUAD_FUZZ_FORMAT=k${first}${rest})
endforeach()
dcquad_add_fuzzer(fuzz_repair fuzz_repair.cpp dcquad_fuzz_mesh)
if(DCQUAD_BUILD_SERVICE)
  find_package(OpenSSL REQUIRED)
  # The server's pure decoding: conversion, upload assembly, status mapping.
  add_library(dcquad_fuzz_server STATIC
    ${PROJECT_SOURCE_DIR}/server/convert.cpp
    ${PROJECT_SOURCE_DIR}/server/upload.cpp
    ${PROJECT_SOURCE_DIR}/server/status_mapping.cpp
  )
  target_link_libraries(dcquad_fuzz_server
    PUBLIC dcquad_fuzz_mesh dcquad::proto gRPC::grpc++ OpenMeshCore nlohmann_json::nlohmann_json
           OpenSSL::Crypto spdlog::spdlog
    PRIVATE dcquad_warnings)
  dcquad_add_fuzzer(fuzz_upload fuzz_upload.cpp dcquad_fuzz_server)
  dcquad_add_fuzzer(fuzz_options fuzz_options.cpp dcquad_fuzz_server)
endif()
add_custom_target(dcquad_fuzzers DEPENDS ${DCQUAD_FUZZERS})
