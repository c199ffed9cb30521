// Smoothing and untangling of the merged quad mesh (core/merge/smooth.h, core/merge/untangle.h)
// and the ear split of the full-quad refinement (core/quad/refine_to_quads.h): issue 9, every
// output quad with a positive scaled Jacobian on the CAD models.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <random>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/geometry/triangle_bvh.h"
#include "core/merge/smooth.h"
#include "core/merge/star_cleanup.h"
#include "core/merge/untangle.h"
#include "core/mesh/mesh_types.h"
#include "core/quad/refine_to_quads.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

double face_sj(const IndexedMesh& m, std::size_t f) {
  const auto* q = m.face_begin(f);
  return quad_scaled_jacobian(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]);
}

double mesh_min_sj(const IndexedMesh& m) {
  double s = 1;
  for (std::size_t f = 0; f < m.num_faces(); ++f) s = std::min(s, face_sj(m, f));
  return s;
}

// An n-by-n grid of unit quads in z = 0 (vertex (i, j) = j * (n + 1) + i); interior vertices are
// owned by surface 0, boundary vertices are fixed (-1).
struct Grid {
  int n;
  IndexedMesh mesh;
  TriangleBVH plane;
  std::vector<int> owner;
  std::uint32_t at(int i, int j) const { return static_cast<std::uint32_t>(j * (n + 1) + i); }
};

Grid make_grid(int n) {
  Grid g{n, testing::make_grid(n, n), TriangleBVH(testing::make_grid(n, n, true)), {}};
  g.owner.assign(g.mesh.num_vertices(), -1);
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) g.owner[g.at(i, j)] = 0;
  return g;
}

TEST(Untangle, UnfoldsAQuadWhoseVertexWasPushedPastItsNeighbour) {
  Grid g = make_grid(4);
  g.mesh.points[g.at(2, 2)] = Vec3(3.4, 2.6, 0);  // past (3, 2): folds two of its quads
  ASSERT_LT(mesh_min_sj(g.mesh), 0.0);
  const auto r = untangle_quad_mesh(g.mesh, g.mesh.points, g.owner, {&g.plane}, {});
  EXPECT_LT(r.min_scaled_jacobian_before, 0.0);
  EXPECT_DOUBLE_EQ(r.min_scaled_jacobian_after, mesh_min_sj(r.mesh));
  EXPECT_GT(r.min_scaled_jacobian_after, 0.3);
  EXPECT_GT(r.moves, 0u);
  for (std::size_t v = 0; v < g.mesh.num_vertices(); ++v) {
    EXPECT_NEAR(r.mesh.points[v].z(), 0.0, 1e-12);  // on the surface
    if (g.owner[v] < 0) {
      EXPECT_EQ(r.mesh.points[v], g.mesh.points[v]);  // fixed vertices stay
    }
  }
  EXPECT_EQ(r.mesh.face_vertices, g.mesh.face_vertices);  // topology unchanged
}

// Seeded perturbations of a grid: the minimum never decreases, results are reproducible, and
// quads already above the target are left alone.
TEST(Untangle, NeverLowersTheMinimumAndIsDeterministic) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    Grid g = make_grid(6);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.7, 0.7);
    for (std::size_t v = 0; v < g.mesh.num_vertices(); ++v)
      if (g.owner[v] >= 0) g.mesh.points[v] += Vec3(jitter(rng), jitter(rng), 0);
    const double before = mesh_min_sj(g.mesh);
    const auto a = untangle_quad_mesh(g.mesh, g.mesh.points, g.owner, {&g.plane}, {});
    const auto b = untangle_quad_mesh(g.mesh, g.mesh.points, g.owner, {&g.plane}, {});
    EXPECT_GE(a.min_scaled_jacobian_after, before) << "seed " << seed;
    EXPECT_EQ(a.mesh.points, b.mesh.points) << "seed " << seed;
    if (before < 0) {
      EXPECT_GT(a.min_scaled_jacobian_after, before) << "seed " << seed;
    }
  }
  Grid clean = make_grid(3);
  const auto r = untangle_quad_mesh(clean.mesh, clean.mesh.points, clean.owner, {&clean.plane}, {});
  EXPECT_EQ(r.moves, 0u);
  EXPECT_EQ(r.mesh.points, clean.mesh.points);
}

// The bottom row of a grid is a curve (ends fixed): a point slid far along it skews its two
// quads; with a high target the untangling slides it back, on the curve, between its neighbours.
TEST(Untangle, SlidesCurvePointsAlongTheirCurveOnly) {
  Grid g = make_grid(4);
  SlidingCurve curve;
  for (int i = 0; i <= 4; ++i) curve.vertices.push_back(g.at(i, 0));
  curve.polyline = {{0, 0, 0}, {1.5, 0, 0}, {2.5, 0, 0}, {4, 0, 0}};
  g.mesh.points[g.at(2, 0)] = Vec3(2.97, 0, 0);  // next to (3, 0): its two quads skewed
  const double before = mesh_min_sj(g.mesh);
  ASSERT_LT(before, 0.8);
  // Interior vertices fixed: only the curve point can help.
  std::vector<int> owner(g.mesh.num_vertices(), -1);
  UntangleOptions options;
  options.target_scaled_jacobian = 0.95;
  const auto r = untangle_quad_mesh(g.mesh, g.mesh.points, owner, {&g.plane}, {curve}, options);
  EXPECT_GT(r.min_scaled_jacobian_after, before + 0.15);
  EXPECT_GT(r.curve_moves, 0u);
  const Vec3& p = r.mesh.points[g.at(2, 0)];
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
  EXPECT_GT(p.x(), 1.0);
  EXPECT_LT(p.x(), 3.0);
  for (std::size_t v = 0; v < g.mesh.num_vertices(); ++v)
    if (v != g.at(2, 0)) {
      EXPECT_EQ(r.mesh.points[v], g.mesh.points[v]);
    }
  // Without the curve, nothing may move.
  const auto fixed = untangle_quad_mesh(g.mesh, g.mesh.points, owner, {&g.plane}, {}, options);
  EXPECT_EQ(fixed.moves, 0u);
  EXPECT_DOUBLE_EQ(fixed.min_scaled_jacobian_after, before);
}

// A roof (two planes meeting at x = 2 at a 90-degree ridge): vertices near the ridge may not
// move so that their anchor ends farther than max_deviation from their quads.
TEST(Untangle, KeepsAnchorsWithinTheDeviationBound) {
  Grid g = make_grid(4);
  auto roof = [](double x) { return 2 - std::abs(x - 2); };
  IndexedMesh surface = testing::make_grid(40, 4, true);
  for (auto& p : surface.points) {
    p.x() *= 0.1;
    p.z() = roof(p.x());
  }
  const TriangleBVH bvh(surface);
  for (auto& p : g.mesh.points) p.z() = roof(p.x());
  g.mesh.points[g.at(2, 2)] = Vec3(3.6, 2.5, roof(3.6));  // folded, far from the ridge it held
  const std::vector<Vec3> anchors = [&] {
    std::vector<Vec3> a = g.mesh.points;
    a[g.at(2, 2)] = Vec3(2, 2, 2);  // where it was before smoothing: on the ridge
    return a;
  }();
  UntangleOptions options;
  options.max_deviation = 0.05;
  const auto r = untangle_quad_mesh(g.mesh, anchors, g.owner, {&bvh}, {}, options);
  EXPECT_GT(r.min_scaled_jacobian_after, r.min_scaled_jacobian_before);
  // Every moved vertex: its anchor within max(bound, its distance before) of its quads.
  for (std::size_t v = 0; v < g.mesh.num_vertices(); ++v) {
    if (r.mesh.points[v] == g.mesh.points[v]) continue;
    auto distance = [&](const IndexedMesh& m) {
      double best = 1e300;
      for (std::size_t f = 0; f < m.num_faces(); ++f) {
        const auto* q = m.face_begin(f);
        if (std::find(q, q + 4, v) == q + 4) continue;
        for (int t = 0; t < 2; ++t)
          best = std::min(best, closest_point_on_triangle(anchors[v], m.points[q[0]], m.points[q[1 + t]], m.points[q[2 + t]])
                                    .squared_distance);
      }
      return std::sqrt(best);
    };
    EXPECT_LE(distance(r.mesh), std::max(options.max_deviation, distance(g.mesh)) + 1e-12) << "vertex " << v;
    EXPECT_LT((bvh.closest_point(r.mesh.points[v]).point - r.mesh.points[v]).norm(), 1e-9);  // on the roof
  }
}

TEST(Untangle, RefusesMismatchedInput) {
  Grid g = make_grid(2);
  EXPECT_THROW(untangle_quad_mesh(g.mesh, {}, g.owner, {&g.plane}, {}), Error);
  std::vector<int> bad_owner = g.owner;
  bad_owner[g.at(1, 1)] = 3;
  EXPECT_THROW(untangle_quad_mesh(g.mesh, g.mesh.points, bad_owner, {&g.plane}, {}), Error);
  SlidingCurve curve{{0, 1, 999}, {{0, 0, 0}, {2, 0, 0}}};
  EXPECT_THROW(untangle_quad_mesh(g.mesh, g.mesh.points, g.owner, {&g.plane}, {curve}), Error);
}

// Regression (issue 9): the smoothing guard compared the star's minimum only, so a good quad
// next to a folded one could sink to the folded one's level. Now no quad of a star ends below
// min(its value before, min_scaled_jacobian) by a Laplacian move.
TEST(Smooth, GoodQuadsDoNotSinkToAFoldedNeighboursLevel) {
  Grid g = make_grid(5);
  // A fold the interior vertices cannot undo: boundary vertex (5, 2) pushed inside, past (4, 2).
  g.mesh.points[g.at(5, 2)] = Vec3(3.6, 2.1, 0);
  for (int i = 1; i < 5; ++i) g.mesh.points[g.at(i, 3)] += Vec3(0.15 * i, 0.1, 0);  // a sheared row
  std::vector<double> before(g.mesh.num_faces());
  for (std::size_t f = 0; f < before.size(); ++f) before[f] = face_sj(g.mesh, f);
  ASSERT_LT(*std::min_element(before.begin(), before.end()), 0.0);
  SmoothOptions options;
  options.untangle_rounds = 0;  // the Laplacian sweeps alone
  options.max_deviation = 0;    // no off-surface untangling moves
  const auto r = smooth_quad_mesh(g.mesh, g.owner, {&g.plane}, options);
  EXPECT_GT(r.moves, 0u);
  for (std::size_t f = 0; f < before.size(); ++f)
    EXPECT_GE(face_sj(r.mesh, f), std::min(before[f], options.min_scaled_jacobian) - 1e-12) << "face " << f;
}

// Smoothing ends with the untangling: the folded grid comes out with every quad positive.
TEST(Smooth, EndsWithEveryQuadPositiveOnAFoldedGrid) {
  Grid g = make_grid(5);
  g.mesh.points[g.at(2, 2)] = Vec3(3.5, 2.5, 0);
  g.mesh.points[g.at(3, 3)] = Vec3(1.6, 1.7, 0);
  ASSERT_LT(mesh_min_sj(g.mesh), 0.0);
  const auto r = smooth_quad_mesh(g.mesh, g.owner, {&g.plane}, {});
  EXPECT_GT(mesh_min_sj(r.mesh), 0.3);
  for (std::size_t v = 0; v < g.mesh.num_vertices(); ++v)
    if (g.owner[v] < 0) {
      EXPECT_EQ(r.mesh.points[v], g.mesh.points[v]);
    }
}

// Regression (issue 9, t13/rocker-arm): a coarse triangle that is a boundary sample's only
// polygon (an ear) on a nearly straight curve gave the sample one output quad with a ~170-degree
// corner. Now the ear and the triangle across its third edge are split through that edge's
// midpoint: the sample gets two quads, and the refinement stays conforming.
TEST(RefineToQuads, EarAtANearlyStraightSampleIsSplit) {
  // Ear (v, b, a) with v = 0 slightly below the chord a-b; the far triangle (a, b, w).
  IndexedMesh soup;
  soup.points = {{0, -0.1, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}};  // v, b, a, w
  soup.add_face({0, 1, 2});
  soup.add_face({2, 1, 3});
  const TriMesh mesh = to_trimesh(soup);
  IndexedMesh plane;
  plane.points = {{-10, -10, 0}, {10, -10, 0}, {10, 10, 0}, {-10, 10, 0}};
  plane.add_face({0, 1, 2});
  plane.add_face({0, 2, 3});
  const TriangleBVH surface(plane);
  const std::vector<std::int64_t> gid{0, 1, 2, 3};
  auto lookup = [&](std::uint32_t a, std::uint32_t b) -> std::optional<SharedPoint> {
    return SharedPoint{0.5 * (soup.points[a] + soup.points[b]), 100 + 10 * std::min(a, b) + std::max(a, b)};
  };
  const std::vector<std::vector<std::uint32_t>> triangles{{0, 1, 2}, {2, 1, 3}};
  auto quads_at = [](const SubmeshQuads& q, std::uint32_t v) {
    std::size_t n = 0;
    for (const auto& f : q.quads) n += static_cast<std::size_t>(std::count(f.begin(), f.end(), v));
    return n;
  };
  auto worst_at = [](const SubmeshQuads& q, std::uint32_t v) {
    double m = 1;
    for (const auto& f : q.quads)
      if (std::count(f.begin(), f.end(), v))
        m = std::min(m, quad_scaled_jacobian(q.points[f[0]], q.points[f[1]], q.points[f[2]], q.points[f[3]]));
    return m;
  };
  RefineToQuadsOptions never;
  never.max_boundary_corner_deg = 180;
  const auto plain = refine_to_quads(mesh, gid, triangles, lookup, surface, never);
  ASSERT_EQ(plain.quads.size(), 6u);
  EXPECT_EQ(quads_at(plain, 0), 1u);
  const auto split = refine_to_quads(mesh, gid, triangles, lookup, surface);
  EXPECT_EQ(split.quads.size(), 12u);  // four triangles, three quads each
  EXPECT_EQ(quads_at(split, 0), 2u);
  EXPECT_GT(worst_at(split, 0), worst_at(plain, 0) + 0.05);
  auto widest_corner_deg = [](const SubmeshQuads& q, std::uint32_t v) {
    double widest = 0;
    for (const auto& f : q.quads)
      for (int k = 0; k < 4; ++k)
        if (f[k] == v) {
          const Vec3 a = q.points[f[(k + 1) % 4]] - q.points[v], b = q.points[f[(k + 3) % 4]] - q.points[v];
          widest = std::max(widest, std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)) * 180 / M_PI);
        }
    return widest;
  };
  EXPECT_GT(widest_corner_deg(plain, 0), 160.0);
  EXPECT_LT(widest_corner_deg(split, 0), 120.0);
  for (const auto& f : split.quads)
    EXPECT_GT(quad_scaled_jacobian(split.points[f[0]], split.points[f[1]], split.points[f[2]], split.points[f[3]]), 0.0);
  // Conforming: every directed edge once; the boundary (4 coarse edges) has 8 output edges, each
  // ending at the shared points of its curve.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& f : split.quads)
    for (int k = 0; k < 4; ++k) ++directed[{f[k], f[(k + 1) % 4]}];
  std::size_t boundary = 0;
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    if (!directed.count({e.second, e.first})) {
      ++boundary;
      EXPECT_GE(split.global_id[e.first], 0);
      EXPECT_GE(split.global_id[e.second], 0);
    }
  }
  EXPECT_EQ(boundary, 8u);
}

// A hexagon outline (boundary points, global ids 0..5) around one interior vertex of valence 3.
SubmeshQuads hexagon_star(const Vec3& centre) {
  SubmeshQuads part;
  for (int k = 0; k < 6; ++k) {
    const double a = M_PI / 3 * k;
    part.points.push_back(Vec3(std::cos(a), std::sin(a), 0));
    part.global_id.push_back(k);
  }
  part.points.push_back(centre);
  part.global_id.push_back(-1);
  part.quads = {{6, 0, 1, 2}, {6, 2, 3, 4}, {6, 4, 5, 0}};
  return part;
}

// Each undirected edge with the number of quads using it.
std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_use(const SubmeshQuads& part) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> use;
  for (const auto& q : part.quads)
    for (int k = 0; k < 4; ++k) ++use[std::minmax(q[k], q[(k + 1) % 4])];
  return use;
}

TEST(StarCleanup, FoldedValenceThreeStarBecomesTwoConvexQuads) {
  SubmeshQuads part = hexagon_star(Vec3(0.5, 1.6, 0));  // pushed out past the outline: folded
  ASSERT_LE(testing::min_scaled_jacobian(part), 0.0);
  const StarCleanupResult r = remove_folded_stars(part);
  EXPECT_EQ(r.removed_valence3, 1u);
  EXPECT_EQ(r.removed_valence2, 0u);
  ASSERT_EQ(part.quads.size(), 2u);
  ASSERT_EQ(part.points.size(), 6u);
  EXPECT_GT(testing::min_scaled_jacobian(part), 0.5);
  EXPECT_GT(r.worst_after, r.worst_before);
  // The outline stays the boundary: its 6 edges once each, the diagonal twice, nothing else.
  int once = 0, twice = 0;
  for (const auto& [e, n] : edge_use(part)) (n == 1 ? once : twice) += 1;
  EXPECT_EQ(once, 6);
  EXPECT_EQ(twice, 1);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(part.global_id[i], static_cast<std::int64_t>(i));
}

TEST(StarCleanup, ConvexStarIsKept) {
  SubmeshQuads part = hexagon_star(Vec3(0, 0, 0));
  const SubmeshQuads before = part;
  const StarCleanupResult r = remove_folded_stars(part);
  EXPECT_EQ(r.removed_valence3 + r.removed_valence2, 0u);
  EXPECT_EQ(part.quads, before.quads);
  EXPECT_EQ(part.points.size(), before.points.size());
}

TEST(StarCleanup, ValenceTwoVertexMergesItsQuads) {
  // A square (a, b, c, d) cut by a flat vertex on its diagonal a-c: two quads sharing two edges.
  SubmeshQuads part;
  part.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(0.5, 0.5, 0)};
  part.global_id = {0, 1, 2, 3, -1};
  part.quads = {{4, 0, 1, 2}, {4, 2, 3, 0}};
  const StarCleanupResult r = remove_folded_stars(part);
  EXPECT_EQ(r.removed_valence2, 1u);
  ASSERT_EQ(part.quads.size(), 1u);
  EXPECT_EQ(part.points.size(), 4u);
  EXPECT_NEAR(testing::min_scaled_jacobian(part), 1.0, 1e-12);
}

TEST(StarCleanup, BoundaryPointsAreNeverRemoved) {
  SubmeshQuads part = hexagon_star(Vec3(0.5, 1.6, 0));
  part.global_id[6] = 6;  // the folded centre is a shared point now
  const StarCleanupResult r = remove_folded_stars(part);
  EXPECT_EQ(r.removed_valence3, 0u);
  EXPECT_EQ(part.quads.size(), 3u);
}

TEST(StarCleanup, RefusesTrianglesAndBadOptions) {
  SubmeshQuads part = hexagon_star(Vec3(0, 0, 0));
  StarCleanupOptions bad;
  bad.max_passes = 0;
  EXPECT_THROW(remove_folded_stars(part, bad), Error);
  part.triangles.push_back({0, 1, 2});
  EXPECT_THROW(remove_folded_stars(part), Error);
  SubmeshQuads wrong = hexagon_star(Vec3(0, 0, 0));
  wrong.quads[0][1] = 99;
  EXPECT_THROW(remove_folded_stars(wrong), Error);
}

}  // namespace
}  // namespace dcquad
