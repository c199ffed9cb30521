#pragma once
// Stitching (Zhang et al., sec. 4): integer quad-edge counts kappa[C] on every curve, so that the
// independently remeshed submeshes meet edge to edge.
//
// The constraints of the paper, assembled into A kappa = 0 over positive integers (eq. 7):
//   - a matched submesh (a quad template) ties each curve of its boundary to the subdivision
//     numbers sigma[s] >= 1 of its template's quad strips: kappa[C] = sum_s m[C][s] sigma[s]
//     (eqs. 1, 5, and the quad-strip condensation of sec. 4.3: one sigma per strip);
//   - an unmatched curve keeps its own kappa[C] (eq. 2);
//   - parity (eq. 4): with ParityMode::kPerSubmesh, sum_{C in dM} kappa[C] = 2 kappa[M] for every
//     unmatched submesh; with ParityMode::kEveryCurveEven (the full-quad path), kappa[C] = 2 n[C]
//     for every curve. Both are rows of the same integer program;
//   - a repeated pair (sec. 4.4) asks its corresponding curves for equal counts. The paper states
//     it as the soft energy (8) on the log size field; the transfer of one quad mesh onto the other
//     needs equal counts, so it is a hard row kappa[a] = kappa[b] here;
//   - every unmatched loop has at least min_loop_segments coarse segments, every curve at least its
//     min_segments (sag bound), so that the quadrangulator gets a usable polygon.
// Feasibility (sec. 4.3): the matched submeshes are added one by one, in id order; one whose rows
// leave A kappa = 0 without a non-zero solution (exact integer echelon form, no floating point) or
// without a positive one (LP) is demoted to unmatched, with the reason recorded.
// Objective (eq. 14): min 1/2 sum_C q_C (kappa_C - kappa0_C)^2, with kappa0 the continuous counts of
// the size field and q the diagonal of G^T H G (stitching_targets() in core/fields/size_field.h
// derives both). Solved exactly by Cbc (a MILP whose convex objective is linearised between integer
// breakpoints, which is exact at integers) or by Bonmin (the MIQP itself, the reference), after
// exact reductions: equal-count rows merge variables, independent parts are solved apart, and a
// part is solved by rounding or as a minimum-cost T-join (parity rows) when that is provably optimal.
// Thread-safety: re-entrant; no global state. The solvers run single-threaded.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace dcquad {

struct StitchingLoop {
  std::vector<std::uint32_t> curves;  // curve ids along one submesh boundary loop
};

enum class SubmeshClass {
  kUnmatched,  // remeshed freely (misc or repeated): its boundary must be even (eq. 4)
  kMatched,    // remeshed by subdividing a quad template: its curves follow the template strips
};

// kappa[curve] = sum over uses of multiplicity * sigma[strip] (strip ids local to the submesh).
struct StripUse {
  std::uint32_t strip = 0;
  int multiplicity = 1;  // template boundary edges of this strip lying on the curve, >= 1
};
struct MatchedCurve {
  std::uint32_t curve = 0;
  std::vector<StripUse> strips;
};

// What an unmatched submesh asks of each of its loops, beyond an even count.
enum class LoopParity {
  kEven,            // sum over the loop of kappa even (every curve even already gives it)
  kMultipleOfFour,  // sum of kappa = 0 mod 4: the Blossom-Quad path, whose coarse mesh has kappa/2
                    // edges per curve, so that an odd sum(kappa)/2 (odd triangle count) cannot occur
};

struct StitchingSubmesh {
  SubmeshClass kind = SubmeshClass::kUnmatched;
  // Unmatched only, with ParityMode::kEveryCurveEven (ignored otherwise): kMultipleOfFour adds the
  // row sum_{C in loop} n[C] = 2 k per loop, except on loops with a curve that a template or
  // repeated-pair row names (those would join Cbc parts; such loops stay only even). When the rows
  // leave the program infeasible (fixed counts), the solve is repeated without them and
  // StitchingResult says so.
  LoopParity loop_parity = LoopParity::kEven;
  std::vector<StitchingLoop> loops;  // its boundary loops
  std::size_t n_strips = 0;          // matched: quad strips of the template
  std::vector<MatchedCurve> matched_curves;  // matched: one entry per boundary curve
};

// Two repeated submeshes: curves[i] = (curve of a, corresponding curve of b).
struct RepeatedPair {
  std::uint32_t a = 0, b = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> curves;
};

struct StitchingInput {
  std::vector<double> curve_lengths;  // #C lengths (input units)
  std::vector<bool> curve_closed;     // #C: a closed curve needs min_loop_segments alone
  std::vector<int> min_segments;      // #C or empty: least coarse segments (kappa / 2) per curve
  // Continuous counts kappa0 and weights q (#C each, or empty: kappa0 = L / edge_length and
  // q = 1 / (2 max(1, kappa0 / 2)), the uniform size field).
  std::vector<double> curve_targets;
  std::vector<double> curve_weights;
  double edge_length = 0;  // output edge length along curves when curve_targets is empty (units)
  // The submeshes. Empty: every entry of `loops` is an unmatched submesh with that one loop.
  std::vector<StitchingSubmesh> submeshes;
  std::vector<StitchingLoop> loops;
  std::vector<RepeatedPair> repeated;
  // #C or empty: counts that must be kept (incremental re-meshing: curves of reused submeshes).
  // A fixed count is a constraint of the same program (its variable is substituted in every row);
  // a fix that leaves the program infeasible (odd under kEveryCurveEven, below the curve's
  // minimum, or against the other rows) makes the solve throw Error(kSolver).
  std::vector<std::optional<int>> fixed_kappa;
};

enum class ParityMode {
  kEveryCurveEven,  // kappa[C] = 2 n[C]: the full-quad path (coarse samples on even points)
  kPerSubmesh,      // sum over each unmatched submesh's boundary = 2 kappa[M] (eq. 4)
};

enum class StitchingSolver {
  kCbc,     // exact MILP reformulation (default; fast)
  kBonmin,  // the MIQP of eq. (14), branch and bound over Ipopt (reference)
};

struct StitchingOptions {
  int min_loop_segments = 3;                     // coarse segments per unmatched loop (a triangle at least)
  ParityMode parity = ParityMode::kEveryCurveEven;  // which parity rows
  StitchingSolver solver = StitchingSolver::kCbc;   // which exact solver
  double time_limit_s = 60;                      // per solve; the best solution so far is kept
  // Exact reductions before the solver (equal-count rows merged, independent parts solved apart,
  // parts solved by rounding or as a T-join when that is provably optimal, Cbc for the rest).
  // false: the whole program goes to the solver in one piece (the benchmark's reference path).
  bool presolve = true;
};

struct Demotion {
  std::uint32_t submesh = 0;
  std::string reason;
};

struct StitchingResult {
  std::vector<int> kappa;                     // #C output edge counts
  std::vector<double> continuous;             // #C kappa0 it was rounded from
  std::vector<double> curve_objective;        // #C 1/2 q_C (kappa_C - kappa0_C)^2
  std::vector<std::vector<int>> strip_sigma;  // per submesh: sigma per strip (empty if unmatched)
  std::vector<Demotion> demoted;              // matched submeshes treated as unmatched, and why
  std::string solver;                         // "cbc-milp" or "bonmin-miqp"
  std::size_t n_integer_vars = 0;             // integer variables of the final program
  double objective = 0;                       // sum of curve_objective
  bool proven_optimal = false;                // false only when a time limit stopped the search
  std::size_t raised = 0;                     // units of kappa/2 above the rounded target (report)
  double solve_ms = 0;                        // wall time of the solves
  // How the program was solved (see stitching_detail::solve_program).
  std::size_t merged_variables = 0;        // folded into another by an equal-count row
  std::size_t components = 0;              // independent parts with rows
  std::size_t components_by_rounding = 0;  // met every row at the per-curve optimum
  std::size_t components_by_t_join = 0;    // parity parts solved as a minimum-cost T-join
  std::size_t components_by_cbc = 0;       // given to Cbc
  std::size_t mod4_loops = 0;              // loops that asked sum kappa = 0 mod 4 (LoopParity)
  bool mod4_dropped = false;               // those rows were infeasible: solved without them
};

// \throw Error(kInvalidInput) when sizes disagree, an id is unknown, or targets are not finite;
//        Error(kSolver) when fixed counts leave no solution;
//        Error(kSolver) when the solver fails or finds no solution within the time limit.
StitchingResult solve_stitching(const StitchingInput& input, const StitchingOptions& options = {});

}  // namespace dcquad
