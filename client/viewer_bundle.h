#pragma once
// The viewer bundle (viewer/dist/viewer.bundle.js), embedded by CMake into a generated .cpp
// (client/embed_file.cmake). Included only by client/html_report.cpp.

#include <cstddef>

namespace dcquad::client {
extern const char kViewerBundle[];
extern const std::size_t kViewerBundleSize;
}  // namespace dcquad::client
