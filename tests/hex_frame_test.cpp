// Tests of core/hex/volume_frame.h (the volume frame field) and of the frontal point insertion
// along it (core/hex/point_insertion.h, VolumeFrameKind::kField; issue 11).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/hex/closed_surface.h"
#include "core/hex/hex_mesh.h"
#include "core/hex/point_insertion.h"
#include "core/hex/volume_frame.h"
#include "core/mesh/repair.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d rotation(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// A closed cylinder of radius 1 around the z axis, z in [0, height]: nu segments around, nv rows
// along the wall, each cap a fan around its centre. Welded, outward oriented.
IndexedMesh closed_cylinder(int nu, int nv, double height) {
  IndexedMesh m;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * kPi * i / nu;
      m.points.emplace_back(std::cos(a), std::sin(a), height * j / nv);
    }
  const auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * nu + (i % nu)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.add_face({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const auto bottom = static_cast<std::uint32_t>(m.points.size());
  m.points.emplace_back(0, 0, 0);
  const auto top = static_cast<std::uint32_t>(m.points.size());
  m.points.emplace_back(0, 0, height);
  for (int i = 0; i < nu; ++i) {
    m.add_face({bottom, id(i + 1, 0), id(i, 0)});
    m.add_face({top, id(i, nv), id(i + 1, nv)});
  }
  return m;
}

// The surface, its inside test and its BVH, as insert_points_frontal takes them.
struct Domain {
  explicit Domain(IndexedMesh m) : surface(std::move(m)), domain(surface), bvh(surface) {}
  IndexedMesh surface;
  ClosedSurface domain;
  TriangleBVH bvh;
};

// Largest |column . d| over the frame's columns.
double best_alignment(const Eigen::Matrix3d& f, const Vec3& d) { return (f.transpose() * d.normalized()).cwiseAbs().maxCoeff(); }

TEST(VolumeFrame, MatchFrameUndoesTheCubeGroup) {
  const Eigen::Matrix3d r = rotation(Vec3(1, 2, 3), 0.7);
  // The 24 rotations of the cube group: signed permutation matrices with det +1.
  int count = 0;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
      for (int c = 0; c < 3; ++c) g(p[c], c) = (signs >> c) & 1 ? -1.0 : 1.0;
      if (g.determinant() < 0) continue;
      ++count;
      const Eigen::Matrix3d q = r * g;
      EXPECT_LT((match_frame(r, q) - r).norm(), 1e-12);
      EXPECT_LT(frame_distance(r, q), 1e-6);
    }
  EXPECT_EQ(count, 24);
  // A rotation by 30 degrees about an axis is 30 degrees away, and so is one by 60 (= -30 after
  // the quarter turn of the group); 45 degrees is the farthest about one axis.
  EXPECT_NEAR(frame_distance(r, r * rotation(Vec3::UnitZ(), kPi / 6)), kPi / 6, 1e-9);
  EXPECT_NEAR(frame_distance(r, r * rotation(Vec3::UnitZ(), kPi / 3)), kPi / 6, 1e-9);
  EXPECT_NEAR(frame_distance(r, r * rotation(Vec3::UnitX(), kPi / 4)), kPi / 4, 1e-9);
  // nearest_rotation: a scaled, slightly perturbed rotation projects back; a singular sum does not.
  Eigen::Matrix3d m = 3 * r;
  m(0, 1) += 1e-3;
  const std::optional<Eigen::Matrix3d> back = nearest_rotation(m);
  ASSERT_TRUE(back.has_value());
  EXPECT_LT((*back - r).norm(), 1e-3);
  EXPECT_NEAR(back->determinant(), 1.0, 1e-12);
  EXPECT_FALSE(nearest_rotation(Eigen::Matrix3d::Zero()).has_value());
}

TEST(VolumeFrame, CubeFieldIsTheAxesEverywhere) {
  const Domain d(repair_mesh(testing::make_cube(4, true)).mesh);
  const VolumeFrameField field(d.surface, d.domain, d.bvh, 0.1);
  const auto& s = field.stats();
  EXPECT_GT(s.inside, 500u);
  EXPECT_GT(s.active, s.fixed);
  double worst = 0;
  for (std::size_t n = 0; n < field.num_nodes(); ++n)
    if (field.node_active(n)) worst = std::max(worst, frame_distance(Eigen::Matrix3d::Identity(), field.node_frame(n)));
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(s.roughness, 1e-9);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const std::optional<Eigen::Matrix3d> f = field.frame_at(p);
    ASSERT_TRUE(f.has_value());
    EXPECT_LT(frame_distance(Eigen::Matrix3d::Identity(), *f), 1e-9);
  }
  // Far outside: no field.
  EXPECT_FALSE(field.frame_at(Vec3(5, 5, 5)).has_value());
  // A rotated cube: its rotation everywhere.
  const Eigen::Matrix3d r = rotation(Vec3(1, 1, 0.3), 0.5);
  IndexedMesh rotated = d.surface;
  for (Vec3& p : rotated.points) p = r * p;
  const Domain dr(rotated);
  const VolumeFrameField fr(dr.surface, dr.domain, dr.bvh, 0.1);
  worst = 0;
  for (std::size_t n = 0; n < fr.num_nodes(); ++n)
    if (fr.node_active(n)) worst = std::max(worst, frame_distance(r, fr.node_frame(n)));
  EXPECT_LT(worst, 1e-6);
}

TEST(VolumeFrame, CylinderFieldFollowsTheAxisAndTheRadius) {
  const Domain d(closed_cylinder(64, 24, 2.0));
  const VolumeFrameField field(d.surface, d.domain, d.bvh, 0.08);
  std::size_t wall = 0, middle = 0;
  for (std::size_t n = 0; n < field.num_nodes(); ++n) {
    if (!field.node_inside(n)) continue;
    const Vec3 p = field.node_position(n);
    if (p.z() < 0.4 || p.z() > 1.6) continue;
    const double r = std::hypot(p.x(), p.y());
    const Eigen::Matrix3d& f = field.node_frame(n);
    // The axis everywhere away from the caps.
    EXPECT_GT(best_alignment(f, Vec3::UnitZ()), 0.97) << p.transpose();
    ++middle;
    if (r > 0.7) {  // near the wall: the radial direction too
      EXPECT_GT(best_alignment(f, Vec3(p.x(), p.y(), 0)), 0.97) << p.transpose();
      ++wall;
    }
  }
  EXPECT_GT(wall, 100u);
  EXPECT_GT(middle, wall);
  // Queries between the nodes agree with the wall's directions.
  for (int i = 0; i < 16; ++i) {
    const double a = 2 * kPi * (i + 0.3) / 16;
    const Vec3 p(0.85 * std::cos(a), 0.85 * std::sin(a), 1.03);
    const std::optional<Eigen::Matrix3d> f = field.frame_at(p);
    ASSERT_TRUE(f.has_value());
    EXPECT_GT(best_alignment(*f, Vec3::UnitZ()), 0.97);
    EXPECT_GT(best_alignment(*f, Vec3(p.x(), p.y(), 0)), 0.97);
  }
}

// snap_frame: the faces facing one of its axes (the cylinder's caps) take it as boundary frame;
// the others (the wall) keep the cross field's frame.
TEST(VolumeFrame, SnapFrameOnTheFacesThatFaceIt) {
  const int nu = 32;
  const Domain d(closed_cylinder(nu, 8, 1.0));
  VolumeFrameFieldOptions options;
  options.smoothing_iterations = 0;
  // Turned by 3 segments: the wall's face normals, at half segments, are 5.6 degrees off its axes.
  const Eigen::Matrix3d turned = rotation(Vec3::UnitZ(), 3 * 2 * kPi / nu);
  options.snap_frame = turned;
  const VolumeFrameField field(d.surface, d.domain, d.bvh, 0.2, options);
  EXPECT_EQ(field.stats().snapped_faces, static_cast<std::size_t>(2 * nu));
  for (std::uint32_t f = 0; f < d.surface.num_faces(); ++f) {
    const bool cap = f >= static_cast<std::uint32_t>(2 * nu * 8);
    if (cap) {
      EXPECT_EQ(field.face_frame(f), turned);
    } else {
      EXPECT_GT(frame_distance(turned, field.face_frame(f)), 1e-3);
    }
  }
}

TEST(VolumeFrame, SmoothingReducesRoughnessAndIsDeterministic) {
  const Domain d(closed_cylinder(48, 16, 1.5));
  VolumeFrameFieldOptions none;
  none.smoothing_iterations = 0;
  const VolumeFrameField raw(d.surface, d.domain, d.bvh, 0.1, none);
  const VolumeFrameField a(d.surface, d.domain, d.bvh, 0.1);
  const VolumeFrameField b(d.surface, d.domain, d.bvh, 0.1);
  EXPECT_EQ(raw.stats().iterations, 0);
  EXPECT_DOUBLE_EQ(raw.stats().roughness, raw.stats().initial_roughness);
  EXPECT_GT(a.stats().initial_roughness, 0);
  EXPECT_LT(a.stats().roughness, 0.9 * a.stats().initial_roughness);
  // The fixed nodes keep their boundary frames; the result is the same bit for bit.
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  std::size_t changed = 0;
  for (std::size_t n = 0; n < a.num_nodes(); ++n) {
    ASSERT_EQ(a.node_frame(n), b.node_frame(n));
    if (a.node_fixed(n)) {
      EXPECT_EQ(a.node_frame(n), raw.node_frame(n));
    }
    if (a.node_active(n) && !a.node_fixed(n) && !(a.node_frame(n) == raw.node_frame(n))) ++changed;
  }
  EXPECT_GT(changed, 0u);
  EXPECT_THROW(VolumeFrameField(d.surface, d.domain, d.bvh, 0.0), Error);
}

HexMeshResult mesh_along_field(const IndexedMesh& surface, double h, PointSeeding seeding) {
  HexMeshOptions options;
  options.size = h;
  options.frame = VolumeFrameKind::kField;
  options.seeding = seeding;
  return hex_dominant_mesh(surface, options);
}

std::size_t hexahedra(const HexMeshResult& r) { return r.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].count; }

TEST(HexMeshAlongField, CubeWithADividingSizeIsTheRegularGrid) {
  const IndexedMesh cube = testing::make_cube(4, true);
  for (const PointSeeding seeding : {PointSeeding::kSurfaceVertices, PointSeeding::kLattice}) {
    const HexMeshResult r = mesh_along_field(cube, 0.25, seeding);
    EXPECT_EQ(r.mesh.points.size(), 125u);
    EXPECT_EQ(hexahedra(r), 64u);
    EXPECT_EQ(r.mesh.elements.size(), 64u);
    EXPECT_NEAR(r.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].min_scaled_jacobian, 1.0, 1e-9);
    EXPECT_EQ(r.inverted.count, 0u);
    EXPECT_LT(r.volume_error, 1e-9);
    // The report carries the field's figures (null for a global frame).
    const auto j = hex_mesh_report_json(r);
    ASSERT_TRUE(j["frame_field"].is_object());
    EXPECT_GT(j["frame_field"]["active_nodes"].get<std::size_t>(), 0u);
    EXPECT_LE(j["frame_field"]["roughness_rad"].get<double>(), 1e-9);  // the axes everywhere
  }
  HexMeshOptions global;
  global.size = 0.25;
  EXPECT_TRUE(hex_mesh_report_json(hex_dominant_mesh(cube, global))["frame_field"].is_null());
}

// The front along the field follows a rotated box; the points are a grid in the box's frame
// (surface vertex + k h along its faces' directions), so it is meshed with hexahedra only.
TEST(HexMeshAlongField, RotatedBoxFollowsItsFaces) {
  IndexedMesh box = repair_mesh(testing::make_cube(4, true)).mesh;
  const Eigen::Matrix3d r = rotation(Vec3(1, 1, 0.3), 0.5);
  for (Vec3& p : box.points) p = r * p;
  const Domain d(box);
  PointInsertionOptions po;
  po.size = 0.25;
  po.frame_kind = VolumeFrameKind::kField;
  po.seeding = PointSeeding::kSurfaceVertices;
  const PointInsertionResult pts = insert_points_frontal(d.surface, d.domain, d.bvh, Eigen::Matrix3d::Identity(), po);
  EXPECT_EQ(pts.points.size() - pts.surface_points, 27u);  // the 3 x 3 x 3 interior nodes
  for (std::size_t i = pts.surface_points; i < pts.points.size(); ++i) {
    const Vec3 u = r.transpose() * pts.points[i] / 0.25;
    EXPECT_LT((u - u.array().round().matrix()).norm(), 1e-9) << u.transpose();
  }
  const HexMeshResult m = mesh_along_field(box, 0.25, PointSeeding::kSurfaceVertices);
  EXPECT_EQ(hexahedra(m), 64u);
  EXPECT_EQ(m.inverted.count, 0u);
  EXPECT_LT(m.volume_error, 1e-9);
}

TEST(HexMeshAlongField, CylinderIsMeshedValidlyAndDeterministically) {
  const IndexedMesh cyl = closed_cylinder(48, 16, 2.0);
  const HexMeshResult a = mesh_along_field(cyl, 0.2, PointSeeding::kSurfaceVertices);
  const HexMeshResult b = mesh_along_field(cyl, 0.2, PointSeeding::kSurfaceVertices);
  EXPECT_EQ(a.inverted.count, 0u);
  EXPECT_LT(a.volume_error, 1e-6);
  EXPECT_GT(hexahedra(a), 0u);
  ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
  for (std::size_t i = 0; i < a.mesh.points.size(); ++i) ASSERT_EQ(a.mesh.points[i], b.mesh.points[i]);
  EXPECT_EQ(a.mesh.elements.size(), b.mesh.elements.size());
}

}  // namespace
}  // namespace dcquad
