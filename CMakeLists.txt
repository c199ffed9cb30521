cmake_minimum_required(VERSION 3.25)
project(dcquad VERSION 0.1.0 LANGUAGES CXX)

# ---- options -------------------------------------------------------------------------------
option(DCQUAD_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(DCQUAD_BUILD_SERVICE "Build proto/, server/ (needs gRPC and Protobuf)" ON)
option(DCQUAD_BUILD_TESTS "Build the GoogleTest suite under tests/" ON)
option(DCQUAD_BUILD_FUZZ "Build the libFuzzer targets under fuzz/ (needs clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings for project targets only (not for generated protobuf code).
add_library(dcquad_warnings INTERFACE)
target_compile_options(dcquad_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(DCQUAD_WERROR)
  # GCC 12 reports maybe-uninitialized inside OpenMesh's inlined property code (deps.md).
  target_compile_options(dcquad_warnings INTERFACE -Werror -Wno-error=maybe-uninitialized)
endif()

# ---- dependencies (Debian 12 packages; see scripts/setup.sh) --------------------------------
# CONFIG first for OpenMesh, Eigen and TBB: CGAL's Find modules would shadow them otherwise.
find_package(OpenMesh CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(lemon CONFIG REQUIRED)
add_library(dcquad_lemon INTERFACE)
target_include_directories(dcquad_lemon SYSTEM INTERFACE ${LEMON_INCLUDE_DIRS})

# ---- targets: one per folder, no cycles ----------------------------------------------------
add_subdirectory(core)          # dcquad::core        (mesh, fields, stitching, quads, merge, metrics)
add_subdirectory(segmentation)  # dcquad::segmentation (-> core)
add_subdirectory(core/pipeline) # dcquad::pipeline    (-> segmentation, core): the remesh driver
add_subdirectory(client)        # build/bin/dcquad    (-> pipeline)
if(DCQUAD_BUILD_SERVICE)
  find_package(Protobuf REQUIRED)
  find_package(gRPC CONFIG REQUIRED)
  add_subdirectory(proto)       # dcquad::proto       (generated code only)
  add_subdirectory(server)      # build/bin/dcquad-server
  add_subdirectory(client/remote)  # dcquad::remote_client (the CLI's remote mode)
endif()
option(DCQUAD_BUILD_BENCH "Build bench/ (end-to-end timer, large inputs, stitching, service load test)" ON)
if(DCQUAD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DCQUAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DCQUAD_BUILD_FUZZ)
  add_subdirectory(fuzz)        # build/bin/fuzz_* (libFuzzer; see scripts/fuzz.sh)
endif()
