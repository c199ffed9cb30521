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

foreach(module io repair metrics stitching quad param)
  dcquad_add_test(dcquad_${module}_test SOURCES ${module}_test.cpp LIBS dcquad::core)
endforeach()
dcquad_add_test(dcquad_segmentation_test SOURCES segmentation_test.cpp LIBS dcquad::segmentation)
dcquad_add_test(dcquad_segmentation_sdf_test SOURCES segmentation_sdf_test.cpp LIBS dcquad::segmentation)
dcquad_add_test(dcquad_pipeline_test SOURCES pipeline_test.cpp LIBS dcquad::pipeline)
add_dependencies(dcquad_pipeline_test dcquad)  # the CLI tests run build/bin/dcquad
dcquad_add_test(dcquad_stitching_miqp_test SOURCES stitching_miqp_test.cpp LIBS dcquad::core)
dcquad_add_test(dcquad_fields_test SOURCES fields_test.cpp LIBS dcquad::core)
dcquad_add_test(dcquad_template_test SOURCES template_test.cpp LIBS dcquad::core)
dcquad_add_test(dcquad_frontal_test SOURCES frontal_test.cpp LIBS dcquad::pipeline)
dcquad_add_test(dcquad_hex_test SOURCES hex_test.cpp LIBS dcquad::pipeline)  # issue 11: core/hex (kRemesh: remesh())
dcquad_add_test(dcquad_hex_exact_test SOURCES hex_exact_test.cpp LIBS dcquad::core)  # issue 11: greedy vs exact
dcquad_add_test(dcquad_hex_frame_test SOURCES hex_frame_test.cpp LIBS dcquad::core)  # issue 11: volume frame field
dcquad_add_test(dcquad_incremental_test SOURCES incremental_test.cpp LIBS dcquad::pipeline)  # issue 13
dcquad_add_test(dcquad_scale_test SOURCES scale_test.cpp ${PROJECT_SOURCE_DIR}/bench/large_input.cpp LIBS dcquad::core)  # issue 9
if(DCQUAD_BUILD_SERVICE)  # issue 13: reuse_job_id through the server's JobStore
  target_link_libraries(dcquad_incremental_test PRIVATE dcquad_server_lib)
  target_compile_definitions(dcquad_incremental_test PRIVATE DCQUAD_INCREMENTAL_SERVICE_TEST=1)
endif()
dcquad_add_test(dcquad_wave_test SOURCES wave_test.cpp LIBS dcquad::pipeline)  # issue 6: core/quad/wave_quad
dcquad_add_test(dcquad_symmetry_test SOURCES symmetry_test.cpp LIBS dcquad::pipeline)  # issue 6: --symmetry
dcquad_add_test(dcquad_smooth_test SOURCES smooth_test.cpp LIBS dcquad::core)  # issue 9: smoothing, untangling, ear split
if(DCQUAD_BUILD_SERVICE)
  dcquad_add_test(dcquad_service_test SOURCES service_test.cpp LIBS dcquad_server_lib dcquad::remote_client spdlog::spdlog)
  add_dependencies(dcquad_service_test dcquad)  # attach --html runs build/bin/dcquad
  dcquad_add_test(dcquad_reliability_test SOURCES reliability_test.cpp LIBS dcquad_server_lib dcquad::server_process dcquad::remote_client spdlog::spdlog)
  add_dependencies(dcquad_reliability_test dcquad-server)  # the SIGKILL test runs build/bin/dcquad-server
  # issue 10: coordinator + worker processes of build/bin/dcquad-server on loopback
  dcquad_add_test(dcquad_distributed_test SOURCES distributed_test.cpp LIBS dcquad_server_lib dcquad::server_process dcquad::remote_client)
  add_dependencies(dcquad_distributed_test dcquad-server)
endif()

# deploy/k8s renders with kustomize (issue 10); skipped (code 77) when kubectl is absent.
add_test(NAME dcquad_deploy_kustomize_test COMMAND bash ${PROJECT_SOURCE_DIR}/deploy/check_manifests.sh)
set_tests_properties(dcquad_deploy_kustomize_test PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

# The HTML report in a real browser (issue 12): headless Debian chromium opens the report of a
# fandisk job via the DevTools pipe (tests/html_report_test.py, Python standard library only).
# Skipped (code 77) when /usr/bin/chromium is absent; screenshots go to build/html_report_test/.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME dcquad_html_report_test
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/html_report_test.py
            --dcquad $<TARGET_FILE:dcquad> --mesh ${DCQUAD_MESH_DIR}/fandisk.off
            --workdir ${PROJECT_BINARY_DIR}/html_report_test --timeout 120)
  set_tests_properties(dcquad_html_report_test PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77)
endif()
