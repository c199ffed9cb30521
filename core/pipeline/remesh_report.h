#pragma once
// The job report: what `dcquad remesh --report R.json` writes and the service returns.
// The JSON names are a schema later stages extend; keep them.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/mesh/repair.h"
#include "core/metrics/quality.h"

namespace dcquad {

struct SubmeshReport {
  int id = 0;
  std::size_t faces = 0;                // input faces
  std::string cls = "misc";             // matched | repeated | misc
  std::optional<std::string> tmpl;      // rectangle | disc | cylinder
  std::string method = "blossom";       // template | wave | blossom | transfer
  std::string placement = "isotropic";  // blossom's coarse points: linf (frontal) | isotropic
  std::optional<std::string> fallback;  // why the first method was abandoned
  std::size_t quads = 0;
  double ms = 0;
  // Details of the blossom path.
  std::size_t coarse_triangles = 0, matched_pairs = 0, unmatched_triangles = 0;
  std::size_t inserted_for_deviation = 0, forced_collapses = 0;
};

struct CurveReport {
  int id = 0;
  std::array<int, 2> submeshes{};  // -1 for the open boundary
  int kappa = 0;
  double continuous = 0;           // kappa0: the size field's count it was rounded from (eq. 1-2)
  double objective = 0;            // its term 1/2 q (kappa - kappa0)^2 of eq. (14)
  int output_edges = 0;            // edges of the output along the curve (== kappa when stitched)
};

struct StitchingReport {
  std::string solver;
  std::size_t n_integer_vars = 0;
  double objective = 0;
  double solve_ms = 0;
  std::size_t demoted = 0;
};

struct StageTimings {
  double load = 0, segment = 0, fields = 0, stitch = 0, quadrangulate = 0, merge = 0, smooth = 0,
         quality = 0, write = 0, total = 0;
};

struct RemeshReport {
  std::size_t input_vertices = 0, input_faces = 0;
  std::vector<Repair> repairs;
  std::vector<SubmeshReport> submeshes;
  std::vector<CurveReport> curves;
  StitchingReport stitching;
  StageTimings timings_ms;
  unsigned threads = 1;
  double target_edge_length = 0;
  std::size_t target_quads = 0;
  std::optional<QualityReport> quality;
};

nlohmann::json report_to_json(const RemeshReport& report);

}  // namespace dcquad
