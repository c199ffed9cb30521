// Frontal L-infinity point placement (issue 7) and its use by the per-submesh Blossom-Quad path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/mesh/io.h"
#include "core/param/harmonic_map.h"
#include "core/pipeline/remesh.h"
#include "core/quad/blossom_quad.h"
#include "core/geometry/triangle_bvh.h"
#include "core/quad/frontal_placement.h"
#include "core/quad/isotropic_remesh.h"
#include "core/quad/quadrangulate_submesh.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A task over a disc: every `stride`-th boundary vertex (from the loop's first) is a coarse sample
// on its outgoing boundary edge, the boundary vertex halfway to the next sample is the midpoint.
// \pre the loop length is a multiple of stride, stride even.
SubmeshTask task_from_disc(const IndexedMesh& disc, std::size_t stride) {
  const std::vector<std::uint32_t> loop = disc_boundary_loop(disc);
  SubmeshTask task;
  task.surface = disc;
  task.loops.emplace_back();
  task.midpoints.emplace_back();
  double gaps = 0;
  const std::size_t n = loop.size();
  for (std::size_t k = 0; k < n; k += stride) {
    const std::uint32_t id = static_cast<std::uint32_t>(task.loops[0].size());
    task.loops[0].push_back({{disc.points[loop[k]], id}, loop[k], loop[(k + 1) % n], 0.0});
    task.midpoints[0].push_back({disc.points[loop[(k + stride / 2) % n]], 100000 + id});
    gaps += (disc.points[loop[(k + stride) % n]] - disc.points[loop[k]]).norm();
  }
  task.edge_length = 0.5 * gaps / static_cast<double>(task.loops[0].size());
  task.max_deviation = 0.1 * task.edge_length;
  return task;
}

// The 6x6 square [0, 6]^2 meshed by 0.5-triangles, through `transform` (a rigid motion).
IndexedMesh square(const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity(), const Vec3& shift = Vec3::Zero()) {
  IndexedMesh m = testing::make_grid(12, 12, /*triangles=*/true);
  for (auto& p : m.points) p = rotation * (0.5 * p) + shift;
  return m;
}

// Corner angles of a triangle, degrees, sorted.
std::array<double, 3> angles(const Vec3& a, const Vec3& b, const Vec3& c) {
  auto angle = [](const Vec3& o, const Vec3& p, const Vec3& q) {
    return std::acos(std::clamp((p - o).normalized().dot((q - o).normalized()), -1.0, 1.0)) * 180 / kPi;
  };
  std::array<double, 3> r{angle(a, b, c), angle(b, c, a), angle(c, a, b)};
  std::sort(r.begin(), r.end());
  return r;
}

Vec3 point(const TriMesh& m, std::uint32_t v) { return to_eigen(m.point(OpenMesh::VertexHandle(static_cast<int>(v)))); }

void expect_regular_grid(const FrontalPlacementResult& r, const SubmeshTask& task) {
  // 24 samples at the integer boundary points; the interior lattice {1..5}^2 is found.
  EXPECT_EQ(r.boundary_points, 24u);
  EXPECT_EQ(r.interior_points, 25u);
  ASSERT_EQ(r.mesh.n_vertices(), 49u);
  EXPECT_EQ(r.mesh.n_faces(), 72u);
  // Every triangle is a right isosceles triangle of legs 1 (the grid spacing h = 2 x edge_length).
  const double h = 2 * task.edge_length;
  for (auto f : r.mesh.faces()) {
    std::vector<Vec3> p;
    for (auto v : r.mesh.fv_range(f)) p.push_back(to_eigen(r.mesh.point(v)));
    const auto a = angles(p[0], p[1], p[2]);
    EXPECT_NEAR(a[0], 45, 1e-3);
    EXPECT_NEAR(a[1], 45, 1e-3);
    EXPECT_NEAR(a[2], 90, 1e-3);
    const double shortest = std::min({(p[1] - p[0]).norm(), (p[2] - p[1]).norm(), (p[0] - p[2]).norm()});
    EXPECT_NEAR(shortest, h, 1e-4 * h);
  }
  // Boundary vertices carry the samples' ids, in order; interior ones none.
  for (std::size_t v = 0; v < r.vertex_global_id.size(); ++v)
    EXPECT_EQ(r.vertex_global_id[v], v < 24 ? static_cast<std::int64_t>(task.loops[0][v].point.global_id) : -1);
}

// The full-quad result of a one-loop task: every output edge in one or two quads, the open ones
// on the task's boundary points, two output edges per sample gap.
void expect_two_edges_per_gap(const SubmeshQuads& q, const SubmeshTask& task) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& quad : q.quads)
    for (int k = 0; k < 4; ++k) ++uses[{std::min(quad[k], quad[(k + 1) % 4]), std::max(quad[k], quad[(k + 1) % 4])}];
  std::size_t boundary_edges = 0;
  for (const auto& [edge, count] : uses) {
    EXPECT_LE(count, 2);
    if (count == 1) {
      ++boundary_edges;
      EXPECT_GE(q.global_id[edge.first], 0);
      EXPECT_GE(q.global_id[edge.second], 0);
    }
  }
  EXPECT_EQ(boundary_edges, 2 * task.loops[0].size());
}

TEST(FrontalPlacement, SquareWithConstantFieldGivesGridOfRightTriangles) {
  const SubmeshTask task = task_from_disc(square(), 2);
  ASSERT_EQ(task.loops[0].size(), 24u);
  FrontalPlacementOptions options;
  options.spacing = 2 * task.edge_length;
  const FrontalPlacementResult r = place_frontal(task, options);
  expect_regular_grid(r, task);
  // The interior points are the lattice points themselves.
  for (auto v : r.mesh.vertices()) {
    const Vec3 p = to_eigen(r.mesh.point(v));
    EXPECT_NEAR(p.x(), std::round(p.x()), 1e-4);
    EXPECT_NEAR(p.y(), std::round(p.y()), 1e-4);
  }
  EXPECT_LT(r.max_vertex_deviation, 1e-9);  // planar: the input lies on the result
}

// The triangles of `mesh` whose centroid passes `keep`, with compact vertex ids (first use order).
template <class Keep>
IndexedMesh keep_faces(const IndexedMesh& mesh, Keep&& keep) {
  IndexedMesh m;
  std::vector<std::int64_t> id(mesh.points.size(), -1);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::uint32_t* v = mesh.face_begin(f);
    if (!keep(Vec3((mesh.points[v[0]] + mesh.points[v[1]] + mesh.points[v[2]]) / 3))) continue;
    std::array<std::uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      if (id[v[k]] < 0) {
        id[v[k]] = static_cast<std::int64_t>(m.points.size());
        m.points.push_back(mesh.points[v[k]]);
      }
      t[k] = static_cast<std::uint32_t>(id[v[k]]);
    }
    m.add_face(t.begin(), t.end());
  }
  return m;
}

// The L-shaped plate [0, 6]^2 minus (cut, 6]^2, meshed by 0.5-triangles (a CAD face with a
// reflex corner), compact vertex ids.
IndexedMesh l_shape(double cut) {
  return keep_faces(square(), [cut](const Vec3& c) { return !(c.x() > cut && c.y() > cut); });
}

// The corners of face f of a placement's mesh.
template <class Mesh, class Face>
std::vector<Vec3> face_points(const Mesh& mesh, Face f) {
  std::vector<Vec3> p;
  for (auto v : mesh.fv_range(f)) p.push_back(to_eigen(mesh.point(v)));
  return p;
}

// On the unit circle the L's reflex corner becomes convex, and the uv Delaunay triangles between
// the samples beside it fold on the plate; the developed boundary is the L itself (planar: the
// map is an isometry), so the placement succeeds and is the grid again.
TEST(FrontalPlacement, LShapedPlateUsesTheDevelopedMap) {
  const SubmeshTask task = task_from_disc(l_shape(3), 2);
  ASSERT_EQ(task.loops[0].size(), 24u);
  FrontalPlacementOptions options;
  // Placed at twice the sample gap on the developed map (no fallback to the circle).
  const auto place_developed = [&options](const SubmeshTask& t) {
    options.spacing = 2 * t.edge_length;
    FrontalPlacementResult result = place_frontal(t, options);
    EXPECT_FALSE(result.map_fallback.has_value()) << *result.map_fallback;
    return result;
  };
  const FrontalPlacementResult r = place_developed(task);
  // The lattice {1..5}^2 minus the removed quadrant's 4 points and its 2 x 2 border points
  // (3, 4), (3, 5), (4, 3), (5, 3) on the boundary: 25 - 4 - 4 - 1 (the corner (3, 3)) = 16.
  EXPECT_EQ(r.interior_points, 16u);
  for (auto f : r.mesh.faces()) {
    const std::vector<Vec3> p = face_points(r.mesh, f);
    EXPECT_GT((p[1] - p[0]).cross(p[2] - p[0]).z(), 1e-9);  // none folded
    const Vec3 c = (p[0] + p[1] + p[2]) / 3;
    EXPECT_FALSE(c.x() > 3 && c.y() > 3);  // none across the reflex corner
    const auto a = angles(p[0], p[1], p[2]);
    EXPECT_NEAR(a[2], 90, 1e-3);
  }
  // A thin L (arms 1 = h wide: no interior point) on the unit circle: the samples' Delaunay
  // triangles across the reflex corner fold, and nothing can be removed to mend them.
  const SubmeshTask thin = task_from_disc(l_shape(1), 2);
  const FrontalPlacementResult t = place_developed(thin);
  EXPECT_EQ(t.interior_points, 0u);
  for (auto f : t.mesh.faces()) {
    const std::vector<Vec3> p = face_points(t.mesh, f);
    EXPECT_GT((p[1] - p[0]).cross(p[2] - p[0]).z(), 1e-9);
  }
  options.developed_map = false;  // the unit circle alone
  EXPECT_THROW(place_frontal(thin, options), Error);
}

// The first row follows the samples, not the field: on the square with the field turned 30
// degrees from its sides (a field that does not follow the boundary, as on an organic input whose
// curves zigzag along its edges), every sample off the corners has an interior point at h along
// its inward normal; stepping along the field instead, none has.
TEST(FrontalPlacement, FirstRowRunsParallelToTheSamples) {
  SubmeshTask task = task_from_disc(square(), 2);
  task.face_direction.assign(task.surface.num_faces(), Vec3(std::cos(kPi / 6), std::sin(kPi / 6), 0));
  FrontalPlacementOptions options;
  options.spacing = 2 * task.edge_length;
  options.max_deviation = 1;
  auto first_row = [&](const FrontalPlacementResult& r) {
    std::size_t found = 0;
    for (const auto& sample : task.loops[0]) {
      const Vec3& p = sample.point.position;
      const bool corner = (p.x() < 0.5 || p.x() > 5.5) && (p.y() < 0.5 || p.y() > 5.5);
      if (corner) continue;
      const Vec3 inward = p.x() < 0.5 ? Vec3(1, 0, 0) : p.x() > 5.5 ? Vec3(-1, 0, 0) : p.y() < 0.5 ? Vec3(0, 1, 0) : Vec3(0, -1, 0);
      const Vec3 target = p + options.spacing * inward;
      for (auto v : r.mesh.vertices())
        if (r.vertex_global_id[v.idx()] < 0 && (to_eigen(r.mesh.point(v)) - target).norm() < 1e-6) {
          ++found;
          break;
        }
    }
    return found;
  };
  EXPECT_EQ(first_row(place_frontal(task, options)), 20u);
  options.chord_seeds = false;
  EXPECT_EQ(first_row(place_frontal(task, options)), 0u);
}

TEST(FrontalPlacement, RigidMotionOfTheSquareGivesTheSameGrid) {
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) * Eigen::AngleAxisd(0.3, Vec3::UnitZ())).toRotationMatrix();
  const SubmeshTask task = task_from_disc(square(rotation, Vec3(5, -2, 1)), 2);
  FrontalPlacementOptions options;
  options.spacing = 2 * task.edge_length;
  expect_regular_grid(place_frontal(task, options), task);
}

TEST(FrontalPlacement, SquareRecombinesIntoRegularQuadGrid) {
  const SubmeshTask task = task_from_disc(square(), 2);
  FrontalPlacementOptions options;
  options.spacing = 2 * task.edge_length;
  const FrontalPlacementResult r = place_frontal(task, options);
  const BlossomQuadResult b = blossom_quad(r.mesh);
  EXPECT_EQ(b.quads, 36u);
  EXPECT_EQ(b.triangles, 0u);
  EXPECT_NEAR(b.mean_quad_quality, 1.0, 1e-6);
  std::vector<int> valence(r.mesh.n_vertices(), 0);
  for (const auto& q : b.polygons) {
    ASSERT_EQ(q.size(), 4u);
    for (int k = 0; k < 4; ++k) {
      ++valence[q[k]];
      const Vec3 o = point(r.mesh, q[k]), p = point(r.mesh, q[(k + 1) % 4]), s = point(r.mesh, q[(k + 3) % 4]);
      EXPECT_NEAR((p - o).normalized().dot((s - o).normalized()), 0.0, 1e-6);  // right corners
    }
  }
  // Regular grid: interior vertices in 4 quads, side vertices in 2, the 4 corners in 1.
  std::map<int, int> histogram;
  for (int v : valence) ++histogram[v];
  EXPECT_EQ(histogram[4], 25);
  EXPECT_EQ(histogram[2], 20);
  EXPECT_EQ(histogram[1], 4);
}

TEST(FrontalPlacement, QuadrangulateSubmeshUsesItAndKeepsTwoEdgesPerSampleGap) {
  const SubmeshTask task = task_from_disc(square(), 2);
  SubmeshQuadOptions options;
  options.placement = Placement::kLinfFrontal;
  const SubmeshQuads q = quadrangulate_submesh(task, options);
  EXPECT_EQ(q.placement, "linf");
  EXPECT_FALSE(q.placement_fallback.has_value());
  EXPECT_EQ(q.quads.size(), 4u * 36u);
  EXPECT_EQ(q.unmatched_triangles, 0u);
  EXPECT_TRUE(q.triangles.empty());
  // Every gap between samples a, b is the two output edges (a, m), (m, b), m the task's midpoint.
  std::set<std::pair<std::int64_t, std::int64_t>> edges;
  for (const auto& quad : q.quads)
    for (int k = 0; k < 4; ++k) {
      const std::int64_t a = q.global_id[quad[k]], b = q.global_id[quad[(k + 1) % 4]];
      if (a >= 0 && b >= 0) edges.insert({std::min(a, b), std::max(a, b)});
    }
  const auto& loop = task.loops[0];
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const std::int64_t a = loop[k].point.global_id, b = loop[(k + 1) % loop.size()].point.global_id;
    const std::int64_t m = task.midpoints[0][k].global_id;
    EXPECT_TRUE(edges.count({std::min(a, m), std::max(a, m)})) << "gap " << k;
    EXPECT_TRUE(edges.count({std::min(b, m), std::max(b, m)})) << "gap " << k;
  }
  EXPECT_EQ(edges.size(), 2 * loop.size());
}

TEST(FrontalPlacement, QuadDominantSkipsTheSplit) {
  const SubmeshTask task = task_from_disc(square(), 2);
  SubmeshQuadOptions options;
  options.placement = Placement::kLinfFrontal;
  options.quad_dominant = true;
  const SubmeshQuads q = quadrangulate_submesh(task, options);
  EXPECT_EQ(q.points.size(), 49u);
  EXPECT_EQ(q.quads.size(), 36u);
  EXPECT_EQ(q.triangles.size(), q.unmatched_triangles);
  EXPECT_EQ(q.quads.size(), q.matched_pairs);
  for (const auto& quad : q.quads)
    for (auto v : quad) ASSERT_LT(v, q.points.size());
}

// A spherical cap (z > 0.35 of an icosphere): curved, irregular boundary.
IndexedMesh sphere_cap() {
  return keep_faces(testing::make_icosphere(4), [](const Vec3& c) { return c.z() >= 0.35; });
}

TEST(FrontalPlacement, SphereCapKeepsBoundaryOrientationAndSpacing) {
  IndexedMesh cap = sphere_cap();
  const std::size_t n = disc_boundary_loop(cap).size();
  const std::size_t stride = n % 4 == 0 ? 4 : 2;
  ASSERT_EQ(n % stride, 0u) << n;
  const SubmeshTask task = task_from_disc(cap, stride);
  FrontalPlacementOptions options;
  options.spacing = 2 * task.edge_length;
  options.max_deviation = 1;  // no deviation-driven insertion: the placement alone
  const FrontalPlacementResult r = place_frontal(task, options);
  EXPECT_EQ(r.inserted_for_deviation, 0u);
  EXPECT_EQ(r.boundary_points, task.loops[0].size());
  EXPECT_GT(r.interior_points, 0u);
  for (auto f : r.mesh.faces()) {
    std::vector<Vec3> p;
    for (auto v : r.mesh.fv_range(f)) p.push_back(to_eigen(r.mesh.point(v)));
    const Vec3 normal = (p[1] - p[0]).cross(p[2] - p[0]);
    EXPECT_GT(normal.dot(p[0] + p[1] + p[2]), 0);  // outward, as the sphere
  }
  // Interior points lie on the input surface (within its chordal error) and no two are closer
  // than the L-infinity box allows: an L2 distance below linf_k x h is an L-inf one too.
  const double h = options.spacing;
  for (auto v : r.mesh.vertices()) {
    const Vec3 p = to_eigen(r.mesh.point(v));
    EXPECT_NEAR(p.norm(), 1.0, 0.01);
    if (r.vertex_global_id[v.idx()] >= 0) continue;
    for (auto w : r.mesh.vv_range(v))
      EXPECT_GE((to_eigen(r.mesh.point(w)) - p).norm(), options.linf_k * h * 0.999);
  }
}

TEST(FrontalPlacement, IsDeterministic) {
  const SubmeshTask task = task_from_disc(sphere_cap(), 2);
  FrontalPlacementOptions options;
  options.spacing = 2 * task.edge_length;
  const FrontalPlacementResult a = place_frontal(task, options);
  const FrontalPlacementResult b = place_frontal(task, options);
  ASSERT_EQ(a.mesh.n_vertices(), b.mesh.n_vertices());
  ASSERT_EQ(a.mesh.n_faces(), b.mesh.n_faces());
  for (auto v : a.mesh.vertices()) EXPECT_EQ(a.mesh.point(v), b.mesh.point(v));
  EXPECT_EQ(to_indexed(a.mesh).face_vertices, to_indexed(b.mesh).face_vertices);
}

TEST(FrontalPlacement, RefusesBadInput) {
  const SubmeshTask task = task_from_disc(square(), 2);
  FrontalPlacementOptions options;
  EXPECT_THROW(place_frontal(task, options), Error);  // spacing 0
  SubmeshTask two_loops = task;
  two_loops.loops.push_back(task.loops[0]);
  options.spacing = 1;
  EXPECT_THROW(place_frontal(two_loops, options), Error);
}

TEST(FrontalPlacement, FallsBackToIsotropicAndSaysWhy) {
  const SubmeshTask task = task_from_disc(square(), 2);
  SubmeshQuadOptions options;
  options.placement = Placement::kLinfFrontal;
  options.linf_k = 0;  // no exclusion: the front never stops, and the point cap refuses it
  const SubmeshQuads q = quadrangulate_submesh(task, options);
  EXPECT_EQ(q.placement, "isotropic");
  ASSERT_TRUE(q.placement_fallback.has_value());
  EXPECT_NE(q.placement_fallback->find("more points"), std::string::npos) << *q.placement_fallback;
  EXPECT_FALSE(q.quads.empty());
}

// On real submeshes, through the pipeline: every curve keeps its count on both sides.
TEST(FrontalPlacement, PipelineKeepsCurveCountsOnFandisk) {
  if (!testing::mesh_exists("fandisk.off")) GTEST_SKIP() << "fandisk.off not found";
  const IndexedMesh input = read_mesh(testing::mesh_path("fandisk.off"));
  RemeshOptions options;
  options.quad.placement = Placement::kLinfFrontal;
  options.templates = TemplateMode::kOff;  // every submesh through the Blossom path
  options.compute_quality = false;
  options.threads = 2;
  const RemeshResult a = remesh(input, options);
  std::size_t linf = 0;
  for (const auto& s : a.report.submeshes) linf += s.placement == "linf";
  EXPECT_GT(linf, a.report.submeshes.size() / 2) << "most submeshes should keep the frontal placement";
  for (const auto& c : a.report.curves) EXPECT_EQ(c.output_edges, c.kappa) << "curve " << c.id;
  for (std::size_t f = 0; f < a.mesh.num_faces(); ++f) ASSERT_EQ(a.mesh.face_degree(f), 4u);
  // Same result with one thread.
  options.threads = 1;
  const RemeshResult b = remesh(input, options);
  EXPECT_EQ(a.mesh.face_vertices, b.mesh.face_vertices);
  EXPECT_EQ(a.mesh.points, b.mesh.points);
}

// Regression (issue 7, tri % on cheese): the deviation-driven insertion of the isotropic placement
// split faces and edges and left their fans obtuse, and Blossom-Quad cannot pair two triangles
// whose corners at the shared edge add up to more than 180 degrees. The split fans are now relaxed
// on the surface between rounds: on a sphere cap with a tight deviation bound, the vertices stay
// on the sphere, the bound holds, and the recombination leaves few triangles.
TEST(IsotropicPlacement, DeviationRefinementKeepsTheCoarseMeshRecombinable) {
  IndexedMesh cap = sphere_cap();
  const std::size_t n = disc_boundary_loop(cap).size();
  const std::size_t stride = n % 4 == 0 ? 4 : 2;
  ASSERT_EQ(n % stride, 0u) << n;
  const SubmeshTask task = task_from_disc(cap, stride);
  const TriangleBVH surface(task.surface);
  FixedBoundaryRemeshOptions options;
  options.target_edge_length = 2 * task.edge_length;
  options.max_deviation = 0.01 * options.target_edge_length;  // tight: the refinement must insert
  const FixedBoundaryRemeshResult r = remesh_with_fixed_boundary(task, surface, options);
  EXPECT_GT(r.inserted_for_deviation, 0u);
  for (auto v : r.mesh.vertices()) EXPECT_NEAR(to_eigen(r.mesh.point(v)).norm(), 1.0, 0.01);
  const BlossomQuadResult quads = blossom_quad(r.mesh);
  const std::size_t parity = r.mesh.n_faces() % 2;
  EXPECT_LE(quads.triangles, parity + r.mesh.n_faces() / 20) << quads.triangles << " of " << r.mesh.n_faces();
}

// Regression (issue 7, tri % on 1002_tray_bottom, cheese, counter, flange): small CAD submeshes
// left triangles beside their boundary, whose pairs made flat or reflex corners at boundary
// vertices of two triangles. quadrangulate_submesh splits the interior edges next to them and
// recombines again: never more triangles than recombining the coarse mesh alone, fewer in all,
// and the result keeps two output edges per sample gap. Small plates: rectangles (which leave
// none) and trapezoids (denser samples on the short side, which do).
TEST(IsotropicPlacement, SplitsBesideTheBoundaryLeaveFewerTriangles) {
  std::size_t direct = 0, with_splits = 0, tasks = 0;
  for (const auto& [w, h] : std::vector<std::pair<std::size_t, std::size_t>>{
           {6, 2}, {8, 2}, {10, 2}, {6, 4}, {8, 4}, {10, 4}, {12, 4}, {8, 6}, {12, 6}, {14, 2}}) {
    for (const double taper : {0.0, 0.6}) {
      // A rectangle, or a trapezoid whose top side is (1 - taper) as long (samples closer there).
      IndexedMesh plate = testing::make_grid(w, h, /*triangles=*/true);
      const double cx = 0.5 * static_cast<double>(w);
      for (auto& p : plate.points)
        p = Vec3(0.5 * (cx + (p.x() - cx) * (1 - taper * p.y() / static_cast<double>(h))), 0.5 * p.y(), 0);
      const SubmeshTask task = task_from_disc(plate, 2);
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " taper " + std::to_string(taper));
      const TriangleBVH surface(task.surface);
      FixedBoundaryRemeshOptions remesh;
      remesh.target_edge_length = 2 * task.edge_length;
      remesh.max_deviation = task.max_deviation;
      const SubmeshQuadOptions options;  // isotropic, as the coarse mesh above
      remesh.iterations = options.remesh_iterations;
      const std::size_t alone = blossom_quad(remesh_with_fixed_boundary(task, surface, remesh).mesh).triangles;
      const SubmeshQuads q = quadrangulate_submesh(task, options);
      EXPECT_LE(q.unmatched_triangles, alone);
      EXPECT_EQ(q.unmatched_triangles % 2, q.coarse_triangles % 2);
      expect_two_edges_per_gap(q, task);  // every output edge in one or two quads
      direct += alone;
      with_splits += q.unmatched_triangles;
      ++tasks;
    }
  }
  EXPECT_LT(with_splits, direct) << tasks << " plates";
}

// Issue 7 (tri % on 1002_tray_bottom, cheese, counter): what the splits beside the boundary
// leave, the re-tiled regions (recombine_regions) and the coarse triangulations at other sizes
// (retry_coarse_sizes) reduce, on the trapezoid plates above and on sphere caps with a tight
// deviation bound (the small curved CAD faces whose deviation inserts leave obtuse triangles):
// never more triangles per task, fewer in all, and still two output edges per sample gap and
// only shared points on the boundary.
TEST(IsotropicPlacement, RegionsAndOtherCoarseSizesLeaveFewerTriangles) {
  std::vector<SubmeshTask> tasks;
  for (const auto& [w, h] : std::vector<std::pair<std::size_t, std::size_t>>{
           {6, 2}, {8, 2}, {10, 2}, {6, 4}, {8, 4}, {10, 4}, {12, 4}, {8, 6}, {12, 6}, {14, 2}}) {
    IndexedMesh plate = testing::make_grid(w, h, /*triangles=*/true);
    const double cx = 0.5 * static_cast<double>(w);
    for (auto& p : plate.points)
      p = Vec3(0.5 * (cx + (p.x() - cx) * (1 - 0.6 * p.y() / static_cast<double>(h))), 0.5 * p.y(), 0);
    tasks.push_back(task_from_disc(plate, 2));
  }
  const IndexedMesh cap = sphere_cap();
  const std::size_t n = disc_boundary_loop(cap).size();
  for (const std::size_t stride : {2, 4, 6, 8}) {
    if (n % stride != 0) continue;
    SubmeshTask task = task_from_disc(cap, stride);
    task.max_deviation = 0.02 * task.edge_length;
    tasks.push_back(task);
  }
  ASSERT_GT(tasks.size(), 11u);
  SubmeshQuadOptions before;
  before.blossom.max_region_quads = 0;
  before.retry_coarse_sizes = false;
  SubmeshQuadOptions regions;  // regions, one coarse size
  regions.retry_coarse_sizes = false;
  SubmeshQuadOptions sizes = regions;  // and the other coarse sizes (the default)
  sizes.retry_coarse_sizes = true;
  std::size_t left_before = 0, left_regions = 0, left_sizes = 0;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    SCOPED_TRACE("task " + std::to_string(t));
    const SubmeshQuads old_way = quadrangulate_submesh(tasks[t], before);
    const SubmeshQuads with_regions = quadrangulate_submesh(tasks[t], regions);
    const SubmeshQuads q = quadrangulate_submesh(tasks[t], sizes);
    EXPECT_LE(with_regions.unmatched_triangles, old_way.unmatched_triangles);
    EXPECT_LE(q.unmatched_triangles, with_regions.unmatched_triangles);
    left_before += old_way.unmatched_triangles;
    left_regions += with_regions.unmatched_triangles;
    left_sizes += q.unmatched_triangles;
    expect_two_edges_per_gap(q, tasks[t]);
  }
  EXPECT_LT(left_regions, left_before) << "triangles left: " << left_before << " -> " << left_regions;
  EXPECT_LT(left_sizes, left_regions) << "triangles left: " << left_regions << " -> " << left_sizes;
}

}  // namespace
}  // namespace dcquad
