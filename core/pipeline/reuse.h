#pragma once
// What incremental re-meshing (issue 13) needs from a previous run: the identities of its
// submeshes and curves, with the digest of each submesh's cached result, read back from that
// run's job report (`dcquad remesh ... --report R.json`, or a finished server job's report).
// remesh() matches the new input's submeshes to these by hash; see RemeshOptions::reuse.
// Thread-safety: pure functions.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace dcquad {

struct PreviousSubmesh {
  std::string hash;           // identity of geometry and options (the cache key)
  std::string geometry_hash;  // identity of the geometry alone (tells "changed" from "option changed")
  std::optional<std::string> result;  // digest of its cached result, if it was cached
};

struct PreviousCurve {
  std::string identity;  // hash_curve() id
  int kappa = 0;
};

struct PreviousRun {
  double edge_length = 0;      // the previous target edge length h (reused when the target is unchanged)
  std::size_t target_quads = 0;
  double diagonal = 0;         // the previous run's scale of tolerances (report input.diagonal)
  std::vector<PreviousSubmesh> submeshes;
  std::vector<PreviousCurve> curves;
  // Its quality distances (x its input's bounding-box diagonal), if it computed them.
  std::optional<double> hausdorff, mean_distance;
  // The key of its face partition in the result cache (report reuse.partition), if it stored one:
  // the new run's segmentation keeps it away from the edit (segmentation/incremental_segmentation.h).
  std::optional<std::string> partition;
};

// \throw Error(kInvalidInput) if `report` is not a job report with submesh hashes (e.g. one
// written before issue 13, or another JSON document).
PreviousRun previous_run_from_json(const nlohmann::json& report);

}  // namespace dcquad
