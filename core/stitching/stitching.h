#pragma once
// Stitching (Zhang et al., sec. 4): integer quad-edge counts kappa[C] on every curve, so that the
// independently remeshed submeshes meet edge to edge. This version serves the full-quad path of
// the foundation: every curve gets kappa = 2 n, n >= 1 coarse segments, so every curve and every
// submesh boundary is even (the parity condition of eq. 4 holds by construction); n minimises
// sum_C w_C (n_C - L_C / (2h))^2 (w_C = 1 / max(1, L_C / 2h)) subject to every boundary loop having
// at least 3 coarse segments and every curve at least its min_segments. With the separable convex objective, rounding then raising the
// cheapest curve of each deficient loop one step at a time is exact for a single loop; for loops
// that share curves it is the greedy of the same order (reported as solver "greedy-rounding").
// Thread-safety: re-entrant; no global state.

#include <cstdint>
#include <string>
#include <vector>

namespace dcquad {

struct StitchingLoop {
  std::vector<std::uint32_t> curves;  // curve ids along one submesh boundary loop
};

struct StitchingInput {
  std::vector<double> curve_lengths;  // #C lengths (input units)
  std::vector<bool> curve_closed;     // #C: a closed curve needs 3 segments alone
  std::vector<int> min_segments;      // #C or empty: least coarse segments per curve (geometry)
  std::vector<StitchingLoop> loops;   // all boundary loops of all submeshes
  double edge_length = 0;             // target length of one output edge along a curve (units)
};

struct StitchingOptions {
  int min_loop_segments = 3;  // coarse segments per loop (a triangle at least)
};

struct StitchingResult {
  std::vector<int> kappa;         // #C output edge counts, even, >= 2
  std::string solver;             // "greedy-rounding"
  std::size_t n_integer_vars = 0; // number of curves
  double objective = 0;           // sum_C w_C (n_C - t_C)^2 at the solution
  std::size_t raised = 0;         // unit raises made to satisfy the loop constraints
};

// \throw Error(kInvalidInput) when edge_length <= 0 or sizes disagree.
StitchingResult solve_stitching(const StitchingInput& input, const StitchingOptions& options = {});

}  // namespace dcquad
