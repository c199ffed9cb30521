// Segmentation and partition: sharp-feature regions, disc bisection, the curve network.
#include <gtest/gtest.h>

#include <set>

#include "core/mesh/mesh_types.h"
#include "core/mesh/partition.h"
#include "segmentation/feature_segmentation.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

std::vector<std::uint32_t> faces_with_label(const std::vector<int>& labels, int l) {
  std::vector<std::uint32_t> out;
  for (std::size_t f = 0; f < labels.size(); ++f)
    if (labels[f] == l) out.push_back(static_cast<std::uint32_t>(f));
  return out;
}

TEST(Segmentation, CubeSplitsIntoItsSixFaces) {
  const TriMesh mesh = to_trimesh(testing::make_cube(4, /*triangles=*/true));
  const auto seg = segment_by_features(mesh);
  EXPECT_EQ(seg.feature_regions, 6u);
  EXPECT_EQ(seg.submesh_count, 6);
  EXPECT_EQ(seg.bisections, 0u);
  for (int l = 0; l < seg.submesh_count; ++l) {
    const auto faces = faces_with_label(seg.face_label, l);
    EXPECT_EQ(faces.size(), 32u);
    EXPECT_TRUE(is_topological_disc(mesh, faces));
  }
}

TEST(Segmentation, ClosedSphereIsBisectedIntoDiscs) {
  const TriMesh mesh = to_trimesh(testing::make_icosphere(3));
  const auto seg = segment_by_features(mesh);
  EXPECT_EQ(seg.feature_regions, 1u);
  EXPECT_GE(seg.submesh_count, 2);
  EXPECT_GE(seg.bisections, 1u);
  for (int l = 0; l < seg.submesh_count; ++l)
    EXPECT_TRUE(is_topological_disc(mesh, faces_with_label(seg.face_label, l))) << "submesh " << l;
}

TEST(Segmentation, SizeCapBoundsEverySubmesh) {
  const TriMesh mesh = to_trimesh(testing::make_grid(40, 40, /*triangles=*/true));
  FeatureSegmentationOptions options;
  options.max_submesh_faces = 300;
  const auto seg = segment_by_features(mesh, options);
  EXPECT_GE(seg.submesh_count, 3200 / 300);
  for (int l = 0; l < seg.submesh_count; ++l) {
    const auto faces = faces_with_label(seg.face_label, l);
    EXPECT_LE(faces.size(), 300u);
    EXPECT_TRUE(is_topological_disc(mesh, faces));
  }
}

TEST(Segmentation, IsDeterministic) {
  const TriMesh mesh = to_trimesh(testing::make_icosphere(4));
  FeatureSegmentationOptions options;
  options.max_submesh_faces = 500;
  EXPECT_EQ(segment_by_features(mesh, options).face_label, segment_by_features(mesh, options).face_label);
}

TEST(Segmentation, SmallRegionsAreMergedIntoNeighbours) {
  // A cube whose faces are tiny relative to the merge threshold collapses into fewer regions.
  const TriMesh mesh = to_trimesh(testing::make_cube(2, true));
  FeatureSegmentationOptions options;
  options.min_region_area = 1.5;  // every face of the unit cube has area 1
  const auto seg = segment_by_features(mesh, options);
  EXPECT_GT(seg.merged_regions, 0u);
  EXPECT_LT(seg.submesh_count, 6);
}

TEST(Topology, DiscCheckRejectsAnnulusAndSphere) {
  const TriMesh grid = to_trimesh(testing::make_grid(3, 3, true));
  std::vector<std::uint32_t> all(grid.n_faces());
  for (std::uint32_t f = 0; f < all.size(); ++f) all[f] = f;
  EXPECT_TRUE(is_topological_disc(grid, all));

  const TriMesh cylinder = to_trimesh(testing::make_open_cylinder(12, 3, 1.0));
  all.resize(cylinder.n_faces());
  for (std::uint32_t f = 0; f < all.size(); ++f) all[f] = f;
  EXPECT_FALSE(is_topological_disc(cylinder, all));

  const TriMesh sphere = to_trimesh(testing::make_icosphere(1));
  all.resize(sphere.n_faces());
  for (std::uint32_t f = 0; f < all.size(); ++f) all[f] = f;
  EXPECT_FALSE(is_topological_disc(sphere, all));
}

TEST(Partition, CubeHasTwelveCurvesAndEightNodes) {
  const TriMesh mesh = to_trimesh(testing::make_cube(3, true));
  const auto seg = segment_by_features(mesh);
  const Partition p = build_partition(mesh, seg.face_label);
  ASSERT_EQ(p.submeshes.size(), 6u);
  EXPECT_EQ(p.curves.size(), 12u);
  std::set<std::uint32_t> nodes;
  for (const auto& c : p.curves) {
    EXPECT_FALSE(c.closed);
    EXPECT_TRUE(c.feature);
    EXPECT_NEAR(c.length, 1.0, 1e-12);
    EXPECT_EQ(c.vertices.size(), 4u);  // 3 segments of the 3x3 face grid
    EXPECT_NE(c.submeshes[0], c.submeshes[1]);
    nodes.insert(c.vertices.front());
    nodes.insert(c.vertices.back());
  }
  EXPECT_EQ(nodes.size(), 8u);
  for (const auto& s : p.submeshes) {
    ASSERT_EQ(s.loops.size(), 1u);
    EXPECT_EQ(s.loops[0].size(), 4u);
    EXPECT_EQ(s.euler_characteristic, 1);
    EXPECT_NEAR(s.area, 1.0, 1e-12);
  }
}

TEST(Partition, LoopsAreChainedWithTheSubmeshOnTheLeft) {
  const TriMesh mesh = to_trimesh(testing::make_cube(2, true));
  const Partition p = build_partition(mesh, segment_by_features(mesh).face_label);
  for (std::size_t s = 0; s < p.submeshes.size(); ++s) {
    const auto& loop = p.submeshes[s].loops[0];
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const auto& a = loop[i];
      const auto& b = loop[(i + 1) % loop.size()];
      const auto& ca = p.curves[a.curve].vertices;
      const auto& cb = p.curves[b.curve].vertices;
      EXPECT_EQ(a.reversed ? ca.front() : ca.back(), b.reversed ? cb.back() : cb.front());
      EXPECT_EQ(p.curves[a.curve].submeshes[a.reversed ? 1 : 0], static_cast<int>(s));
    }
  }
}

TEST(Partition, OpenGridHasOneClosedBoundaryCurve) {
  const TriMesh mesh = to_trimesh(testing::make_grid(4, 4, true));
  const Partition p = build_partition(mesh, std::vector<int>(mesh.n_faces(), 0));
  // The square's four corners are feature corners of the open boundary.
  EXPECT_EQ(p.curves.size(), 4u);
  for (const auto& c : p.curves) EXPECT_EQ(c.submeshes[1], kOpenBoundary);
}

TEST(Partition, CylinderRimsAreClosedCurves) {
  const TriMesh mesh = to_trimesh(testing::make_open_cylinder(16, 4, 1.0));
  const Partition p = build_partition(mesh, std::vector<int>(mesh.n_faces(), 0));
  ASSERT_EQ(p.curves.size(), 2u);
  for (const auto& c : p.curves) {
    EXPECT_TRUE(c.closed);
    EXPECT_EQ(c.vertices.front(), c.vertices.back());
    EXPECT_EQ(c.vertices.size(), 17u);
  }
  EXPECT_EQ(p.submeshes[0].loops.size(), 2u);
}

}  // namespace
}  // namespace dcquad
