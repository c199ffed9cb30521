#pragma once
// The self-contained HTML job report (issue 12): one file that any browser opens offline, with
// the output (and optionally the input) mesh embedded as zlib-deflated, base64 typed arrays, the
// job report's tables, and the three.js viewer of viewer/ (bundled by esbuild, embedded by CMake).
// Page contract: window.dcquadViewer = {ready, counts: {submeshes, curves, quads, singularities},
// setMode(name)}; see README "HTML report".
// Figures (histograms, singularities, per-quad scaled Jacobian and angle deviation) are computed
// here from the full meshes; only the *displayed* input is decimated beyond max_input_faces.
// Thread-safety: re-entrant; no global state.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/mesh/indexed_mesh.h"

namespace dcquad::client {

struct HtmlReportInput {
  const IndexedMesh* output = nullptr;               // required: the all-quad output
  const IndexedMesh* input = nullptr;                // optional: the input surface (shown as is or as a proxy)
  const nlohmann::json* report = nullptr;            // optional: report_to_json() of the job
  std::vector<int> face_submesh;                     // #F of output, or empty (submesh unknown)
  std::vector<std::vector<std::uint32_t>> curves;    // per curve: output vertex ids along it
  std::string title = "dcquad report";
};

struct HtmlReportOptions {
  std::size_t max_input_faces = 200000;  // beyond this the displayed input is a vertex-clustered proxy
};

// The page as one string. \throw Error(kInvalidInput) if output is null, not all-quad, or an index is
// out of range; Error(kInternal) if compression fails.
std::string render_html_report(const HtmlReportInput& input, const HtmlReportOptions& options = {});

// render_html_report() written to `path`. \throw as render_html_report, Error(kIo) if it cannot write.
void write_html_report(const std::string& path, const HtmlReportInput& input, const HtmlReportOptions& options = {});

}  // namespace dcquad::client
