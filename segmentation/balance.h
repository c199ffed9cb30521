#pragma once
// Balance for the worker pool (issue 3): every submesh larger than the size cap (faces, or area)
// is split into k balanced, edge-connected parts, k the fewest parts whose mean stays within the
// cap with the allowed imbalance, so that no single quadrangulation task dominates the parallel
// run. Splitters:
//   kMetis    — METIS 5.1 `METIS_PartGraphKway` on the submesh's face dual graph (vertex weights:
//               1 per face, plus the face area as a second constraint when max_area is set;
//               contiguous parts, fixed seed: deterministic);
//   kGeodesic — the competing-Dijkstra bisection of segment_by_features (split_into_bounded_discs).
// Last, every submesh that is still not a disc (or, with keep_cylinders, an annulus) or over the
// cap goes through split_into_bounded_discs, so the result is discs (and kept annuli) within the
// caps whatever the splitter did.
// Thread-safety: re-entrant; single-threaded; METIS keeps no global state.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/mesh/mesh_types.h"
#include "core/run_context.h"

namespace dcquad {

enum class BalanceSplitter { kMetis, kGeodesic };

struct BalanceOptions {
  std::size_t max_faces = 20000;       // cap on input faces per submesh (>= 1)
  std::optional<double> max_area;      // cap on area per submesh (input units^2, > 0)
  BalanceSplitter splitter = BalanceSplitter::kMetis;
  double imbalance = 0.05;             // allowed excess of a part over the mean (METIS ufactor), in [0.001, 1]
  int seed = 1;                        // METIS_OPTION_SEED
  bool keep_cylinders = false;         // annuli within the caps stay whole (open cylinders), as in
                                       // segment_by_features; an annulus over a cap is split
};

struct BalanceResult {
  std::vector<int> face_label;     // #F submesh id per face, 0..submesh_count-1 (lowest-face order)
  int submesh_count = 0;
  BalanceSplitter splitter = BalanceSplitter::kMetis;  // the splitter that ran (as asked)
  std::size_t oversized = 0;       // input submeshes over a cap
  std::size_t added_parts = 0;     // submeshes added by the splitter
  std::size_t disc_bisections = 0; // cuts made afterwards to reach discs within the caps
};

// Input labels: #F, >= 0 (a label's faces may be disconnected: each piece counts on its own).
// \throw Error(kInvalidInput) for bad labels or options; Error(kSolver) if METIS reports an error;
// Error(kCancelled) when the context asks to stop (polled per oversized submesh).
BalanceResult balance_submeshes(const TriMesh& mesh, const std::vector<int>& face_label,
                                const BalanceOptions& options = {}, const RunContext& context = {});

// "metis" or "geodesic".
const char* balance_splitter_name(BalanceSplitter splitter);

}  // namespace dcquad
