// Blossom-Quad recombination, full-quad refinement, merge and smoothing.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/geometry/triangle_bvh.h"
#include "core/merge/merge.h"
#include "core/merge/smooth.h"
#include "core/mesh/mesh_types.h"
#include "core/quad/blossom_quad.h"
#include "core/quad/refine_to_quads.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

TEST(BlossomQuad, QualityOfSquareIsOneAndOfFoldIsZero) {
  EXPECT_NEAR(quad_quality({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(quad_quality({0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}), 1.0, 1e-12);  // rectangles too
  EXPECT_EQ(quad_quality({0, 0, 0}, {1, 0, 0}, {0.2, 0.2, 0}, {0, 1, 0}), 0.0);       // reflex corner
  const double rhombus = quad_quality({0, 0, 0}, {1, 0, 0}, {1.5, 0.866, 0}, {0.5, 0.866, 0});
  EXPECT_NEAR(rhombus, 1.0 - 30.0 / 90.0, 1e-3);
}

TEST(BlossomQuad, TriangulatedGridRecombinesCompletely) {
  const TriMesh mesh = to_trimesh(testing::make_grid(6, 4, /*triangles=*/true));
  const auto r = blossom_quad(mesh);
  EXPECT_EQ(r.quads, 24u);
  EXPECT_EQ(r.triangles, 0u);
  EXPECT_NEAR(r.mean_quad_quality, 1.0, 1e-9);
  ASSERT_EQ(r.polygons.size(), 24u);
  // Recombined quads keep the orientation (normal +z).
  for (const auto& q : r.polygons) {
    ASSERT_EQ(q.size(), 4u);
    const Vec3 a = to_eigen(mesh.point(OpenMesh::VertexHandle(q[0])));
    const Vec3 c = to_eigen(mesh.point(OpenMesh::VertexHandle(q[2])));
    const Vec3 b = to_eigen(mesh.point(OpenMesh::VertexHandle(q[1])));
    const Vec3 d = to_eigen(mesh.point(OpenMesh::VertexHandle(q[3])));
    EXPECT_GT((c - a).cross(d - b).z(), 0);
  }
}

TEST(BlossomQuad, OddTriangleCountLeavesOneTriangle) {
  IndexedMesh soup = testing::make_grid(3, 1, true);  // 6 triangles
  soup.points.emplace_back(1.5, -1, 0);
  soup.add_face({1, 0, 8});  // a 7th triangle below the strip
  const auto r = blossom_quad(to_trimesh(soup));
  EXPECT_EQ(r.quads, 3u);
  EXPECT_EQ(r.triangles, 1u);
}

TEST(RefineToQuads, SplitsQuadsIntoFourAndTrianglesIntoThree) {
  IndexedMesh soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  soup.add_face({0, 1, 2});
  soup.add_face({0, 2, 3});
  const TriMesh mesh = to_trimesh(soup);
  const TriangleBVH surface(soup);
  // Boundary vertices carry global ids 0..3; boundary midpoints get ids 10+.
  const std::vector<std::int64_t> gid{0, 1, 2, 3};
  auto lookup = [&](std::uint32_t a, std::uint32_t b) -> std::optional<SharedPoint> {
    return SharedPoint{0.5 * (soup.points[a] + soup.points[b]), 10 + std::min(a, b) * 4 + std::max(a, b)};
  };
  const auto as_quad = refine_to_quads(mesh, gid, {{0, 1, 2, 3}}, lookup, surface);
  EXPECT_EQ(as_quad.quads.size(), 4u);
  EXPECT_EQ(as_quad.points.size(), 9u);
  const auto as_tris = refine_to_quads(mesh, gid, {{0, 1, 2}, {0, 2, 3}}, lookup, surface);
  EXPECT_EQ(as_tris.quads.size(), 6u);
  EXPECT_EQ(as_tris.points.size(), 4u + 5u + 2u);  // corners, 5 edge midpoints, 2 centres
  std::size_t shared = 0;
  for (auto g : as_tris.global_id) shared += g >= 0;
  EXPECT_EQ(shared, 8u);  // 4 corners + 4 boundary midpoints
}

TEST(Merge, SharedPointsMakeOneConformingMesh) {
  // Two unit quads sharing the edge x = 1 through global ids 0 and 1.
  const std::vector<Vec3> shared{{1, 0, 0}, {1, 1, 0}};
  SubmeshQuads left, right;
  left.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  left.global_id = {-1, 0, 1, -1};
  left.quads = {{0, 1, 2, 3}};
  right.points = {{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}};
  right.global_id = {0, -1, -1, 1};
  right.quads = {{0, 1, 2, 3}};
  const auto merged = merge_submeshes(shared, {left, right});
  EXPECT_EQ(merged.mesh.num_vertices(), 6u);
  EXPECT_EQ(merged.mesh.num_faces(), 2u);
  EXPECT_EQ(merged.vertex_owner[0], -1);
  EXPECT_EQ(merged.vertex_owner[2], 0);
  EXPECT_EQ(merged.vertex_owner[5], 1);
  // The same piece twice: the shared edge runs the same way twice, which must be refused.
  EXPECT_THROW(merge_submeshes(shared, {left, left}), Error);
}

TEST(Smooth, RelaxesInteriorVerticesAndKeepsFixedOnes) {
  IndexedMesh grid = testing::make_grid(4, 4);
  const std::size_t centre = 2 * 5 + 2;
  grid.points[centre] += Vec3(0.3, 0.2, 0);
  const TriangleBVH plane(testing::make_grid(4, 4, true));
  std::vector<int> owner(grid.num_vertices(), -1);
  for (int j = 1; j < 4; ++j)
    for (int i = 1; i < 4; ++i) owner[j * 5 + i] = 0;
  const auto r = smooth_quad_mesh(grid, owner, {&plane}, {});
  EXPECT_LT((r.mesh.points[centre] - Vec3(2, 2, 0)).norm(), 0.1);
  for (std::size_t v = 0; v < grid.num_vertices(); ++v)
    if (owner[v] < 0) {
      EXPECT_EQ(r.mesh.points[v], grid.points[v]);
    }
  EXPECT_GT(r.moves, 0u);
}

TEST(QuadShape, ScaledJacobianOfUnitSquareIsOne) {
  EXPECT_NEAR(quad_scaled_jacobian({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}), 1.0, 1e-12);
  EXPECT_LT(quad_scaled_jacobian({0, 0, 0}, {1, 0, 0}, {0.2, 0.2, 0}, {0, 1, 0}), 0.0);
}

}  // namespace
}  // namespace dcquad
