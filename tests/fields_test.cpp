// Cross field and size field (core/fields) on procedural shapes.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <complex>

#include "core/error.h"
#include "core/fields/anisotropic_size.h"
#include "core/fields/cross_field.h"
#include "core/fields/size_field.h"
#include "test_util.h"

namespace dcquad {
namespace {

// The cross of a unit tangent direction as an axis-independent number: |d . axis| is 1 along it.
double alignment(const Vec3& d, const Vec3& a, const Vec3& b) { return std::max(std::abs(d.dot(a)), std::abs(d.dot(b))); }

TEST(CrossField, PlaneIsConstantWithoutSingularities) {
  const IndexedMesh grid = testing::make_grid(8, 6, true);
  const CrossField cf = compute_cross_field(grid);
  ASSERT_EQ(cf.direction.size(), grid.num_faces());
  for (const auto& d : cf.direction) EXPECT_NEAR(alignment(d, Vec3::UnitX(), Vec3::UnitY()), 1.0, 1e-9);
  EXPECT_TRUE(cf.singularities.empty());
  EXPECT_EQ(cf.total_index, 0.0);
}

// Regression: on a flat region that is not axis-aligned, acos of a round-off cosine gave tiny
// dihedral angles that counted as reliable curvature and twisted the field away from the boundary.
TEST(CrossField, TiltedPlaneIsAlignedToItsBoundary) {
  IndexedMesh grid = testing::make_grid(12, 9, true);
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) * Eigen::AngleAxisd(0.3, Vec3::UnitX())).toRotationMatrix();
  for (auto& p : grid.points) p = rotation * p;
  const CrossField cf = compute_cross_field(grid);
  const Vec3 ex = rotation * Vec3::UnitX(), ey = rotation * Vec3::UnitY();
  for (const auto& d : cf.direction) EXPECT_NEAR(alignment(d, ex, ey), 1.0, 1e-6);
  EXPECT_TRUE(cf.singularities.empty());
}

TEST(CrossField, CubeIsEdgeAlignedWithEightQuarterSingularities) {
  const IndexedMesh cube = testing::make_cube(4, true);
  const CrossField cf = compute_cross_field(cube);  // the 90-degree edges are features
  for (std::size_t f = 0; f < cube.num_faces(); ++f) {
    const auto* v = cube.face_begin(f);
    const Vec3 n = (cube.points[v[1]] - cube.points[v[0]]).cross(cube.points[v[2]] - cube.points[v[0]]).normalized();
    // The two tangent axes of this cube face.
    Vec3 a = std::abs(n.x()) > 0.5 ? Vec3::UnitY() : Vec3::UnitX();
    Vec3 b = n.cross(a);
    EXPECT_NEAR(alignment(cf.direction[f], a, b), 1.0, 1e-6) << "face " << f;
  }
  ASSERT_EQ(cf.singularities.size(), 8u);
  for (const auto& s : cf.singularities) {
    EXPECT_EQ(s.index_quarters, 1);
    const Vec3& p = cube.points[s.vertex];
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(p[k] == 0.0 || p[k] == 1.0);  // a corner
  }
  EXPECT_DOUBLE_EQ(cf.total_index, 2.0);
}

TEST(CrossField, SphereHasTotalIndexTwo) {
  const IndexedMesh sphere = testing::make_icosphere(3);
  const CrossField cf = compute_cross_field(sphere);
  EXPECT_DOUBLE_EQ(cf.total_index, 2.0);
  EXPECT_FALSE(cf.singularities.empty());
  for (const auto& d : cf.direction) EXPECT_NEAR(d.norm(), 1.0, 1e-9);
}

TEST(CrossField, HardConstraintsAreKept) {
  IndexedMesh grid = testing::make_grid(4, 4, true);
  const CrossField cf = compute_cross_field(grid, {}, {});
  std::size_t constrained = 0;
  for (std::size_t f = 0; f < grid.num_faces(); ++f) constrained += cf.constrained[f];
  EXPECT_GT(constrained, 0u);  // the open boundary
  EXPECT_THROW(compute_cross_field(grid, {{0, 9999}}), Error);
}

TEST(CrossField, IsDeterministic) {
  const IndexedMesh sphere = testing::make_icosphere(2);
  const CrossField a = compute_cross_field(sphere), b = compute_cross_field(sphere);
  for (std::size_t f = 0; f < a.direction.size(); ++f) EXPECT_EQ(a.direction[f], b.direction[f]);
}

double area_of(const IndexedMesh& m) {
  double a = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto* v = m.face_begin(f);
    a += 0.5 * (m.points[v[1]] - m.points[v[0]]).cross(m.points[v[2]] - m.points[v[0]]).norm();
  }
  return a;
}

TEST(SizeField, UniformMatchesTheQuadBudget) {
  const IndexedMesh sphere = testing::make_icosphere(3);
  SizeFieldOptions opt;
  opt.target_quads = 500;
  const SizeField f = compute_size_field(sphere, opt);
  EXPECT_NEAR(f.edge_length, std::sqrt(area_of(sphere) / 500), 1e-12);
  for (double h : f.vertex_h) EXPECT_EQ(h, f.edge_length);
}

TEST(SizeField, CurvatureAdaptiveIsSmallerWhereCurved) {
  // A cylinder: flat along its axis, curvature 1 around.
  const IndexedMesh cyl = testing::make_open_cylinder(48, 10, 2.0);
  SizeFieldOptions opt;
  opt.target_quads = 400;
  opt.mode = SizeFieldMode::kCurvature;
  opt.points_per_circle = 16;
  const SizeField f = compute_size_field(cyl, opt);
  ASSERT_EQ(f.vertex_h.size(), cyl.num_vertices());
  // Interior vertices share one radius, so one size (Remacle: 2 pi R / Np, then rescaled).
  double lo = INFINITY, hi = 0;
  for (std::size_t v = 0; v < cyl.num_vertices(); ++v) {
    const double z = cyl.points[v].z();
    if (z <= 1e-9 || z >= 2.0 - 1e-9) continue;
    lo = std::min(lo, f.vertex_h[v]);
    hi = std::max(hi, f.vertex_h[v]);
  }
  EXPECT_NEAR(lo / hi, 1.0, 0.05);
  // A sphere of radius 1 and 2: same Np gives twice the size on the larger one before rescaling;
  // with max_ratio 1 the result is the uniform field.
  opt.max_ratio = 1;
  const SizeField u = compute_size_field(cyl, opt);
  for (double h : u.vertex_h) EXPECT_NEAR(h, u.edge_length, 1e-12);
}

TEST(SizeField, CreasesAndTheRimAreNotCurvature) {
  // A cube is flat everywhere but along its creases: with the feature angle they are no
  // curvature, so the adaptive field is uniform; without it the crease vertices are refined.
  const IndexedMesh cube = testing::make_cube(6, /*triangles=*/true);
  SizeFieldOptions opt;
  opt.target_quads = 600;
  opt.mode = SizeFieldMode::kCurvature;
  const SizeField f = compute_size_field(cube, opt);
  for (double h : f.vertex_h) EXPECT_NEAR(h, f.edge_length, 1e-9 * f.edge_length);
  opt.feature_angle_deg.reset();
  const SizeField raw = compute_size_field(cube, opt);
  const auto [lo, hi] = std::minmax_element(raw.vertex_h.begin(), raw.vertex_h.end());
  EXPECT_LT(*lo, 0.5 * *hi) << "without a feature angle the creases read as curvature";
  // The open cylinder's rim takes its neighbours' curvature: the same size as the wall.
  const IndexedMesh cyl = testing::make_open_cylinder(48, 10, 2.0);
  SizeFieldOptions c_opt;
  c_opt.target_quads = 400;
  c_opt.mode = SizeFieldMode::kCurvature;
  const SizeField c = compute_size_field(cyl, c_opt);
  const auto [c_lo, c_hi] = std::minmax_element(c.vertex_h.begin(), c.vertex_h.end());
  EXPECT_NEAR(*c_lo / *c_hi, 1.0, 0.05);
}

TEST(SizeField, UserDensityScalesTheSize) {
  const IndexedMesh grid = testing::make_grid(10, 10, true);
  SizeFieldOptions opt;
  opt.target_quads = 100;
  opt.mode = SizeFieldMode::kDensity;
  opt.density.assign(grid.num_vertices(), 1.0);
  for (std::size_t v = 0; v < grid.num_vertices(); ++v)
    if (grid.points[v].x() > 5) opt.density[v] = 4.0;
  const SizeField f = compute_size_field(grid, opt);
  double left = 0, right = 0;
  for (std::size_t v = 0; v < grid.num_vertices(); ++v) (grid.points[v].x() > 5 ? right : left) = f.vertex_h[v];
  EXPECT_NEAR(left / right, 2.0, 1e-9);  // 4x the density: half the edge length
  opt.density.pop_back();
  EXPECT_THROW(compute_size_field(grid, opt), Error);
}

TEST(SizeField, StitchingTargetIsLengthOverSize) {
  const std::vector<Vec3> line = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0)};
  const CurveTarget t = stitching_target(line, {0.5, 0.5, 0.5});
  EXPECT_NEAR(t.kappa0, 6.0, 1e-12);
  EXPECT_NEAR(t.weight, 2.0 / 6.0, 1e-12);
  const CurveTarget g = stitching_target(line, {1.0, 1.0, 0.5});  // mu = 1 then 0.75
  EXPECT_NEAR(g.kappa0, 1.0 + 2.0 / 0.75, 1e-12);
  EXPECT_THROW(stitching_target(line, {1.0}), Error);
}

// A planar annulus r in [r0, r1], triangulated on a polar grid (each cell split by a diagonal).
IndexedMesh make_annulus(int rings, int sectors, double r0, double r1) {
  IndexedMesh m;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const double r = r0 + (r1 - r0) * i / rings, a = 2 * M_PI * j / sectors;
      m.points.emplace_back(r * std::cos(a), r * std::sin(a), 0);
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * sectors + (j % sectors)); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      m.add_face({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      m.add_face({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  return m;
}

Vec3 face_centre(const IndexedMesh& m, std::size_t f) {
  const auto* v = m.face_begin(f);
  return (m.points[v[0]] + m.points[v[1]] + m.points[v[2]]) / 3;
}

TEST(CurlMinimisation, ConstantFieldOnAPlaneKeepsTheIsotropicSize) {
  const IndexedMesh grid = testing::make_grid(10, 7, true);
  const CrossField cf = compute_cross_field(grid);
  const std::vector<double> h(grid.num_faces(), 0.25);
  const AnisotropicSizeField s = minimise_curl(grid, cf, h);
  ASSERT_EQ(s.mu.size(), grid.num_faces());
  EXPECT_NEAR(s.curl_energy_before, 0, 1e-12);
  EXPECT_NEAR(s.curl_energy_after, 0, 1e-12);
  EXPECT_GT(s.vertices_used, 0u);
  for (std::size_t f = 0; f < grid.num_faces(); ++f) {
    EXPECT_NEAR(s.mu[f], 0.25, 1e-9);
    EXPECT_NEAR(s.eta[f], 0.25, 1e-9);
  }
}

// The polar cross field of an annulus (aligned with its circles) is integrable with an angular
// edge length proportional to r: the iso-lines of the angle. Curl minimisation must find that
// trend from a uniform start, and keep the quad count.
TEST(CurlMinimisation, AnnulusAngularSizeGrowsWithTheRadius) {
  const double r0 = 1, r1 = 3;
  const IndexedMesh annulus = make_annulus(12, 64, r0, r1);
  const CrossField cf = compute_cross_field(annulus);
  const std::vector<double> h(annulus.num_faces(), 0.2);
  const AnisotropicSizeField s = minimise_curl(annulus, cf, h);
  EXPECT_LT(s.curl_energy_after, 0.35 * s.curl_energy_before);  // 0.27 measured
  double inner = 0, outer = 0, quads = 0, quads_target = 0;
  int n_inner = 0, n_outer = 0;
  for (std::size_t f = 0; f < annulus.num_faces(); ++f) {
    const Vec3 c = face_centre(annulus, f);
    const Vec3 angular = Vec3(-c.y(), c.x(), 0).normalized();
    // The face's X is along the circle or across it: its angular size is mu or eta.
    const bool x_angular = std::abs(cf.direction[f].dot(angular)) > std::sqrt(0.5);
    const double tangential = x_angular ? s.mu[f] : s.eta[f];
    const auto* v = annulus.face_begin(f);
    const double area =
        0.5 * (annulus.points[v[1]] - annulus.points[v[0]]).cross(annulus.points[v[2]] - annulus.points[v[0]]).norm();
    quads += area / (s.mu[f] * s.eta[f]);
    quads_target += area / (h[f] * h[f]);
    if (c.norm() < r0 + 0.25 * (r1 - r0)) {
      inner += tangential;
      ++n_inner;
    } else if (c.norm() > r1 - 0.25 * (r1 - r0)) {
      outer += tangential;
      ++n_outer;
    }
  }
  ASSERT_GT(n_inner, 0);
  ASSERT_GT(n_outer, 0);
  // Ideal ratio of the ring means: (r1 - (r1 - r0) / 8) / (r0 + (r1 - r0) / 8) = 2.2.
  EXPECT_GT((outer / n_outer) / (inner / n_inner), 1.5);
  EXPECT_NEAR(quads / quads_target, 1.0, 0.05);  // clamping may move it a little
}

TEST(CurlMinimisation, RefusesSizesThatDoNotMatchTheMesh) {
  const IndexedMesh grid = testing::make_grid(3, 3, true);
  const CrossField cf = compute_cross_field(grid);
  EXPECT_THROW(minimise_curl(grid, cf, std::vector<double>(2, 1.0)), Error);
  std::vector<double> h(grid.num_faces(), 1.0);
  h[3] = 0;
  EXPECT_THROW(minimise_curl(grid, cf, h), Error);
}

}  // namespace
}  // namespace dcquad
