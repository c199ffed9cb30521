// The stitching integer program (core/stitching): exact integer echelon form, LP positivity,
// demotion, and optimality of the Cbc and Bonmin solvers, against brute-force enumeration on
// small random instances with fixed seeds; the documented special cases of Zhang et al. sec. 4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>

#include "core/error.h"
#include "core/stitching/integer_program.h"
#include "core/stitching/stitching.h"
#include "test_util.h"

namespace dcquad {
namespace {

constexpr int kKappaMax = 10;  // brute force: kappa in [lower, kKappaMax]
constexpr int kSigmaMax = 6;   // brute force: sigma in [1, kSigmaMax]

struct Instance {
  StitchingInput input;
  StitchingOptions options;
};

Instance random_instance(std::mt19937& rng, ParityMode parity) {
  std::uniform_real_distribution<double> target(0.3, 6.0), weight(0.2, 2.0), unit(0, 1);
  Instance ins;
  ins.options.parity = parity;
  ins.options.min_loop_segments = 1 + static_cast<int>(rng() % 3);
  const int n_sub = 2 + static_cast<int>(rng() % 2);
  const int nc = 2 + static_cast<int>(rng() % 3);
  auto& in = ins.input;
  in.submeshes.resize(static_cast<std::size_t>(n_sub));
  for (auto& s : in.submeshes) s.loops.resize(1);
  for (int c = 0; c < nc; ++c) {
    const int a = static_cast<int>(rng() % static_cast<unsigned>(n_sub));
    int b = static_cast<int>(rng() % static_cast<unsigned>(n_sub + 1)) - 1;  // -1: open boundary
    if (b == a) b = -1;
    in.submeshes[static_cast<std::size_t>(a)].loops[0].curves.push_back(static_cast<std::uint32_t>(c));
    if (b >= 0) in.submeshes[static_cast<std::size_t>(b)].loops[0].curves.push_back(static_cast<std::uint32_t>(c));
    in.curve_lengths.push_back(1.0);
    in.curve_closed.push_back(false);
    in.curve_targets.push_back(target(rng));
    in.curve_weights.push_back(weight(rng));
  }
  int strips_left = 3;
  for (auto& s : in.submeshes) {
    if (s.loops[0].curves.empty() || unit(rng) > 0.5 || strips_left == 0) continue;
    s.kind = SubmeshClass::kMatched;
    s.n_strips = 1 + rng() % static_cast<unsigned>(std::min(2, strips_left));
    strips_left -= static_cast<int>(s.n_strips);
    for (auto c : s.loops[0].curves) {
      MatchedCurve mc;
      mc.curve = c;
      for (std::uint32_t k = 0; k < s.n_strips; ++k)
        if (mc.strips.empty() || unit(rng) < 0.4) mc.strips.push_back({k, 1 + static_cast<int>(rng() % 2)});
      s.matched_curves.push_back(mc);
    }
  }
  if (unit(rng) < 0.3) {
    RepeatedPair r;
    r.a = 0;
    r.b = 1;
    r.curves.push_back({static_cast<std::uint32_t>(rng() % static_cast<unsigned>(nc)),
                        static_cast<std::uint32_t>(rng() % static_cast<unsigned>(nc))});
    in.repeated.push_back(r);
  }
  return ins;
}

// The brute force: kept[s] for the matched submeshes that stay matched; enumerates sigma, then the
// curves no template determines. Returns the least objective (or +inf) and calls `visit`.
struct Brute {
  double best = INFINITY;
  std::vector<int> kappa;
};

Brute brute_force(const Instance& ins, const std::vector<bool>& kept, bool feasibility_only) {
  const auto& in = ins.input;
  const std::size_t nc = in.curve_targets.size();
  const bool even = ins.options.parity == ParityMode::kEveryCurveEven;
  std::vector<std::pair<std::size_t, std::uint32_t>> strips;  // (submesh, strip)
  for (std::size_t s = 0; s < in.submeshes.size(); ++s)
    if (kept[s])
      for (std::uint32_t k = 0; k < in.submeshes[s].n_strips; ++k) strips.push_back({s, k});
  const int sigma_max = feasibility_only ? 8 : kSigmaMax;
  Brute out;
  std::vector<int> sigma(strips.size(), 1);
  auto sigma_of = [&](std::size_t s, std::uint32_t k) {
    for (std::size_t i = 0; i < strips.size(); ++i)
      if (strips[i].first == s && strips[i].second == k) return sigma[i];
    return 0;
  };
  std::function<void(std::size_t)> over_sigma = [&](std::size_t i) {
    if (i < strips.size()) {
      for (sigma[i] = 1; sigma[i] <= sigma_max; ++sigma[i]) over_sigma(i + 1);
      return;
    }
    std::vector<int> kappa(nc, 0);
    for (std::size_t s = 0; s < in.submeshes.size(); ++s) {
      if (!kept[s]) continue;
      for (const auto& mc : in.submeshes[s].matched_curves) {
        int v = 0;
        for (const auto& u : mc.strips) v += u.multiplicity * sigma_of(s, u.strip);
        if (kappa[mc.curve] != 0 && kappa[mc.curve] != v) return;
        kappa[mc.curve] = v;
      }
    }
    if (feasibility_only) {
      // Repeated rows: classes of equal curves; a class with two different fixed values fails.
      std::vector<int> k = kappa;
      for (int pass = 0; pass < 4; ++pass)
        for (const auto& r : in.repeated)
          for (const auto& [a, b] : r.curves) {
            if (k[a] != 0 && k[b] != 0 && k[a] != k[b]) return;
            if (k[a] == 0) k[a] = k[b];
            if (k[b] == 0) k[b] = k[a];
          }
      out.best = 0;
      return;
    }
    std::vector<std::size_t> free_curves;
    for (std::size_t c = 0; c < nc; ++c)
      if (kappa[c] == 0) free_curves.push_back(c);
    std::function<void(std::size_t)> over_kappa = [&](std::size_t j) {
      if (j < free_curves.size()) {
        for (kappa[free_curves[j]] = 1; kappa[free_curves[j]] <= kKappaMax; ++kappa[free_curves[j]]) over_kappa(j + 1);
        kappa[free_curves[j]] = 0;
        return;
      }
      for (std::size_t c = 0; c < nc; ++c)
        if (even && kappa[c] % 2 != 0) return;
      for (const auto& r : in.repeated)
        for (const auto& [a, b] : r.curves)
          if (kappa[a] != kappa[b]) return;
      for (std::size_t s = 0; s < in.submeshes.size(); ++s) {
        if (kept[s]) continue;
        int sum = 0;
        for (auto c : in.submeshes[s].loops[0].curves) sum += kappa[c];
        if (in.submeshes[s].loops[0].curves.empty()) continue;
        if (sum < 2 * ins.options.min_loop_segments) return;
        if (!even && sum % 2 != 0) return;
      }
      double f = 0;
      for (std::size_t c = 0; c < nc; ++c) {
        const double d = kappa[c] - in.curve_targets[c];
        f += 0.5 * in.curve_weights[c] * d * d;
      }
      if (f < out.best) {
        out.best = f;
        out.kappa = kappa;
      }
    };
    over_kappa(0);
  };
  over_sigma(0);
  return out;
}

std::vector<bool> brute_force_kept(const Instance& ins) {
  std::vector<bool> kept(ins.input.submeshes.size(), false);
  for (std::size_t s = 0; s < kept.size(); ++s) {
    if (ins.input.submeshes[s].kind != SubmeshClass::kMatched) continue;
    kept[s] = true;
    if (std::isinf(brute_force(ins, kept, true).best)) kept[s] = false;
  }
  return kept;
}

void check_against_brute_force(StitchingSolver solver, ParityMode parity, unsigned seed, int n_instances) {
  std::mt19937 rng(seed);
  int compared = 0, demotions = 0, matched_kept = 0;
  for (int i = 0; i < n_instances; ++i) {
    Instance ins = random_instance(rng, parity);
    ins.options.solver = solver;
    ins.options.time_limit_s *= testing::kSanitizerSlowdown;  // a limit the solve must not reach
    const std::vector<bool> kept = brute_force_kept(ins);
    StitchingResult r;
    try {
      r = solve_stitching(ins.input, ins.options);
    } catch (const Error& e) {
      ADD_FAILURE() << "instance " << i << ": " << e.what();
      continue;
    }
    std::vector<bool> demoted(kept.size(), false);
    for (const auto& d : r.demoted) demoted[d.submesh] = true;
    for (std::size_t s = 0; s < kept.size(); ++s) {
      if (ins.input.submeshes[s].kind != SubmeshClass::kMatched) continue;
      EXPECT_EQ(!demoted[s], kept[s]) << "instance " << i << " submesh " << s;
      demotions += demoted[s];
      matched_kept += kept[s];
    }
    const Brute b = brute_force(ins, kept, false);
    bool in_range = true;
    for (int k : r.kappa) in_range = in_range && k <= kKappaMax;
    for (const auto& sig : r.strip_sigma)
      for (int s : sig) in_range = in_range && s <= kSigmaMax;
    ASSERT_TRUE(r.proven_optimal);
    EXPECT_LE(r.objective, b.best + 1e-9) << "instance " << i;
    if (in_range) {
      EXPECT_NEAR(r.objective, b.best, 1e-9) << "instance " << i;
      ++compared;
    }
    // The solution satisfies the rows the header documents.
    for (std::size_t s = 0; s < kept.size(); ++s) {
      if (!kept[s]) continue;
      for (const auto& mc : ins.input.submeshes[s].matched_curves) {
        int v = 0;
        for (const auto& u : mc.strips) v += u.multiplicity * r.strip_sigma[s][u.strip];
        EXPECT_EQ(r.kappa[mc.curve], v);
      }
    }
    if (parity == ParityMode::kEveryCurveEven) {
      for (int k : r.kappa) EXPECT_EQ(k % 2, 0);
    }
  }
  EXPECT_GT(compared, n_instances * 3 / 4);
  EXPECT_GT(demotions, 0);  // the generator does produce infeasible templates
  EXPECT_GT(matched_kept, 0);
}

TEST(StitchingMiqp, CbcMatchesBruteForcePerSubmeshParity) {
  check_against_brute_force(StitchingSolver::kCbc, ParityMode::kPerSubmesh, 1234, 300);
}
TEST(StitchingMiqp, CbcMatchesBruteForceEveryCurveEven) {
  check_against_brute_force(StitchingSolver::kCbc, ParityMode::kEveryCurveEven, 99, 300);
}
TEST(StitchingMiqp, BonminMatchesBruteForce) {
  check_against_brute_force(StitchingSolver::kBonmin, ParityMode::kPerSubmesh, 7, 50);
}

// A cube of 6 rectangle templates (one quad each): strip 0 crosses sides 0 and 2, strip 1 sides 1
// and 3, so the 4 parallel edges of each of the 3 directions must get the same count.
TEST(StitchingMiqp, CubeOfRectanglesNeedsEqualOppositeCounts) {
  // Cube edges by direction: x edges 0-3, y edges 4-7, z edges 8-11. Faces list their sides in order.
  const std::vector<std::array<std::uint32_t, 4>> faces = {
      {0, 4, 1, 5}, {2, 6, 3, 7},     // z = 0, z = 1: x, y, x, y
      {0, 8, 2, 9}, {1, 10, 3, 11},   // y = 0, y = 1: x, z, x, z
      {4, 8, 6, 10}, {5, 9, 7, 11}};  // x = 0, x = 1: y, z, y, z
  StitchingInput in;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-1.5, 1.5);
  for (int c = 0; c < 12; ++c) {
    in.curve_lengths.push_back(1);
    in.curve_closed.push_back(false);
    in.curve_targets.push_back((c < 4 ? 8.0 : c < 8 ? 12.0 : 4.0) + jitter(rng));
    in.curve_weights.push_back(1.0);
  }
  for (const auto& f : faces) {
    StitchingSubmesh s;
    s.kind = SubmeshClass::kMatched;
    s.n_strips = 2;
    s.loops.push_back({{f[0], f[1], f[2], f[3]}});
    for (std::uint32_t k = 0; k < 4; ++k) s.matched_curves.push_back({f[k], {{k % 2, 1}}});
    in.submeshes.push_back(s);
  }
  for (auto parity : {ParityMode::kPerSubmesh, ParityMode::kEveryCurveEven}) {
    StitchingOptions opt;
    opt.parity = parity;
    const auto r = solve_stitching(in, opt);
    EXPECT_TRUE(r.demoted.empty());
    for (int c = 1; c < 4; ++c) EXPECT_EQ(r.kappa[c], r.kappa[0]);
    for (int c = 5; c < 8; ++c) EXPECT_EQ(r.kappa[c], r.kappa[4]);
    for (int c = 9; c < 12; ++c) EXPECT_EQ(r.kappa[c], r.kappa[8]);
    // The group optimum: the mean target, rounded (to an even number with parity on every curve).
    double mean = 0;
    for (int c = 0; c < 4; ++c) mean += in.curve_targets[c] / 4;
    EXPECT_LE(std::abs(r.kappa[0] - mean), parity == ParityMode::kEveryCurveEven ? 1.0 : 0.5);
  }
}

// A mismatched template: a rectangle whose opposite sides are asked to be 1:2 by its neighbour, a
// second rectangle on the same two curves that wants them equal — it is demoted, with a reason.
TEST(StitchingMiqp, ConflictingTemplateIsDemoted) {
  StitchingInput in;
  for (int c = 0; c < 2; ++c) {
    in.curve_lengths.push_back(1);
    in.curve_closed.push_back(false);
    in.curve_targets.push_back(4);
    in.curve_weights.push_back(1);
  }
  StitchingSubmesh a, b;
  a.kind = b.kind = SubmeshClass::kMatched;
  a.n_strips = b.n_strips = 1;
  a.loops = b.loops = {{{0, 1}}};
  a.matched_curves = {{0, {{0, 1}}}, {1, {{0, 2}}}};  // kappa1 = 2 kappa0
  b.matched_curves = {{0, {{0, 1}}}, {1, {{0, 1}}}};  // kappa1 = kappa0
  in.submeshes = {a, b};
  const auto r = solve_stitching(in, {});
  ASSERT_EQ(r.demoted.size(), 1u);
  EXPECT_EQ(r.demoted[0].submesh, 1u);
  EXPECT_FALSE(r.demoted[0].reason.empty());
  EXPECT_EQ(r.kappa[1], 2 * r.kappa[0]);
}

// Eq. (4): an unmatched triangle whose three curves want 3 edges each (9, odd) must change one.
TEST(StitchingMiqp, OddBoundaryForcesAChange) {
  StitchingInput in;
  for (int c = 0; c < 3; ++c) {
    in.curve_lengths.push_back(3);
    in.curve_closed.push_back(false);
  }
  in.edge_length = 1;  // kappa0 = 3 each
  in.loops = {{{0, 1, 2}}};
  StitchingOptions opt;
  opt.parity = ParityMode::kPerSubmesh;
  const auto r = solve_stitching(in, opt);
  const int sum = r.kappa[0] + r.kappa[1] + r.kappa[2];
  EXPECT_EQ(sum % 2, 0);
  EXPECT_EQ(std::abs(sum - 9), 1);
  EXPECT_GT(r.objective, 0);
  EXPECT_EQ(r.continuous[0], 3.0);
}

TEST(StitchingMiqp, RepeatedPairsGetEqualCounts) {
  StitchingInput in;
  in.curve_lengths = {3, 7, 5, 5};
  in.curve_closed = {false, false, false, false};
  in.edge_length = 1;
  in.loops = {{{0, 1}}, {{2, 3}}};
  in.repeated.push_back({0, 1, {{0, 2}, {1, 3}}});
  const auto r = solve_stitching(in, {});
  EXPECT_EQ(r.kappa[0], r.kappa[2]);
  EXPECT_EQ(r.kappa[1], r.kappa[3]);
}

TEST(StitchingMiqp, IntegerEchelonIsExact) {
  using stitching_detail::Row;
  // Rows 2x - y, 4x - 2y (dependent) and y - 2z: rank 2, one free column.
  const std::vector<Row> rows = {{{{0, 2}, {1, -1}}, 0, true}, {{{0, 4}, {1, -2}}, 0, true}, {{{1, 1}, {2, -2}}, 0, true}};
  const auto e = stitching_detail::integer_echelon(rows, 3);
  EXPECT_EQ(e.rank, 2u);
  EXPECT_EQ(e.free_columns.size(), 1u);
  EXPECT_TRUE(stitching_detail::lp_positive_feasible(rows, {1, 1, 1}));
  // x - y = 0 and x + y = 0 only admit zero.
  const std::vector<Row> zero = {{{{0, 1}, {1, -1}}, 0, true}, {{{0, 1}, {1, 1}}, 0, true}};
  EXPECT_TRUE(stitching_detail::integer_echelon(zero, 2).free_columns.empty());
  EXPECT_FALSE(stitching_detail::lp_positive_feasible(zero, {1, 1}));
}

TEST(StitchingMiqp, RejectsBadInput) {
  StitchingInput in;
  in.curve_lengths = {1};
  in.curve_closed = {false};
  in.curve_targets = {1};
  in.curve_weights = {0};  // weight must be positive
  in.loops = {{{0}}};
  EXPECT_THROW(solve_stitching(in), Error);
}

// The exact reductions (merged equal-count rows, independent parts, rounding, the minimum-cost
// T-join of the parity rows) against the whole program in one Cbc solve, on instances too large
// for brute force: random submesh adjacency graphs with open-boundary curves, some rectangle
// templates (their rows merge curves into classes) and some repeated pairs.
TEST(StitchingMiqp, ReductionsMatchTheWholeProgram) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> target(0.5, 9.0), weight(0.2, 2.0), unit(0, 1);
  int t_joins = 0, cbc_parts = 0, merged = 0;
  for (int i = 0; i < 30; ++i) {
    StitchingInput in;
    const int n_sub = 6 + static_cast<int>(rng() % 9);
    in.submeshes.resize(static_cast<std::size_t>(n_sub));
    for (auto& s : in.submeshes) s.loops.resize(1);
    const int nc = n_sub + static_cast<int>(rng() % static_cast<unsigned>(n_sub));
    for (int c = 0; c < nc; ++c) {
      const int a = static_cast<int>(rng() % static_cast<unsigned>(n_sub));
      int b = unit(rng) < 0.2 ? -1 : static_cast<int>(rng() % static_cast<unsigned>(n_sub));
      if (b == a) b = -1;
      in.submeshes[static_cast<std::size_t>(a)].loops[0].curves.push_back(static_cast<std::uint32_t>(c));
      if (b >= 0) in.submeshes[static_cast<std::size_t>(b)].loops[0].curves.push_back(static_cast<std::uint32_t>(c));
      in.curve_lengths.push_back(1.0);
      in.curve_closed.push_back(false);
      in.curve_targets.push_back(target(rng));
      in.curve_weights.push_back(weight(rng));
    }
    for (auto& s : in.submeshes) {
      const auto& cs = s.loops[0].curves;
      if (cs.size() != 4 || unit(rng) < 0.5) continue;  // a rectangle: opposite curves equal
      s.kind = SubmeshClass::kMatched;
      s.n_strips = 2;
      s.matched_curves = {{cs[0], {{0, 1}}}, {cs[1], {{1, 1}}}, {cs[2], {{0, 1}}}, {cs[3], {{1, 1}}}};
    }
    if (i % 4 == 0 && nc >= 2) in.repeated.push_back({0, 1, {{0, 1}}});
    for (ParityMode parity : {ParityMode::kPerSubmesh, ParityMode::kEveryCurveEven}) {
      StitchingOptions fast, whole;
      fast.parity = whole.parity = parity;
      whole.presolve = false;
      const StitchingResult a = solve_stitching(in, fast);
      const StitchingResult b = solve_stitching(in, whole);
      ASSERT_TRUE(a.proven_optimal && b.proven_optimal) << "instance " << i;
      EXPECT_NEAR(a.objective, b.objective, 1e-9 * std::max(1.0, b.objective)) << "instance " << i;
      EXPECT_EQ(a.demoted.size(), b.demoted.size()) << "instance " << i;
      if (parity == ParityMode::kEveryCurveEven) {
        for (int k : a.kappa) EXPECT_EQ(k % 2, 0);
      }
      t_joins += static_cast<int>(a.components_by_t_join);
      cbc_parts += static_cast<int>(a.components_by_cbc);
      merged += static_cast<int>(a.merged_variables);
    }
  }
  // The instances do reach every route.
  EXPECT_GT(t_joins, 5);
  EXPECT_GT(cbc_parts, 0);
  EXPECT_GT(merged, 0);
}

}  // namespace
}  // namespace dcquad
