// Template remeshing of matched submeshes and transfer to repeated ones (issue 5):
// core/quad/template_quad.h, core/quad/transfer.h, core/quad/boundary_sampling.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include <Eigen/Geometry>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/geometry/triangle_bvh.h"
#include "core/merge/merge.h"
#include "core/metrics/quality.h"
#include "core/quad/boundary_sampling.h"
#include "core/quad/template_quad.h"
#include "core/quad/transfer.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Global ids shared by position (rounded to 1e-9), so neighbouring tasks agree on curve points.
struct SharedIds {
  std::map<std::array<long long, 3>, std::uint32_t> index;
  std::vector<Vec3> points;
  std::uint32_t operator()(const Vec3& p) {
    const std::array<long long, 3> key{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9)};
    auto [it, inserted] = index.emplace(key, static_cast<std::uint32_t>(points.size()));
    if (inserted) points.push_back(p);
    return it->second;
  }
};

std::uint32_t vertex_near(const IndexedMesh& mesh, const Vec3& p) {
  std::uint32_t best = 0;
  for (std::uint32_t v = 0; v < mesh.num_vertices(); ++v)
    if ((mesh.points[v] - p).norm() < (mesh.points[best] - p).norm()) best = v;
  return best;
}

BoundarySamplingResult sample(const IndexedMesh& surface, const std::vector<CurveStart>& curves, SharedIds& ids,
                              double edge_length) {
  BoundarySamplingInput input;
  input.surface = surface;
  input.curves = curves;
  input.global_id = [&ids](const Vec3& p) { return ids(p); };
  input.edge_length = edge_length;
  input.max_deviation = 0.01;
  BoundarySamplingResult result = sample_task_boundary(input);
  // These tests look at the templates' shape with coarse counts on curved patches, whose chords
  // lie farther than 0.01 from the surface: the template's deviation check has its own test
  // (DeviationCheckTakesTheExactDecision) and stays off here.
  result.task.max_deviation = 0;
  return result;
}

IndexedMesh to_mesh(const SubmeshQuads& q) {
  IndexedMesh m;
  m.points = q.points;
  for (const auto& f : q.quads) m.add_face(f.begin(), f.end());
  return m;
}

// Per vertex: number of distinct neighbours through quad edges, and whether it is on the boundary.
struct Valence {
  std::vector<int> valence;
  std::vector<bool> boundary;
};
Valence valences(const SubmeshQuads& q) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& f : q.quads)
    for (int k = 0; k < 4; ++k) ++edges[{std::min(f[k], f[(k + 1) % 4]), std::max(f[k], f[(k + 1) % 4])}];
  Valence v{std::vector<int>(q.points.size(), 0), std::vector<bool>(q.points.size(), false)};
  for (const auto& [e, n] : edges) {
    ++v.valence[e.first], ++v.valence[e.second];
    if (n == 1) v.boundary[e.first] = v.boundary[e.second] = true;
  }
  return v;
}


// The output boundary is exactly the task's samples and midpoints: every gap's two edges are
// quad edges used once, and no other boundary edge exists.
void expect_boundary_is_task(const SubmeshQuads& q, const SubmeshTask& task) {
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  for (const auto& f : q.quads)
    for (int k = 0; k < 4; ++k) ++directed[{f[k], f[(k + 1) % 4]}];
  std::size_t boundary_edges = 0;
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    if (!directed.count({e.second, e.first})) ++boundary_edges;
  }
  std::map<std::int64_t, std::uint32_t> vertex_of_gid;
  for (std::uint32_t v = 0; v < q.points.size(); ++v)
    if (q.global_id[v] >= 0) vertex_of_gid[q.global_id[v]] = v;
  std::size_t expected = 0;
  for (std::size_t l = 0; l < task.loops.size(); ++l) {
    std::vector<SharedPoint> out;
    for (std::size_t k = 0; k < task.loops[l].size(); ++k) {
      out.push_back(task.loops[l][k].point);
      out.push_back(task.midpoints[l][k]);
    }
    expected += out.size();
    for (std::size_t k = 0; k < out.size(); ++k) {
      const auto a = vertex_of_gid.find(out[k].global_id), b = vertex_of_gid.find(out[(k + 1) % out.size()].global_id);
      ASSERT_NE(a, vertex_of_gid.end());
      ASSERT_NE(b, vertex_of_gid.end());
      EXPECT_EQ((q.points[a->second] - out[k].position).norm(), 0.0);
      EXPECT_EQ(directed.count({a->second, b->second}), 1u) << "loop " << l << " gap edge " << k;
    }
  }
  EXPECT_EQ(boundary_edges, expected);
}

// A rectangle patch: a triangulated nx-by-ny grid with interior vertices jittered, optionally
// bent onto a cylinder of radius 1 over `bend` radians (x -> angle), height 1.
IndexedMesh make_patch(int nx, int ny, bool bent, double bend = 0.5 * kPi) {
  IndexedMesh m = testing::make_grid(nx, ny, true);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    Vec3& p = m.points[v];
    const bool on_boundary = p.x() == 0 || p.y() == 0 || p.x() == nx || p.y() == ny;
    if (!on_boundary) {
      p.x() += 0.2 * std::sin(3.0 * static_cast<double>(v));
      p.y() += 0.2 * std::cos(5.0 * static_cast<double>(v));
    }
    if (bent) {
      const double a = bend * p.x() / nx;
      p = Vec3(std::cos(a), std::sin(a), p.y() / ny);
    }
  }
  return m;
}

std::vector<CurveStart> rectangle_curves(const IndexedMesh& m, const std::array<Vec3, 4>& corners, int n, int k) {
  return {{vertex_near(m, corners[0]), n}, {vertex_near(m, corners[1]), k},
          {vertex_near(m, corners[2]), n}, {vertex_near(m, corners[3]), k}};
}

TemplateSpec rectangle_spec(const BoundarySamplingResult& s) {
  TemplateSpec spec;
  spec.kind = QuadTemplate::kRectangle;
  spec.corners = s.curve_first_sample;
  return spec;
}

TEST(TemplateStrips, RectangleDiscAndCylinderStrips) {
  TemplateSpec rect;
  rect.kind = QuadTemplate::kRectangle;
  const auto r = template_strips(rect, {{3, 2, 3, 2}});
  EXPECT_EQ(r.n_strips, 2u);
  ASSERT_EQ(r.sides.size(), 1u);
  ASSERT_EQ(r.sides[0].size(), 4u);
  EXPECT_EQ(r.sides[0][0][0].strip, r.sides[0][2][0].strip);  // opposite sides share a strip
  EXPECT_NE(r.sides[0][0][0].strip, r.sides[0][1][0].strip);
  EXPECT_EQ(r.sigma[0], 6);
  EXPECT_EQ(r.sigma[1], 4);
  EXPECT_THROW(template_strips(rect, {{3, 2, 4, 2}}), Error);

  TemplateSpec disc;
  disc.kind = QuadTemplate::kDisc;
  const auto d = template_strips(disc, {{7}});
  EXPECT_EQ(d.n_strips, 3u);
  ASSERT_EQ(d.sigma.size(), 3u);
  // The loop's output edges (2 per gap) = sum of multiplicity * sigma over its strip uses.
  int edges = 0;
  for (const auto& use : d.sides[0][0]) edges += use.multiplicity * *d.sigma[use.strip];
  EXPECT_EQ(edges, 14);
  EXPECT_FALSE(d.sigma[2].has_value());  // the ring is free
  EXPECT_THROW(template_strips(disc, {{1}}), Error);

  TemplateSpec cyl;
  cyl.kind = QuadTemplate::kOpenCylinder;
  const auto c = template_strips(cyl, {{5}, {5}});
  EXPECT_EQ(c.n_strips, 2u);
  EXPECT_EQ(c.sides[0][0][0].strip, c.sides[1][0][0].strip);
  EXPECT_EQ(c.sigma[0], 10);
  EXPECT_FALSE(c.sigma[1].has_value());
  EXPECT_THROW(template_strips(cyl, {{5}, {6}}), Error);
}

TEST(TemplateQuad, SquarePatchBecomesExactGrid) {
  for (const auto& [n, k] : std::vector<std::pair<int, int>>{{3, 2}, {4, 4}, {1, 5}}) {
    const IndexedMesh m = make_patch(8, 8, false);
    SharedIds ids;
    const auto s = sample(m, rectangle_curves(m, {Vec3(0, 0, 0), Vec3(8, 0, 0), Vec3(8, 8, 0), Vec3(0, 8, 0)}, n, k), ids, 1.0);
    const SubmeshQuads q = quadrangulate_template(s.task, rectangle_spec(s));
    EXPECT_EQ(q.method, "template-rectangle");
    EXPECT_EQ(q.quads.size(), static_cast<std::size_t>(4 * n * k));
    EXPECT_EQ(q.points.size(), static_cast<std::size_t>((2 * n + 1) * (2 * k + 1)));
    expect_boundary_is_task(q, s.task);
    EXPECT_GE(testing::min_scaled_jacobian(q), 0.9) << n << "x" << k;
    const Valence v = valences(q);
    for (std::size_t i = 0; i < q.points.size(); ++i) {
      if (!v.boundary[i]) {
        EXPECT_EQ(v.valence[i], 4);
      }
      EXPECT_NEAR(q.points[i].z(), 0.0, 1e-12);
      EXPECT_GE(q.points[i].x(), -1e-9);
      EXPECT_LE(q.points[i].x(), 8 + 1e-9);
    }
  }
}

TEST(TemplateQuad, CurvedRectangleLiesOnTheSurface) {
  // A quarter and a half cylinder (a U: its 3D Coons patch would be a flat lid, the harmonic map is not).
  for (const double bend : {0.5 * kPi, kPi}) {
    const IndexedMesh m = make_patch(24, 6, true, bend);
    SharedIds ids;
    const Vec3 end(std::cos(bend), std::sin(bend), 0);
    const auto s = sample(m, rectangle_curves(m, {Vec3(1, 0, 0), end, end + Vec3(0, 0, 1), Vec3(1, 0, 1)}, 4, 3), ids, 0.2);
    const SubmeshQuads q = quadrangulate_template(s.task, rectangle_spec(s));
    EXPECT_EQ(q.quads.size(), 4u * 4 * 3);
    expect_boundary_is_task(q, s.task);
    EXPECT_GE(testing::min_scaled_jacobian(q), 0.9) << "bend " << bend;
    const TriangleBVH surface(m);
    for (const auto& p : q.points) {
      EXPECT_LE(std::hypot(p.x(), p.y()), 1 + 1e-9);  // on the input's chords: inside the circle
      EXPECT_LT(surface.closest_point(p).squared_distance, 1e-20);  // exactly on the input
    }
  }
}

// The lift walks the parameterised triangles from the last located face or a cell hint, and the
// boundary lookups are binary searches in flat arrays: the quads must not depend on the order of
// the input's faces (the walks then start elsewhere and the edge rows are filled in another order).
TEST(TemplateQuad, ResultDoesNotDependOnTheInputFaceOrder) {
  const IndexedMesh m = make_patch(32, 12, true);
  SharedIds ids;
  const Vec3 end(std::cos(0.5 * kPi), std::sin(0.5 * kPi), 0);
  const auto s = sample(m, rectangle_curves(m, {Vec3(1, 0, 0), end, end + Vec3(0, 0, 1), Vec3(1, 0, 1)}, 5, 3), ids, 0.2);
  SubmeshTask reversed = s.task;
  reversed.surface = IndexedMesh();
  reversed.surface.points = s.task.surface.points;
  for (std::size_t f = s.task.surface.num_faces(); f-- > 0;) {
    const std::uint32_t* v = s.task.surface.face_begin(f);
    reversed.surface.add_face({v[1], v[2], v[0]});  // also another first corner
  }
  const SubmeshQuads a = quadrangulate_template(s.task, rectangle_spec(s));
  const SubmeshQuads b = quadrangulate_template(reversed, rectangle_spec(s));
  ASSERT_EQ(a.quads, b.quads);
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.global_id, b.global_id);
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_LT((a.points[i] - b.points[i]).norm(), 1e-9) << "vertex " << i;
  const TriangleBVH surface(m);
  for (const auto& p : b.points) EXPECT_LT(surface.closest_point(p).squared_distance, 1e-20);
}

// The cube's 6 faces, each a submesh in local ids with its 4 corners.
struct CubeFace {
  IndexedMesh surface;
  std::array<Vec3, 4> corners;
};
std::vector<CubeFace> cube_faces(int n) {
  const IndexedMesh cube = testing::make_cube(n, true);
  std::map<int, CubeFace> faces;
  std::map<int, std::map<std::uint32_t, std::uint32_t>> local;
  for (std::size_t f = 0; f < cube.num_faces(); ++f) {
    const std::uint32_t* t = cube.face_begin(f);
    const Vec3 normal = (cube.points[t[1]] - cube.points[t[0]]).cross(cube.points[t[2]] - cube.points[t[0]]);
    int axis = 0;
    normal.cwiseAbs().maxCoeff(&axis);
    const int key = 2 * axis + (normal[axis] > 0 ? 1 : 0);
    auto& face = faces[key];
    std::uint32_t tri[3];
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = local[key].emplace(t[k], static_cast<std::uint32_t>(face.surface.points.size()));
      if (inserted) face.surface.points.push_back(cube.points[t[k]]);
      tri[k] = it->second;
    }
    face.surface.add_face({tri[0], tri[1], tri[2]});
  }
  std::vector<CubeFace> out;
  for (auto& [key, face] : faces) {
    int c = 0;
    for (const auto& p : face.surface.points) {
      const int axis = key / 2;
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      if ((p[u] == 0 || p[u] == 1) && (p[w] == 0 || p[w] == 1) && c < 4) face.corners[c++] = p;
    }
    EXPECT_EQ(c, 4);
    out.push_back(face);
  }
  return out;
}

TEST(TemplateQuad, CubeOfSixRectanglesHasEightIrregularVertices) {
  const int gaps = 3;
  SharedIds ids;
  std::vector<SubmeshQuads> parts;
  for (const CubeFace& face : cube_faces(4)) {
    std::vector<CurveStart> curves;
    for (const auto& c : face.corners) curves.push_back({vertex_near(face.surface, c), gaps});
    const auto s = sample(face.surface, curves, ids, 1.0 / (2 * gaps));
    ASSERT_EQ(s.curve_first_sample[0].size(), 4u);
    parts.push_back(quadrangulate_template(s.task, rectangle_spec(s)));
    expect_boundary_is_task(parts.back(), s.task);
  }
  const MergedMesh merged = merge_submeshes(ids.points, parts);
  const QualityReport quality = compute_quality(merged.mesh);
  EXPECT_EQ(quality.quads, 6u * 4 * gaps * gaps);
  EXPECT_EQ(quality.boundary_edges, 0u);
  EXPECT_TRUE(quality.orientation_consistent);
  EXPECT_EQ(quality.singularities, 8u);
  EXPECT_EQ(quality.valence_histogram[3], 8u);
  EXPECT_GE(quality.scaled_jacobian.min, 0.9);
  EXPECT_EQ(quality.euler_characteristic, 2);
}

// A disc: polar rings around the origin (rings x segments), optionally lifted onto a sphere cap.
IndexedMesh make_disc(int rings, int segments, bool cap) {
  IndexedMesh m;
  m.points.emplace_back(0, 0, 0);
  for (int r = 1; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * kPi * (s + 0.5 * (r % 2)) / segments, rho = static_cast<double>(r) / rings;
      m.points.emplace_back(rho * std::cos(a), rho * std::sin(a), 0);
    }
  auto id = [&](int r, int s) { return r == 0 ? 0u : static_cast<std::uint32_t>(1 + (r - 1) * segments + (s % segments)); };
  for (int s = 0; s < segments; ++s) m.add_face({0, id(1, s), id(1, s + 1)});
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      if (r % 2 == 1) {  // ring r is shifted half a segment forward of ring r + 1
        m.add_face({id(r, s), id(r + 1, s + 1), id(r, s + 1)});
        m.add_face({id(r, s), id(r + 1, s), id(r + 1, s + 1)});
      } else {
        m.add_face({id(r, s), id(r + 1, s), id(r, s + 1)});
        m.add_face({id(r, s + 1), id(r + 1, s), id(r + 1, s + 1)});
      }
    }
  if (cap)
    for (auto& p : m.points) p.z() = std::sqrt(4.0 - p.x() * p.x() - p.y() * p.y());
  return m;
}

TEST(TemplateQuad, DiscCapHasFourValenceThreeVertices) {
  for (bool cap : {false, true}) {
    for (int gaps : {8, 9, 12}) {
      const IndexedMesh m = make_disc(8, 48, cap);
      SharedIds ids;
      const auto s = sample(m, {{vertex_near(m, Vec3(1, 0, 0)), gaps}}, ids, 2 * kPi / (2 * gaps));
      TemplateSpec spec;
      spec.kind = QuadTemplate::kDisc;
      const SubmeshQuads q = quadrangulate_template(s.task, spec);
      EXPECT_EQ(q.method, "template-disc");
      expect_boundary_is_task(q, s.task);
      const Valence v = valences(q);
      int valence3 = 0, other = 0;
      for (std::size_t i = 0; i < q.points.size(); ++i) {
        if (v.boundary[i]) continue;
        if (v.valence[i] == 3) ++valence3;
        else if (v.valence[i] != 4) ++other;
      }
      EXPECT_EQ(valence3, 4) << "gaps " << gaps << " cap " << cap;
      EXPECT_EQ(other, 0);
      EXPECT_GT(testing::min_scaled_jacobian(q), 0.3) << "gaps " << gaps << " cap " << cap;
      const TemplateStrips strips = template_strips(spec, {{gaps}});
      const int a = *strips.sigma[0], b = *strips.sigma[1];
      // centre a x b, ring of depth r around: a*b + 2*r*(a + b) quads.
      const std::size_t ring = (q.quads.size() - static_cast<std::size_t>(a * b)) / static_cast<std::size_t>(2 * (a + b));
      EXPECT_GE(ring, 1u);
      EXPECT_EQ(q.quads.size(), static_cast<std::size_t>(a * b) + 2 * ring * static_cast<std::size_t>(a + b));
    }
  }
}

TEST(TemplateQuad, OpenCylinderWallIsARingGrid) {
  for (int gaps : {6, 9}) {
    const double height = 1.5;
    const IndexedMesh m = testing::make_open_cylinder(40, 10, height);
    SharedIds ids;
    const double edge = 2 * kPi / (2 * gaps);
    // Loop 0 at z = 0 (starts at angle 0), loop 1 at the top, starting elsewhere (a twist to undo).
    const auto s = sample(m, {{vertex_near(m, Vec3(1, 0, 0)), gaps}, {vertex_near(m, Vec3(0, 1, height)), gaps}}, ids, edge);
    TemplateSpec spec;
    spec.kind = QuadTemplate::kOpenCylinder;
    const SubmeshQuads q = quadrangulate_template(s.task, spec);
    EXPECT_EQ(q.method, "template-cylinder");
    expect_boundary_is_task(q, s.task);
    const Valence v = valences(q);
    for (std::size_t i = 0; i < q.points.size(); ++i) {
      if (!v.boundary[i]) {
        EXPECT_EQ(v.valence[i], 4);
      }
    }
    const std::size_t rows = q.quads.size() / static_cast<std::size_t>(2 * gaps);
    EXPECT_EQ(q.quads.size(), rows * static_cast<std::size_t>(2 * gaps));
    EXPECT_EQ(rows, static_cast<std::size_t>(std::lround(height / edge)));
    EXPECT_GE(testing::min_scaled_jacobian(q), 0.9);
    const QualityReport quality = compute_quality(to_mesh(q));
    EXPECT_EQ(quality.boundary_loops, 2u);
    EXPECT_EQ(quality.euler_characteristic, 0);
    EXPECT_EQ(quality.singularities, 0u);
  }
}

// The largest distance from a quad's centre or edge midpoint to the surface, by the tree.
double worst_deviation(const SubmeshQuads& q, const IndexedMesh& surface) {
  const TriangleBVH tree(surface);
  double worst = 0;
  for (const auto& f : q.quads) {
    Vec3 centre = Vec3::Zero();
    for (int k = 0; k < 4; ++k) centre += 0.25 * q.points[f[k]];
    worst = std::max(worst, tree.closest_point(centre).squared_distance);
    for (int k = 0; k < 4; ++k)
      worst = std::max(worst, tree.closest_point(0.5 * (q.points[f[k]] + q.points[f[(k + 1) % 4]])).squared_distance);
  }
  return std::sqrt(worst);
}

// The template's deviation check (centre and edge midpoints within task.max_deviation, decided on
// the lifted triangles first) takes exactly the decision of a search over the whole surface: just
// above the worst distance the quads are accepted unchanged, just below refused, naming it. On a
// half cylinder with coarse quads (chords well off the surface) and on a cylinder wall (midpoints
// across the periodic seam).
TEST(TemplateQuad, DeviationCheckTakesTheExactDecision) {
  struct Case {
    IndexedMesh mesh;
    SubmeshTask task;
    TemplateSpec spec;
  };
  std::vector<Case> cases;
  {
    const IndexedMesh m = make_patch(24, 6, true, kPi);
    SharedIds ids;
    const Vec3 end(-1, 0, 0);
    const auto s = sample(m, rectangle_curves(m, {Vec3(1, 0, 0), end, end + Vec3(0, 0, 1), Vec3(1, 0, 1)}, 3, 2), ids, 0.3);
    cases.push_back({m, s.task, rectangle_spec(s)});
  }
  {
    const IndexedMesh m = testing::make_open_cylinder(40, 10, 1.0);
    SharedIds ids;
    const auto s = sample(m, {{vertex_near(m, Vec3(1, 0, 0)), 4}, {vertex_near(m, Vec3(0, 1, 1.0)), 4}}, ids, 0.8);
    TemplateSpec spec;
    spec.kind = QuadTemplate::kOpenCylinder;
    cases.push_back({m, s.task, spec});
  }
  for (std::size_t c = 0; c < cases.size(); ++c) {
    SubmeshTask task = cases[c].task;
    task.max_deviation = 0;  // no check
    const SubmeshQuads free = quadrangulate_template(task, cases[c].spec);
    const double worst = worst_deviation(free, cases[c].mesh);
    ASSERT_GT(worst, 1e-3) << "case " << c << ": the chords must leave the surface for the test to mean anything";
    task.max_deviation = 1.001 * worst;
    const SubmeshQuads accepted = quadrangulate_template(task, cases[c].spec);
    EXPECT_EQ(accepted.quads, free.quads) << "case " << c;
    EXPECT_EQ(accepted.points, free.points) << "case " << c;
    task.max_deviation = 0.999 * worst;
    try {
      quadrangulate_template(task, cases[c].spec);
      ADD_FAILURE() << "case " << c << ": accepted at 0.999 x its worst deviation";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kSolver);
      EXPECT_NE(std::string(e.what()).find("from the surface"), std::string::npos) << e.what();
    }
  }
}

TEST(TemplateQuad, OpenCylinderHeightOption) {
  const IndexedMesh m = testing::make_open_cylinder(24, 4, 1.0);
  SharedIds ids;
  const auto s = sample(m, {{0, 5}, {24 * 4, 5}}, ids, 0.5);
  TemplateSpec spec;
  spec.kind = QuadTemplate::kOpenCylinder;
  TemplateOptions options;
  options.cylinder_height = 3;
  EXPECT_EQ(quadrangulate_template(s.task, spec, options).quads.size(), 3u * 10);
}

TEST(TemplateQuad, ValidityCheckRefusesBadSpecs) {
  const IndexedMesh m = make_patch(8, 8, false);
  SharedIds ids;
  const auto s = sample(m, rectangle_curves(m, {Vec3(0, 0, 0), Vec3(8, 0, 0), Vec3(8, 8, 0), Vec3(0, 8, 0)}, 2, 2), ids, 1.0);
  TemplateOptions strict;
  strict.min_scaled_jacobian = 0.8;
  EXPECT_NO_THROW(quadrangulate_template(s.task, rectangle_spec(s), strict));
  // Opposite sides with different counts: refused before any mapping.
  TemplateSpec uneven = rectangle_spec(s);
  uneven.corners[0] = {0, 1, 3, 5};
  try {
    quadrangulate_template(s.task, uneven, strict);
    ADD_FAILURE() << "uneven sides accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  }
  // Counts that fit (1, 3, 1, 3 gaps) but corners in the middle of the square's sides: the true
  // corners are flattened, the quads there are sheared: the validity check refuses them.
  TemplateSpec sheared = rectangle_spec(s);
  sheared.corners[0] = {1, 2, 5, 6};
  try {
    quadrangulate_template(s.task, sheared, strict);
    ADD_FAILURE() << "sheared template accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kSolver);
  }
  // Wrong template kinds: a disc is no annulus; a rectangle needs 4 corners.
  TemplateSpec cyl;
  cyl.kind = QuadTemplate::kOpenCylinder;
  EXPECT_THROW(quadrangulate_template(s.task, cyl), Error);
  TemplateSpec three = rectangle_spec(s);
  three.corners[0].pop_back();
  EXPECT_THROW(quadrangulate_template(s.task, three), Error);
}

// The angle-RSD gate (TemplateOptions::max_angle_rsd): a right-angled grid passes a tight bound;
// a template whose corners sit in the middle of the square's sides is skewed and refused by it,
// even when the scaled-Jacobian bound is switched off.
TEST(TemplateQuad, AngleRsdGateRefusesSkewedTemplates) {
  const IndexedMesh m = make_patch(8, 8, false);
  SharedIds ids;
  const auto s = sample(m, rectangle_curves(m, {Vec3(0, 0, 0), Vec3(8, 0, 0), Vec3(8, 8, 0), Vec3(0, 8, 0)}, 2, 2), ids, 1.0);
  TemplateOptions tight;
  tight.max_angle_rsd = 0.05;
  EXPECT_NO_THROW(quadrangulate_template(s.task, rectangle_spec(s), tight));
  TemplateSpec sheared = rectangle_spec(s);
  sheared.corners[0] = {1, 2, 5, 6};
  TemplateOptions no_jacobian;
  no_jacobian.min_scaled_jacobian = -1;
  no_jacobian.max_angle_rsd = std::nullopt;
  EXPECT_NO_THROW(quadrangulate_template(s.task, sheared, no_jacobian));
  no_jacobian.max_angle_rsd = 0.1;
  try {
    quadrangulate_template(s.task, sheared, no_jacobian);
    ADD_FAILURE() << "skewed template accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kSolver);
    EXPECT_NE(std::string(e.what()).find("RSD"), std::string::npos) << e.what();
  }
  TemplateOptions bad;
  bad.max_angle_rsd = 0;
  EXPECT_THROW(quadrangulate_template(s.task, rectangle_spec(s), bad), Error);
}

TEST(Transfer, RotatedCopyGetsIdenticalConnectivity) {
  const IndexedMesh m = make_patch(12, 6, true);  // a quarter cylinder
  SharedIds ids;
  const auto corners = std::array<Vec3, 4>{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 1, 1), Vec3(1, 0, 1)};
  const auto rep = sample(m, rectangle_curves(m, corners, 4, 3), ids, 0.2);
  const SubmeshQuads rep_quads = quadrangulate_template(rep.task, rectangle_spec(rep));

  RigidTransform motion;
  motion.rotation = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  motion.translation = Vec3(5, -2, 3);
  IndexedMesh copy = m;
  for (auto& p : copy.points) p = motion.apply(p);
  // The instance's sampling starts at another corner: the transfer must find the rotation of the loop.
  std::vector<CurveStart> curves = rectangle_curves(copy, {motion.apply(corners[2]), motion.apply(corners[3]),
                                                           motion.apply(corners[0]), motion.apply(corners[1])}, 4, 3);
  const auto instance = sample(copy, curves, ids, 0.2);
  const SubmeshQuads moved = transfer_quads(rep_quads, motion, instance.task);
  EXPECT_EQ(moved.method, "transfer");
  EXPECT_EQ(moved.quads, rep_quads.quads);
  expect_boundary_is_task(moved, instance.task);
  for (std::size_t v = 0; v < moved.points.size(); ++v)
    EXPECT_NEAR((moved.points[v] - motion.apply(rep_quads.points[v])).norm(), 0.0, 1e-9);
  // And the template itself gives the instance the same mesh up to the loop's starting point.
  const SubmeshQuads direct = quadrangulate_template(instance.task, rectangle_spec(instance));
  EXPECT_EQ(direct.quads.size(), moved.quads.size());
  EXPECT_NEAR(testing::min_scaled_jacobian(direct), testing::min_scaled_jacobian(moved), 1e-6);
}

TEST(Transfer, CountMismatchNamesTheLoop) {
  const IndexedMesh m = testing::make_open_cylinder(24, 6, 1.0);
  SharedIds ids;
  TemplateSpec spec;
  spec.kind = QuadTemplate::kOpenCylinder;
  const auto rep = sample(m, {{0, 6}, {24 * 6, 6}}, ids, 0.5);
  const SubmeshQuads rep_quads = quadrangulate_template(rep.task, spec);
  RigidTransform shift;
  shift.translation = Vec3(3, 0, 0);
  IndexedMesh copy = m;
  for (auto& p : copy.points) p = shift.apply(p);
  const auto same = sample(copy, {{0, 6}, {24 * 6, 6}}, ids, 0.5);
  EXPECT_EQ(transfer_quads(rep_quads, shift, same.task).quads, rep_quads.quads);
  const auto finer = sample(copy, {{0, 7}, {24 * 6, 7}}, ids, 0.5);
  try {
    transfer_quads(rep_quads, shift, finer.task);
    ADD_FAILURE() << "count mismatch accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
    EXPECT_NE(std::string(e.what()).find("loop 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("re-mesh"), std::string::npos) << e.what();
  }
  RigidTransform mirror = shift;
  mirror.rotation = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_THROW(transfer_quads(rep_quads, mirror, same.task), Error);
}

TEST(TemplateQuad, BothMapWeightsGiveTheTemplate) {
  // The symmetrised mean-value map (default, sparse Cholesky) and parameterize_disc()'s
  // mean-value map: same connectivity, both valid, geometry close on a curved cap.
  const IndexedMesh m = make_disc(8, 48, true);
  SharedIds ids;
  const auto s = sample(m, {{vertex_near(m, Vec3(1, 0, 0)), 10}}, ids, 0.3);
  TemplateSpec spec;
  spec.kind = QuadTemplate::kDisc;
  TemplateOptions lu;
  lu.map_weights = TemplateMapWeights::kMeanValue;
  lu.disc_ring_depth = 2;
  TemplateOptions cholesky = lu;
  cholesky.map_weights = TemplateMapWeights::kSymmetricMeanValue;
  const SubmeshQuads a = quadrangulate_template(s.task, spec, lu), b = quadrangulate_template(s.task, spec, cholesky);
  EXPECT_EQ(a.quads, b.quads);
  ASSERT_EQ(a.points.size(), b.points.size());
  double far = 0;
  for (std::size_t v = 0; v < a.points.size(); ++v) far = std::max(far, (a.points[v] - b.points[v]).norm());
  EXPECT_LT(far, 0.5 * 0.3);  // within half an output edge
  EXPECT_GT(testing::min_scaled_jacobian(a), 0.3);
  EXPECT_GT(testing::min_scaled_jacobian(b), 0.3);
}

TEST(TemplateQuad, DeterministicForTheSameTask) {
  const IndexedMesh m = make_disc(6, 36, true);
  SharedIds ids;
  const auto s = sample(m, {{vertex_near(m, Vec3(1, 0, 0)), 10}}, ids, 0.3);
  TemplateSpec spec;
  spec.kind = QuadTemplate::kDisc;
  const SubmeshQuads a = quadrangulate_template(s.task, spec), b = quadrangulate_template(s.task, spec);
  EXPECT_EQ(a.quads, b.quads);
  EXPECT_EQ(a.points, b.points);
}

}  // namespace
}  // namespace dcquad
