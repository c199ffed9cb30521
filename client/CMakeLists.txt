# build/bin/dcquad — the command-line client: runs the pipeline locally (remesh, metrics, view)
# and, with the service, remotely (remesh --server, jobs, attach, cancel).

# dcquad::html_report — the self-contained HTML job report (client/html_report.h); it embeds the
# committed viewer bundle (viewer/, built with esbuild).
set(DCQUAD_VIEWER_BUNDLE ${PROJECT_SOURCE_DIR}/viewer/dist/viewer.bundle.js)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp
  COMMAND ${CMAKE_COMMAND} -DIN=${DCQUAD_VIEWER_BUNDLE} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp
          -DSYMBOL=kViewerBundle -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  DEPENDS ${DCQUAD_VIEWER_BUNDLE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  COMMENT "Embedding viewer/dist/viewer.bundle.js")
find_package(ZLIB REQUIRED)
add_library(dcquad_html_report STATIC html_report.cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp)
add_library(dcquad::html_report ALIAS dcquad_html_report)
target_include_directories(dcquad_html_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dcquad_html_report
  PUBLIC dcquad::core nlohmann_json::nlohmann_json
  PRIVATE ZLIB::ZLIB dcquad_warnings)

add_executable(dcquad main.cpp)
target_sources(dcquad PRIVATE segment_command.cpp)  # dcquad segment (issue 3)
target_sources(dcquad PRIVATE hexmesh_command.cpp)  # dcquad hexmesh (issue 11)
target_link_libraries(dcquad PRIVATE dcquad::pipeline dcquad::html_report CLI11::CLI11 spdlog::spdlog dcquad_warnings)
target_compile_definitions(dcquad PRIVATE DCQUAD_VERSION="${PROJECT_VERSION}")
if(DCQUAD_BUILD_SERVICE)  # remote mode: remesh --server, jobs, attach, cancel
  target_link_libraries(dcquad PRIVATE dcquad::remote_cli)
  target_compile_definitions(dcquad PRIVATE DCQUAD_REMOTE=1)
endif()
