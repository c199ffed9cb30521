// Blossom-Quad recombination, full-quad refinement, merge and smoothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>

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

// Area, projected on z, of a polygon (triangle or quad of vertex ids of `mesh`) and of the whole mesh.
double projected_area(const TriMesh& mesh, const std::vector<std::uint32_t>& p) {
  auto pt = [&](std::uint32_t v) { return to_eigen(mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)))); };
  if (p.size() == 4) return 0.5 * (pt(p[2]) - pt(p[0])).cross(pt(p[3]) - pt(p[1])).z();
  return 0.5 * (pt(p[1]) - pt(p[0])).cross(pt(p[2]) - pt(p[0])).z();
}
double projected_area(const TriMesh& mesh) {
  double area = 0;
  for (auto f : mesh.faces()) {
    std::vector<std::uint32_t> t;
    for (auto v : mesh.fv_range(f)) t.push_back(static_cast<std::uint32_t>(v.idx()));
    area += projected_area(mesh, t);
  }
  return area;
}

// The invariants of any recombination of `mesh` (whose edges it may have flipped): the polygons
// tile its surface (same area projected on z, for meshes over the xy plane; no directed edge twice; its boundary edges each used once, in
// its direction), quads are convex, the counts add up, and no interior vertex is left with fewer
// than three polygons.
void expect_valid_recombination(const TriMesh& mesh, const BlossomQuadResult& r) {
  ASSERT_EQ(r.polygons.size(), r.quads + r.triangles);
  EXPECT_EQ(2 * r.quads + r.triangles, mesh.n_faces());
  EXPECT_EQ(r.triangles % 2, mesh.n_faces() % 2);
  // Every mesh halfedge with a face is used by exactly one polygon, except the quads' diagonals,
  // which no polygon uses: directed polygon edges are distinct and are mesh edges.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> used;
  std::vector<int> polygons_at(mesh.n_vertices(), 0);
  double area = 0;
  for (const auto& p : r.polygons) {
    ASSERT_TRUE(p.size() == 3 || p.size() == 4);
    for (std::size_t k = 0; k < p.size(); ++k) {
      const std::uint32_t a = p[k], b = p[(k + 1) % p.size()];
      const int uses = ++used[std::make_pair(a, b)];
      EXPECT_EQ(uses, 1) << "edge " << a << "-" << b << " used twice in the same direction";
      ++polygons_at[a];
    }
    auto pt = [&](std::uint32_t v) { return to_eigen(mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)))); };
    if (p.size() == 4) {
      EXPECT_GT(quad_quality(pt(p[0]), pt(p[1]), pt(p[2]), pt(p[3])), 0.0) << "a non-convex quad";
    }
    area += projected_area(mesh, p);
  }
  const double mesh_area = projected_area(mesh);
  EXPECT_NEAR(area, mesh_area, 1e-9 * mesh_area);
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(mesh.opposite_halfedge_handle(h))) continue;  // h has a face, its twin none
    const auto key = std::make_pair(static_cast<std::uint32_t>(mesh.from_vertex_handle(h).idx()),
                                    static_cast<std::uint32_t>(mesh.to_vertex_handle(h).idx()));
    EXPECT_EQ(used.count(key), 1u) << "boundary edge not in any polygon";
  }
  for (auto v : mesh.vertices()) {
    if (!mesh.is_boundary(v)) {
      EXPECT_GE(polygons_at[v.idx()], 3) << "interior vertex " << v.idx();
    }
  }
}

// A jittered n x m grid, each square split along a random diagonal, then a tenth of the triangles
// split through their centroid: the degree-3 vertices that the deviation refinement of a coarse
// triangulation makes. Deterministic (a fixed linear congruential sequence per seed).
TriMesh jittered_triangulation(std::uint32_t seed) {
  std::uint64_t state = 0x9E3779B97F4A7C15ull * (seed + 1);
  auto uniform = [&] {  // in [0, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  const IndexedMesh grid = testing::make_grid(5, 4, /*triangles=*/false);
  IndexedMesh tri;
  tri.points = grid.points;
  for (auto& p : tri.points)
    if (p.x() > 0 && p.x() < 5 && p.y() > 0 && p.y() < 4) p += Vec3(0.6 * uniform() - 0.3, 0.6 * uniform() - 0.3, 0);
  std::vector<std::array<std::uint32_t, 3>> faces;
  for (std::size_t f = 0; f < grid.num_faces(); ++f) {
    const std::uint32_t* v = grid.face_begin(f);
    if (uniform() < 0.5) {
      faces.push_back({v[0], v[1], v[2]});
      faces.push_back({v[0], v[2], v[3]});
    } else {
      faces.push_back({v[0], v[1], v[3]});
      faces.push_back({v[1], v[2], v[3]});
    }
  }
  for (const auto& t : faces) {
    if (uniform() < 0.1) {
      tri.points.push_back((tri.points[t[0]] + tri.points[t[1]] + tri.points[t[2]]) / 3.0);
      const auto m = static_cast<std::uint32_t>(tri.points.size() - 1);
      for (int k = 0; k < 3; ++k) tri.add_face({t[k], t[(k + 1) % 3], m});
    } else {
      tri.add_face({t[0], t[1], t[2]});
    }
  }
  return to_trimesh(tri);
}

// Regression (issue 7, tri % on cheese and counter): a vertex of degree 3 makes every pair of its
// triangles reflex there, and the matching alone left more than one triangle in ten on such
// triangulations; the flips (away from degree 3, then the search around unpaired triangles)
// bring that under one in fifteen, and every result is a valid recombination.
TEST(BlossomQuad, TriangulationsWithInsertedVerticesRecombineAlmostCompletely) {
  std::size_t faces = 0, triangles = 0, flips = 0;
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const TriMesh mesh = jittered_triangulation(seed);
    const auto r = blossom_quad(mesh);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_valid_recombination(mesh, r);
    faces += mesh.n_faces();
    triangles += r.triangles;
    flips += r.flips;
  }
  EXPECT_GT(flips, 0u);
  EXPECT_LE(triangles * 15, faces) << triangles << " triangles left of " << faces;
}

// PairingPriority::kPairsFirst maximises the pairs before their quality: on the
// same triangulations it leaves fewer triangles than weights under which the quality of a few
// good quads outweighs a pair, and every result is a valid recombination.
TEST(BlossomQuad, PairsFirstLeavesFewerTrianglesThanQualityFirstWeights) {
  BlossomQuadOptions pairs_first;
  pairs_first.priority = PairingPriority::kPairsFirst;
  BlossomQuadOptions quality_first;
  quality_first.priority = PairingPriority::kWeighted;
  quality_first.pair_weight = 1;  // the quality term (up to 1000 per quad) dominates
  std::size_t first = 0, weighted = 0;
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const TriMesh mesh = jittered_triangulation(seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto a = blossom_quad(mesh, pairs_first);
    const auto b = blossom_quad(mesh, quality_first);
    expect_valid_recombination(mesh, a);
    expect_valid_recombination(mesh, b);
    first += a.triangles;
    weighted += b.triangles;
  }
  EXPECT_LT(first, weighted);
}

// A triangle subdivided into four through its edge midpoints (issue 7): the matching pairs the
// centre with one corner and leaves the two other corners, and every tiling of the hexagon by
// two quads has a flat corner at a midpoint, so no flip helps. recombine_regions() re-tiles
// the two triangles and the quad between them as three quads around a new centre vertex.
TEST(BlossomQuad, RegionAroundTwoCornerTrianglesBecomesAStarOfQuads) {
  IndexedMesh soup;
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(1, std::sqrt(3.0), 0);
  soup.points = {a, 0.5 * (a + b), b, 0.5 * (b + c), c, 0.5 * (c + a)};  // corners 0, 2, 4
  soup.add_face({0, 1, 5});
  soup.add_face({1, 2, 3});
  soup.add_face({3, 4, 5});
  soup.add_face({1, 3, 5});
  const TriMesh mesh = to_trimesh(soup);
  BlossomQuadResult r = blossom_quad(mesh);
  ASSERT_EQ(r.quads, 1u);
  ASSERT_EQ(r.triangles, 2u);
  BlossomQuadOptions off;
  off.max_region_quads = 0;
  BlossomQuadResult unchanged = r;
  EXPECT_TRUE(recombine_regions(mesh, unchanged, off, [](const Vec3& p) { return p; }).empty());
  EXPECT_EQ(unchanged.triangles, 2u);
  // Without a projection there is no star, and no tiling of the hexagon's own vertices is good.
  BlossomQuadResult no_star = r;
  EXPECT_TRUE(recombine_regions(mesh, no_star, {}, ProjectToSurface()).empty());
  EXPECT_EQ(no_star.triangles, 2u);

  const std::vector<Vec3> added = recombine_regions(mesh, r, {}, [](const Vec3& p) { return p; });
  ASSERT_EQ(added.size(), 1u);
  EXPECT_NEAR((added[0] - (a + b + c) / 3.0).norm(), 0.0, 1e-12);
  EXPECT_EQ(r.region_pairs, 1u);
  EXPECT_EQ(r.triangles, 0u);
  ASSERT_EQ(r.quads, 3u);
  ASSERT_EQ(r.polygons.size(), 3u);
  std::vector<int> polygons_at(7, 0);
  for (const auto& q : r.polygons) {
    ASSERT_EQ(q.size(), 4u);
    auto pt = [&](std::uint32_t v) { return v < 6 ? soup.points[v] : added[0]; };
    EXPECT_NEAR(quad_quality(pt(q[0]), pt(q[1]), pt(q[2]), pt(q[3])), 1.0 - 30.0 / 90.0, 1e-9);  // 60-90-90-120
    EXPECT_GT((pt(q[2]) - pt(q[0])).cross(pt(q[3]) - pt(q[1])).z(), 0);  // oriented as the input
    for (const auto v : q) ++polygons_at[v];
  }
  EXPECT_EQ(polygons_at[6], 3);  // the centre
  for (const int corner : {0, 2, 4}) EXPECT_EQ(polygons_at[corner], 1);
  for (const int midpoint : {1, 3, 5}) EXPECT_EQ(polygons_at[midpoint], 2);  // flat: two polygons
}

// Without a projection, recombine_regions() re-tiles regions with their own vertices only: on
// jittered triangulations the result is still a tiling of the same surface by the same
// vertices (each directed edge once, same area), with no quad below region_min_quality.
TEST(BlossomQuad, RegionsWithoutNewVertexKeepTheTiling) {
  std::size_t regions = 0;
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const TriMesh mesh = jittered_triangulation(seed);
    BlossomQuadResult r = blossom_quad(mesh);
    const std::size_t before = r.triangles;
    auto canonical = [](std::vector<std::uint32_t> p) {
      std::rotate(p.begin(), std::min_element(p.begin(), p.end()), p.end());
      return p;
    };
    std::set<std::vector<std::uint32_t>> matched;  // the quads of the matching
    for (const auto& p : r.polygons)
      if (p.size() == 4) matched.insert(canonical(p));
    BlossomQuadOptions options;
    options.region_min_quality = 0.05;
    EXPECT_TRUE(recombine_regions(mesh, r, options, ProjectToSurface()).empty());
    EXPECT_LE(r.triangles, before);
    EXPECT_EQ(before - r.triangles, 2 * r.region_pairs);
    ASSERT_EQ(r.polygons.size(), r.quads + r.triangles);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> used;
    double area = 0;
    for (const auto& p : r.polygons) {
      for (std::size_t k = 0; k < p.size(); ++k) EXPECT_EQ(++used[std::make_pair(p[k], p[(k + 1) % p.size()])], 1);
      auto pt = [&](std::uint32_t v) { return to_eigen(mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)))); };
      if (p.size() == 4 && !matched.count(canonical(p))) {
        EXPECT_GE(quad_quality(pt(p[0]), pt(p[1]), pt(p[2]), pt(p[3])), 0.05);
      }
      area += projected_area(mesh, p);
    }
    const double mesh_area = projected_area(mesh);
    EXPECT_NEAR(area, mesh_area, 1e-9 * mesh_area);
    regions += r.region_pairs;
  }
  EXPECT_GT(regions, 0u);  // the seeds leave triangles that a re-tiling removes
}

// A one-row strip of parallelogram cells (corners 63 and 117 degrees, eta 0.70) triangulated
// along alternating diagonals: a coarse mesh without interior vertex, as on counter's thread
// flanks. With min_quality 0.9 the matching pairs nothing; retile_polygon() (issue 7) tiles the
// boundary polygon with its own vertices, here one quad per cell.
TriMesh parallelogram_strip(int cells) {
  IndexedMesh soup;
  for (int i = 0; i <= cells; ++i) soup.points.emplace_back(i, 0, 0);        // bottom: 0 .. cells
  for (int i = 0; i <= cells; ++i) soup.points.emplace_back(i + 0.5, 1, 0);  // top: cells + 1 ..
  const auto top = [&](int i) { return static_cast<std::uint32_t>(cells + 1 + i); };
  for (int i = 0; i < cells; ++i) {
    const auto b0 = static_cast<std::uint32_t>(i), b1 = b0 + 1;
    if (i % 2 == 0) {
      soup.add_face({b0, b1, top(i + 1)});
      soup.add_face({b0, top(i + 1), top(i)});
    } else {
      soup.add_face({b0, b1, top(i)});
      soup.add_face({b1, top(i + 1), top(i)});
    }
  }
  return to_trimesh(soup);
}

SurfaceQuery plane_z0(double lift = 0) {
  return [lift](const Vec3& p) { return SurfaceSample{Vec3(p.x(), p.y(), lift), Vec3(0, 0, 1)}; };
}

TEST(BlossomQuad, StripWithoutInteriorVertexIsRetiledByItsBoundaryPolygon) {
  const TriMesh mesh = parallelogram_strip(6);
  BlossomQuadOptions strict;
  strict.min_quality = 0.9;
  BlossomQuadResult r = blossom_quad(mesh, strict);
  ASSERT_EQ(r.triangles, 12u);  // no candidate pair
  BlossomQuadOptions options;   // region_min_quality 0.3
  // A cell's quality: corners of atan(2) = 63.4 and 116.6 degrees.
  const double kCell = 1.0 - (90.0 - std::atan(2.0) * 180.0 / 3.14159265358979323846) / 90.0;
  ASSERT_TRUE(retile_polygon(mesh, r, options, plane_z0(), 1e-6));
  EXPECT_EQ(r.triangles, 0u);
  EXPECT_EQ(r.quads, 6u);
  EXPECT_EQ(r.polygon_pairs, 6u);
  expect_valid_recombination(mesh, r);
  std::vector<int> polygons_at(mesh.n_vertices(), 0);
  for (const auto& q : r.polygons) {
    auto pt = [&](std::uint32_t v) { return to_eigen(mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)))); };
    EXPECT_NEAR(quad_quality(pt(q[0]), pt(q[1]), pt(q[2]), pt(q[3])), kCell, 1e-9);
    for (const auto v : q) ++polygons_at[v];
  }
  // The straight sides' inner vertices (180 degrees: they need two polygons) have two.
  for (int i = 1; i < 6; ++i) {
    EXPECT_EQ(polygons_at[static_cast<std::size_t>(i)], 2) << "bottom " << i;
    EXPECT_EQ(polygons_at[static_cast<std::size_t>(7 + i)], 2) << "top " << i;
  }
  EXPECT_NEAR(r.mean_quad_quality, kCell, 1e-9);
}

// New chords and faces must stay within max_deviation of the surface: with the surface lifted
// off the strip, only the coarse mesh's own edges and triangles are allowed, so no tiling
// improves on the matching and the result is left as it was. A mesh with an interior vertex
// is not a polygon: nothing happens either.
TEST(BlossomQuad, PolygonRetilingKeepsToTheSurfaceAndToPolygons) {
  const TriMesh mesh = parallelogram_strip(6);
  BlossomQuadOptions strict;
  strict.min_quality = 0.9;
  const BlossomQuadResult before = blossom_quad(mesh, strict);
  BlossomQuadResult r = before;
  EXPECT_FALSE(retile_polygon(mesh, r, {}, plane_z0(/*lift=*/1.0), 0.1));
  EXPECT_EQ(r.triangles, before.triangles);
  EXPECT_EQ(r.polygons, before.polygons);
  EXPECT_TRUE(retile_polygon(mesh, r, {}, plane_z0(/*lift=*/0.05), 0.1));  // within the deviation
  EXPECT_EQ(r.triangles, 0u);
  EXPECT_FALSE(retile_polygon(mesh, r, {}, plane_z0(), 0.1));  // nothing left to improve
  EXPECT_FALSE(retile_polygon(mesh, r, {}, SurfaceQuery(), 0.1));  // no surface

  const TriMesh grid = jittered_triangulation(1);  // interior vertices
  BlossomQuadResult g = blossom_quad(grid, strict);
  ASSERT_GT(g.triangles, 0u);
  const auto polygons = g.polygons;
  EXPECT_FALSE(retile_polygon(grid, g, {}, plane_z0(), 0.1));
  EXPECT_EQ(g.polygons, polygons);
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

// A flat coarse mesh over `points` (z = 0) whose vertices are all boundary samples with global
// ids 0..n-1, the plane it lies on, and the shared midpoints of its boundary edges: `bent` for
// the listed edges (a curve that bends between two samples), the edge's own midpoint otherwise.
struct FlatCoarse {
  TriMesh mesh;
  std::vector<std::int64_t> gid;
  TriangleBVH plane;
  std::map<std::pair<std::uint32_t, std::uint32_t>, Vec3> bent;
  BoundaryMidpointLookup lookup() const {
    return [this](std::uint32_t a, std::uint32_t b) -> std::optional<SharedPoint> {
      const auto it = bent.find({std::min(a, b), std::max(a, b)});
      const Vec3 pa = to_eigen(mesh.point(OpenMesh::VertexHandle(static_cast<int>(a))));
      const Vec3 pb = to_eigen(mesh.point(OpenMesh::VertexHandle(static_cast<int>(b))));
      return SharedPoint{it != bent.end() ? it->second : Vec3(0.5 * (pa + pb)), 100 + 10 * std::min(a, b) + std::max(a, b)};
    };
  }
};

FlatCoarse make_flat_coarse(const std::vector<Vec3>& points, const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  IndexedMesh soup;
  soup.points = points;
  for (const auto& t : triangles) soup.add_face({t[0], t[1], t[2]});
  IndexedMesh plane;
  plane.points = {{-10, -10, 0}, {10, -10, 0}, {10, 10, 0}, {-10, 10, 0}};
  plane.add_face({0, 1, 2});
  plane.add_face({0, 2, 3});
  FlatCoarse c{to_trimesh(soup), {}, TriangleBVH(plane), {}};
  for (std::size_t v = 0; v < points.size(); ++v) c.gid.push_back(static_cast<std::int64_t>(v));
  return c;
}

double min_sj(const SubmeshQuads& q) {
  double m = 1;
  for (const auto& f : q.quads) m = std::min(m, quad_scaled_jacobian(q.points[f[0]], q.points[f[1]], q.points[f[2]], q.points[f[3]]));
  return m;
}

std::size_t quads_at(const SubmeshQuads& q, std::uint32_t v) {
  std::size_t n = 0;
  for (const auto& f : q.quads) n += std::count(f.begin(), f.end(), v);
  return n;
}

// Regression (issue 9, flange): a sample whose only coarse polygon is a quad with a 141-degree
// corner there, on a curve that runs straight through the sample and bends before the next one.
// Refined 1:4, the sample's one output quad had a 176-degree corner (scaled Jacobian ~0.07).
TEST(RefineToQuads, QuadAloneAtAStraightSampleIsRefinedAsTwoTriangles) {
  // Samples a = 0, v = 1, b = 2 along the bottom, x = 3 on top; the quad (a, v, b, x).
  FlatCoarse c = make_flat_coarse({{-1, 0, 0}, {0, 0, 0}, {1, 0.8, 0}, {0, 1.2, 0}}, {{0, 1, 3}, {1, 2, 3}});
  c.bent[{1, 2}] = Vec3(0.6, 0.04, 0);  // straight on from v, then up to b
  const std::vector<std::vector<std::uint32_t>> quad{{0, 1, 2, 3}};
  RefineToQuadsOptions never;
  never.max_boundary_corner_deg = 180;
  const auto plain = refine_to_quads(c.mesh, c.gid, quad, c.lookup(), c.plane, never);
  ASSERT_EQ(plain.quads.size(), 4u);
  EXPECT_EQ(quads_at(plain, 1), 1u);
  EXPECT_LT(min_sj(plain), 0.1);  // the flat corner at v
  const auto split = refine_to_quads(c.mesh, c.gid, quad, c.lookup(), c.plane);
  EXPECT_EQ(split.quads.size(), 6u);  // two triangles, 3 quads each
  EXPECT_EQ(quads_at(split, 1), 2u);
  EXPECT_GT(min_sj(split), 0.3);
  // Both sides of every boundary gap still meet the shared midpoint.
  std::size_t shared = 0;
  for (auto g : split.global_id) shared += g >= 100;
  EXPECT_EQ(shared, 4u);
}

// Regression (issue 9, flange/tray holes): a curve bending between two samples puts its shared
// midpoint inside the coarse polygon, beyond the polygon's centroid; with the centre at the
// centroid the refined quads folded.
TEST(RefineToQuads, CentreFollowsAMidpointInsideThePolygon) {
  {  // a triangle of height 0.6: centroid at 0.2, the midpoint of its bottom edge at 0.25
    FlatCoarse c = make_flat_coarse({{0, 0, 0}, {1, 0, 0}, {0.5, 0.6, 0}}, {{0, 1, 2}});
    c.bent[{0, 1}] = Vec3(0.5, 0.25, 0);
    const auto q = refine_to_quads(c.mesh, c.gid, {{0, 1, 2}}, c.lookup(), c.plane);
    ASSERT_EQ(q.quads.size(), 3u);
    EXPECT_GT(min_sj(q), 0.0);
    // What the centroid would give: the centre below the midpoint folds the two bottom quads.
    const Vec3 centroid(0.5, 0.2, 0), m(0.5, 0.25, 0);
    EXPECT_LT(quad_scaled_jacobian({0, 0, 0}, m, centroid, {0.25, 0.3, 0}), 0.0);
  }
  {  // a unit square whose bottom midpoint is pulled up to 0.6, past the centroid
    FlatCoarse c = make_flat_coarse({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
    c.bent[{0, 1}] = Vec3(0.5, 0.6, 0);
    const auto q = refine_to_quads(c.mesh, c.gid, {{0, 1, 2, 3}}, c.lookup(), c.plane);
    ASSERT_EQ(q.quads.size(), 4u);
    EXPECT_GT(min_sj(q), 0.0);
  }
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

// Quad-dominant parts (issue 7): their unpaired triangles are merged as triangles.
TEST(Merge, QuadDominantPartsKeepTheirTriangles) {
  const std::vector<Vec3> shared{{1, 0, 0}, {1, 1, 0}};
  SubmeshQuads left, right;
  left.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  left.global_id = {-1, 0, 1, -1};
  left.quads = {{0, 1, 2, 3}};
  right.points = {{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}};
  right.global_id = {0, -1, -1, 1};
  right.triangles = {{0, 1, 2}, {0, 2, 3}};
  const auto merged = merge_submeshes(shared, {left, right});
  EXPECT_EQ(merged.mesh.num_vertices(), 6u);
  ASSERT_EQ(merged.mesh.num_faces(), 3u);
  EXPECT_EQ(merged.mesh.face_degree(0), 4u);
  EXPECT_EQ(merged.mesh.face_degree(1), 3u);
  EXPECT_EQ(merged.mesh.face_degree(2), 3u);
  SubmeshQuads flipped = right;  // the shared edge the same way as the left quad: refused
  flipped.triangles = {{0, 2, 1}, {0, 3, 2}};
  EXPECT_THROW(merge_submeshes(shared, {left, flipped}), Error);
}

// A mixed mesh (the grid with the quads around the centre split into triangles by diagonals
// that miss the centre) smooths like the all-quad grid: the displaced centre goes back, the
// fixed vertices stay, and no triangle or quad folds. A pentagon is refused.
// Smooths a mesh of the 4 x 4 unit grid's 25 vertices (quads, some maybe split into triangles)
// on the z = 0 plane with its 9 interior vertices free, and checks what any such run must give:
// the displaced `centre` relaxes back near (2, 2), the boundary does not move, something moved.
SmoothResult relax_grid_interior(const IndexedMesh& mesh, std::size_t centre) {
  const TriangleBVH plane(testing::make_grid(4, 4, true));
  std::vector<int> owner(mesh.num_vertices(), -1);
  for (int j = 1; j < 4; ++j)
    for (int i = 1; i < 4; ++i) owner[j * 5 + i] = 0;
  SmoothResult r = smooth_quad_mesh(mesh, owner, {&plane}, {});
  EXPECT_LT((r.mesh.points[centre] - Vec3(2, 2, 0)).norm(), 0.1);
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
    if (owner[v] < 0) {
      EXPECT_EQ(r.mesh.points[v], mesh.points[v]);
    }
  EXPECT_GT(r.moves, 0u);
  return r;
}

TEST(Smooth, MixedQuadsAndTrianglesRelaxWithoutFolding) {
  const IndexedMesh grid = testing::make_grid(4, 4);
  const std::uint32_t centre = 2 * 5 + 2;
  IndexedMesh mixed;
  mixed.points = grid.points;
  std::size_t split = 0;
  for (std::size_t f = 0; f < grid.num_faces(); ++f) {
    const auto* v = grid.face_begin(f);
    const auto at = std::find(v, v + 4, centre);
    if (at == v + 4 || split == 2) {
      mixed.add_face({v[0], v[1], v[2], v[3]});
      continue;
    }
    const auto k = static_cast<std::size_t>(at - v);
    mixed.add_face({v[(k + 1) % 4], v[(k + 2) % 4], v[(k + 3) % 4]});
    mixed.add_face({v[(k + 3) % 4], v[k], v[(k + 1) % 4]});
    ++split;
  }
  ASSERT_EQ(split, 2u);
  mixed.points[centre] += Vec3(0.3, 0.2, 0);
  const auto r = relax_grid_interior(mixed, centre);
  ASSERT_EQ(r.mesh.num_faces(), mixed.num_faces());
  for (std::size_t f = 0; f < r.mesh.num_faces(); ++f) {
    const auto* v = r.mesh.face_begin(f);
    const auto& p = r.mesh.points;
    EXPECT_GT((p[v[1]] - p[v[0]]).cross(p[v[2]] - p[v[0]]).z(), 0) << "face " << f << " folded";
  }
  IndexedMesh pentagon;
  pentagon.points = {{0, 0, 0}, {1, 0, 0}, {1.5, 1, 0}, {0.5, 1.5, 0}, {-0.5, 1, 0}};
  pentagon.add_face({0, 1, 2, 3, 4});
  EXPECT_THROW(smooth_quad_mesh(pentagon, std::vector<int>(5, -1), {}, {}), Error);
}

TEST(Smooth, RelaxesInteriorVerticesAndKeepsFixedOnes) {
  IndexedMesh grid = testing::make_grid(4, 4);
  const std::size_t centre = 2 * 5 + 2;
  grid.points[centre] += Vec3(0.3, 0.2, 0);
  const auto r = relax_grid_interior(grid, centre);
}

TEST(QuadShape, ScaledJacobianOfUnitSquareIsOne) {
  EXPECT_NEAR(quad_scaled_jacobian({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}), 1.0, 1e-12);
  EXPECT_LT(quad_scaled_jacobian({0, 0, 0}, {1, 0, 0}, {0.2, 0.2, 0}, {0, 1, 0}), 0.0);
}

}  // namespace
}  // namespace dcquad
