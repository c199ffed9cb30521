#pragma once
// The exact counterpart of select_compatible() (core/hex/recombine.h): the slides' view of
// recombination as a maximum-weight clique of the compatibility graph, i.e. a maximum-weight
// independent set of the conflict graph, solved as a 0-1 program by Cbc (COIN-OR):
//
//   max sum_i w_i x_i   s.t.  sum_{i holds t} x_i <= 1        for every tetrahedron t in >= 2 candidates,
//                             x_a + x_b <= 1                   for every pair (a, b) that shares a boundary
//                                                              triangle on different faces and no tetrahedron,
//                             x_i in {0, 1}.
//
// The conflicts are exactly select_compatible()'s two rules (a shared tetrahedron; a boundary
// triangle held by two different element faces — a matched quad, the same face on both sides, is
// no conflict), so the greedy pass's selection is a feasible point of this program, and the exact
// optimum bounds what any order of the greedy pass can reach. It is meant for small cases (a few
// thousand candidates): the greedy pass is what the mesher runs, and this is how it is checked
// (tests/hex_exact_test.cpp) or, on request, what a small mesh gets (RecombineOptions::hex_selection).
// Deterministic: Cbc runs single-threaded with a fixed seed; ties between equal optima are Cbc's.
// Thread-safety: re-entrant (each call builds its own solver objects).

#include <cstddef>
#include <string>
#include <vector>

#include "core/hex/recombine.h"

namespace dcquad {

// Conflict pairs (a < b) of `candidates` under select_compatible()'s rules, sorted.
std::vector<std::pair<std::size_t, std::size_t>> candidate_conflicts(const std::vector<ElementCandidate>& candidates);

// True when no two of `selected` (indices into `candidates`) conflict.
bool selection_is_compatible(const std::vector<ElementCandidate>& candidates, const std::vector<std::size_t>& selected);

struct ExactSelection {
  std::vector<std::size_t> selected;  // indices into the candidates, increasing
  double objective = 0;               // sum of the selected weights
  double bound = 0;                   // Cbc's best bound (= objective when proven optimal)
  bool proven_optimal = false;        // false: the time limit stopped Cbc (selected is its incumbent)
  std::size_t conflict_rows = 0;      // tetrahedron rows + pair rows given to Cbc
  double ms = 0;                      // wall time of the solve
  std::string status;                 // "optimal", "time limit", "no candidates"
};

// \pre weight.size() == candidates.size(), weights >= 0 and finite.
// `incumbent` (optional, e.g. the greedy selection) is given to Cbc as a starting solution.
// \throw Error(kInvalidInput) on a size mismatch or a bad weight; Error(kSolver) if Cbc returns a
// selection that breaks a rule (a bug).
ExactSelection select_compatible_exact(const std::vector<ElementCandidate>& candidates, const std::vector<double>& weight,
                                       double time_limit_s = 60, const std::vector<std::size_t>& incumbent = {});

}  // namespace dcquad
