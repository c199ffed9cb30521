// Stitching counts and equal-arc curve sampling.
#include <gtest/gtest.h>

#include <cmath>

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
