// Tests of core/geometry/triangle_bvh.h and core/metrics/quality.h (+ quality_json.h): known
// answers on procedural shapes, and the BVH against brute force.

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/geometry/triangle_bvh.h"
#include "core/metrics/quality.h"
#include "core/metrics/quality_json.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

using testing::make_cube;
using testing::make_grid;
using testing::make_icosphere;

constexpr double kPi = 3.14159265358979323846;

IndexedMesh translated(IndexedMesh mesh, const Vec3& t) {
  for (Vec3& p : mesh.points) p += t;
  return mesh;
}

QualityOptions fast_options() {
  QualityOptions options;
  options.hausdorff_samples = 5000;
  return options;
}

// ---- TriangleBVH ------------------------------------------------------------------------------

// Lexicographic minimum of (squared distance, triangle index) over all triangles.
ClosestPoint brute_force(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                         const std::vector<Vec3>& c, const Vec3& q) {
  ClosestPoint best{Vec3::Zero(), std::numeric_limits<double>::infinity(), 0, Vec3::Zero()};
  for (std::size_t t = 0; t < a.size(); ++t) {
    ClosestPoint cp = closest_point_on_triangle(q, a[t], b[t], c[t]);
    if (cp.squared_distance < best.squared_distance) {
      best = cp;
      best.triangle = static_cast<std::uint32_t>(t);
    }
  }
  return best;
}

void expect_matches_brute_force(const std::vector<Vec3>& points,
                                const std::vector<std::uint32_t>& triangles, std::uint64_t seed) {
  const TriangleBVH tree(points, triangles);
  ASSERT_EQ(tree.triangle_count(), triangles.size() / 3);
  std::vector<Vec3> a, b, c;
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    a.push_back(points[triangles[t]]);
    b.push_back(points[triangles[t + 1]]);
    c.push_back(points[triangles[t + 2]]);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(-2.0, 2.0);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 q(coord(rng), coord(rng), coord(rng));
    const ClosestPoint expected = brute_force(a, b, c, q);
    const ClosestPoint got = tree.closest_point(q);
    ASSERT_EQ(got.squared_distance, expected.squared_distance) << "query " << i;
    ASSERT_EQ(got.triangle, expected.triangle) << "query " << i;
    const std::uint32_t t = got.triangle;
    const Vec3 from_bary =
        got.barycentric[0] * a[t] + got.barycentric[1] * b[t] + got.barycentric[2] * c[t];
    EXPECT_LT((from_bary - got.point).norm(), 1e-12);
    EXPECT_NEAR((q - got.point).squaredNorm(), got.squared_distance, 1e-12);
    // A hint (any triangle) never changes the answer.
    const ClosestPoint hinted =
        tree.closest_point(q, static_cast<std::uint32_t>(rng() % tree.triangle_count()));
    EXPECT_EQ(hinted.triangle, got.triangle);
    EXPECT_EQ(hinted.squared_distance, got.squared_distance);
  }
}

TEST(TriangleBvh, MatchesBruteForceOnIcosphere) {
  const IndexedMesh sphere = make_icosphere(3);
  expect_matches_brute_force(sphere.points, sphere.face_vertices, 7);
}

TEST(TriangleBvh, MatchesBruteForceOnRandomSoupWithDegenerateTriangles) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  std::vector<Vec3> points;
  for (int i = 0; i < 900; ++i) points.emplace_back(coord(rng), coord(rng), coord(rng));
  // Collinear and collapsed points for slivers.
  points.emplace_back(0, 0, 0);
  points.emplace_back(0.5, 0.5, 0.5);
  points.emplace_back(1, 1, 1);
  std::vector<std::uint32_t> triangles;
  for (int t = 0; t < 300; ++t)
    for (int k = 0; k < 3; ++k) triangles.push_back(static_cast<std::uint32_t>(rng() % 900));
  for (std::uint32_t t : {900u, 901u, 902u, 900u, 900u, 901u, 902u, 902u, 902u})
    triangles.push_back(t);
  expect_matches_brute_force(points, triangles, 13);
}

TEST(TriangleBvh, ClosestPointOnTriangleIsTheMinimum) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3 a(coord(rng), coord(rng), coord(rng)), b(coord(rng), coord(rng), coord(rng)),
        c(coord(rng), coord(rng), coord(rng)), q(coord(rng), coord(rng), coord(rng));
    const ClosestPoint cp = closest_point_on_triangle(q, a, b, c);
    EXPECT_NEAR(cp.barycentric.sum(), 1.0, 1e-12);
    EXPECT_GE(cp.barycentric.minCoeff(), -1e-12);
    double sampled = std::numeric_limits<double>::infinity();
    const int n = 60;
    for (int u = 0; u <= n; ++u)
      for (int v = 0; u + v <= n; ++v) {
        const Vec3 p = a + (b - a) * (double(u) / n) + (c - a) * (double(v) / n);
        sampled = std::min(sampled, (q - p).squaredNorm());
      }
    EXPECT_LE(cp.squared_distance, sampled + 1e-12);
  }
}

TEST(TriangleBvh, BuildsFromSoupAndMapsTrianglesToFaces) {
  const IndexedMesh grid = make_grid(3, 2);  // 6 quads -> 12 triangles
  const TriangleBVH tree(grid);
  ASSERT_EQ(tree.triangle_count(), 12u);
  const ClosestPoint cp = tree.closest_point(Vec3(2.5, 1.5, 3.0));
  EXPECT_NEAR(cp.squared_distance, 9.0, 1e-12);
  EXPECT_EQ(tree.triangle_to_face(cp.triangle), 5u);  // the quad [2,3]x[1,2]
  EXPECT_TRUE(TriangleBVH().empty());
}

TEST(TriangleBvh, RejectsOutOfRangeIndices) {
  IndexedMesh mesh = make_grid(1, 1);
  mesh.add_face({0, 1, 7});
  EXPECT_THROW(TriangleBVH{mesh}, Error);
  EXPECT_THROW(TriangleBVH(mesh.points, {0, 1}), Error);
}

TEST(TriangleBvh, FarQueryIsNearlyExact) {
  const IndexedMesh sphere = make_icosphere(4);
  const TriangleBVH tree(sphere);
  const Vec3 q(1e21, 3e20, 0);
  const ClosestPoint cp = tree.closest_point(q);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < sphere.num_faces(); ++f) {
    const std::uint32_t* v = sphere.face_begin(f);
    best = std::min(best, closest_point_on_triangle(q, sphere.points[v[0]], sphere.points[v[1]],
                                                    sphere.points[v[2]])
                              .squared_distance);
  }
  EXPECT_LE(cp.squared_distance, best * (1 + 1e-9));
  EXPECT_EQ(tree.closest_point(q, 17u).triangle, cp.triangle);  // the hint is ignored
}

// A stray vertex at 1e21 (as in broken Gmsh outputs) must not make the distance pass crawl.
TEST(Quality, RegressionStrayVertexFarAwayIsFast) {
  const IndexedMesh reference = make_icosphere(5);
  IndexedMesh mesh = reference;
  mesh.points.emplace_back(1e21, 0, 0);
  mesh.add_face({0, 1, static_cast<std::uint32_t>(mesh.points.size() - 1)});
  const QualityReport r = compute_quality(mesh, &reference, fast_options());
  ASSERT_TRUE(r.hausdorff.has_value());
  EXPECT_NEAR(*r.hausdorff * testing::bbox_diagonal(reference) / 1e21, 1.0, 1e-6);
}

// ---- compute_quality: known answers ------------------------------------------------------------

TEST(Quality, GridIsRegular) {
  const QualityReport r = compute_quality(make_grid(4, 3));
  EXPECT_EQ(r.vertices, 20u);
  EXPECT_EQ(r.faces, 12u);
  EXPECT_EQ(r.quads, 12u);
  EXPECT_EQ(r.quad_fraction, 1.0);
  EXPECT_EQ(r.boundary_edges, 14u);
  EXPECT_EQ(r.boundary_loops, 1u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.non_manifold_vertices, 0u);
  EXPECT_EQ(r.degenerate_faces, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_TRUE(r.orientation_consistent);
  EXPECT_EQ(r.euler_characteristic, 1);
  EXPECT_FALSE(is_closed(r));
  EXPECT_TRUE(is_manifold(r));
  EXPECT_NEAR(r.corner_angle_deg.min, 90.0, 1e-9);
  EXPECT_NEAR(r.corner_angle_deg.max, 90.0, 1e-9);
  EXPECT_NEAR(r.angle_rsd, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.scaled_jacobian.min, 1.0);
  EXPECT_DOUBLE_EQ(r.scaled_jacobian.max, 1.0);
  EXPECT_EQ(r.sj_below_0_3, 0.0);
  EXPECT_EQ(r.sj_histogram[9], 12u);
  EXPECT_EQ(r.singularities, 0u);
  EXPECT_EQ(r.valence_histogram[4], 6u);  // the 3 x 2 interior vertices
  EXPECT_DOUBLE_EQ(r.edge_length.min, 1.0);
  EXPECT_DOUBLE_EQ(r.edge_length.max, 1.0);
  EXPECT_FALSE(r.hausdorff.has_value());
  EXPECT_FALSE(r.mean_distance.has_value());
}

TEST(Quality, TriangleGridHasNoQuadStats) {
  const QualityReport r = compute_quality(make_grid(2, 2, true));
  EXPECT_EQ(r.triangles, 8u);
  EXPECT_EQ(r.quads, 0u);
  EXPECT_EQ(r.quad_fraction, 0.0);
  EXPECT_EQ(r.scaled_jacobian.min, 0.0);
  EXPECT_EQ(r.euler_characteristic, 1);
  // All diagonals run from (i, j) to (i+1, j+1): the centre vertex has 6 edges.
  EXPECT_EQ(r.valence_histogram[6], 1u);
  EXPECT_EQ(r.singularities, 1u);
}

TEST(Quality, QuadCubeIsClosedWithEightValenceThreeCorners) {
  const int n = 3;
  const QualityReport r = compute_quality(make_cube(n));
  EXPECT_EQ(r.vertices, static_cast<std::size_t>(6 * n * n + 2));
  EXPECT_EQ(r.quads, static_cast<std::size_t>(6 * n * n));
  EXPECT_TRUE(is_closed(r));
  EXPECT_TRUE(is_manifold(r));
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.boundary_loops, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_TRUE(r.orientation_consistent);
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_EQ(r.singularities, 8u);
  EXPECT_EQ(r.valence_histogram[3], 8u);
  EXPECT_EQ(r.valence_histogram[4], r.vertices - 8);
  EXPECT_NEAR(r.angle_rsd, 0.0, 1e-12);
  EXPECT_NEAR(r.scaled_jacobian.min, 1.0, 1e-12);
}

TEST(Quality, TriangulatedCubeAndIcosphereHaveEulerTwo) {
  const QualityReport cube = compute_quality(make_cube(2, true));
  EXPECT_EQ(cube.euler_characteristic, 2);
  EXPECT_TRUE(is_closed(cube));
  const QualityReport sphere = compute_quality(make_icosphere(2));
  EXPECT_EQ(sphere.euler_characteristic, 2);
  EXPECT_EQ(sphere.valence_histogram[5], 12u);
  EXPECT_EQ(sphere.singularities, sphere.vertices);  // valences 5 and 6 only
  EXPECT_TRUE(sphere.orientation_consistent);
}

TEST(Quality, GridWithHoleHasTwoLoops) {
  IndexedMesh grid = make_grid(3, 3);
  IndexedMesh holed;
  holed.points = grid.points;
  for (std::size_t f = 0; f < grid.num_faces(); ++f)
    if (f != 4) holed.add_face(grid.face_begin(f), grid.face_begin(f) + 4);
  const QualityReport r = compute_quality(holed);
  EXPECT_EQ(r.boundary_loops, 2u);
  EXPECT_EQ(r.boundary_edges, 16u);
  EXPECT_EQ(r.euler_characteristic, 0);
  EXPECT_EQ(r.singularities, 0u);  // no interior vertex left
}

TEST(Quality, DisjointPiecesAndUnreferencedVertices) {
  IndexedMesh mesh = make_grid(1, 1);
  IndexedMesh other = translated(make_grid(1, 1), Vec3(5, 0, 0));
  const auto base = static_cast<std::uint32_t>(mesh.points.size());
  mesh.points.insert(mesh.points.end(), other.points.begin(), other.points.end());
  mesh.add_face({base, base + 1, base + 3, base + 2});
  mesh.points.emplace_back(9, 9, 9);  // unreferenced
  const QualityReport r = compute_quality(mesh);
  EXPECT_EQ(r.components, 2u);
  EXPECT_EQ(r.boundary_loops, 2u);
  EXPECT_EQ(r.unreferenced_vertices, 1u);
  EXPECT_EQ(r.euler_characteristic, 2);
}

TEST(Quality, CountsNonManifoldEdge) {
  IndexedMesh mesh;
  mesh.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(0.5, -1, 0),
                 Vec3(0.5, 0, 1)};
  mesh.add_face({0, 1, 2});
  mesh.add_face({1, 0, 3});
  mesh.add_face({0, 1, 4});
  const QualityReport r = compute_quality(mesh);
  EXPECT_EQ(r.non_manifold_edges, 1u);
  EXPECT_EQ(r.non_manifold_vertices, 2u);  // both ends: three fans each
  EXPECT_EQ(r.boundary_edges, 6u);
  EXPECT_FALSE(r.orientation_consistent);  // three uses: one direction twice
  EXPECT_FALSE(is_manifold(r));
  EXPECT_EQ(r.components, 1u);
}

TEST(Quality, CountsBowTieVertex) {
  IndexedMesh mesh;
  mesh.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-1, 0, 0), Vec3(-1, -1, 0)};
  mesh.add_face({0, 1, 2});
  mesh.add_face({0, 3, 4});
  const QualityReport r = compute_quality(mesh);
  EXPECT_EQ(r.non_manifold_vertices, 1u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_TRUE(r.orientation_consistent);
  EXPECT_FALSE(is_manifold(r));
}

TEST(Quality, ClosedFanAroundVertexIsManifold) {
  // A cone of 5 triangles: the apex is one fan even though no face pair shares its first vertex.
  IndexedMesh mesh;
  mesh.points.emplace_back(0, 0, 1);
  for (int i = 0; i < 5; ++i)
    mesh.points.emplace_back(std::cos(i * 2 * kPi / 5), std::sin(i * 2 * kPi / 5), 0);
  for (std::uint32_t i = 0; i < 5; ++i) mesh.add_face({0, 1 + i, 1 + (i + 1) % 5});
  const QualityReport r = compute_quality(mesh);
  EXPECT_EQ(r.non_manifold_vertices, 0u);
  EXPECT_EQ(r.valence_histogram[5], 1u);
  EXPECT_EQ(r.singularities, 1u);
}

TEST(Quality, FlippedFaceIsInconsistentlyOriented) {
  IndexedMesh grid = make_grid(2, 2);
  std::reverse(grid.face_vertices.begin() + grid.face_offsets[3],
               grid.face_vertices.begin() + grid.face_offsets[4]);
  const QualityReport r = compute_quality(grid);
  EXPECT_FALSE(r.orientation_consistent);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.non_manifold_vertices, 0u);
  EXPECT_TRUE(compute_quality(make_grid(2, 2)).orientation_consistent);
}

TEST(Quality, DuplicateFaceIsInconsistentlyOriented) {
  IndexedMesh mesh = make_grid(1, 1);
  mesh.add_face({0, 1, 3, 2});
  const QualityReport r = compute_quality(mesh);
  EXPECT_FALSE(r.orientation_consistent);
  EXPECT_EQ(r.boundary_edges, 0u);
}

TEST(Quality, FoldedQuadHasNegativeJacobianAndReflexAngle) {
  IndexedMesh mesh;
  mesh.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.2, 0.2, 0), Vec3(0, 1, 0)};
  mesh.add_face({0, 1, 2, 3});
  const QualityReport r = compute_quality(mesh);
  EXPECT_NEAR(r.scaled_jacobian.min, -0.6 / 0.68, 1e-12);
  EXPECT_EQ(r.sj_below_0, 1.0);
  EXPECT_EQ(r.sj_below_0_3, 1.0);
  EXPECT_EQ(r.sj_histogram[0], 1u);
  EXPECT_GT(r.corner_angle_deg.max, 180.0);
  EXPECT_NEAR(r.corner_angle_deg.mean, 90.0, 1e-9);  // a planar quad's angles sum to 360
  EXPECT_EQ(r.degenerate_faces, 0u);
}

TEST(Quality, ScaledJacobianOfAParallelogram) {
  IndexedMesh mesh;
  mesh.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1.5, 1, 0), Vec3(0.5, 1, 0)};
  mesh.add_face({0, 1, 2, 3});
  const QualityReport r = compute_quality(mesh);
  const double sin_angle = 1.0 / std::sqrt(1.25);
  EXPECT_NEAR(r.scaled_jacobian.min, sin_angle, 1e-12);
  EXPECT_NEAR(r.scaled_jacobian.max, sin_angle, 1e-12);
  EXPECT_NEAR(r.corner_angle_deg.min, std::atan2(1.0, 0.5) * 180 / kPi, 1e-9);
  EXPECT_GT(r.angle_rsd, 0.0);
}

TEST(Quality, CountsDegenerateFaces) {
  IndexedMesh mesh = make_grid(1, 1);
  mesh.points.emplace_back(2, 0, 0);
  mesh.points.emplace_back(3, 0, 0);
  mesh.add_face({1, 4, 5});      // collinear: zero area
  mesh.add_face({0, 1, 1, 3});   // repeated vertex
  mesh.add_face({0, 1});         // fewer than 3 vertices
  const QualityReport r = compute_quality(mesh);
  EXPECT_EQ(r.degenerate_faces, 3u);
  EXPECT_EQ(r.other_polygons, 1u);
  EXPECT_EQ(r.quads, 2u);
}

TEST(Quality, EmptyMeshGivesZerosAndNoDistance) {
  const IndexedMesh empty;
  const QualityReport r = compute_quality(empty);
  EXPECT_EQ(r.faces, 0u);
  EXPECT_EQ(r.components, 0u);
  EXPECT_EQ(r.euler_characteristic, 0);
  EXPECT_FALSE(is_closed(r));
  const IndexedMesh sphere = make_icosphere(1);
  EXPECT_FALSE(compute_quality(empty, &sphere, fast_options()).hausdorff.has_value());
  EXPECT_FALSE(compute_quality(sphere, &empty, fast_options()).hausdorff.has_value());
}

TEST(Quality, RejectsOutOfRangeIndex) {
  IndexedMesh mesh = make_grid(1, 1);
  mesh.add_face({0, 1, 99});
  try {
    compute_quality(mesh);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  }
  const IndexedMesh grid = make_grid(1, 1);
  EXPECT_THROW(compute_quality(grid, &mesh, fast_options()), Error);
  QualityOptions few;
  few.hausdorff_samples = 10;
  EXPECT_THROW(compute_quality(grid, &grid, few), Error);
}

// ---- distances ---------------------------------------------------------------------------------

TEST(Quality, IdenticalReferenceHasZeroDistance) {
  const IndexedMesh sphere = make_icosphere(3);
  const QualityReport r = compute_quality(sphere, &sphere, fast_options());
  ASSERT_TRUE(r.hausdorff.has_value());
  EXPECT_LT(*r.hausdorff, 1e-12);
  EXPECT_LT(*r.mean_distance, 1e-12);
}

TEST(Quality, OffsetPlaneGivesExactDistance) {
  const IndexedMesh grid = make_grid(4, 3);
  const IndexedMesh lifted = translated(grid, Vec3(0, 0, 0.1));
  const QualityReport r = compute_quality(grid, &lifted, fast_options());
  ASSERT_TRUE(r.hausdorff && r.mean_distance);
  EXPECT_NEAR(*r.hausdorff, 0.1 / 5.0, 1e-12);
  EXPECT_NEAR(*r.mean_distance, 0.1 / 5.0, 1e-12);
}

TEST(Quality, TranslatedCubeHausdorffIsTheTranslation) {
  const IndexedMesh cube = make_cube(4);
  const IndexedMesh moved = translated(cube, Vec3(0.05, 0, 0));
  const QualityReport r = compute_quality(cube, &moved, fast_options());
  ASSERT_TRUE(r.hausdorff.has_value());
  EXPECT_NEAR(*r.hausdorff, 0.05 / std::sqrt(3.0), 1e-9);
  EXPECT_GT(*r.mean_distance, 0.0);
  EXPECT_LT(*r.mean_distance, *r.hausdorff);
}

TEST(Quality, TranslatedSphereHausdorffIsNearTheTranslation) {
  const IndexedMesh sphere = make_icosphere(4);
  const IndexedMesh moved = translated(sphere, Vec3(0.03, 0.04, 0));  // |t| = 0.05
  const QualityReport r = compute_quality(sphere, &moved, fast_options());
  ASSERT_TRUE(r.hausdorff.has_value());
  EXPECT_NEAR(*r.hausdorff * testing::bbox_diagonal(moved), 0.05, 0.005);
  // Mean of |t cos(theta)| over the sphere = |t| / 2.
  EXPECT_NEAR(*r.mean_distance * testing::bbox_diagonal(moved), 0.025, 0.0025);
}

TEST(Quality, DistancesAreDeterministicForASeed) {
  const IndexedMesh sphere = make_icosphere(3);
  const IndexedMesh moved = translated(sphere, Vec3(0.01, 0.02, 0.03));
  const QualityReport a = compute_quality(sphere, &moved, fast_options());
  const QualityReport b = compute_quality(sphere, &moved, fast_options());
  EXPECT_EQ(*a.hausdorff, *b.hausdorff);
  EXPECT_EQ(*a.mean_distance, *b.mean_distance);
}

// ---- JSON and text -----------------------------------------------------------------------------

TEST(QualityJson, UsesFieldNamesAndNullsForMissingDistances) {
  const QualityReport r = compute_quality(make_cube(2));
  const nlohmann::json j = quality_to_json(r);
  EXPECT_EQ(j.at("quads").get<std::size_t>(), 24u);
  EXPECT_EQ(j.at("euler_characteristic").get<long long>(), 2);
  EXPECT_EQ(j.at("singularities").get<std::size_t>(), 8u);
  EXPECT_TRUE(j.at("closed").get<bool>());
  EXPECT_TRUE(j.at("manifold").get<bool>());
  EXPECT_TRUE(j.at("orientation_consistent").get<bool>());
  EXPECT_DOUBLE_EQ(j.at("scaled_jacobian").at("min").get<double>(), 1.0);
  ASSERT_TRUE(j.at("sj_histogram").is_array());
  EXPECT_EQ(j.at("sj_histogram").size(), 10u);
  EXPECT_EQ(j.at("valence_histogram").size(), 13u);
  EXPECT_EQ(j.at("valence_histogram")[3].get<std::size_t>(), 8u);
  EXPECT_TRUE(j.at("hausdorff").is_null());
  EXPECT_TRUE(j.at("mean_distance").is_null());
  for (const char* key : {"corner_angle_deg", "edge_length"})
    for (const char* stat : {"min", "mean", "max"}) EXPECT_TRUE(j.at(key).contains(stat));

  const IndexedMesh cube = make_cube(2);
  const nlohmann::json with_reference =
      quality_to_json(compute_quality(cube, &cube, fast_options()));
  EXPECT_TRUE(with_reference.at("hausdorff").is_number());
}

TEST(QualityJson, TextSummaryMentionsTheKeyFigures) {
  const IndexedMesh cube = make_cube(2);
  const std::string without = quality_to_text(compute_quality(cube));
  EXPECT_NE(without.find("closed"), std::string::npos);
  EXPECT_NE(without.find("8 singularities"), std::string::npos);
  EXPECT_EQ(without.find("Hausdorff"), std::string::npos);
  const std::string with = quality_to_text(compute_quality(cube, &cube, fast_options()));
  EXPECT_NE(with.find("Hausdorff"), std::string::npos);
}

}  // namespace
}  // namespace dcquad
