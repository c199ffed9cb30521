// Issue 9 (large inputs): the generator of refined real models (bench/large_input.h) and the
// exactness of the quality metric's fast path for vertex distances (core/metrics/quality.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "bench/large_input.h"
#include "core/error.h"
#include "core/geometry/triangle_bvh.h"
#include "core/metrics/quality.h"
#include "test_util.h"

namespace dcquad {
namespace {

double area(const IndexedMesh& m) {
  double a = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto* v = m.face_begin(f);
    a += 0.5 * (m.points[v[1]] - m.points[v[0]]).cross(m.points[v[2]] - m.points[v[0]]).norm();
  }
  return a;
}

// Largest distance from a referenced vertex of `from` to the triangles of `to`, by brute force
// (the same point-triangle routine the tree uses).
double brute_vertex_max(const IndexedMesh& from, const IndexedMesh& to) {
  std::vector<char> used(from.num_vertices(), 0);
  for (auto v : from.face_vertices) used[v] = 1;
  double worst = 0;
  for (std::size_t v = 0; v < from.num_vertices(); ++v) {
    if (!used[v]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < to.num_faces(); ++f) {
      const auto* t = to.face_begin(f);
      best = std::min(best, closest_point_on_triangle(from.points[v], to.points[t[0]], to.points[t[1]], to.points[t[2]])
                                .squared_distance);
    }
    worst = std::max(worst, std::sqrt(best));
  }
  return worst;
}

TEST(RefineUniformly, CountsTopologyAndGeometryAreKept) {
  for (const IndexedMesh& input : {testing::make_icosphere(1), testing::make_cube(2, true), testing::make_grid(3, 2, true)}) {
    const QualityReport before = compute_quality(input);
    for (int k = 1; k <= 5; ++k) {
      RefineOptions options;
      options.splits = k;
      const IndexedMesh out = refine_uniformly(input, options);
      EXPECT_EQ(out.num_faces(), input.num_faces() * static_cast<std::size_t>(k * k)) << "k " << k;
      EXPECT_EQ(out.num_vertices(), refined_vertex_count(input, k)) << "k " << k;
      QualityOptions q;
      q.hausdorff_samples = 2000;
      const QualityReport after = compute_quality(out, &input, q);
      EXPECT_EQ(after.unreferenced_vertices, 0u) << "k " << k;
      EXPECT_EQ(after.non_manifold_edges, 0u) << "k " << k;
      EXPECT_EQ(after.non_manifold_vertices, 0u) << "k " << k;
      EXPECT_TRUE(after.orientation_consistent) << "k " << k;
      EXPECT_EQ(after.degenerate_faces, 0u) << "k " << k;
      EXPECT_EQ(after.euler_characteristic, before.euler_characteristic) << "k " << k;
      EXPECT_EQ(after.boundary_loops, before.boundary_loops) << "k " << k;
      EXPECT_EQ(after.boundary_edges, before.boundary_edges * static_cast<std::size_t>(k)) << "k " << k;
      EXPECT_NEAR(area(out), area(input), 1e-12 * area(input)) << "k " << k;
      ASSERT_TRUE(after.hausdorff.has_value());
      EXPECT_LT(*after.hausdorff, 1e-12) << "k " << k << ": every new point lies on its input triangle";
      // Edges are split evenly: the longest output edge is the longest input edge over k.
      EXPECT_NEAR(after.edge_length.max, before.edge_length.max / k, 1e-12 * before.edge_length.max) << "k " << k;
    }
  }
}

TEST(RefineUniformly, IsDeterministicAndRefusesWhatItCannotSplit) {
  const IndexedMesh sphere = testing::make_icosphere(1);
  RefineOptions three;
  three.splits = 3;
  const IndexedMesh a = refine_uniformly(sphere, three), b = refine_uniformly(sphere, three);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.face_vertices, b.face_vertices);
  RefineOptions zero;
  zero.splits = 0;
  EXPECT_THROW(refine_uniformly(sphere, zero), Error);
  try {
    refine_uniformly(testing::make_grid(2, 2, false), three);  // quads
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  }
}

// The vertex part of the Hausdorff distance skips the tree query of a vertex that cannot raise
// the running maximum; no vertex that would raise it may be skipped.
TEST(QualityDistances, RegressionVertexMaximumIsNeverSkipped) {
  const IndexedMesh coarse = testing::make_icosphere(2);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    IndexedMesh bumpy = testing::make_icosphere(4);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> push(0.0, 0.05);
    for (auto& p : bumpy.points) p *= 1.0 + push(rng);
    QualityOptions options;
    options.hausdorff_samples = 1000;  // few samples: the vertices decide the maximum
    options.seed = seed;
    const double diagonal = testing::bbox_diagonal(bumpy);
    const QualityReport r = compute_quality(coarse, &bumpy, options);
    ASSERT_TRUE(r.hausdorff.has_value());
    EXPECT_GE(*r.hausdorff, brute_vertex_max(bumpy, coarse) / diagonal) << "seed " << seed;
    EXPECT_GE(*r.hausdorff, brute_vertex_max(coarse, bumpy) / diagonal) << "seed " << seed;
    const QualityReport again = compute_quality(coarse, &bumpy, options);
    EXPECT_EQ(*again.hausdorff, *r.hausdorff);
  }
}

}  // namespace
}  // namespace dcquad
