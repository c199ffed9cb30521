// Wave-based quadrangulation (core/quad/wave_quad.h) and its dispatch in quadrangulate_submesh:
// exact grids on planar patches with a constant field, exact boundary counts, clean refusals with
// the Blossom fallback reported, the validity check, determinism.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/geometry/triangle_bvh.h"
#include "core/mesh/io.h"
#include "core/metrics/quality.h"
#include "core/pipeline/remesh.h"
#include "core/quad/boundary_sampling.h"
#include "core/quad/quadrangulate_submesh.h"
#include "core/quad/wave_quad.h"
#include "core/quad/wave_untangle.h"
#include "test_util.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct SharedIds {
  std::map<std::array<long long, 3>, std::uint32_t> index;
  std::uint32_t operator()(const Vec3& p) {
    const std::array<long long, 3> key{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9)};
    return index.emplace(key, static_cast<std::uint32_t>(index.size())).first->second;
  }
};

std::uint32_t vertex_near(const IndexedMesh& mesh, const Vec3& p) {
  std::uint32_t best = 0;
  for (std::uint32_t v = 0; v < mesh.num_vertices(); ++v)
    if ((mesh.points[v] - p).norm() < (mesh.points[best] - p).norm()) best = v;
  return best;
}

SubmeshTask make_task(const IndexedMesh& surface, const std::vector<CurveStart>& curves, double edge_length,
                      double max_deviation = 0.01) {
  SharedIds ids;
  BoundarySamplingInput input;
  input.surface = surface;
  input.curves = curves;
  input.global_id = [&ids](const Vec3& p) { return ids(p); };
  input.edge_length = edge_length;
  input.max_deviation = max_deviation;
  return sample_task_boundary(input).task;
}

// A triangulated nx-by-ny grid of cells of size (sx, sy), interior vertices jittered (the field
// stays constant on a plane; the extraction must not depend on the input triangulation).
IndexedMesh make_plate(int nx, int ny, double sx, double sy) {
  IndexedMesh m = testing::make_grid(nx, ny, true);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    Vec3& p = m.points[v];
    const bool boundary = p.x() == 0 || p.y() == 0 || p.x() == nx || p.y() == ny;
    if (!boundary) {
      p.x() += 0.2 * std::sin(3.0 * static_cast<double>(v));
      p.y() += 0.2 * std::cos(5.0 * static_cast<double>(v));
    }
    p.x() *= sx;
    p.y() *= sy;
  }
  return m;
}

// Curves starting at the 4 corners of a plate of size (w, h), counter-clockwise from (0, 0).
std::vector<CurveStart> corners(const IndexedMesh& m, double w, double h, std::array<int, 4> gaps) {
  return {{vertex_near(m, Vec3(0, 0, 0)), gaps[0]},
          {vertex_near(m, Vec3(w, 0, 0)), gaps[1]},
          {vertex_near(m, Vec3(w, h, 0)), gaps[2]},
          {vertex_near(m, Vec3(0, h, 0)), gaps[3]}};
}

// Independent of check_submesh_quads: the output boundary is the task's, 2 edges per sample gap.
void expect_exact_boundary(const SubmeshQuads& q, const SubmeshTask& task) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& f : q.quads)
    for (int k = 0; k < 4; ++k) ++directed[{f[k], f[(k + 1) % 4]}];
  std::size_t boundary = 0;
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    if (!directed.count({e.second, e.first})) ++boundary;
  }
  std::map<std::int64_t, std::uint32_t> vertex_of;
  for (std::uint32_t v = 0; v < q.points.size(); ++v)
    if (q.global_id[v] >= 0) vertex_of[q.global_id[v]] = v;
  std::vector<SharedPoint> out;
  for (std::size_t k = 0; k < task.loops[0].size(); ++k) {
    out.push_back(task.loops[0][k].point);
    out.push_back(task.midpoints[0][k]);
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    const auto a = vertex_of.find(out[k].global_id), b = vertex_of.find(out[(k + 1) % out.size()].global_id);
    ASSERT_NE(a, vertex_of.end());
    ASSERT_NE(b, vertex_of.end());
    EXPECT_EQ(q.points[a->second], out[k].position);
    EXPECT_EQ(directed.count({a->second, b->second}), 1u) << "gap edge " << k;
  }
  EXPECT_EQ(boundary, out.size());
}

std::vector<int> valences(const SubmeshQuads& q, std::vector<bool>* on_boundary) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> undirected;
  for (const auto& f : q.quads)
    for (int k = 0; k < 4; ++k) ++undirected[{std::min(f[k], f[(k + 1) % 4]), std::max(f[k], f[(k + 1) % 4])}];
  std::vector<int> valence(q.points.size(), 0);
  on_boundary->assign(q.points.size(), false);
  for (const auto& [e, n] : undirected) {
    ++valence[e.first];
    ++valence[e.second];
    if (n == 1) (*on_boundary)[e.first] = (*on_boundary)[e.second] = true;
  }
  return valence;
}

// What the dispatch must return: a wave result that passes the check, or the Blossom result
// with the refusal reported.
void expect_valid_or_clean_fallback(const SubmeshTask& task, const SubmeshQuads& q) {
  ::testing::Test::RecordProperty("method_" + std::to_string(task.loops[0].size()), q.method_fallback.value_or(q.method));
  if (q.method == "wave") {
    EXPECT_FALSE(q.method_fallback.has_value());
    EXPECT_NO_THROW(check_submesh_quads(task, q, WaveOptions{}.min_scaled_jacobian));
  } else {
    EXPECT_EQ(q.method, "blossom");
    ASSERT_TRUE(q.method_fallback.has_value());
    EXPECT_EQ(q.method_fallback->rfind("wave refused: ", 0), 0u) << *q.method_fallback;
    EXPECT_GT(q.method_fallback->size(), std::string("wave refused: ").size());
    // Only the topology here: the Blossom path keeps its own shape and deviation bounds (on the
    // round cap below, 8 of its boundary quads face against the surface).
  }
  expect_exact_boundary(q, task);
}

TEST(WaveQuad, PlanarSquareWithConstantFieldGivesTheExactRegularGrid) {
  for (int gaps : {2, 3, 5}) {
    const double size = 6;
    const IndexedMesh plate = make_plate(12, 12, size / 12, size / 12);
    const SubmeshTask task = make_task(plate, corners(plate, size, size, {gaps, gaps, gaps, gaps}), size / (2 * gaps));
    const SubmeshQuads q = quadrangulate_wave(task);
    EXPECT_EQ(q.method, "wave");
    const int n = 2 * gaps;  // output edges per side
    ASSERT_EQ(q.quads.size(), static_cast<std::size_t>(n * n));
    ASSERT_EQ(q.points.size(), static_cast<std::size_t>((n + 1) * (n + 1)));
    expect_exact_boundary(q, task);
    EXPECT_NO_THROW(check_submesh_quads(task, q, 0.5));
    std::vector<bool> on_boundary;
    const std::vector<int> valence = valences(q, &on_boundary);
    const double h = size / n;
    for (std::size_t v = 0; v < q.points.size(); ++v) {
      if (on_boundary[v]) continue;
      EXPECT_EQ(valence[v], 4) << "interior vertex " << v;
      EXPECT_LT(q.global_id[v], 0);
      // Exactly on the regular grid of spacing h.
      const Vec3& p = q.points[v];
      EXPECT_NEAR(p.x() / h, std::round(p.x() / h), 1e-6);
      EXPECT_NEAR(p.y() / h, std::round(p.y() / h), 1e-6);
      EXPECT_NEAR(p.z(), 0.0, 1e-12);
    }
    for (const auto& f : q.quads) {
      const Vec3 &a = q.points[f[0]], &b = q.points[f[1]], &c = q.points[f[2]], &d = q.points[f[3]];
      EXPECT_GT(quad_scaled_jacobian(a, b, c, d), 0.999);
      for (const double e : {(b - a).norm(), (c - b).norm(), (d - c).norm(), (a - d).norm()}) EXPECT_NEAR(e, h, 1e-6 * h);
    }
  }
}

TEST(WaveQuad, RectangleWithEqualOppositeCountsIsAnExactGrid) {
  const IndexedMesh plate = make_plate(16, 6, 0.5, 0.5);  // 8 x 3
  const SubmeshTask task = make_task(plate, corners(plate, 8, 3, {4, 2, 4, 2}), 1.0);
  const SubmeshQuads q = quadrangulate_wave(task);
  EXPECT_EQ(q.quads.size(), 8u * 4u);
  expect_exact_boundary(q, task);
  std::vector<bool> on_boundary;
  const std::vector<int> valence = valences(q, &on_boundary);
  for (std::size_t v = 0; v < q.points.size(); ++v) {
    if (!on_boundary[v]) {
      EXPECT_EQ(valence[v], 4);
    }
  }
  // Quads are 1 x 0.75 rectangles: the field is constant, the counts differ per direction.
  for (const auto& f : q.quads) EXPECT_GT(quad_scaled_jacobian(q.points[f[0]], q.points[f[1]], q.points[f[2]], q.points[f[3]]), 0.999);
}

// An L-shaped plate: [0, 8]^2 without (4, 8]^2, cells of 0.5, vertices off its boundary jittered.
IndexedMesh make_l_plate() {
  const int n = 16;
  auto removed = [](int i, int j) { return i >= 8 && j >= 8; };  // cell (i, j) in the cut quadrant
  std::vector<int> id((n + 1) * (n + 1), -1);
  IndexedMesh m;
  auto vertex = [&](int i, int j) {
    int& v = id[j * (n + 1) + i];
    if (v < 0) {
      v = static_cast<int>(m.points.size());
      const bool boundary = i == 0 || j == 0 || i == n || j == n || (i == 8 && j >= 8) || (j == 8 && i >= 8);
      const double k = static_cast<double>(v);
      m.points.emplace_back(0.5 * i + (boundary ? 0.0 : 0.1 * std::sin(3 * k)), 0.5 * j + (boundary ? 0.0 : 0.1 * std::cos(5 * k)), 0);
    }
    return static_cast<std::uint32_t>(v);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (!removed(i, j)) {
        m.add_face({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
        m.add_face({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
      }
  return m;
}

TEST(WaveQuad, LShapedPlateWithSixCornersIsAnExactGrid) {
  // Six sides (a shape no template covers): 8, 4, 4, 4, 4, 8 long, one output edge per unit.
  const IndexedMesh plate = make_l_plate();
  std::vector<CurveStart> curves;
  const std::array<Vec3, 6> corner{Vec3(0, 0, 0), Vec3(8, 0, 0), Vec3(8, 4, 0), Vec3(4, 4, 0), Vec3(4, 8, 0), Vec3(0, 8, 0)};
  const std::array<int, 6> gaps{4, 2, 2, 2, 2, 4};
  for (int k = 0; k < 6; ++k) curves.push_back({vertex_near(plate, corner[static_cast<std::size_t>(k)]), gaps[static_cast<std::size_t>(k)]});
  const SubmeshTask task = make_task(plate, curves, 1.0);
  const SubmeshQuads q = quadrangulate_wave(task);
  EXPECT_EQ(q.quads.size(), static_cast<std::size_t>(8 * 8 - 4 * 4));
  expect_exact_boundary(q, task);
  std::vector<bool> on_boundary;
  const std::vector<int> valence = valences(q, &on_boundary);
  for (std::size_t v = 0; v < q.points.size(); ++v) {
    if (on_boundary[v]) continue;
    EXPECT_EQ(valence[v], 4);
    EXPECT_NEAR(q.points[v].x(), std::round(q.points[v].x()), 1e-6);
    EXPECT_NEAR(q.points[v].y(), std::round(q.points[v].y()), 1e-6);
  }
}

TEST(WaveQuad, DispatchTakesTheWaveAndReportsIt) {
  const IndexedMesh plate = make_plate(12, 12, 0.5, 0.5);
  const SubmeshTask task = make_task(plate, corners(plate, 6, 6, {3, 3, 3, 3}), 1.0);
  SubmeshQuadOptions options;
  EXPECT_EQ(options.unmatched, UnmatchedMethod::kBlossom);  // the default until wave wins
  const SubmeshQuads blossom = quadrangulate_submesh(task, options);
  EXPECT_EQ(blossom.method, "blossom");
  EXPECT_FALSE(blossom.method_fallback.has_value());
  options.unmatched = UnmatchedMethod::kWave;
  const SubmeshQuads wave = quadrangulate_submesh(task, options);
  EXPECT_EQ(wave.method, "wave");
  EXPECT_FALSE(wave.method_fallback.has_value());
  expect_valid_or_clean_fallback(task, wave);
  options.quad_dominant = true;  // one edge per gap: the wave path is not tried, and it says so
  const SubmeshQuads dominant = quadrangulate_submesh(task, options);
  EXPECT_EQ(dominant.method, "blossom");
  ASSERT_TRUE(dominant.method_fallback.has_value());
  EXPECT_NE(dominant.method_fallback->find("quad-dominant"), std::string::npos);
}

TEST(WaveQuad, RectangleWithUnequalOppositeCountsIsValidOrFallsBackCleanly) {
  const IndexedMesh plate = make_plate(16, 8, 0.5, 0.5);  // 8 x 4
  for (const std::array<int, 4> gaps : {std::array<int, 4>{4, 2, 3, 2}, std::array<int, 4>{5, 2, 4, 3}}) {
    const SubmeshTask task = make_task(plate, corners(plate, 8, 4, gaps), 1.0);
    SubmeshQuadOptions options;
    options.unmatched = UnmatchedMethod::kWave;
    const SubmeshQuads q = quadrangulate_submesh(task, options);
    expect_valid_or_clean_fallback(task, q);
    if (q.method != "wave") {
      // The refusal itself: a typed error that names the reason.
      try {
        (void)quadrangulate_wave(task);
        ADD_FAILURE() << "quadrangulate_wave did not refuse, yet the dispatch fell back";
      } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_EQ("wave refused: " + what.substr(what.rfind("wave: ", 0) == 0 ? 6 : 0), *q.method_fallback);
      }
    }
  }
}

// A square patch of a sphere of radius 2 (x, y in [-1, 1]) and a round cap (one curve).
IndexedMesh make_sphere_square(int n) {
  IndexedMesh m = make_plate(n, n, 2.0 / n, 2.0 / n);
  for (auto& p : m.points) {
    p.x() -= 1;
    p.y() -= 1;
    p.z() = std::sqrt(4.0 - p.x() * p.x() - p.y() * p.y());
  }
  return m;
}

IndexedMesh make_cap(int rings, int segments) {
  IndexedMesh m;
  m.points.emplace_back(0, 0, 2);
  for (int r = 1; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * kPi * (s + 0.5 * (r % 2)) / segments, rho = static_cast<double>(r) / rings;
      m.points.emplace_back(rho * std::cos(a), rho * std::sin(a), std::sqrt(4.0 - rho * rho));
    }
  auto id = [&](int r, int s) { return r == 0 ? 0u : static_cast<std::uint32_t>(1 + (r - 1) * segments + (s % segments)); };
  for (int s = 0; s < segments; ++s) m.add_face({0, id(1, s), id(1, s + 1)});
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      if (r % 2 == 1) {
        m.add_face({id(r, s), id(r + 1, s + 1), id(r, s + 1)});
        m.add_face({id(r, s), id(r + 1, s), id(r + 1, s + 1)});
      } else {
        m.add_face({id(r, s), id(r + 1, s), id(r, s + 1)});
        m.add_face({id(r, s + 1), id(r + 1, s), id(r + 1, s + 1)});
      }
    }
  return m;
}

TEST(WaveQuad, CurvedSpherePatchesAreValidOrFallBackCleanly) {
  SubmeshQuadOptions options;
  options.unmatched = UnmatchedMethod::kWave;
  {
    const IndexedMesh patch = make_sphere_square(16);
    std::vector<CurveStart> curves;
    for (const Vec3& c : {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0)})
      curves.push_back({vertex_near(patch, Vec3(c.x(), c.y(), std::sqrt(2.0))), 3});
    const SubmeshTask task = make_task(patch, curves, 0.4, 0.02);
    const SubmeshQuads q = quadrangulate_submesh(task, options);
    expect_valid_or_clean_fallback(task, q);
    if (q.method == "wave") {  // interior vertices on the surface (the sphere, up to the triangles' sag)
      for (std::size_t v = 0; v < q.points.size(); ++v) EXPECT_NEAR(q.points[v].norm(), 2.0, 0.02);
      EXPECT_EQ(q.quads.size(), 36u);
    }
  }
  {
    const IndexedMesh cap = make_cap(8, 48);
    const SubmeshTask task = make_task(cap, {{vertex_near(cap, Vec3(1, 0, std::sqrt(3.0))), 8}}, 2 * kPi / 16, 0.02);
    const SubmeshQuads q = quadrangulate_submesh(task, options);
    expect_valid_or_clean_fallback(task, q);
  }
}

TEST(WaveQuad, ACubeSplitIntoItsFacesStitchesThroughTheWaveWithoutTJunctions) {
  // Templates off, so every face of the cube is an unmatched 4-sided submesh for the wave path;
  // the merge refuses any non-conforming interface, and every curve must carry kappa edges.
  RemeshOptions options;
  options.templates = TemplateMode::kOff;
  options.quad.unmatched = UnmatchedMethod::kWave;
  options.threads = 1;
  options.compute_quality = false;
  const RemeshResult r = remesh(testing::make_cube(8, true), options);
  ASSERT_GE(r.report.submeshes.size(), 6u);
  std::size_t wave = 0;
  for (const auto& s : r.report.submeshes) wave += s.method == "wave";
  EXPECT_EQ(wave, r.report.submeshes.size()) << "every face of the cube is a combable 4-sided disc";
  for (const auto& c : r.report.curves) EXPECT_EQ(c.output_edges, c.kappa) << "curve " << c.id;
  const QualityReport quality = compute_quality(r.mesh);
  EXPECT_EQ(quality.quads, quality.faces);
  EXPECT_EQ(quality.boundary_edges, 0u);
  EXPECT_EQ(quality.non_manifold_edges, 0u);
  EXPECT_EQ(quality.euler_characteristic, 2);
  // A cube's quad mesh needs exactly its 8 corners as singularities (valence 3).
  EXPECT_EQ(quality.singularities, 8u);
  EXPECT_EQ(quality.valence_histogram[3], 8u);
}

TEST(WaveQuad, ASphereSplitIntoDiscsStitchesWhateverEachDiscTook) {
  // Smooth discs whose fields need singularities: the wave refuses them and the Blossom path
  // takes over; the pieces still stitch into one closed all-quad mesh.
  RemeshOptions options;
  options.quad.unmatched = UnmatchedMethod::kWave;
  options.threads = 1;
  options.compute_quality = false;
  const RemeshResult r = remesh(testing::make_icosphere(3), options);
  ASSERT_GE(r.report.submeshes.size(), 2u);
  int wave = 0;
  for (const auto& s : r.report.submeshes) {
    EXPECT_TRUE(s.method == "wave" || s.method == "blossom" || s.method.rfind("template-", 0) == 0) << s.method;
    wave += s.method == "wave";
  }
  RecordProperty("wave_submeshes", wave);
  RecordProperty("submeshes", static_cast<int>(r.report.submeshes.size()));
  for (const auto& c : r.report.curves) EXPECT_EQ(c.output_edges, c.kappa) << "curve " << c.id;
  const QualityReport quality = compute_quality(r.mesh);
  EXPECT_EQ(quality.quads, quality.faces);
  EXPECT_EQ(quality.boundary_edges, 0u);
  EXPECT_EQ(quality.non_manifold_edges, 0u);
  EXPECT_EQ(quality.euler_characteristic, 2);
}

// The wave stage runs in the pipeline's parallel loop over submeshes: its output must not depend
// on the thread count (the cube with templates off: its six faces all take the wave).
TEST(WaveQuad, ThePipelineWithTheWaveDoesNotDependOnTheThreadCount) {
  {
    const IndexedMesh input = testing::make_cube(8, true);
    RemeshOptions options;
    options.templates = TemplateMode::kOff;
    options.quad.unmatched = UnmatchedMethod::kWave;
    options.compute_quality = false;
    options.threads = 1;
    const RemeshResult one = remesh(input, options);
    options.threads = 2;
    const RemeshResult two = remesh(input, options);
    EXPECT_EQ(one.mesh.points, two.mesh.points);
    ASSERT_EQ(one.mesh.num_faces(), two.mesh.num_faces());
    for (std::size_t f = 0; f < one.mesh.num_faces(); ++f)
      ASSERT_TRUE(std::equal(one.mesh.face_begin(f), one.mesh.face_begin(f) + one.mesh.face_degree(f),
                             two.mesh.face_begin(f), two.mesh.face_begin(f) + two.mesh.face_degree(f)))
          << "face " << f;
    ASSERT_EQ(one.report.submeshes.size(), two.report.submeshes.size());
    std::size_t wave = 0;
    for (const auto& sub : one.report.submeshes) wave += sub.method == "wave";
    EXPECT_EQ(wave, one.report.submeshes.size()) << "the test is about the wave stage";
    for (std::size_t s = 0; s < one.report.submeshes.size(); ++s) {
      EXPECT_EQ(one.report.submeshes[s].method, two.report.submeshes[s].method) << "submesh " << s;
      EXPECT_EQ(one.report.submeshes[s].placement, two.report.submeshes[s].placement) << "submesh " << s;
    }
  }
}

TEST(WaveQuad, TheWaveIsDeterministic) {
  const IndexedMesh patch = make_sphere_square(12);
  std::vector<CurveStart> curves;
  for (const Vec3& c : {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0)})
    curves.push_back({vertex_near(patch, Vec3(c.x(), c.y(), std::sqrt(2.0))), 2});
  const SubmeshTask task = make_task(patch, curves, 0.5, 0.05);
  SubmeshQuadOptions options;
  options.unmatched = UnmatchedMethod::kWave;
  const SubmeshQuads a = quadrangulate_submesh(task, options), b = quadrangulate_submesh(task, options);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.method_fallback, b.method_fallback);
  EXPECT_EQ(a.quads, b.quads);
  EXPECT_EQ(a.global_id, b.global_id);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t v = 0; v < a.points.size(); ++v) EXPECT_EQ(a.points[v], b.points[v]);
}

TEST(WaveQuad, TheValidityCheckNamesEachProblem) {
  const IndexedMesh plate = make_plate(8, 8, 0.5, 0.5);
  const SubmeshTask task = make_task(plate, corners(plate, 4, 4, {2, 2, 2, 2}), 1.0);
  const SubmeshQuads good = quadrangulate_wave(task);
  ASSERT_NO_THROW(check_submesh_quads(task, good));
  auto message = [&](const SubmeshQuads& q) -> std::string {
    try {
      check_submesh_quads(task, q);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInternal);
      return e.what();
    }
    return "";
  };
  SubmeshQuads q = good;
  q.triangles.push_back({0, 1, 2});
  EXPECT_NE(message(q).find("not quads"), std::string::npos);
  q = good;  // an inner quad removed: a hole, i.e. open edges inside
  std::vector<bool> on_boundary;
  valences(q, &on_boundary);
  for (std::size_t i = 0; i < q.quads.size(); ++i) {
    bool inner = true;
    for (auto v : q.quads[i]) inner = inner && !on_boundary[v];
    if (inner) {
      q.quads.erase(q.quads.begin() + static_cast<long>(i));
      break;
    }
  }
  ASSERT_LT(q.quads.size(), good.quads.size());
  EXPECT_NE(message(q).find("boundary edges"), std::string::npos) << message(q);
  q = good;  // a quad turned over
  std::swap(q.quads[0][1], q.quads[0][3]);
  EXPECT_NE(message(q), "");
  q = good;  // a boundary point moved
  for (std::size_t v = 0; v < q.points.size(); ++v)
    if (q.global_id[v] >= 0) {
      q.points[v].x() += 1e-3;
      break;
    }
  EXPECT_NE(message(q).find("moved off"), std::string::npos);
  q = good;  // an inner point lifted off the surface
  for (std::size_t v = 0; v < q.points.size(); ++v)
    if (q.global_id[v] < 0) {
      q.points[v].z() += 0.5;
      break;
    }
  EXPECT_NE(message(q).find("deviates"), std::string::npos) << message(q);
  q = good;  // wrong counts: a task whose loop lost a sample gap does not match
  SubmeshTask fewer = task;
  fewer.loops[0].pop_back();
  fewer.midpoints[0].pop_back();
  EXPECT_THROW(check_submesh_quads(fewer, q), Error);
}


// ---- the pattern layout (core/quad/wave_pattern.h): discs that need interior singularities ----

// A planar regular c-gon of circumradius r, each of its c fan sectors split into n x n triangles
// (interior vertices shared by position).
IndexedMesh make_polygon_disc(int c, int n, double r) {
  IndexedMesh m;
  std::map<std::array<long long, 2>, std::uint32_t> id;
  auto vertex = [&](const Vec3& p) {
    const std::array<long long, 2> key{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9)};
    const auto [it, added] = id.emplace(key, static_cast<std::uint32_t>(m.points.size()));
    if (added) m.points.push_back(p);
    return it->second;
  };
  for (int i = 0; i < c; ++i) {
    const double a0 = 2 * kPi * i / c, a1 = 2 * kPi * (i + 1) / c;
    const Vec3 p0(r * std::cos(a0), r * std::sin(a0), 0), p1(r * std::cos(a1), r * std::sin(a1), 0);
    auto at = [&](int a, int b) { return vertex((static_cast<double>(a) / n) * p0 + (static_cast<double>(b) / n) * p1); };
    for (int a = 0; a < n; ++a)
      for (int b = 0; a + b < n; ++b) {
        m.add_face({at(a, b), at(a + 1, b), at(a, b + 1)});
        if (a + b + 1 < n) m.add_face({at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)});
      }
  }
  return m;
}

// The c-gon's task: one curve per side starting at its corners, `gaps` sample gaps each.
SubmeshTask polygon_task(const IndexedMesh& disc, int c, double r, int gaps) {
  std::vector<CurveStart> curves;
  for (int i = 0; i < c; ++i)
    curves.push_back({vertex_near(disc, Vec3(r * std::cos(2 * kPi * i / c), r * std::sin(2 * kPi * i / c), 0)), gaps});
  const double side = 2 * r * std::sin(kPi / c);
  return make_task(disc, curves, side / (2 * gaps), 0.01);
}

// Interior vertices by valence.
std::map<int, int> interior_valences(const SubmeshQuads& q) {
  std::vector<bool> on_boundary;
  const std::vector<int> valence = valences(q, &on_boundary);
  std::map<int, int> count;
  for (std::size_t v = 0; v < q.points.size(); ++v)
    if (!on_boundary[v]) ++count[valence[v]];
  return count;
}

TEST(WavePattern, APentagonGetsOneValenceFiveSingularity) {
  // Five corners: one chart cannot turn 5 quarter turns; the star-5 pattern has exactly one
  // interior singularity, of valence 5, at its centre.
  const IndexedMesh disc = make_polygon_disc(5, 8, 2.0);
  const SubmeshTask task = polygon_task(disc, 5, 2.0, 3);
  WaveOptions refuse;
  refuse.singular = WaveSingular::kRefuse;
  EXPECT_THROW(quadrangulate_wave(task, refuse), Error);  // the single chart alone refuses
  const SubmeshQuads q = quadrangulate_wave(task);
  EXPECT_EQ(q.method, "wave");
  EXPECT_EQ(q.placement, "pattern:star-5");
  EXPECT_NO_THROW(check_submesh_quads(task, q, WaveOptions{}.min_scaled_jacobian));
  expect_exact_boundary(q, task);
  const std::map<int, int> irregular = [&] {
    std::map<int, int> m = interior_valences(q);
    m.erase(4);
    return m;
  }();
  EXPECT_EQ(irregular, (std::map<int, int>{{5, 1}}));
  // Every boundary point is one of the task's (global id), every interior one lies on the plane.
  for (std::size_t v = 0; v < q.points.size(); ++v)
    if (q.global_id[v] < 0) {
      EXPECT_NEAR(q.points[v].z(), 0.0, 1e-12);
    }
}

TEST(WavePattern, ATriangleGetsOneValenceThreeSingularity) {
  const IndexedMesh disc = make_polygon_disc(3, 10, 2.0);
  const SubmeshTask task = polygon_task(disc, 3, 2.0, 3);
  const SubmeshQuads q = quadrangulate_wave(task);
  EXPECT_EQ(q.method, "wave");
  EXPECT_EQ(q.placement, "pattern:star-3");
  EXPECT_NO_THROW(check_submesh_quads(task, q, WaveOptions{}.min_scaled_jacobian));
  expect_exact_boundary(q, task);
  std::map<int, int> irregular = interior_valences(q);
  irregular.erase(4);
  EXPECT_EQ(irregular, (std::map<int, int>{{3, 1}}));
  // Each side has 6 output edges = s + s: three 3 x 3 patches around the centre.
  EXPECT_EQ(q.quads.size(), 3u * 3u * 3u);
}

TEST(WavePattern, ARoundDiscGetsTheRingWithFourValenceThreeSingularities) {
  // A 24-gon is round at the output scale (turns of 15 degrees): no corner, the ring pattern.
  const IndexedMesh disc = make_polygon_disc(24, 3, 2.0);
  std::vector<CurveStart> curves;
  for (int i = 0; i < 24; i += 6)
    curves.push_back({vertex_near(disc, Vec3(2 * std::cos(2 * kPi * i / 24), 2 * std::sin(2 * kPi * i / 24), 0)), 4});
  const SubmeshTask task = make_task(disc, curves, 2 * kPi * 2 / 32, 0.01);
  const SubmeshQuads q = quadrangulate_wave(task);
  EXPECT_EQ(q.method, "wave");
  EXPECT_EQ(q.placement, "pattern:ring");
  EXPECT_NO_THROW(check_submesh_quads(task, q, WaveOptions{}.min_scaled_jacobian));
  expect_exact_boundary(q, task);
  std::map<int, int> irregular = interior_valences(q);
  irregular.erase(4);
  EXPECT_EQ(irregular, (std::map<int, int>{{3, 4}}));
}

TEST(WavePattern, RectangleWithUnequalOppositeCountsGetsAValidPattern) {
  // 4 corners with 5 / 3 gaps on opposite sides: no grid fits, a pattern with singularities does.
  const IndexedMesh plate = make_plate(16, 8, 0.5, 0.5);  // 8 x 4
  const SubmeshTask task = make_task(plate, corners(plate, 8, 4, {5, 2, 3, 2}), 1.0);
  const SubmeshQuads q = quadrangulate_wave(task);
  EXPECT_EQ(q.method, "wave");
  EXPECT_EQ(q.placement.rfind("pattern:", 0), 0u) << q.placement;
  EXPECT_NO_THROW(check_submesh_quads(task, q, WaveOptions{}.min_scaled_jacobian));
  expect_exact_boundary(q, task);
}

TEST(WavePattern, ZigZagRefusalsOnTheBunnyGetAValidPattern) {
  // The former refusal: on the bunny's unmatched submeshes (segmented along triangle edges, so
  // their output boundaries zig-zag at the output edge's scale), the former pattern options (the
  // polygon's own turn for corners, no padding) put a quad at scaled Jacobian <= 0.05 in every
  // candidate. With corners from the smoothed loop's turn and the padded stars, some are valid now:
  // each such result has exactly the task's boundary (2 output edges per sample gap, the task's
  // points), passes every check, and has its pattern's singularities (one of valence c for a
  // star-c, none for c = 4; four of valence 3 for the ring).
  if (!testing::mesh_exists("bunny.off")) GTEST_SKIP() << "bunny.off not available";
  RemeshOptions options;
  options.threads = 1;
  options.compute_quality = false;
  std::mutex mutex;
  std::vector<SubmeshTask> tasks;
  options.submesh_executor = [&](const SubmeshTask& task, const SubmeshQuadOptions& quad) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      tasks.push_back(task);
    }
    return quadrangulate_submesh(task, quad);
  };
  (void)remesh(read_mesh(testing::mesh_path("bunny.off")), options);
  ASSERT_FALSE(tasks.empty());
  WaveOptions former;
  former.pattern.padding = PatternPadding::kOff;
  former.pattern.corner_window = 1;
  std::size_t rescued = 0;
  for (const SubmeshTask& task : tasks) {
    if (task.loops.size() != 1) continue;
    bool former_refused = false;
    try {
      (void)quadrangulate_wave(task, former);
    } catch (const Error&) {
      former_refused = true;
    }
    if (!former_refused) continue;
    SubmeshQuads q;
    try {
      q = quadrangulate_wave(task);
    } catch (const Error&) {
      continue;  // still refused: Blossom takes it (the bench counts these)
    }
    ++rescued;
    EXPECT_NO_THROW(check_submesh_quads(task, q, WaveOptions{}.min_scaled_jacobian)) << "task " << task.id;
    expect_exact_boundary(q, task);
    std::map<int, int> expected;
    const std::size_t dash = q.placement.find_last_of('-');
    if (q.placement.rfind("pattern:spike-padded-", 0) == 0 || q.placement == "pattern:padded-ring") {
      // The row's spikes and reflex vertices add a few valence 3 / 5 vertices next to it: the
      // pattern's own singularities and those, far fewer than Blossom's.
      std::map<int, int> irregular = interior_valences(q);
      irregular.erase(4);
      int count = 0;
      for (const auto& [valence, n] : irregular) count += n;
      EXPECT_LE(count, 16) << "task " << task.id << " " << q.placement;
      continue;
    }
    if (q.placement == "pattern:ring") {
      expected[3] = 4;
    } else {
      ASSERT_NE(dash, std::string::npos) << q.placement;
      const int c = std::stoi(q.placement.substr(dash + 1));
      if (c != 4) expected[c] = 1;
    }
    std::map<int, int> irregular = interior_valences(q);
    irregular.erase(4);
    EXPECT_EQ(irregular, expected) << "task " << task.id << " " << q.placement;
  }
  EXPECT_GE(rescued, 1u) << "no former zig-zag refusal is taken now";
}

// A planar square [-r, r]^2 with a notch of opening `gap` from the right side's midpoint to the
// centre: a polar grid (rings x segments over the angles gap / 2 .. 2 pi - gap / 2, a fan at the
// centre) pushed out onto the square. The centre is a reflex boundary vertex of interior angle
// 2 pi - gap; the square's corners and the notch's mouth are near right angles (6 convex corners).
// \pre the square's corners at 45, 135, 225, 315 degrees are grid angles.
IndexedMesh make_notched_square(int rings, int segments, double r, double gap) {
  IndexedMesh m;
  m.points.push_back(Vec3::Zero());
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      const double a = 0.5 * gap + (2 * kPi - gap) * j / segments;
      const double rho = r * i / rings / std::max(std::abs(std::cos(a)), std::abs(std::sin(a)));
      m.points.emplace_back(rho * std::cos(a), rho * std::sin(a), 0);
    }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i == 0 ? 0 : 1 + (i - 1) * (segments + 1) + j); };
  for (int j = 0; j < segments; ++j) m.add_face({at(0, 0), at(1, j), at(1, j + 1)});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.add_face({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

TEST(WavePattern, AReflexNotchGetsThreeQuadsAtItsTipInTheSpikePaddedStar) {
  // The tip of a 6 degree notch has an interior angle of 354 degrees: two quads there get about
  // 177 degrees each (a scaled Jacobian near 0.05 at best). The spike-padded star gives it three
  // quads of the padding row (a concave corner), the square's and the notch mouth's corners one.
  const double gap = 6 * kPi / 180, r = 2;
  const IndexedMesh disc = make_notched_square(12, 118, r, gap);
  std::vector<CurveStart> curves{{0, 3}};
  for (const auto& [deg, gaps] : std::vector<std::pair<double, int>>{{3, 3}, {45, 6}, {135, 6}, {225, 6}, {315, 3}, {357, 3}}) {
    const double a = deg * kPi / 180, rho = r / std::max(std::abs(std::cos(a)), std::abs(std::sin(a)));
    curves.push_back({vertex_near(disc, Vec3(rho * std::cos(a), rho * std::sin(a), 0)), gaps});
  }
  const SubmeshTask task = make_task(disc, curves, r / 6, 0.01);
  WavePatternOptions only;
  only.only = "pattern:spike-padded-star";
  const SubmeshQuads q = quadrangulate_wave_pattern(task, only);
  EXPECT_EQ(q.placement.rfind("pattern:spike-padded-star-", 0), 0u) << q.placement;
  EXPECT_NO_THROW(check_submesh_quads(task, q, WaveOptions{}.min_scaled_jacobian));
  expect_exact_boundary(q, task);
  std::vector<bool> on_boundary;
  const std::vector<int> valence = valences(q, &on_boundary);
  std::size_t tip = q.points.size();
  for (std::size_t v = 0; v < q.points.size(); ++v)
    if (q.global_id[v] >= 0 && q.points[v].norm() < 1e-12) tip = v;
  ASSERT_LT(tip, q.points.size());
  EXPECT_EQ(valence[tip], 4);  // 3 quads: 2 boundary edges and 2 inner edges
  // Without the spike / reflex kinds the padded star has the tip in 2 quads.
  only.only = "pattern:padded-star";
  only.spike_angle_deg = 0;
  only.reflex_angle_deg = 360;
  try {
    const SubmeshQuads plain = quadrangulate_wave_pattern(task, only);
    const std::vector<int> plain_valence = valences(plain, &on_boundary);
    for (std::size_t v = 0; v < plain.points.size(); ++v)
      if (plain.global_id[v] >= 0 && plain.points[v].norm() < 1e-12) {
        EXPECT_EQ(plain_valence[v], 3);
      }
  } catch (const Error&) {
    // the plain padded star may be refused here: that is the point of the reflex kind
  }
  // The default options take the notch with a valid mesh, whichever candidate wins.
  const SubmeshQuads best = quadrangulate_wave(task);
  EXPECT_EQ(best.method, "wave");
  EXPECT_NO_THROW(check_submesh_quads(task, best, WaveOptions{}.min_scaled_jacobian));
}

TEST(WavePattern, ThePatternIsDeterministic) {
  const IndexedMesh disc = make_polygon_disc(5, 8, 2.0);
  const SubmeshTask task = polygon_task(disc, 5, 2.0, 3);
  const SubmeshQuads a = quadrangulate_wave_pattern(task), b = quadrangulate_wave_pattern(task);
  EXPECT_EQ(a.placement, b.placement);
  EXPECT_EQ(a.quads, b.quads);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t v = 0; v < a.points.size(); ++v) EXPECT_EQ(a.points[v], b.points[v]);
}

TEST(WavePattern, OptionsOutOfRangeAreInvalidInput) {
  const IndexedMesh disc = make_polygon_disc(5, 4, 2.0);
  const SubmeshTask task = polygon_task(disc, 5, 2.0, 2);
  WavePatternOptions bad;
  bad.max_star_corners = 2;
  try {
    (void)quadrangulate_wave_pattern(task, bad);
    ADD_FAILURE() << "accepted max_star_corners = 2";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  }
  for (int which = 0; which < 5; ++which) {
    WavePatternOptions o;
    if (which == 0) o.spike_angle_deg = -1;
    if (which == 1) o.reflex_angle_deg = 170;
    if (which == 2) o.reflex_angle_deg = 361;
    if (which == 3) o.retry_smoothing = -1;
    if (which == 4) o.untangle_sweeps = -1;
    try {
      (void)quadrangulate_wave_pattern(task, o);
      ADD_FAILURE() << "accepted bad padding / retry / untangle option " << which;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput) << which;
    }
  }
}

// ---- the global untangling (core/quad/wave_untangle.h) -----------------------------------------

// An n x n grid of quads over the surface's square [0, n]^2 (boundary points with ids, interior
// ones -1), its interior points jittered by `jitter` cells (deterministically), each point the
// closest on the surface to (x, y, height(x, y)).
SubmeshQuads jittered_quads(int n, double jitter, const TriangleBVH& surface, double (*height)(double, double)) {
  SubmeshQuads q;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && j > 0 && i < n && j < n;
      const double v = static_cast<double>(j * (n + 1) + i);
      Vec3 p(i + (inner ? jitter * std::sin(7.3 * v) : 0.0), j + (inner ? jitter * std::cos(4.1 * v) : 0.0), 0);
      p.z() = height(p.x(), p.y());
      q.points.push_back(surface.closest_point(p).point);
      q.global_id.push_back(inner ? -1 : static_cast<std::int64_t>(q.points.size()));
    }
  auto id = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) q.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return q;
}

double min_scaled_jacobian(const SubmeshQuads& q) {
  double m = 1;
  for (const auto& f : q.quads) m = std::min(m, quad_scaled_jacobian(q.points[f[0]], q.points[f[1]], q.points[f[2]], q.points[f[3]]));
  return m;
}

TEST(WaveUntangle, UnfoldsAJitteredGridOnAPlane) {
  // Interior points jittered by up to 0.9 cells: many folded corners. The untangling leaves the
  // boundary where it is and every point on the plane, and the grid near-regular.
  const int n = 8;
  const IndexedMesh plate = make_plate(16, 16, 0.5, 0.5);  // [0, 8]^2
  const TriangleBVH bvh(plate);
  SubmeshQuads q = jittered_quads(n, 0.9, bvh, [](double, double) { return 0.0; });
  const SubmeshQuads before = q;
  ASSERT_LT(min_scaled_jacobian(q), 0.0);
  const WaveUntangleResult r = untangle_wave_quads(q, plate, bvh);
  EXPECT_GT(r.folded_before, 0u);
  EXPECT_EQ(r.folded_after, 0u);
  EXPECT_LT(r.energy_after, r.energy_before);
  EXPECT_GT(r.moves, 0u);
  EXPECT_GT(min_scaled_jacobian(q), 0.8);
  for (std::size_t v = 0; v < q.points.size(); ++v) {
    if (q.global_id[v] >= 0) {
      EXPECT_EQ(q.points[v], before.points[v]) << v;
    }
    EXPECT_NEAR(q.points[v].z(), 0.0, 1e-12) << v;
  }
  EXPECT_EQ(q.quads, before.quads);
}

TEST(WaveUntangle, KeepsThePointsOnACurvedSurfaceAndIsDeterministic) {
  // A bumpy height field: every moved point is on the surface (closest point at distance 0), no
  // corner is folded against the surface's normal, and a second run gives the same points.
  double (*height)(double, double) = [](double x, double y) { return 0.6 * std::sin(0.8 * x) * std::cos(0.6 * y); };
  IndexedMesh bumpy = make_plate(24, 24, 1.0 / 3, 1.0 / 3);  // [0, 8]^2
  for (Vec3& p : bumpy.points) p.z() = height(p.x(), p.y());
  const TriangleBVH bvh(bumpy);
  SubmeshQuads a = jittered_quads(8, 0.8, bvh, height), b = a;
  const WaveUntangleResult r = untangle_wave_quads(a, bumpy, bvh);
  EXPECT_GT(r.folded_before, 0u);
  EXPECT_EQ(r.folded_after, 0u);
  EXPECT_GT(min_scaled_jacobian(a), 0.5);
  for (const Vec3& p : a.points) EXPECT_LT(bvh.closest_point(p).squared_distance, 1e-20);
  (void)untangle_wave_quads(b, bumpy, bvh);
  EXPECT_EQ(a.points, b.points);
  // max_sweeps 0 moves nothing; options out of range are invalid input.
  SubmeshQuads c = jittered_quads(8, 0.8, bvh, height);
  const SubmeshQuads c0 = c;
  WaveUntangleOptions none;
  none.max_sweeps = 0;
  EXPECT_EQ(untangle_wave_quads(c, bumpy, bvh, none).moves, 0u);
  EXPECT_EQ(c.points, c0.points);
  for (int which = 0; which < 3; ++which) {
    WaveUntangleOptions bad;
    if (which == 0) bad.max_sweeps = -1;
    if (which == 1) bad.newton_steps = 0;
    if (which == 2) bad.epsilon = 0;
    try {
      (void)untangle_wave_quads(c, bumpy, bvh, bad);
      ADD_FAILURE() << "accepted bad option " << which;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput) << which;
    }
  }
}

// A comb: a base of b x (fingers * w + (fingers - 1) * s) output edges with `fingers` fingers of
// w x d output edges, slots s wide between them; k x k cells of 2 triangles per output edge,
// z = bump sin(0.7 x) sin(0.5 y). The slots' bottoms are reflex corners of 270 degrees.
struct Comb {
  IndexedMesh surface;
  std::vector<std::array<int, 2>> corners;  // counter-clockwise, in output edges
  int k = 1;
};

Comb make_comb(int fingers, int w, int s, int d, int b, int k, double bump) {
  Comb c;
  c.k = k;
  const int W = fingers * w + (fingers - 1) * s, H = b + d;
  std::map<std::pair<int, int>, std::uint32_t> id;
  auto vertex = [&](int i, int j) {
    const auto [it, added] = id.emplace(std::make_pair(i, j), static_cast<std::uint32_t>(c.surface.points.size()));
    if (added) {
      const double x = static_cast<double>(i) / k, y = static_cast<double>(j) / k;
      c.surface.points.emplace_back(x, y, bump * std::sin(0.7 * x) * std::sin(0.5 * y));
    }
    return it->second;
  };
  for (int j = 0; j < H * k; ++j)
    for (int i = 0; i < W * k; ++i) {
      if (j / k >= b && (i / k) % (w + s) >= w) continue;  // a slot
      if ((i + j) % 2 == 0) {
        c.surface.add_face({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
        c.surface.add_face({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
      } else {
        c.surface.add_face({vertex(i, j), vertex(i + 1, j), vertex(i, j + 1)});
        c.surface.add_face({vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
      }
    }
  c.corners = {{0, 0}, {W, 0}};
  for (int f = fingers - 1; f >= 0; --f) {
    const int x0 = f * (w + s);
    c.corners.push_back({x0 + w, H});
    c.corners.push_back({x0, H});
    if (f > 0) {
      c.corners.push_back({x0, b});
      c.corners.push_back({x0 - s, b});
    }
  }
  return c;
}

TEST(WavePattern, ACombWithDeepSlotsIsTakenAfterTheGlobalUntangle) {
  // The former refusal: the harmonic map onto the convex domain squeezes the comb's fingers, so
  // the lifted pattern crowds its points next to the slots' reflex corners, and the local repair
  // (also after 3 and 9 smoothing sweeps) leaves a folded or degenerate quad in every candidate.
  // The global untangling unfolds the lifted layout on the surface first: a valid pattern.
  const Comb comb = make_comb(3, 2, 2, 6, 2, 2, 0.3);
  std::vector<CurveStart> curves;
  for (std::size_t i = 0; i < comb.corners.size(); ++i) {
    const auto& a = comb.corners[i];
    const auto& e = comb.corners[(i + 1) % comb.corners.size()];
    const int length = std::abs(a[0] - e[0]) + std::abs(a[1] - e[1]);
    curves.push_back({vertex_near(comb.surface, Vec3(a[0], a[1], 0.3 * std::sin(0.7 * a[0]) * std::sin(0.5 * a[1]))), std::max(1, length / 2)});
  }
  const SubmeshTask task = make_task(comb.surface, curves, 1.0, 0.3);
  WavePatternOptions former;
  former.untangle_sweeps = 0;
  EXPECT_THROW(quadrangulate_wave_pattern(task, former), Error);
  const SubmeshQuads q = quadrangulate_wave_pattern(task);
  EXPECT_EQ(q.method, "wave");
  EXPECT_EQ(q.placement.rfind("pattern:", 0), 0u) << q.placement;
  EXPECT_NO_THROW(check_submesh_quads(task, q, WavePatternOptions{}.min_scaled_jacobian));
  expect_exact_boundary(q, task);
  // The dispatch takes it too (the single chart refuses or is valid; either way no fallback).
  const SubmeshQuads w = quadrangulate_wave(task);
  EXPECT_EQ(w.method, "wave");
  EXPECT_NO_THROW(check_submesh_quads(task, w, WaveOptions{}.min_scaled_jacobian));
}

}  // namespace
}  // namespace dcquad
