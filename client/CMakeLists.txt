# build/bin/dcquad — the command-line client: runs the pipeline locally (remesh, metrics).
add_executable(dcquad main.cpp)
target_link_libraries(dcquad PRIVATE dcquad::pipeline CLI11::CLI11 spdlog::spdlog dcquad_warnings)
target_compile_definitions(dcquad PRIVATE DCQUAD_VERSION="${PROJECT_VERSION}")
if(DCQUAD_BUILD_SERVICE)  # remote mode: remesh --server, jobs, attach, cancel
  target_link_libraries(dcquad PRIVATE dcquad::remote_cli)
  target_compile_definitions(dcquad PRIVATE DCQUAD_REMOTE=1)
endif()

# The HTML report (client/html_report.h) embeds the committed viewer bundle (viewer/, esbuild).
set(DCQUAD_VIEWER_BUNDLE ${PROJECT_SOURCE_DIR}/viewer/dist/viewer.bundle.js)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp
  COMMAND ${CMAKE_COMMAND} -DIN=${DCQUAD_VIEWER_BUNDLE} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp
          -DSYMBOL=kViewerBundle -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  DEPENDS ${DCQUAD_VIEWER_BUNDLE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  COMMENT "Embedding viewer/dist/viewer.bundle.js")
find_package(ZLIB REQUIRED)
target_sources(dcquad PRIVATE html_report.cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp)
target_include_directories(dcquad PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dcquad PRIVATE ZLIB::ZLIB)
