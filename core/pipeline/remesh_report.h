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
  std::optional<int> representative;    // in a repeated group: its representative (itself for the representative)
  std::size_t quads = 0;
  double ms = 0;
  // Details of the blossom path.
  std::size_t coarse_triangles = 0, matched_pairs = 0, unmatched_triangles = 0;
  std::size_t inserted_for_deviation = 0, forced_collapses = 0;
  std::size_t removed_stars = 0;  // folded valence-2/3 stars removed after smoothing (core/merge/star_cleanup.h)
  // Incremental re-meshing (issue 13).
  std::string hash;                   // identity of its geometry and options: the result cache's key
  std::string geometry_hash;          // identity of its geometry alone
  bool reused = false;                // its quads come from the previous run (not quadrangulated)
  std::string reuse_reason;           // why (not) reused: "hash match", "changed", "option changed", ...
  std::optional<std::string> result;  // digest of its cached result (what a later --reuse checks)
};

struct CurveReport {
  int id = 0;
  std::array<int, 2> submeshes{};  // -1 for the open boundary
  int kappa = 0;
  double continuous = 0;           // kappa0: the size field's count it was rounded from (eq. 1-2)
  double objective = 0;            // its term 1/2 q (kappa - kappa0)^2 of eq. (14)
  int output_edges = 0;            // edges of the output along the curve (== kappa when stitched)
  std::string identity;            // hash of its quantised polyline (incremental re-meshing)
  bool fixed = false;              // its kappa was kept from the previous run
};

struct ReuseReport {
  bool requested = false;     // a previous run was given
  std::size_t reused = 0;     // submeshes whose quads were reused
  std::size_t remeshed = 0;   // submeshes quadrangulated whole
  std::size_t patched = 0;    // changed submeshes of which only the edited patch was re-meshed
  std::size_t released = 0;   // reusable submeshes re-meshed because the fixed counts were infeasible
  std::size_t cached = 0;     // results written to the cache by this run
  // The segmentation of this run: "full", or "incremental" (the previous run's partition kept
  // away from the edit, segmentation/incremental_segmentation.h) with its figures.
  std::string segmentation = "full";
  std::size_t kept_submeshes = 0;   // incremental: previous submeshes none of whose faces changed
  std::size_t changed_faces = 0;    // incremental: input faces not in the previous partition
  std::optional<std::string> partition;  // key of this run's face partition in the result cache
};

struct StitchingReport {
  std::string solver;
  std::size_t n_integer_vars = 0;
  double objective = 0;
  double solve_ms = 0;
  std::size_t demoted = 0;
};

// The fields stage (core/pipeline/fields_stage.h).
struct FieldReport {
  std::string size_mode = "uniform";  // uniform | curvature | density
  bool anisotropic = false;
  double min_edge_length = 0, max_edge_length = 0;  // the output edge length over the vertices (input units)
  double expected_quads = 0;                        // the quads the size field asks for (SizeField)
  bool cross_field = false;                         // computed on the whole mesh
  std::size_t singularities = 0;                    // of the cross field, interior vertices
  double total_index = 0;                           // their index sum
  double curl_energy_before = 0, curl_energy_after = 0;  // anisotropic only
};

struct StageTimings {
  double load = 0, segment = 0, fields = 0, stitch = 0, quadrangulate = 0, merge = 0, smooth = 0,
         quality = 0, write = 0, total = 0;
  double patch = 0;  // incremental: re-meshing the edited patches of changed submeshes (core/pipeline/patch_remesh.h)
};

// A mirror-symmetric run (RemeshOptions::symmetry): the half on the positive side of the plane was
// remeshed (the submeshes, curves and stitching of this report are that half's) and glued to its
// reflection.
struct SymmetryReport {
  std::string source;                 // "auto" (detected) | "plane" (given)
  std::array<double, 4> plane{};      // a, b, c, d of ax + by + cz = d, (a, b, c) unit
  double input_mean_distance = 0;     // the input against its reflection, x diagonal
  double input_hausdorff = 0;         // ditto, the Hausdorff distance
  double output_hausdorff = 0;        // the output against its reflection, measured, x diagonal
  std::size_t half_faces = 0;         // triangles of the half that was remeshed
  std::size_t seam_vertices = 0, seam_edges = 0;  // shared by both halves, on the plane
  double cut_ms = 0, glue_ms = 0;
};

struct RemeshReport {
  std::size_t input_vertices = 0, input_faces = 0;
  // The bounding-box diagonal that scales tolerances and max_deviation (the previous run's in an
  // incremental run, when the input's own is within a factor 2 of it).
  double input_diagonal = 0;
  std::vector<Repair> repairs;
  std::vector<SubmeshReport> submeshes;
  std::vector<CurveReport> curves;
  StitchingReport stitching;
  StageTimings timings_ms;
  unsigned threads = 1;
  // Options the run did not follow as asked, each with the reason (e.g. "templates off:
  // --quad-dominant gives one edge per sample gap on every curve, which the templates do not").
  std::vector<std::string> overridden;
  double target_edge_length = 0;
  std::size_t target_quads = 0;
  FieldReport fields;
  std::optional<QualityReport> quality;
  // "full": quality's distances sampled over the whole output; "remeshed": over the re-meshed
  // submeshes only, combined with the previous run's (RemeshOptions::reuse_quality).
  std::string quality_distances = "full";
  ReuseReport reuse;
  std::optional<SymmetryReport> symmetry;  // set for a mirror-symmetric run
};

nlohmann::json report_to_json(const RemeshReport& report);

}  // namespace dcquad
