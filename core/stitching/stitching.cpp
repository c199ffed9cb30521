#include "core/stitching/stitching.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"
#include "core/stitching/integer_program.h"

namespace dcquad {
namespace {

using stitching_detail::IntegerProgram;
using stitching_detail::ProgramSolution;
using stitching_detail::Row;

// Ties of the rounding (a target exactly between two feasible counts) go up, deterministically.
constexpr double kTieBreak = 1e-6;

void validate(const StitchingInput& in, const std::vector<StitchingSubmesh>& subs) {
  const std::size_t nc = in.curve_lengths.size();
  auto bad = [](const std::string& what) { throw Error(ErrorKind::kInvalidInput, "stitching: " + what); };
  if (in.curve_closed.size() != nc || (!in.min_segments.empty() && in.min_segments.size() != nc))
    bad("one closed flag (and minimum) per curve expected");
  if (!in.fixed_kappa.empty() && in.fixed_kappa.size() != nc) bad("one (optional) fixed count per curve expected");
  if (in.curve_targets.empty()) {
    if (!(in.edge_length > 0) || !std::isfinite(in.edge_length)) bad("edge length must be positive");
  } else {
    if (in.curve_targets.size() != nc || in.curve_weights.size() != nc) bad("one target and weight per curve expected");
    for (std::size_t c = 0; c < nc; ++c)
      if (!std::isfinite(in.curve_targets[c]) || !(in.curve_weights[c] > 0) || !std::isfinite(in.curve_weights[c]))
        bad("targets must be finite and weights positive");
  }
  for (const auto& s : subs) {
    for (const auto& loop : s.loops)
      for (auto c : loop.curves)
        if (c >= nc) bad("loop names an unknown curve");
    for (const auto& mc : s.matched_curves) {
      if (mc.curve >= nc) bad("matched submesh names an unknown curve");
      if (mc.strips.empty()) bad("matched curve without strips");
      for (const auto& u : mc.strips)
        if (u.strip >= s.n_strips || u.multiplicity < 1) bad("bad strip use");
    }
  }
  for (const auto& r : in.repeated) {
    if (r.a >= subs.size() || r.b >= subs.size()) bad("repeated pair names an unknown submesh");
    for (const auto& [a, b] : r.curves)
      if (a >= nc || b >= nc) bad("repeated pair names an unknown curve");
  }
}

}  // namespace

StitchingResult solve_stitching(const StitchingInput& input, const StitchingOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  std::vector<StitchingSubmesh> subs = input.submeshes;
  if (subs.empty())
    for (const auto& loop : input.loops) {
      StitchingSubmesh s;
      s.loops = {loop};
      subs.push_back(std::move(s));
    }
  validate(input, subs);
  const std::size_t nc = input.curve_lengths.size();
  const bool even = options.parity == ParityMode::kEveryCurveEven;

  StitchingResult result;
  result.continuous.resize(nc);
  std::vector<double> weight(nc);
  std::vector<std::int64_t> lower(nc);  // on kappa
  for (std::size_t c = 0; c < nc; ++c) {
    if (input.curve_targets.empty()) {
      result.continuous[c] = input.curve_lengths[c] / input.edge_length;
      weight[c] = 1.0 / (2.0 * std::max(1.0, result.continuous[c] / 2));
    } else {
      result.continuous[c] = input.curve_targets[c];
      weight[c] = input.curve_weights[c];
    }
    std::int64_t coarse = input.curve_closed[c] ? options.min_loop_segments : 1;
    if (!input.min_segments.empty()) coarse = std::max<std::int64_t>(coarse, input.min_segments[c]);
    lower[c] = even ? 2 * coarse : std::max<std::int64_t>(input.curve_closed[c] ? options.min_loop_segments : 1,
                                                          input.min_segments.empty() ? 1 : 2 * input.min_segments[c]);
  }

  // Strip variables of every matched submesh: columns nc + strip_base[s] + strip.
  std::vector<std::size_t> strip_base(subs.size(), 0);
  std::size_t n_strips = 0;
  for (std::size_t s = 0; s < subs.size(); ++s) {
    strip_base[s] = n_strips;
    if (subs[s].kind == SubmeshClass::kMatched) n_strips += subs[s].n_strips;
  }
  auto matched_rows = [&](std::size_t s) {
    std::vector<Row> rows;
    for (const auto& mc : subs[s].matched_curves) {
      Row r;
      r.terms.push_back({static_cast<int>(mc.curve), 1});
      for (const auto& u : mc.strips)
        r.terms.push_back({static_cast<int>(nc + strip_base[s] + u.strip), -static_cast<std::int64_t>(u.multiplicity)});
      rows.push_back(std::move(r));
    }
    return rows;
  };
  std::vector<Row> repeated_rows;
  for (const auto& rp : input.repeated)
    for (const auto& [a, b] : rp.curves)
      if (a != b) repeated_rows.push_back({{{static_cast<int>(a), 1}, {static_cast<int>(b), -1}}, 0, true});

  // Sec. 4.3: add the matched submeshes one by one; demote one whose rows admit no positive solution.
  // The rows split into independent parts; a candidate is checked against the part its rows join
  // (the accepted rows that share variables with it, transitively), not against all of them.
  std::vector<Row> hard = repeated_rows;
  std::vector<std::vector<std::size_t>> rows_of_var(nc + n_strips);
  for (std::size_t i = 0; i < hard.size(); ++i)
    for (const auto& t : hard[i].terms) rows_of_var[static_cast<std::size_t>(t.first)].push_back(i);
  std::vector<bool> matched(subs.size(), false);
  auto accept = [&](std::size_t s, std::vector<Row>& rows) {
    for (auto& r : rows) {
      for (const auto& t : r.terms) rows_of_var[static_cast<std::size_t>(t.first)].push_back(hard.size());
      hard.push_back(std::move(r));
    }
    matched[s] = true;
  };
  for (std::size_t s = 0; s < subs.size(); ++s) {
    if (subs[s].kind != SubmeshClass::kMatched) continue;
    std::vector<Row> candidate = matched_rows(s);
    // The part: breadth-first over variables and the accepted rows that name them.
    std::vector<int> used;
    std::vector<bool> seen_var(nc + n_strips, false), seen_row(hard.size(), false);
    std::vector<std::size_t> queue;
    for (const auto& r : candidate)
      for (const auto& t : r.terms)
        if (!seen_var[static_cast<std::size_t>(t.first)]) {
          seen_var[static_cast<std::size_t>(t.first)] = true;
          queue.push_back(static_cast<std::size_t>(t.first));
        }
    std::vector<Row> part = candidate;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      for (std::size_t i : rows_of_var[queue[q]]) {
        if (seen_row[i]) continue;
        seen_row[i] = true;
        part.push_back(hard[i]);
        for (const auto& t : hard[i].terms)
          if (!seen_var[static_cast<std::size_t>(t.first)]) {
            seen_var[static_cast<std::size_t>(t.first)] = true;
            queue.push_back(static_cast<std::size_t>(t.first));
          }
      }
    }
    used.assign(queue.begin(), queue.end());
    std::sort(used.begin(), used.end());
    for (auto& r : part)
      for (auto& t : r.terms) t.first = static_cast<int>(std::lower_bound(used.begin(), used.end(), t.first) - used.begin());
    // A positive integer point that meets every row (exact integer arithmetic) proves the part
    // feasible at once; the all-ones vector is one whenever the rows only tie counts 1:1.
    const bool ones_solve = std::all_of(part.begin(), part.end(), [](const Row& r) {
      std::int64_t sum = 0;
      for (const auto& t : r.terms) sum += t.second;
      return sum == r.rhs;
    });
    if (ones_solve) {
      accept(s, candidate);
      continue;
    }
    // Exact integer echelon form of the part: no free variable means only kappa = 0.
    const auto echelon = stitching_detail::integer_echelon(part, used.size());
    if (echelon.free_columns.empty()) {
      result.demoted.push_back({static_cast<std::uint32_t>(s), "A kappa = 0 has only the zero solution (rank " +
                                                                   std::to_string(echelon.rank) + " of " +
                                                                   std::to_string(used.size()) + " variables)"});
      continue;
    }
    if (!stitching_detail::lp_positive_feasible(part, std::vector<std::int64_t>(used.size(), 1))) {
      result.demoted.push_back({static_cast<std::uint32_t>(s), "A kappa = 0 has no positive solution (LP infeasible, " +
                                                                   std::to_string(echelon.free_columns.size()) +
                                                                   " free variables)"});
      continue;
    }
    accept(s, candidate);
  }

  // The program: x[C] first (they carry the objective), then strips, then the kappa[M] of eq. (4).
  // ParityMode::kEveryCurveEven is the row kappa[C] = 2 n[C] folded into the variable: x[C] = n[C]
  // and kappa[C] = scale x[C] with scale 2 in every row and in the objective.
  const std::int64_t scale = even ? 2 : 1;
  auto scaled = [&](Row r) {
    for (auto& t : r.terms)
      if (static_cast<std::size_t>(t.first) < nc) t.second *= scale;
    return r;
  };
  // Curves named by a template or repeated-pair row. A loop with one of them gets no mod-4 row: it
  // would join the parity rows to those rows, a part that only Cbc solves, and slowly.
  std::vector<bool> tied(nc, false);
  for (const auto& r : hard)
    for (const auto& t : r.terms)
      if (static_cast<std::size_t>(t.first) < nc) tied[static_cast<std::size_t>(t.first)] = true;
  // Built twice at most: with the mod-4 loop rows, then (when they leave it infeasible) without.
  auto build_program = [&](bool mod4, std::size_t& mod4_loops) {
    mod4_loops = 0;
    IntegerProgram p;
    p.lower.resize(nc + n_strips, 1);
    p.target.resize(nc);
    p.weight.resize(nc);
    for (std::size_t c = 0; c < nc; ++c) {
      p.lower[c] = lower[c] / scale;
      p.target[c] = (result.continuous[c] + kTieBreak) / static_cast<double>(scale);
      p.weight[c] = weight[c] * static_cast<double>(scale * scale);
    }
    for (const auto& r : hard) p.rows.push_back(scaled(r));
    for (std::size_t s = 0; s < subs.size(); ++s) {
      if (matched[s]) continue;
      Row parity;
      for (const auto& loop : subs[s].loops) {
        Row at_least{{}, 2 * static_cast<std::int64_t>(options.min_loop_segments), false};
        for (auto c : loop.curves) {
          at_least.terms.push_back({static_cast<int>(c), 1});
          parity.terms.push_back({static_cast<int>(c), 1});
        }
        if (!at_least.terms.empty()) p.rows.push_back(scaled(std::move(at_least)));
        // sum kappa = 0 mod 4 is sum n = 2 k in the halved variables (a row of n, not scaled).
        const bool free_loop = std::none_of(loop.curves.begin(), loop.curves.end(), [&](std::uint32_t c) { return tied[c]; });
        if (mod4 && even && subs[s].loop_parity == LoopParity::kMultipleOfFour && !loop.curves.empty() && free_loop) {
          Row four;
          for (auto c : loop.curves) four.terms.push_back({static_cast<int>(c), 1});
          four.terms.push_back({static_cast<int>(p.lower.size()), -2});
          p.lower.push_back(0);
          p.rows.push_back(std::move(four));
          p.parity_rows = true;
          ++mod4_loops;
        }
      }
      if (!even && !parity.terms.empty()) {
        const int m_var = static_cast<int>(p.lower.size());
        p.lower.push_back(1);
        parity.terms.push_back({m_var, -2});
        p.rows.push_back(std::move(parity));
        p.parity_rows = true;
      }
    }

    // Fixed counts: x[C] = kappa / scale substituted into every row; the variable keeps only its own
    // objective, centred on the fixed value with the fixed value as its bound, so it stays there.
    if (!input.fixed_kappa.empty()) {
      for (std::size_t c = 0; c < nc; ++c) {
        if (!input.fixed_kappa[c]) continue;
        const std::int64_t k = *input.fixed_kappa[c];
        if (k % scale != 0 || k < lower[c])
          throw Error(ErrorKind::kSolver, "stitching: fixed count " + std::to_string(k) + " of curve " +
                                              std::to_string(c) + " is odd or below its minimum " +
                                              std::to_string(lower[c]));
        const std::int64_t x = k / scale;
        for (auto& row : p.rows) {
          for (const auto& t : row.terms)
            if (t.first == static_cast<int>(c)) row.rhs -= t.second * x;
          row.terms.erase(std::remove_if(row.terms.begin(), row.terms.end(),
                                         [&](const std::pair<int, std::int64_t>& t) { return t.first == static_cast<int>(c); }),
                          row.terms.end());
        }
        p.lower[c] = x;
        p.target[c] = static_cast<double>(x);
      }
      // A row left without variables is either met or a contradiction of the fixes.
      for (std::size_t i = 0; i < p.rows.size(); ++i) {
        const auto& row = p.rows[i];
        if (!row.terms.empty()) continue;
        if (row.equality ? row.rhs != 0 : row.rhs > 0)
          throw Error(ErrorKind::kSolver, "stitching: the fixed counts violate a row of the program");
      }
      p.rows.erase(std::remove_if(p.rows.begin(), p.rows.end(), [](const Row& r) { return r.terms.empty(); }),
                   p.rows.end());
    }
    return p;
  };

  std::size_t mod4_loops = 0;
  IntegerProgram p = build_program(true, mod4_loops);
  stitching_detail::SolveProgramOptions solve_options;
  solve_options.presolve = options.presolve;
  solve_options.time_limit_s = options.time_limit_s;
  ProgramSolution sol = stitching_detail::solve_program(p, solve_options);
  if (!sol.feasible && mod4_loops > 0) {  // proven infeasible (or no point in time): the even rows alone
    result.mod4_dropped = true;
    p = build_program(false, mod4_loops);
    sol = stitching_detail::solve_program(p, solve_options);
  }
  result.mod4_loops = mod4_loops;
  result.components = sol.components;
  result.components_by_rounding = sol.by_rounding;
  result.components_by_t_join = sol.by_t_join;
  result.components_by_cbc = sol.by_cbc;
  result.merged_variables = sol.merged_variables;
  if (sol.feasible && options.solver == StitchingSolver::kBonmin)  // the Cbc point bounds the boxes
    sol = stitching_detail::solve_with_bonmin(p, sol, options.time_limit_s);
  if (!sol.feasible) throw Error(ErrorKind::kSolver, "stitching: " + sol.status);
  result.solver = options.solver == StitchingSolver::kBonmin ? "bonmin-miqp" : "cbc-milp";
  std::size_t unused_strips = 0;  // of demoted submeshes: no row names them
  for (std::size_t s = 0; s < subs.size(); ++s)
    if (subs[s].kind == SubmeshClass::kMatched && !matched[s]) unused_strips += subs[s].n_strips;
  result.n_integer_vars = p.lower.size() - unused_strips;
  result.proven_optimal = sol.proven_optimal;
  result.kappa.resize(nc);
  result.curve_objective.resize(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    result.kappa[c] = static_cast<int>(scale * sol.x[c]);
    const double d = result.kappa[c] - result.continuous[c];
    result.curve_objective[c] = 0.5 * weight[c] * d * d;
    result.objective += result.curve_objective[c];
    const std::int64_t base = std::max<std::int64_t>(lower[c] / scale, std::llround(result.continuous[c] / scale));
    result.raised += static_cast<std::size_t>(std::max<std::int64_t>(0, sol.x[c] - base));
  }
  result.strip_sigma.resize(subs.size());
  for (std::size_t s = 0; s < subs.size(); ++s)
    if (matched[s])
      for (std::size_t k = 0; k < subs[s].n_strips; ++k)
        result.strip_sigma[s].push_back(static_cast<int>(sol.x[nc + strip_base[s] + k]));
  result.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

}  // namespace dcquad
