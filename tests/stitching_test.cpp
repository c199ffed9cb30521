// Stitching counts and equal-arc curve sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "core/stitching/curve_sampling.h"
#include "core/stitching/stitching.h"

namespace dcquad {
namespace {

TEST(Stitching, RoundsLengthsToEvenCounts) {
  StitchingInput in;
  in.edge_length = 1.0;  // kappa ~ L / 1, n ~ L / 2
  in.curve_lengths = {10.0, 4.2, 7.0};
  in.curve_closed = {false, false, false};
  in.loops = {{{0, 1, 2}}};
  const auto r = solve_stitching(in);
  ASSERT_EQ(r.kappa.size(), 3u);
  EXPECT_EQ(r.kappa[0], 10);
  EXPECT_EQ(r.kappa[1], 4);
  EXPECT_EQ(r.kappa[2], 8);  // 3.5 rounds away from zero
  for (int k : r.kappa) EXPECT_EQ(k % 2, 0);
  EXPECT_EQ(r.raised, 0u);
  EXPECT_EQ(r.n_integer_vars, 3u);
}

TEST(Stitching, RaisesShortLoopsToThreeSegments) {
  StitchingInput in;
  in.edge_length = 10.0;
  in.curve_lengths = {1.0, 1.0};
  in.curve_closed = {false, false};
  in.loops = {{{0, 1}}};
  const auto r = solve_stitching(in);
  EXPECT_EQ(r.kappa[0] / 2 + r.kappa[1] / 2, 3);
  EXPECT_EQ(r.raised, 1u);
  EXPECT_GT(r.objective, 0);
}

TEST(Stitching, ClosedCurveAloneGetsThreeSegments) {
  StitchingInput in;
  in.edge_length = 100.0;
  in.curve_lengths = {1.0};
  in.curve_closed = {true};
  in.loops = {{{0}}};
  EXPECT_EQ(solve_stitching(in).kappa[0], 6);
}

TEST(Stitching, HonoursMinimumSegments) {
  StitchingInput in;
  in.edge_length = 1.0;
  in.curve_lengths = {2.0, 2.0, 2.0};
  in.curve_closed = {false, false, false};
  in.min_segments = {1, 5, 1};
  in.loops = {{{0, 1, 2}}};
  const auto r = solve_stitching(in);
  EXPECT_EQ(r.kappa[1], 10);
  EXPECT_EQ(r.kappa[0], 2);
}

TEST(Stitching, RejectsBadInput) {
  StitchingInput in;
  in.curve_lengths = {1.0};
  in.curve_closed = {false};
  EXPECT_THROW(solve_stitching(in), Error);  // edge length 0
  in.edge_length = 1;
  in.loops = {{{3}}};
  EXPECT_THROW(solve_stitching(in), Error);  // unknown curve
}

// A planar grid of cols x rows cells, each cell one unmatched submesh with one loop of its four
// sides; a side is one curve, shared by the two cells it separates. Lengths in [1, 9) from a seed.
StitchingInput grid_network(int cols, int rows, unsigned seed, LoopParity parity) {
  StitchingInput in;
  in.edge_length = 1.0;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> length(1.0, 9.0);
  const int n_horizontal = cols * (rows + 1);
  const int n_vertical = (cols + 1) * rows;
  for (int c = 0; c < n_horizontal + n_vertical; ++c) {
    in.curve_lengths.push_back(length(rng));
    in.curve_closed.push_back(false);
  }
  auto horizontal = [&](int i, int j) { return static_cast<std::uint32_t>(j * cols + i); };
  auto vertical = [&](int i, int j) { return static_cast<std::uint32_t>(n_horizontal + j * (cols + 1) + i); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      StitchingSubmesh sub;
      sub.loop_parity = parity;
      sub.loops = {{{horizontal(i, j), vertical(i + 1, j), horizontal(i, j + 1), vertical(i, j)}}};
      in.submeshes.push_back(std::move(sub));
    }
  return in;
}

int loop_sum(const StitchingResult& r, const StitchingLoop& loop) {
  int sum = 0;
  for (auto c : loop.curves) sum += r.kappa[c];
  return sum;
}

TEST(Stitching, MultipleOfFourOnEveryBlossomLoop) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const StitchingInput even_in = grid_network(4, 3, seed, LoopParity::kEven);
    const StitchingInput four_in = grid_network(4, 3, seed, LoopParity::kMultipleOfFour);
    const auto even = solve_stitching(even_in);
    const auto four = solve_stitching(four_in);
    EXPECT_EQ(four.mod4_loops, four_in.submeshes.size());
    EXPECT_FALSE(four.mod4_dropped);
    for (int k : four.kappa) EXPECT_EQ(k % 2, 0);
    for (const auto& sub : four_in.submeshes) EXPECT_EQ(loop_sum(four, sub.loops[0]) % 4, 0) << "seed " << seed;
    // A restriction of the same program: never cheaper, and both routes are exact, so the
    // reductions (T-join) and the whole program given to Cbc reach the same optimum.
    EXPECT_GE(four.objective, even.objective - 1e-9);
    StitchingOptions whole;
    whole.presolve = false;
    const auto cbc = solve_stitching(four_in, whole);
    EXPECT_NEAR(four.objective, cbc.objective, 1e-9) << "seed " << seed;
    EXPECT_GT(four.components_by_t_join + four.components_by_rounding, 0u);
  }
}

TEST(Stitching, MultipleOfFourWithFixedCounts) {
  StitchingInput in = grid_network(3, 2, 7, LoopParity::kMultipleOfFour);
  in.fixed_kappa.assign(in.curve_lengths.size(), std::nullopt);
  in.fixed_kappa[0] = 6;  // odd half count on a boundary side: the other sides of its cell make up
  in.fixed_kappa[4] = 4;
  const auto r = solve_stitching(in);
  EXPECT_FALSE(r.mod4_dropped);
  EXPECT_EQ(r.kappa[0], 6);
  EXPECT_EQ(r.kappa[4], 4);
  for (const auto& sub : in.submeshes) EXPECT_EQ(loop_sum(r, sub.loops[0]) % 4, 0);
  StitchingOptions whole;
  whole.presolve = false;
  EXPECT_NEAR(r.objective, solve_stitching(in, whole).objective, 1e-9);
}

TEST(Stitching, MultipleOfFourDroppedWhenFixedCountsForbidIt) {
  // One closed curve alone in its loop, fixed at 6: sum kappa = 6 cannot be 0 mod 4, so the
  // solve proves it and keeps the even rows only.
  StitchingInput in;
  in.edge_length = 1.0;
  in.curve_lengths = {6.0};
  in.curve_closed = {true};
  StitchingSubmesh sub;
  sub.loop_parity = LoopParity::kMultipleOfFour;
  sub.loops = {{{0}}};
  in.submeshes = {sub};
  in.fixed_kappa = {6};
  const auto r = solve_stitching(in);
  EXPECT_TRUE(r.mod4_dropped);
  EXPECT_EQ(r.kappa[0], 6);
  in.fixed_kappa.clear();  // free: 6 rounds to 8 (or 4 is below the three-segment minimum)
  const auto free = solve_stitching(in);
  EXPECT_FALSE(free.mod4_dropped);
  EXPECT_EQ(free.kappa[0] % 4, 0);
  EXPECT_GE(free.kappa[0], 6);
}

TEST(Stitching, MultipleOfFourNextToATemplate) {
  // A matched rectangle (curves 0..3, strips 0: sides 0 and 2, 1: sides 1 and 3) beside an
  // unmatched Blossom cell sharing side 1 (curves 1, 4, 5, 6).
  StitchingInput in;
  in.edge_length = 1.0;
  in.curve_lengths = {5.0, 3.0, 5.0, 3.0, 7.0, 3.0, 7.0};
  in.curve_closed.assign(7, false);
  StitchingSubmesh rect;
  rect.kind = SubmeshClass::kMatched;
  rect.loops = {{{0, 1, 2, 3}}};
  rect.n_strips = 2;
  rect.matched_curves = {{0, {{0, 1}}}, {1, {{1, 1}}}, {2, {{0, 1}}}, {3, {{1, 1}}}};
  StitchingSubmesh cell;
  cell.loop_parity = LoopParity::kMultipleOfFour;
  cell.loops = {{{1, 4, 5, 6}}};
  in.submeshes = {rect, cell};
  const auto r = solve_stitching(in);
  EXPECT_TRUE(r.demoted.empty());
  EXPECT_FALSE(r.mod4_dropped);
  EXPECT_EQ(r.kappa[0], r.kappa[2]);
  EXPECT_EQ(r.kappa[1], r.kappa[3]);
  EXPECT_EQ(loop_sum(r, in.submeshes[1].loops[0]) % 4, 0);
  for (int k : r.kappa) EXPECT_EQ(k % 2, 0);
}

TEST(CurveSampling, EqualArcOnAPolyline) {
  const std::vector<Vec3> line{{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  const auto s = sample_equal_arc(line, 4);
  ASSERT_EQ(s.size(), 5u);
  const double expected[5] = {0, 1, 2, 3, 4};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(s[k].position.x(), expected[k], 1e-12);
  EXPECT_EQ(s[1].segment, 1u);  // exactly on vertex 1
  EXPECT_EQ(s[1].t, 0.0);
  EXPECT_EQ(s[2].segment, 1u);
  EXPECT_NEAR(s[2].t, 0.5, 1e-12);
  EXPECT_EQ(s[4].segment, 3u);
  EXPECT_DOUBLE_EQ(sampling_deviation(line, s), 0.0);
}

TEST(CurveSampling, FinerToleranceNeedsMoreSegments) {
  std::vector<Vec3> arc;
  const double kPi = 3.14159265358979323846;
  for (int i = 0; i <= 200; ++i) arc.emplace_back(std::cos(kPi * i / 200), std::sin(kPi * i / 200), 0);
  const int coarse = min_segments_within(arc, 0.05, 200);
  const int fine = min_segments_within(arc, 0.005, 200);
  EXPECT_GT(fine, coarse);
  EXPECT_LE(sampling_deviation(arc, sample_equal_arc(arc, 2 * fine)), 0.005);
}

}  // namespace
}  // namespace dcquad
