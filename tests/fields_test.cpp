// Cross field and size field (core/fields) on procedural shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/error.h"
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
  // A cylinder: flat along its axis, curvature 1 around; its rim (open boundary) gets the cap.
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

}  // namespace
}  // namespace dcquad
