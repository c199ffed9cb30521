// Mirror symmetry (issue 6, --symmetry): the plane, the cut, the glue, the detection, and the
// pipeline's mirror-symmetric run (core/geometry/mirror.h, core/pipeline/mirror_remesh.h).

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/geometry/mirror.h"
#include "core/mesh/io.h"
#include "core/metrics/quality.h"
#include "core/pipeline/remesh.h"
#include "core/mesh/edge_key.h"
#include "test_util.h"

namespace dcquad {
namespace {

double area(const IndexedMesh& m) {
  double a = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const std::uint32_t* v = m.face_begin(f);
    for (std::uint32_t k = 1; k + 1 < m.face_degree(f); ++k)
      a += (m.points[v[k]] - m.points[v[0]]).cross(m.points[v[k + 1]] - m.points[v[0]]).norm() / 2;
  }
  return a;
}

// The open edges of a mesh (used by one face).
std::vector<std::pair<std::uint32_t, std::uint32_t>> open_edges(const IndexedMesh& m) {
  std::map<std::uint64_t, int> uses;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const std::uint32_t* v = m.face_begin(f);
    for (std::uint32_t k = 0; k < m.face_degree(f); ++k) ++uses[edge_key(v[k], v[(k + 1) % m.face_degree(f)])];
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& [key, n] : uses)
    if (n == 1) out.emplace_back(static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xFFFFFFFFu));
  return out;
}

// The reflection of a mesh (orientation reversed), for measuring it against itself independently
// of core/geometry/mirror.cpp.
IndexedMesh reflect(const IndexedMesh& m, const Vec3& n, double d) {
  IndexedMesh r;
  for (const Vec3& p : m.points) r.points.push_back(p - 2 * (n.dot(p) - d) * n);
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    std::vector<std::uint32_t> face(m.face_begin(f), m.face_begin(f) + m.face_degree(f));
    std::reverse(face.begin(), face.end());
    r.add_face(face.begin(), face.end());
  }
  return r;
}

// A right-triangle prism, extruded along z over [0, 2], with its side walls split at uneven
// heights: mirror-symmetric about z = 1 only (its tessellation is not).
IndexedMesh make_wedge() {
  IndexedMesh m;
  const double zs[] = {0, 0.3, 1.2, 2};
  const Vec3 corner[3] = {{0, 0, 0}, {3, 0, 0}, {0, 1, 0}};
  for (const double z : zs)
    for (const Vec3& c : corner) m.points.push_back(c + Vec3(0, 0, z));
  const auto at = [](int level, int k) { return static_cast<std::uint32_t>(3 * level + k); };
  m.add_face({at(0, 0), at(0, 2), at(0, 1)});  // bottom, facing -z
  m.add_face({at(3, 0), at(3, 1), at(3, 2)});  // top
  for (int level = 0; level < 3; ++level)
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      m.add_face({at(level, k), at(level, j), at(level + 1, j)});
      m.add_face({at(level, k), at(level + 1, j), at(level + 1, k)});
    }
  return m;
}

TEST(MirrorPlane, CoefficientsAreNormalisedAndBadOnesRefused) {
  const MirrorPlane p = mirror_plane_from_coefficients(0, 2, 0, 1);
  EXPECT_NEAR(p.normal.y(), 1, 1e-15);
  EXPECT_NEAR(p.offset, 0.5, 1e-15);
  EXPECT_NEAR((p.reflect(Vec3(1, 0, 3)) - Vec3(1, 1, 3)).norm(), 0, 1e-15);
  EXPECT_THROW(mirror_plane_from_coefficients(0, 0, 0, 1), Error);
  EXPECT_THROW(mirror_plane_from_coefficients(1, NAN, 0, 1), Error);
}

TEST(MirrorCut, KeepsThePositiveSideWithItsCutOnThePlane) {
  const IndexedMesh sphere = testing::make_icosphere(4);
  const MirrorPlane plane = mirror_plane_from_coefficients(1, 1, 0, 0.3);  // crosses triangles, not at vertices
  const IndexedMesh half = cut_at_plane(sphere, plane, 1e-9);
  for (const Vec3& p : half.points) EXPECT_GE(plane.signed_distance(p), -1e-12);
  const auto open = open_edges(half);
  ASSERT_FALSE(open.empty());
  for (const auto& [a, b] : open) {
    EXPECT_NEAR(plane.signed_distance(half.points[a]), 0, 1e-12);
    EXPECT_NEAR(plane.signed_distance(half.points[b]), 0, 1e-12);
  }
  // The spherical cap beyond the plane: 2 pi r h with h = 1 - offset (up to the tessellation).
  const double cap = 2 * 3.14159265358979323846 * (1 - plane.offset);
  EXPECT_NEAR(area(half) / cap, area(sphere) / (4 * 3.14159265358979323846), 2e-3);
  const QualityReport q = compute_quality(half);
  EXPECT_EQ(q.non_manifold_edges, 0u);
  EXPECT_TRUE(q.orientation_consistent);
  EXPECT_EQ(q.boundary_loops, 1u);
  EXPECT_EQ(q.degenerate_faces, 0u);
}

TEST(MirrorCut, RefusesAPlaneThatMissesTheMesh) {
  const IndexedMesh sphere = testing::make_icosphere(2);
  EXPECT_THROW(cut_at_plane(sphere, mirror_plane_from_coefficients(1, 0, 0, -2), 1e-9), Error);  // all positive
  EXPECT_THROW(cut_at_plane(sphere, mirror_plane_from_coefficients(1, 0, 0, 2), 1e-9), Error);   // all negative
}

TEST(MirrorGlue, AHalfAndItsReflectionCloseUpExactly) {
  const IndexedMesh sphere = testing::make_icosphere(3);
  const MirrorPlane plane = mirror_plane_from_coefficients(0, 0, 1, 0.1);
  const IndexedMesh half = cut_at_plane(sphere, plane, 1e-9);
  const MirroredMesh glued = mirror_and_glue(half, plane, 1e-12);
  EXPECT_EQ(glued.seam_edges, open_edges(half).size());
  EXPECT_EQ(glued.mesh.num_faces(), 2 * half.num_faces());
  const QualityReport q = compute_quality(glued.mesh);
  EXPECT_EQ(q.boundary_edges, 0u);
  EXPECT_EQ(q.non_manifold_edges, 0u);
  EXPECT_EQ(q.non_manifold_vertices, 0u);
  EXPECT_TRUE(q.orientation_consistent);
  EXPECT_EQ(q.euler_characteristic, 2);
  // Every vertex's reflection is a vertex.
  for (const Vec3& p : glued.mesh.points) {
    const Vec3 r = plane.reflect(p);
    double best = 1e9;
    for (const Vec3& w : glued.mesh.points) best = std::min(best, (w - r).norm());
    EXPECT_LT(best, 1e-12);
  }
}

TEST(MirrorDetect, FindsTheOnlyMirrorPlaneOfAWedge) {
  const IndexedMesh wedge = make_wedge();
  const std::vector<MirrorCandidate> c = detect_mirror_plane(wedge);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_NEAR(std::abs(c[0].plane.normal.z()), 1, 1e-9);
  EXPECT_NEAR(c[0].plane.offset * c[0].plane.normal.z(), 1, 1e-9);
  EXPECT_LT(c[0].distance.hausdorff, 1e-9);
  // The other principal planes are not mirror planes of a right-triangle prism: auto refuses them.
  EXPECT_GT(c[1].distance.mean, SymmetryOptions{}.max_mean_distance);
  EXPECT_GT(c[2].distance.mean, SymmetryOptions{}.max_mean_distance);
}

TEST(SymmetricRemesh, APlateWithHolesCutThroughItsHolesIsMirrorSymmetric) {
  // Three holes; the plane y = 0.5 cuts every hole wall in two.
  const IndexedMesh plate = testing::make_plate_with_holes(3, 4);
  RemeshOptions options;
  options.threads = 2;
  options.target_quads = 600;
  options.symmetry.mode = SymmetryMode::kPlane;
  options.symmetry.plane = mirror_plane_from_coefficients(0, 1, 0, 0.5);
  const RemeshResult r = remesh(plate, options);
  ASSERT_TRUE(r.report.symmetry.has_value());
  EXPECT_EQ(r.report.symmetry->source, "plane");
  EXPECT_LT(r.report.symmetry->input_hausdorff, 1e-9);
  EXPECT_GT(r.report.symmetry->seam_edges, 0u);
  ASSERT_TRUE(r.report.quality.has_value());
  const QualityReport& q = *r.report.quality;
  EXPECT_EQ(q.quad_fraction, 1.0);
  EXPECT_EQ(q.boundary_edges, 0u);
  EXPECT_EQ(q.non_manifold_edges, 0u);
  EXPECT_TRUE(q.orientation_consistent);
  EXPECT_EQ(q.euler_characteristic, 2 - 2 * 3);  // genus 3, as the input
  // Measured here, independently of the report: the output against its reflection.
  QualityOptions qo;
  qo.hausdorff_samples = 20000;
  const QualityReport mirrored = compute_quality(reflect(r.mesh, Vec3::UnitY(), 0.5), &r.mesh, qo);
  ASSERT_TRUE(mirrored.hausdorff.has_value());
  EXPECT_LE(*mirrored.hausdorff, 1e-9);
  EXPECT_LE(r.report.symmetry->output_hausdorff, 1e-9);
  EXPECT_LT(*q.hausdorff, 0.01);
  EXPECT_EQ(r.face_submesh.size(), r.mesh.num_faces());
}

TEST(SymmetricRemesh, AutoFindsTheMirrorPlaneOfARealPartAndTheOutputIsSymmetric) {
  // t13 is mirror-symmetric about one principal plane (x = 0); fandisk is not (2.35 % mean).
  if (!testing::mesh_exists("t13_data.stl")) GTEST_SKIP() << "t13_data.stl is not in " << testing::mesh_path("");
  const IndexedMesh input = read_mesh(testing::mesh_path("t13_data.stl"));
  RemeshOptions options;
  options.threads = 2;
  options.symmetry.mode = SymmetryMode::kAuto;
  const RemeshResult r = remesh(input, options);
  ASSERT_TRUE(r.report.symmetry.has_value());
  EXPECT_EQ(r.report.symmetry->source, "auto");
  EXPECT_LE(r.report.symmetry->input_mean_distance, options.symmetry.max_mean_distance);
  const QualityReport& q = *r.report.quality;
  EXPECT_EQ(q.quad_fraction, 1.0);
  EXPECT_EQ(q.boundary_edges, 0u);
  EXPECT_EQ(q.non_manifold_edges, 0u);
  EXPECT_TRUE(q.orientation_consistent);
  const auto& pl = r.report.symmetry->plane;
  QualityOptions qo;
  qo.hausdorff_samples = 20000;
  const QualityReport mirrored = compute_quality(reflect(r.mesh, Vec3(pl[0], pl[1], pl[2]), pl[3]), &r.mesh, qo);
  EXPECT_LE(*mirrored.hausdorff, 0.001);  // the bar: 0.1 % of the diagonal
  EXPECT_LT(*q.hausdorff, 0.01);
}

TEST(SymmetricRemesh, AutoRefusesAnAsymmetricPartNamingTheBestPlane) {
  const IndexedMesh input = read_mesh(testing::mesh_path("fandisk.off"));
  RemeshOptions options;
  options.threads = 2;
  options.symmetry.mode = SymmetryMode::kAuto;
  try {
    remesh(input, options);
    FAIL() << "fandisk has no mirror plane";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
    EXPECT_NE(std::string(e.what()).find("no mirror symmetry plane"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dcquad
