# GoogleTest suite, run by ctest. One test executable per module; integration tests read the real
# meshes of ../shared/data/meshes (falling back to data/ when ../shared is absent).
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

if(EXISTS ${PROJECT_SOURCE_DIR}/../shared/data/meshes)
  get_filename_component(DCQUAD_MESH_DIR ${PROJECT_SOURCE_DIR}/../shared/data/meshes ABSOLUTE)
else()
  set(DCQUAD_MESH_DIR ${PROJECT_SOURCE_DIR}/data)
endif()
message(STATUS "dcquad tests read meshes from ${DCQUAD_MESH_DIR}")

# dcquad_add_test(NAME SOURCES... LIBS ...)
function(dcquad_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} test_util.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} dcquad_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DCQUAD_MESH_DIR="${DCQUAD_MESH_DIR}" DCQUAD_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    DCQUAD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endfunction()

foreach(module io repair metrics)  # BOOTSTRAP-GUARD
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}_test.cpp)
    dcquad_add_test(dcquad_${module}_test SOURCES ${module}_test.cpp LIBS dcquad::core)
  endif()
endforeach()
