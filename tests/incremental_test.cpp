// Incremental re-meshing (issue 13): submesh identities, the result cache, fixed counts in the
// stitching, and remesh() with a previous run: same input twice, one feature edited, an option changed.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/mesh/io.h"
#include "core/geometry/triangle_bvh.h"
#include "core/pipeline/patch_remesh.h"
#include "core/pipeline/remesh.h"
#include "core/pipeline/result_cache.h"
#include "core/pipeline/reuse.h"
#include "core/pipeline/submesh_hash.h"
#include "core/mesh/repair.h"
#include "segmentation/incremental_segmentation.h"
#include "core/stitching/stitching.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

// ---- identities ----------------------------------------------------------------------------

// The same triangles with vertices and faces permuted and each triangle's corner list rotated.
IndexedMesh shuffled(const IndexedMesh& m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint32_t> perm(m.num_vertices());
  for (std::uint32_t i = 0; i < perm.size(); ++i) perm[i] = i;
  std::shuffle(perm.begin(), perm.end(), rng);
  IndexedMesh out;
  out.points.resize(m.num_vertices());
  for (std::size_t i = 0; i < perm.size(); ++i) out.points[perm[i]] = m.points[i];
  std::vector<std::size_t> faces(m.num_faces());
  for (std::size_t f = 0; f < faces.size(); ++f) faces[f] = f;
  std::shuffle(faces.begin(), faces.end(), rng);
  for (auto f : faces) {
    const auto* v = m.face_begin(f);
    const int r = static_cast<int>(rng() % 3);
    out.add_face({perm[v[r]], perm[v[(r + 1) % 3]], perm[v[(r + 2) % 3]]});
  }
  return out;
}

constexpr double kTolerance = 1e-6;

TEST(SubmeshHash, DoesNotDependOnVertexOrFaceOrder) {
  const IndexedMesh grid = testing::make_grid(6, 5, true);
  const std::vector<Vec3> nodes = {grid.points[0], grid.points[6], grid.points.back()};
  const std::string h = hash_submesh_geometry(grid, nodes, kTolerance);
  EXPECT_EQ(h.size(), 32u);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::vector<Vec3> other_nodes = {nodes[2], nodes[0], nodes[1]};
    EXPECT_EQ(hash_submesh_geometry(shuffled(grid, seed), other_nodes, kTolerance), h) << "seed " << seed;
  }
}

TEST(SubmeshHash, ChangesWhenAVertexMovesAndNotBelowTheTolerance) {
  const IndexedMesh grid = testing::make_grid(6, 5, true);
  const std::string h = hash_submesh_geometry(grid, {}, kTolerance);
  for (std::size_t v : {std::size_t{0}, std::size_t{17}, grid.num_vertices() - 1}) {
    IndexedMesh moved = grid;
    moved.points[v].z() += 10 * kTolerance;
    EXPECT_NE(hash_submesh_geometry(moved, {}, kTolerance), h) << "vertex " << v;
    IndexedMesh noise = grid;
    noise.points[v].z() += 1e-3 * kTolerance;
    EXPECT_EQ(hash_submesh_geometry(noise, {}, kTolerance), h) << "vertex " << v;
  }
  // A different boundary node (where curves meet) is a different submesh.
  EXPECT_NE(hash_submesh_geometry(grid, {grid.points[3]}, kTolerance), h);
  // Flipping the orientation is a different submesh.
  IndexedMesh flipped;
  flipped.points = grid.points;
  for (std::size_t f = 0; f < grid.num_faces(); ++f) {
    const auto* v = grid.face_begin(f);
    flipped.add_face({v[0], v[2], v[1]});
  }
  EXPECT_NE(hash_submesh_geometry(flipped, {}, kTolerance), h);
}

TEST(SubmeshHash, EveryOptionThatChangesTheResultChangesTheHash) {
  const SubmeshResultOptions base{};
  const std::string h = hash_submesh_options(base);
  EXPECT_EQ(hash_submesh_options(base), h);
  std::vector<SubmeshResultOptions> variants(8, base);
  variants[0].quad.remesh_iterations += 1;
  variants[1].quad.placement = Placement::kLinfFrontal;
  variants[2].quad.linf_k = 0.8;
  variants[3].path = "template-disc";
  variants[4].edge_length = 0.01;
  variants[5].max_deviation = 0.02;
  variants[6].smooth.iterations = 0;
  variants[7].quad.blossom.quality_weight = 10;
  std::set<std::string> seen = {h};
  for (std::size_t i = 0; i < variants.size(); ++i)
    EXPECT_TRUE(seen.insert(hash_submesh_options(variants[i])).second) << "variant " << i;
}

TEST(SubmeshHash, CurveIdentityIsTheSameInBothDirections) {
  const std::vector<Vec3> line = {Vec3(0, 0, 0), Vec3(1, 0.5, 0), Vec3(2, 0, 1)};
  std::vector<Vec3> back(line.rbegin(), line.rend());
  const CurveIdentity a = hash_curve(line, kTolerance), b = hash_curve(back, kTolerance);
  EXPECT_EQ(a.id, b.id);
  EXPECT_NE(a.reversed, b.reversed);
  std::vector<Vec3> moved = line;
  moved[1].y() += 1e-3;
  EXPECT_NE(hash_curve(moved, kTolerance).id, a.id);
  EXPECT_THROW(hash_curve({}, kTolerance), Error);
  EXPECT_THROW(hash_curve(line, 0), Error);
}

// ---- the cache ---------------------------------------------------------------------------------

CacheEntry sample_entry() {
  CacheEntry e;
  e.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(0.5, 0.5, 0.1)};
  e.refs = {{0, 0}, {0, 2}, {-1, 0}, {-1, 0}, {-1, 0}};
  e.quads = {{0, 1, 2, 3}, {0, 4, 2, 1}};
  e.curves = {{"0123456789abcdef0123456789abcdef", 2, {Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(1, 0, 0)}}};
  e.method = "blossom";
  e.placement = "isotropic";
  return e;
}
const std::string kKey = "00112233445566778899aabbccddeeff";

TEST(ResultCache, RoundTripsAnEntryWithItsDigest) {
  const auto dir = testing::make_temp_dir("dcquad", "cache-roundtrip");
  ResultCache cache({dir});
  EXPECT_FALSE(cache.get(kKey));
  const CacheEntry e = sample_entry();
  const auto digest = cache.put(kKey, e);
  ASSERT_TRUE(digest);
  EXPECT_EQ(*digest, cache_entry_digest(kKey, e));
  const auto hit = cache.get(kKey);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->digest, *digest);
  EXPECT_EQ(hit->entry.points, e.points);
  EXPECT_EQ(hit->entry.quads, e.quads);
  ASSERT_EQ(hit->entry.curves.size(), 1u);
  EXPECT_EQ(hit->entry.curves[0].points, e.curves[0].points);
  EXPECT_EQ(hit->entry.refs[1].index, 2);
  EXPECT_EQ(cache.stats().hits, 1u);
  EXPECT_THROW(cache.get("../../etc/passwd"), Error);
  CacheEntry bad = e;
  bad.quads.push_back({0, 1, 2, 99});
  EXPECT_THROW(cache.put(kKey, bad), Error);
  std::filesystem::remove_all(dir);
}

TEST(ResultCache, ADamagedOrForeignEntryIsAMissNeverServed) {
  const auto dir = testing::make_temp_dir("dcquad", "cache-damaged");
  ResultCache cache({dir});
  ASSERT_TRUE(cache.put(kKey, sample_entry()));
  const auto path = dir / (kKey + ".entry");
  const std::string bytes = testing::read_bytes(path);
  ASSERT_FALSE(bytes.empty());
  // Every single flipped byte, and every truncation, is detected.
  for (std::size_t i = 0; i < bytes.size(); i += 7) {
    std::string damaged = bytes;
    damaged[i] = static_cast<char>(damaged[i] ^ 0x5a);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << damaged;
    EXPECT_FALSE(cache.get(kKey)) << "byte " << i;
  }
  for (std::size_t n : {std::size_t{0}, std::size_t{5}, bytes.size() / 2, bytes.size() - 1}) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, n);
    EXPECT_FALSE(cache.get(kKey)) << "truncated to " << n;
  }
  EXPECT_GT(cache.stats().damaged, 0u);
  // An intact entry stored under another key's name is foreign.
  const std::string other = "ffeeddccbbaa99887766554433221100";
  std::ofstream(dir / (other + ".entry"), std::ios::binary) << bytes;
  EXPECT_FALSE(cache.get(other));
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_TRUE(cache.get(kKey));
  std::filesystem::remove_all(dir);
}

TEST(ResultCache, TrimRemovesTheLeastRecentlyUsedFirst) {
  const auto dir = testing::make_temp_dir("dcquad", "cache-lru");
  const std::string keys[3] = {"a0000000000000000000000000000000", "b0000000000000000000000000000000",
                               "c0000000000000000000000000000000"};
  {
    ResultCache cache({dir});
    for (const auto& k : keys) ASSERT_TRUE(cache.put(k, sample_entry()));
  }
  const auto size = std::filesystem::file_size(dir / (keys[0] + ".entry"));
  // Make the order explicit (file times have a coarse resolution): a oldest, then c, then b.
  const auto now = std::filesystem::file_time_type::clock::now();
  std::filesystem::last_write_time(dir / (keys[0] + ".entry"), now - std::chrono::hours(3));
  std::filesystem::last_write_time(dir / (keys[2] + ".entry"), now - std::chrono::hours(2));
  std::filesystem::last_write_time(dir / (keys[1] + ".entry"), now - std::chrono::hours(1));
  ResultCache cache({dir, 2 * size});
  cache.trim();
  EXPECT_FALSE(std::filesystem::exists(dir / (keys[0] + ".entry")));
  EXPECT_TRUE(std::filesystem::exists(dir / (keys[1] + ".entry")));
  EXPECT_TRUE(std::filesystem::exists(dir / (keys[2] + ".entry")));
  EXPECT_EQ(cache.stats().evicted, 1u);
  // Reading c makes it the most recent: b goes next.
  std::filesystem::last_write_time(dir / (keys[2] + ".entry"), now - std::chrono::hours(4));
  ASSERT_TRUE(cache.get(keys[2]));
  ResultCache smaller({dir, size});
  smaller.trim();
  EXPECT_FALSE(std::filesystem::exists(dir / (keys[1] + ".entry")));
  EXPECT_TRUE(std::filesystem::exists(dir / (keys[2] + ".entry")));
  std::filesystem::remove_all(dir);
}

// ---- fixed counts in the stitching -------------------------------------------------------------

// Two quads side by side: curves 0 (shared), 1-3 (left), 4-6 (right).
StitchingInput two_squares() {
  StitchingInput in;
  in.curve_lengths = {1, 1, 1, 1, 1, 1, 1};
  in.curve_closed.assign(7, false);
  in.edge_length = 0.25;
  in.loops = {{{0, 1, 2, 3}}, {{0, 4, 5, 6}}};
  return in;
}

TEST(StitchingFixedKappa, AFixedCountIsKeptAndTheRestStillSolved) {
  StitchingInput in = two_squares();
  const StitchingResult free = solve_stitching(in);
  in.fixed_kappa.assign(7, std::nullopt);
  const int fixed = free.kappa[0] + 6;
  in.fixed_kappa[0] = fixed;
  const StitchingResult r = solve_stitching(in);
  EXPECT_EQ(r.kappa[0], fixed);
  for (std::size_t c = 1; c < 7; ++c) EXPECT_EQ(r.kappa[c] % 2, 0);
  EXPECT_GT(r.objective, free.objective);
}

TEST(StitchingFixedKappa, AnImpossibleFixIsASolverError) {
  StitchingInput in = two_squares();
  in.fixed_kappa.assign(7, std::nullopt);
  in.fixed_kappa[2] = 3;  // odd under every-curve-even
  try {
    solve_stitching(in);
    FAIL() << "an odd fixed count was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kSolver);
  }
  in.fixed_kappa[2] = std::nullopt;
  in.fixed_kappa.resize(3);
  EXPECT_THROW(solve_stitching(in), Error);
}

// ---- remesh() with a previous run --------------------------------------------------------------

struct RunOutput {
  RemeshResult result;
  PreviousRun previous;  // read back from the report's JSON, as --reuse does
};

RunOutput run(const IndexedMesh& input, RemeshOptions options, const std::optional<PreviousRun>& reuse) {
  options.reuse = reuse;
  RunOutput r{remesh(input, options), {}};
  r.previous = previous_run_from_json(nlohmann::json::parse(report_to_json(r.result.report).dump()));
  return r;
}

// Output quads of one submesh as sorted position tuples (exact coordinates).
std::vector<std::array<double, 12>> quads_of(const RemeshResult& r, int submesh) {
  std::vector<std::array<double, 12>> out;
  for (std::size_t f = 0; f < r.mesh.num_faces(); ++f) {
    if (r.face_submesh[f] != submesh) continue;
    std::array<double, 12> q{};
    const auto* v = r.mesh.face_begin(f);
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) q[3 * k + d] = r.mesh.points[v[k]][d];
    out.push_back(q);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_valid(const RemeshResult& r) {
  ASSERT_TRUE(r.report.quality);
  const QualityReport& q = *r.report.quality;
  EXPECT_EQ(q.quads, q.faces);
  EXPECT_EQ(q.triangles, 0u);
  EXPECT_EQ(q.boundary_edges, 0u);
  EXPECT_EQ(q.non_manifold_edges, 0u);
  EXPECT_EQ(q.non_manifold_vertices, 0u);
  EXPECT_TRUE(q.orientation_consistent);
  for (const auto& c : r.report.curves) EXPECT_EQ(c.output_edges, c.kappa) << "curve " << c.id;
}

class Incremental : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::make_temp_dir("dcquad", "incremental");
    options_.threads = 2;
    options_.target_quads = 1500;
    options_.cache = std::make_shared<ResultCache>(ResultCacheOptions{dir_});
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  RemeshOptions options_;
};

TEST_F(Incremental, SameInputTwiceReusesEverySubmeshAndTheOutputIsIdentical) {
  const IndexedMesh input = testing::make_cube(8, true);
  const RunOutput first = run(input, options_, std::nullopt);
  expect_valid(first.result);
  EXPECT_EQ(first.result.report.reuse.cached, first.result.report.submeshes.size());
  const RunOutput second = run(input, options_, first.previous);
  const auto& rep = second.result.report;
  EXPECT_EQ(rep.reuse.reused, rep.submeshes.size());
  EXPECT_EQ(rep.reuse.remeshed, 0u);
  for (const auto& s : rep.submeshes) {
    EXPECT_TRUE(s.reused) << "submesh " << s.id << ": " << s.reuse_reason;
    EXPECT_EQ(s.reuse_reason, "hash match");
  }
  for (const auto& c : rep.curves) EXPECT_TRUE(c.fixed);
  EXPECT_EQ(second.result.mesh.points, first.result.mesh.points);
  EXPECT_EQ(second.result.mesh.face_vertices, first.result.mesh.face_vertices);
  // Byte-identical files.
  write_mesh((dir_ / "a.obj").string(), first.result.mesh);
  write_mesh((dir_ / "b.obj").string(), second.result.mesh);
  EXPECT_EQ(testing::read_bytes(dir_ / "a.obj"), testing::read_bytes(dir_ / "b.obj"));
  expect_valid(second.result);
}

TEST_F(Incremental, AChangedOptionInvalidatesTheCache) {
  const IndexedMesh input = testing::make_cube(8, true);
  const RunOutput first = run(input, options_, std::nullopt);
  RemeshOptions changed = options_;
  changed.smooth.iterations = 3;
  const RunOutput second = run(input, changed, first.previous);
  EXPECT_EQ(second.result.report.reuse.reused, 0u);
  for (const auto& s : second.result.report.submeshes) {
    EXPECT_FALSE(s.reused);
    EXPECT_EQ(s.reuse_reason, "option changed");
  }
  expect_valid(second.result);
  // Without the cache nothing can be reused either, and the report says why.
  RemeshOptions no_cache = options_;
  no_cache.cache.reset();
  const RunOutput third = run(input, no_cache, first.previous);
  EXPECT_EQ(third.result.report.reuse.reused, 0u);
  EXPECT_EQ(third.result.report.submeshes[0].reuse_reason, "no result cache");
}

TEST_F(Incremental, ADamagedCacheEntryIsReMeshed) {
  const IndexedMesh input = testing::make_cube(8, true);
  const RunOutput first = run(input, options_, std::nullopt);
  const std::string victim = first.result.report.submeshes[2].hash;
  std::ofstream(dir_ / (victim + ".entry"), std::ios::binary | std::ios::trunc) << "garbage";
  const RunOutput second = run(input, options_, first.previous);
  EXPECT_EQ(second.result.report.reuse.remeshed, 1u);
  for (const auto& s : second.result.report.submeshes)
    if (s.hash == victim) {
      EXPECT_FALSE(s.reused);
      EXPECT_EQ(s.reuse_reason, "cache entry missing or damaged");
    }
  expect_valid(second.result);
}

// The edit: every vertex within `radius` of `centre` that is not on a sharp edge (all incident
// face normals within 10 degrees) is pushed along its normal by a smooth bump, and one triangle
// inside the bump is split 1:3 (new vertex and faces appended): new geometry and connectivity.
IndexedMesh bump(const IndexedMesh& in, const Vec3& centre, double radius, double height) {
  IndexedMesh out = in;
  const std::size_t nv = in.num_vertices();
  std::vector<Vec3> normal(nv, Vec3::Zero());
  std::vector<std::vector<Vec3>> face_normals(nv);
  for (std::size_t f = 0; f < in.num_faces(); ++f) {
    const auto* v = in.face_begin(f);
    const Vec3 n = (in.points[v[1]] - in.points[v[0]]).cross(in.points[v[2]] - in.points[v[0]]).normalized();
    for (int k = 0; k < 3; ++k) {
      normal[v[k]] += n;
      face_normals[v[k]].push_back(n);
    }
  }
  std::vector<bool> moved(nv, false);
  for (std::size_t v = 0; v < nv; ++v) {
    const double d = (in.points[v] - centre).norm();
    if (d >= radius) continue;
    const Vec3 n = normal[v].normalized();
    if (std::any_of(face_normals[v].begin(), face_normals[v].end(), [&](const Vec3& fn) { return fn.dot(n) < 0.985; }))
      continue;
    const double w = 0.5 * (1 + std::cos(3.14159265358979 * d / radius));
    out.points[v] += height * w * n;
    moved[v] = true;
  }
  for (std::size_t f = 0; f < in.num_faces(); ++f) {
    const auto* v = in.face_begin(f);
    if (!(moved[v[0]] && moved[v[1]] && moved[v[2]])) continue;
    const std::uint32_t a = v[0], b = v[1], c = v[2];
    const auto m = static_cast<std::uint32_t>(out.points.size());
    out.points.push_back((out.points[a] + out.points[b] + out.points[c]) / 3);
    IndexedMesh rebuilt;
    rebuilt.points = out.points;
    for (std::size_t g = 0; g < in.num_faces(); ++g) {
      const auto* w = in.face_begin(g);
      if (g == f)
        rebuilt.add_face({a, b, m});
      else
        rebuilt.add_face({w[0], w[1], w[2]});
    }
    rebuilt.add_face({b, c, m});
    rebuilt.add_face({c, a, m});
    return rebuilt;
  }
  return out;
}

// The submesh with the most output quads, and the mean of the first corners of its output quads.
int largest_submesh(const RemeshResult& result) {
  const auto& subs = result.report.submeshes;
  return static_cast<int>(
      std::max_element(subs.begin(), subs.end(), [](const auto& a, const auto& b) { return a.quads < b.quads; }) -
      subs.begin());
}

Vec3 output_middle(const RemeshResult& result, int submesh) {
  Vec3 middle = Vec3::Zero();
  std::size_t n = 0;
  for (std::size_t f = 0; f < result.mesh.num_faces(); ++f)
    if (result.face_submesh[f] == submesh) {
      middle += result.mesh.points[result.mesh.face_begin(f)[0]];
      ++n;
    }
  return middle / static_cast<double>(n);
}

TEST_F(Incremental, OneEditedFeatureReMeshesOnlyItAndItsNeighbours) {
  if (!testing::mesh_exists("fandisk.off")) GTEST_SKIP() << "fandisk.off is not in " << DCQUAD_MESH_DIR;
  const IndexedMesh input = read_mesh(testing::mesh_path("fandisk.off"));
  options_.target_quads = 4000;
  const RunOutput first = run(input, options_, std::nullopt);
  expect_valid(first.result);
  // The bump: centred on the input vertex nearest the middle of the largest submesh's output.
  const auto& subs0 = first.result.report.submeshes;
  const int largest = largest_submesh(first.result);
  Vec3 centre = output_middle(first.result, largest);
  const double h = first.result.report.target_edge_length;
  const IndexedMesh edited = bump(input, centre, 3 * h, 0.3 * h);
  ASSERT_NE(edited.num_faces(), input.num_faces());

  const RunOutput second = run(edited, options_, first.previous);
  expect_valid(second.result);
  const auto& rep = second.result.report;
  std::map<std::string, int> first_by_hash;
  for (const auto& s : subs0) first_by_hash[s.hash] = s.id;
  // Changed submeshes (hash not in the first run), and their neighbours through the curves.
  std::set<int> changed, allowed;
  for (const auto& s : rep.submeshes)
    if (!first_by_hash.count(s.hash)) changed.insert(s.id);
  ASSERT_FALSE(changed.empty()) << "the edit changed no submesh";
  allowed = changed;
  for (const auto& c : rep.curves)
    if (changed.count(c.submeshes[0]) || changed.count(c.submeshes[1]))
      for (int side : c.submeshes)
        if (side >= 0) allowed.insert(side);
  std::size_t reused = 0;
  for (const auto& s : rep.submeshes) {
    if (!s.reused) {
      EXPECT_TRUE(allowed.count(s.id)) << "submesh " << s.id << " re-meshed: " << s.reuse_reason;
      continue;
    }
    ++reused;
    // Its output quads are exactly the first run's.
    EXPECT_EQ(quads_of(second.result, s.id), quads_of(first.result, first_by_hash.at(s.hash))) << "submesh " << s.id;
  }
  EXPECT_EQ(reused, rep.reuse.reused);
  EXPECT_GE(reused + allowed.size(), rep.submeshes.size());
  EXPECT_GT(reused, rep.submeshes.size() / 2) << "a local edit should leave most submeshes reusable";
  // The new run's report is a valid previous run in turn: the edited part twice reuses everything.
  const RunOutput third = run(edited, options_, second.previous);
  EXPECT_EQ(third.result.report.reuse.remeshed, 0u);
  EXPECT_EQ(third.result.mesh.points, second.result.mesh.points);
}

// ---- re-meshing only the edited patch (issue 13, goal "re-mesh only what changed") -----------

// A previous result: an n-by-n grid of unit quads; its border points are curve points (curve 0).
CacheEntry grid_entry(int n) {
  const IndexedMesh grid = testing::make_grid(n, n);
  CacheEntry entry;
  entry.points = grid.points;
  for (const auto& p : grid.points) {
    const bool border = p.x() == 0 || p.y() == 0 || p.x() == n || p.y() == n;
    entry.refs.push_back(border ? CachedPointRef{0, static_cast<std::int32_t>(entry.refs.size())} : CachedPointRef{});
  }
  for (std::size_t f = 0; f < grid.num_faces(); ++f) {
    const auto* v = grid.face_begin(f);
    entry.quads.push_back({v[0], v[1], v[2], v[3]});
  }
  entry.curves.push_back({"grid", 4 * n, {}});
  return entry;
}

// The same square as triangles of side 1/2, with a smooth bump of `radius` and `height` at `c`;
// `changed` receives the faces with a moved vertex.
IndexedMesh bumped_square(int n, const Vec3& c, double radius, double height, std::vector<std::uint32_t>& changed) {
  IndexedMesh s = testing::make_grid(2 * n, 2 * n, true);
  std::vector<bool> moved(s.num_vertices(), false);
  for (std::size_t v = 0; v < s.num_vertices(); ++v) {
    s.points[v] *= 0.5;
    const double d = (s.points[v] - c).norm();
    if (d >= radius) continue;
    s.points[v].z() += height * 0.5 * (1 + std::cos(3.14159265358979 * d / radius));
    moved[v] = true;
  }
  for (std::uint32_t f = 0; f < s.num_faces(); ++f) {
    const auto* v = s.face_begin(f);
    if (moved[v[0]] || moved[v[1]] || moved[v[2]]) changed.push_back(f);
  }
  return s;
}

using QuadCorners = std::array<double, 12>;
QuadCorners corners_of(const std::vector<Vec3>& points, const std::array<std::uint32_t, 4>& q) {
  QuadCorners c{};
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 3; ++d) c[3 * k + d] = points[q[k]][d];
  return c;
}

// Undirected open edges of a quad set, by their end positions.
std::set<std::array<double, 6>> open_edges_by_position(const std::vector<Vec3>& points,
                                                       const std::vector<std::array<std::uint32_t, 4>>& quads) {
  std::map<std::array<double, 6>, int> uses;
  for (const auto& q : quads)
    for (int k = 0; k < 4; ++k) {
      Vec3 a = points[q[k]], b = points[q[(k + 1) % 4]];
      if (std::lexicographical_compare(b.data(), b.data() + 3, a.data(), a.data() + 3)) std::swap(a, b);
      ++uses[{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()}];
    }
  std::set<std::array<double, 6>> open;
  for (const auto& [e, n] : uses)
    if (n == 1) open.insert(e);
  return open;
}

PatchRemeshOptions unit_patch_options() {
  PatchRemeshOptions o;
  o.edge_length = 1;
  o.coarse_half_edge = std::sqrt(2 / std::sqrt(3.0));
  o.max_deviation = 0.05;
  return o;
}

// The invariants of a spliced result: all quads, every directed edge once, the previous open
// edges (the submesh's boundary) and boundary points unchanged.
void expect_valid_splice(const CacheEntry& previous, const PatchRemeshResult& r) {
  ASSERT_EQ(r.refs.size(), r.points.size());
  std::set<std::pair<std::uint32_t, std::uint32_t>> half;
  for (const auto& q : r.quads)
    for (int k = 0; k < 4; ++k) {
      ASSERT_LT(q[k], r.points.size());
      EXPECT_TRUE(half.insert({q[k], q[(k + 1) % 4]}).second) << "a directed edge used twice";
    }
  EXPECT_EQ(open_edges_by_position(r.points, r.quads), open_edges_by_position(previous.points, previous.quads));
  std::set<std::array<double, 3>> boundary_before;
  for (std::size_t v = 0; v < previous.points.size(); ++v)
    if (previous.refs[v].curve >= 0) boundary_before.insert({previous.points[v].x(), previous.points[v].y(), previous.points[v].z()});
  for (std::size_t v = 0; v < r.points.size(); ++v) {
    if (r.refs[v].curve < 0) continue;
    EXPECT_TRUE(boundary_before.count({r.points[v].x(), r.points[v].y(), r.points[v].z()})) << "boundary point moved";
  }
}

TEST(PatchRemesh, ABumpInsideKeepsTheQuadsAwayFromItByteForByte) {
  const int n = 24;
  const CacheEntry previous = grid_entry(n);
  const Vec3 centre(12, 12, 0);
  std::vector<std::uint32_t> changed;
  const IndexedMesh surface = bumped_square(n, centre, 3, 0.3, changed);
  const PatchRemeshResult r = remesh_patch(previous, surface, changed, unit_patch_options());
  expect_valid_splice(previous, r);
  EXPECT_GT(r.removed_quads, 0u);
  EXPECT_LT(2 * r.removed_quads, previous.quads.size());
  EXPECT_EQ(r.loop_edges % 2, 0u);
  EXPECT_FALSE(r.touches_boundary);
  EXPECT_EQ(r.kept_quads + r.removed_quads, previous.quads.size());
  // The kept quads are previous quads, byte for byte; every previous quad far from the bump is kept.
  std::set<QuadCorners> before, kept;
  for (const auto& q : previous.quads) before.insert(corners_of(previous.points, q));
  for (std::size_t q = 0; q < r.kept_quads; ++q) {
    kept.insert(corners_of(r.points, r.quads[q]));
    EXPECT_TRUE(before.count(corners_of(r.points, r.quads[q]))) << "kept quad " << q << " changed";
  }
  for (const auto& q : previous.quads) {
    bool far = true;
    for (auto v : q) far = far && (previous.points[v] - centre).norm() > 9;
    if (!far) continue;
    EXPECT_TRUE(kept.count(corners_of(previous.points, q))) << "a quad far from the bump was replaced";
  }
  // The patch lies on the new (bumped) surface, and near the bump.
  const TriangleBVH bvh(surface);
  for (std::size_t q = r.kept_quads; q < r.quads.size(); ++q)
    for (auto v : r.quads[q]) {
      EXPECT_LT(std::sqrt(bvh.closest_point(r.points[v]).squared_distance), 1e-6) << "patch point off the surface";
      EXPECT_LT((r.points[v] - centre).norm(), 10.0);
    }
  EXPECT_GT(r.min_scaled_jacobian, 0.05);
}

TEST(PatchRemesh, ABumpReachingTheBoundaryIsRefusedOrKeepsTheCurvePoints) {
  const int n = 24;
  const CacheEntry previous = grid_entry(n);
  std::vector<std::uint32_t> changed;
  const IndexedMesh surface = bumped_square(n, Vec3(3, 12, 0), 3, 0.3, changed);
  PatchRemeshOptions off = unit_patch_options();
  off.keep_off_boundary = true;
  try {
    remesh_patch(previous, surface, changed, off);
    FAIL() << "a patch touching the boundary was accepted with keep_off_boundary";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInternal);
    EXPECT_NE(std::string(e.what()).find("boundary"), std::string::npos) << e.what();
  }
  // Allowed to reach the curves: their points stay where they were.
  const PatchRemeshResult r = remesh_patch(previous, surface, changed, unit_patch_options());
  EXPECT_TRUE(r.touches_boundary);
  expect_valid_splice(previous, r);
}

TEST(PatchRemesh, NothingNearTheChangedFacesIsRefused) {
  const CacheEntry previous = grid_entry(8);
  std::vector<std::uint32_t> changed;
  const IndexedMesh surface = bumped_square(8, Vec3(100, 100, 0), 1, 0.3, changed);  // moves nothing
  EXPECT_THROW(remesh_patch(previous, surface, {0}, unit_patch_options()), Error);
  EXPECT_THROW(remesh_patch(previous, surface, {}, unit_patch_options()), Error);
}

// The previous quads a patch result replaced (by corner positions): those not among its kept quads.
std::set<QuadCorners> replaced_quads(const CacheEntry& previous, const PatchRemeshResult& r) {
  std::set<QuadCorners> kept, replaced;
  for (std::size_t q = 0; q < r.kept_quads; ++q) kept.insert(corners_of(r.points, r.quads[q]));
  for (const auto& q : previous.quads)
    if (!kept.count(corners_of(previous.points, q))) replaced.insert(corners_of(previous.points, q));
  return replaced;
}

// The smallest angle of a hole at a vertex of its boundary: at each point that is a corner of
// both a kept and a replaced quad, the sum of the replaced quads' corner angles there (degrees).
double smallest_hole_angle(const CacheEntry& previous, const PatchRemeshResult& r) {
  const auto replaced = replaced_quads(previous, r);
  std::map<std::array<double, 3>, double> angle;
  std::set<std::array<double, 3>> on_kept;
  for (const auto& q : previous.quads) {
    const bool gone = replaced.count(corners_of(previous.points, q)) != 0;
    for (int k = 0; k < 4; ++k) {
      const Vec3& p = previous.points[q[k]];
      const std::array<double, 3> key{p.x(), p.y(), p.z()};
      if (!gone) {
        on_kept.insert(key);
        continue;
      }
      const Vec3 a = previous.points[q[(k + 1) % 4]] - p, b = previous.points[q[(k + 3) % 4]] - p;
      angle[key] += std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / 3.14159265358979;
    }
  }
  double smallest = 360;
  for (const auto& [key, a] : angle)
    if (on_kept.count(key)) smallest = std::min(smallest, a);
  return smallest;
}

// Regression (t13_data, session 7): a hole whose boundary had a 6 degree corner (a sliver between
// a kept quad and a curve) made the general path fold a quad there and the patch was refused.
// On a sheared grid (quads with 40 degree corners) the hole has such corners unless the rule of
// min_corner_angle takes their kept quads.
TEST(PatchRemesh, AnAcuteCornerOfTheHoleLosesItsKeptQuads) {
  const int n = 24;
  const double shear = 1 / std::tan(40 * 3.14159265358979 / 180);
  CacheEntry previous = grid_entry(n);
  for (auto& p : previous.points) p.x() += shear * p.y();
  std::vector<std::uint32_t> changed;
  IndexedMesh surface = bumped_square(n, Vec3(12, 12, 0), 3, 0.3, changed);
  for (auto& p : surface.points) p.x() += shear * p.y();
  PatchRemeshOptions off = unit_patch_options();
  off.min_corner_angle = 0;
  const PatchRemeshResult sharp = remesh_patch(previous, surface, changed, off);
  EXPECT_LT(smallest_hole_angle(previous, sharp), 45) << "the test needs a hole with an acute corner";
  const PatchRemeshResult rounded = remesh_patch(previous, surface, changed, unit_patch_options());
  expect_valid_splice(previous, rounded);
  EXPECT_GE(smallest_hole_angle(previous, rounded), unit_patch_options().min_corner_angle - 1e-9);
  EXPECT_GT(rounded.removed_quads, sharp.removed_quads);
  const auto hole_sharp = replaced_quads(previous, sharp), hole_rounded = replaced_quads(previous, rounded);
  EXPECT_TRUE(std::includes(hole_rounded.begin(), hole_rounded.end(), hole_sharp.begin(), hole_sharp.end()));
}

// Step 6 of remesh_patch: a first attempt refused (forced here) is retried on the hole grown by
// one ring; the retry keeps every quad outside the grown hole byte for byte, still replaces a
// union of discs spliced as before, grows away from the curves, and says which attempt it is.
TEST(PatchRemesh, ARefusedPatchIsRetriedOnAGrownHole) {
  const int n = 24;
  const CacheEntry previous = grid_entry(n);
  for (const Vec3& centre : {Vec3(12, 12, 0), Vec3(3, 12, 0)}) {  // inside; reaching the curves
    SCOPED_TRACE(centre.transpose());
    std::vector<std::uint32_t> changed;
    const IndexedMesh surface = bumped_square(n, centre, 3, 0.3, changed);
    const PatchRemeshResult first = remesh_patch(previous, surface, changed, unit_patch_options());
    EXPECT_EQ(first.attempt, 1);
    EXPECT_EQ(first.grown_rings, 0);
    EXPECT_TRUE(first.first_refusal.empty());
    PatchRemeshOptions forced = unit_patch_options();
    forced.forced_refusals = 1;
    const PatchRemeshResult retry = remesh_patch(previous, surface, changed, forced);
    EXPECT_EQ(retry.attempt, 2);
    EXPECT_EQ(retry.grown_rings, forced.retry_rings);
    EXPECT_NE(retry.first_refusal.find("forced"), std::string::npos) << retry.first_refusal;
    expect_valid_splice(previous, retry);
    EXPECT_EQ(retry.kept_quads + retry.removed_quads, previous.quads.size());
    EXPECT_GE(retry.min_scaled_jacobian, 0.05);
    // Quads outside the grown hole: previous quads, byte for byte.
    std::set<QuadCorners> before;
    for (const auto& q : previous.quads) before.insert(corners_of(previous.points, q));
    for (std::size_t q = 0; q < retry.kept_quads; ++q)
      EXPECT_TRUE(before.count(corners_of(retry.points, retry.quads[q]))) << "kept quad " << q << " changed";
    // The grown hole holds the first one, and more; the quads it added have no curve corner.
    const auto hole1 = replaced_quads(previous, first), hole2 = replaced_quads(previous, retry);
    EXPECT_EQ(hole1.size(), first.removed_quads);
    EXPECT_EQ(hole2.size(), retry.removed_quads);
    EXPECT_GT(hole2.size(), hole1.size());
    EXPECT_TRUE(std::includes(hole2.begin(), hole2.end(), hole1.begin(), hole1.end()));
    const auto on_curve = [n](const QuadCorners& q) {
      for (int k = 0; k < 4; ++k) {
        const double x = q[3 * k], y = q[3 * k + 1];
        if (x == 0 || y == 0 || x == n || y == n) return true;
      }
      return false;
    };
    for (const auto& q : hole2) {
      if (!hole1.count(q)) {
        EXPECT_FALSE(on_curve(q)) << "the grown hole took a quad on the curves";
      }
    }
    EXPECT_EQ(retry.touches_boundary, first.touches_boundary);
    // The patch is on the new surface.
    const TriangleBVH bvh(surface);
    for (std::size_t q = retry.kept_quads; q < retry.quads.size(); ++q)
      for (auto v : retry.quads[q]) {
        if (retry.refs[v].curve < 0) {
          EXPECT_LT(std::sqrt(bvh.closest_point(retry.points[v]).squared_distance), 1e-6) << "patch point off the surface";
        }
      }
  }
  // More forced refusals than retries: refused, naming the attempt and the first refusal.
  std::vector<std::uint32_t> changed;
  const IndexedMesh surface = bumped_square(n, Vec3(12, 12, 0), 3, 0.3, changed);
  PatchRemeshOptions always = unit_patch_options();
  always.forced_refusals = always.retries + 1;
  try {
    remesh_patch(previous, surface, changed, always);
    FAIL() << "every attempt was to be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInternal);
    EXPECT_NE(std::string(e.what()).find("attempt " + std::to_string(always.retries + 1)), std::string::npos) << e.what();
  }
  PatchRemeshOptions none = unit_patch_options();
  none.retries = 0;
  none.forced_refusals = 1;
  EXPECT_THROW(remesh_patch(previous, surface, changed, none), Error);
  none.retry_rings = 0;
  try {
    remesh_patch(previous, surface, changed, none);
    FAIL() << "retry_rings 0 was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  }
}

// Regression (t13_data's largest edit, refused after three attempts): previous corners far from
// the edit that lie off the surface (the smoothing's untangling may leave it, within its bound)
// were taken for a moved surface and made far holes of their own, one in a 6-degree sliver
// along a curve where no patch reaches the quality bound. Off-surface seeds count only near the
// changed faces: those corners and their quads stay, byte for byte, and the patch is accepted.
TEST(PatchRemesh, CornersOffTheSurfaceFarFromTheEditStay) {
  const int n = 24;
  CacheEntry previous = grid_entry(n);
  const Vec3 centre(12, 12, 0);
  PatchRemeshOptions options = unit_patch_options();
  options.smooth.max_deviation = 0.5 * options.max_deviation;  // as remesh() sets it
  // Lifted by 40 % of the allowed deviation: 8 x keep_deviation x max_deviation, within the
  // smoothing's bound (half the deviation). One more corner, far too, is lifted beyond that
  // bound: no previous run left it there, so the surface under it moved and its quads go.
  const double lift = 0.4 * options.max_deviation;
  std::set<std::size_t> lifted;
  std::size_t beyond = previous.points.size();
  for (std::size_t v = 0; v < previous.points.size(); ++v) {
    const Vec3& p = previous.points[v];
    if (p.x() == 5 && p.y() == 5) {
      previous.points[v].z() += 3 * lift;
      beyond = v;
    }
    const bool far_corner = (p.x() == 20 && p.y() == 20) || (p.x() == 4 && p.y() == 19) || (p.x() == 21 && p.y() == 1);
    if (!far_corner) continue;
    previous.points[v].z() += lift;
    lifted.insert(v);
  }
  ASSERT_EQ(lifted.size(), 3u);
  ASSERT_LT(beyond, previous.points.size());
  std::vector<std::uint32_t> changed;
  const IndexedMesh surface = bumped_square(n, centre, 3, 0.3, changed);
  const PatchRemeshResult r = remesh_patch(previous, surface, changed, options);
  expect_valid_splice(previous, r);
  EXPECT_EQ(r.attempt, 1) << r.first_refusal;
  EXPECT_GE(r.min_scaled_jacobian, options.min_scaled_jacobian);
  // Every quad at a lifted corner is kept, byte for byte (the lifted position included).
  std::set<QuadCorners> kept;
  for (std::size_t q = 0; q < r.kept_quads; ++q) kept.insert(corners_of(r.points, r.quads[q]));
  std::size_t at_lifted = 0;
  for (const auto& q : previous.quads)
    if (std::any_of(q.begin(), q.end(), [&](std::uint32_t v) { return lifted.count(v) > 0; })) {
      ++at_lifted;
      EXPECT_TRUE(kept.count(corners_of(previous.points, q))) << "a quad at a far off-surface corner was replaced";
    }
  EXPECT_GT(at_lifted, 0u);
  // What is replaced is the hole around the edit and the one around the corner beyond the
  // bound: every replaced quad has a corner within radius + margin + rings + notches of the
  // bump's centre, or rings + notches of that corner; the corner's quads are replaced.
  const Vec3 corner = previous.points[beyond];
  const double slack = options.rings + options.notch_rounds + 1;
  const double reach = 3 + options.margin * options.edge_length + slack;
  const auto replaced = replaced_quads(previous, r);
  EXPECT_EQ(replaced.size(), r.removed_quads);
  std::size_t at_corner = 0;
  for (const auto& q : replaced) {
    double to_bump = std::numeric_limits<double>::infinity(), to_corner = to_bump;
    for (int k = 0; k < 4; ++k) {
      const Vec3 p(q[3 * k], q[3 * k + 1], q[3 * k + 2]);
      to_bump = std::min(to_bump, (p - centre).norm());
      to_corner = std::min(to_corner, (p - corner).norm());
    }
    at_corner += to_corner == 0;
    EXPECT_TRUE(to_bump < reach || to_corner < slack) << "a replaced quad far from the edit and the lifted corner";
  }
  EXPECT_EQ(at_corner, 4u) << "the quads at the corner beyond the smoothing's bound were kept";
}

// A full run, then the largest submesh bumped in its middle (radius 3h, height 0.3h): only a patch
// of it is re-meshed; the rest of it, and every other submesh, come back byte for byte.
TEST_F(Incremental, ABumpInsideALargeSubmeshReMeshesOnlyAPatch) {
  if (!testing::mesh_exists("fandisk.off")) GTEST_SKIP() << "fandisk.off is not in " << DCQUAD_MESH_DIR;
  const IndexedMesh input = read_mesh(testing::mesh_path("fandisk.off"));
  options_.target_quads = 4000;
  const RunOutput first = run(input, options_, std::nullopt);
  expect_valid(first.result);
  const auto& subs0 = first.result.report.submeshes;
  const int largest = largest_submesh(first.result);
  const Vec3 middle = output_middle(first.result, largest);
  Vec3 centre = input.points.front();  // the input vertex nearest the middle
  for (const auto& p : input.points)
    if ((p - middle).squaredNorm() < (centre - middle).squaredNorm()) centre = p;
  const double h = first.result.report.target_edge_length;
  const IndexedMesh edited = bump(input, centre, 3 * h, 0.3 * h);
  ASSERT_NE(edited.num_faces(), input.num_faces());

  const RunOutput second = run(edited, options_, first.previous);
  expect_valid(second.result);
  const auto& rep = second.result.report;
  ASSERT_EQ(rep.reuse.patched, 1u) << "the bumped submesh should be patched";
  EXPECT_EQ(rep.reuse.reused + rep.reuse.patched + rep.reuse.remeshed, rep.submeshes.size());
  EXPECT_EQ(rep.reuse.remeshed, 0u);
  int patched = -1;
  for (const auto& s : rep.submeshes)
    if (s.reuse_reason.rfind("patch re-meshed: ", 0) == 0) patched = s.id;
  ASSERT_GE(patched, 0);
  EXPECT_FALSE(rep.submeshes[static_cast<std::size_t>(patched)].reused);
  // Away from the bump its quads are the first run's, byte for byte; what is new lies near the
  // bump and on the edited surface.
  const auto before = quads_of(first.result, largest);
  const auto after = quads_of(second.result, patched);
  const std::set<std::array<double, 12>> before_set(before.begin(), before.end()), after_set(after.begin(), after.end());
  auto far = [&](const std::array<double, 12>& q) {
    for (int k = 0; k < 4; ++k)
      if ((Vec3(q[3 * k], q[3 * k + 1], q[3 * k + 2]) - centre).norm() < 10 * h) return false;
    return true;
  };
  std::size_t far_quads = 0, fresh = 0;
  for (const auto& q : before)
    if (far(q)) {
      ++far_quads;
      EXPECT_TRUE(after_set.count(q)) << "a quad far from the bump changed";
    }
  EXPECT_GT(far_quads, before.size() / 4);
  const TriangleBVH surface(edited);
  const double allowed = options_.max_deviation * testing::bbox_diagonal(input);
  for (const auto& q : after) {
    if (before_set.count(q)) continue;
    ++fresh;
    EXPECT_FALSE(far(q)) << "a new quad far from the bump";
    Vec3 centroid = Vec3::Zero();
    for (int k = 0; k < 4; ++k) {
      const Vec3 p(q[3 * k], q[3 * k + 1], q[3 * k + 2]);
      centroid += 0.25 * p;
      // Within the smoothing's bound: its untangling may leave the surface by up to half the
      // allowed deviation (SmoothOptions::max_deviation in remesh()), as in a full run.
      EXPECT_LT(std::sqrt(surface.closest_point(p).squared_distance), 0.5 * allowed) << "patch corner off the surface";
    }
    EXPECT_LT(std::sqrt(surface.closest_point(centroid).squared_distance), allowed) << "patch quad off the surface";
  }
  EXPECT_GT(fresh, 0u);
  EXPECT_LT(2 * fresh, after.size());
  // Every other submesh: reused, byte for byte.
  std::map<std::string, int> first_by_hash;
  for (const auto& s : subs0) first_by_hash[s.hash] = s.id;
  for (const auto& s : rep.submeshes) {
    if (!s.reused) continue;
    EXPECT_EQ(quads_of(second.result, s.id), quads_of(first.result, first_by_hash.at(s.hash))) << "submesh " << s.id;
  }
  // The patched result is cached in turn: the edited part again reuses everything.
  const RunOutput third = run(edited, options_, second.previous);
  EXPECT_EQ(third.result.report.reuse.remeshed, 0u);
  EXPECT_EQ(third.result.report.reuse.patched, 0u);
  EXPECT_EQ(third.result.mesh.points, second.result.mesh.points);
  EXPECT_EQ(third.result.mesh.face_vertices, second.result.mesh.face_vertices);
}

// Regression (issue 13, t13_data at 1.9x / 2.4x): the benchmark's edits of t13_data (a bump of
// radius 3h, height 0.3h, at the middle of the largest and of the median-sized submesh, as
// bench/incremental_bench.cpp makes them) are patched, not re-meshed whole: far previous corners
// off the surface no longer make holes of their own. Away from the bump the quads are the first
// run's, byte for byte.
TEST_F(Incremental, TheT13EditsArePatched) {
  if (!testing::mesh_exists("t13_data.stl")) GTEST_SKIP() << "t13_data.stl is not in " << DCQUAD_MESH_DIR;
  const IndexedMesh input = read_mesh(testing::mesh_path("t13_data.stl"));
  options_.target_quads = 2000;  // the benchmark's (remesh()'s default for this part)
  const RunOutput first = run(input, options_, std::nullopt);
  expect_valid(first.result);
  const auto& subs = first.result.report.submeshes;
  std::vector<int> by_size(subs.size());
  for (std::size_t k = 0; k < subs.size(); ++k) by_size[k] = static_cast<int>(k);
  std::stable_sort(by_size.begin(), by_size.end(), [&](int a, int b) { return subs[a].quads < subs[b].quads; });
  const double h = first.result.report.target_edge_length;
  for (const bool median : {false, true}) {
    SCOPED_TRACE(median ? "median-sized submesh" : "largest submesh");
    // From the chosen submesh on, the first whose bump moves a vertex (as the benchmark does).
    IndexedMesh edited;
    Vec3 centre = Vec3::Zero();
    for (std::size_t rank = 0; rank < by_size.size() && edited.num_faces() == 0; ++rank) {
      const std::size_t at = median ? (by_size.size() / 2 + rank) % by_size.size() : by_size.size() - 1 - rank;
      const Vec3 middle = output_middle(first.result, by_size[at]);
      centre = input.points.front();
      for (const auto& p : input.points)
        if ((p - middle).squaredNorm() < (centre - middle).squaredNorm()) centre = p;
      IndexedMesh bumped = bump(input, centre, 3 * h, 0.3 * h);
      if (bumped.num_faces() != input.num_faces() || bumped.points != input.points) edited = std::move(bumped);
    }
    ASSERT_GT(edited.num_faces(), 0u) << "no submesh takes the bump";
    const RunOutput second = run(edited, options_, first.previous);
    expect_valid(second.result);
    const auto& rep = second.result.report;
    EXPECT_EQ(rep.reuse.remeshed, 0u);
    ASSERT_EQ(rep.reuse.patched, 1u);
    EXPECT_EQ(rep.reuse.reused + 1, rep.submeshes.size());
    for (const auto& s : rep.submeshes)
      if (!s.reused) {
        EXPECT_EQ(s.reuse_reason.rfind("patch re-meshed: ", 0), 0u) << s.reuse_reason;
      }
    // Far from the bump, the output is the first run's, byte for byte.
    std::set<std::array<double, 12>> before;
    for (std::size_t f = 0; f < first.result.mesh.num_faces(); ++f)
      before.insert(corners_of(first.result.mesh.points, {first.result.mesh.face_begin(f)[0], first.result.mesh.face_begin(f)[1],
                                                          first.result.mesh.face_begin(f)[2], first.result.mesh.face_begin(f)[3]}));
    std::size_t far_quads = 0;
    for (std::size_t f = 0; f < second.result.mesh.num_faces(); ++f) {
      const auto* v = second.result.mesh.face_begin(f);
      const auto q = corners_of(second.result.mesh.points, {v[0], v[1], v[2], v[3]});
      bool far = true;
      for (int k = 0; k < 4; ++k) far = far && (second.result.mesh.points[v[k]] - centre).norm() > 10 * h;
      if (!far) continue;
      ++far_quads;
      EXPECT_TRUE(before.count(q)) << "output quad " << f << " far from the bump is not the first run's";
    }
    EXPECT_GT(2 * far_quads, second.result.mesh.num_faces());
  }
}

// The same edit with patches turned off re-meshes the submesh whole; an edit that moves the
// submesh's boundary curve cannot be a patch (its curves are not the previous ones) and says so.
TEST_F(Incremental, ABumpThatMovesTheBoundaryReMeshesTheSubmeshWhole) {
  if (!testing::mesh_exists("fandisk.off")) GTEST_SKIP() << "fandisk.off is not in " << DCQUAD_MESH_DIR;
  const IndexedMesh input = read_mesh(testing::mesh_path("fandisk.off"));
  options_.target_quads = 4000;
  const RunOutput first = run(input, options_, std::nullopt);
  const int largest = largest_submesh(first.result);
  // A curve point of the largest submesh (the middle of its longest curve), pushed with the bump.
  int curve = -1;
  for (const auto& c : first.result.report.curves)
    if ((c.submeshes[0] == largest || c.submeshes[1] == largest) &&
        (curve < 0 || c.kappa > first.result.report.curves[static_cast<std::size_t>(curve)].kappa))
      curve = c.id;
  ASSERT_GE(curve, 0);
  const auto& along = first.result.curve_vertices[static_cast<std::size_t>(curve)];
  const Vec3 on_curve = first.result.mesh.points[along[along.size() / 2]];
  Vec3 centre = input.points.front();
  for (const auto& p : input.points)
    if ((p - on_curve).squaredNorm() < (centre - on_curve).squaredNorm()) centre = p;
  const double h = first.result.report.target_edge_length;
  // Every vertex within the radius moves, sharp or not: the curve itself moves.
  IndexedMesh edited = input;
  for (auto& p : edited.points) {
    const double d = (p - centre).norm();
    if (d < 3 * h) p += 0.3 * h * 0.5 * (1 + std::cos(3.14159265358979 * d / (3 * h))) * Vec3(0.3, 0.5, 0.8).normalized();
  }
  const RunOutput second = run(edited, options_, first.previous);
  expect_valid(second.result);
  const auto& rep = second.result.report;
  EXPECT_EQ(rep.reuse.patched, 0u);
  std::size_t whole = 0;
  for (const auto& s : rep.submeshes) {
    EXPECT_EQ(s.reuse_reason.rfind("patch", 0), std::string::npos) << s.reuse_reason;
    if (!s.reused) {
      ++whole;
      EXPECT_FALSE(s.reuse_reason.empty());
    }
  }
  EXPECT_GT(whole, 0u);
  EXPECT_EQ(rep.reuse.remeshed, whole);
}

// ---- a stable segmentation (issue 13, goal 1) ---------------------------------------------------

// Every submesh of a labelling as the sorted face keys of its faces (order-free identity of its extent).
std::set<std::vector<std::uint64_t>> extents(const std::vector<std::uint64_t>& keys, const std::vector<int>& label) {
  std::map<int, std::vector<std::uint64_t>> by_label;
  for (std::size_t f = 0; f < keys.size(); ++f) by_label[label[f]].push_back(keys[f]);
  std::set<std::vector<std::uint64_t>> out;
  for (auto& [l, k] : by_label) {
    std::sort(k.begin(), k.end());
    out.insert(k);
  }
  return out;
}

// The invariants of segment_by_features's result: ids 0..n-1 all used, every submesh a disc within the caps.
void expect_bounded_discs(const TriMesh& mesh, const SegmentationResult& seg, const FeatureSegmentationOptions& o) {
  ASSERT_EQ(seg.face_label.size(), mesh.n_faces());
  std::vector<std::vector<std::uint32_t>> faces(static_cast<std::size_t>(seg.submesh_count));
  for (std::size_t f = 0; f < seg.face_label.size(); ++f) {
    ASSERT_GE(seg.face_label[f], 0);
    ASSERT_LT(seg.face_label[f], seg.submesh_count);
    faces[static_cast<std::size_t>(seg.face_label[f])].push_back(static_cast<std::uint32_t>(f));
  }
  for (std::size_t s = 0; s < faces.size(); ++s) {
    ASSERT_FALSE(faces[s].empty()) << "submesh id " << s << " unused";
    EXPECT_TRUE(is_topological_disc(mesh, faces[s])) << "submesh " << s;
    EXPECT_LE(faces[s].size(), o.max_submesh_faces) << "submesh " << s;
  }
}

FeatureSegmentationOptions segmentation_caps(const TriMesh& mesh, double pieces) {
  double area = 0;
  for (auto f : mesh.faces()) area += mesh.calc_face_area(f);
  FeatureSegmentationOptions o;
  o.max_submesh_area = area / pieces;
  o.min_region_area = area / (100 * pieces);
  return o;
}

TEST(IncrementalSegmentation, TheSameMeshInAnyOrderGivesThePreviousPartition) {
  const IndexedMesh input = testing::make_cube(10, true);
  const TriMesh mesh = to_trimesh(input);
  const FeatureSegmentationOptions o = segmentation_caps(mesh, 24);
  const SegmentationResult full = segment_by_features(mesh, o);
  ASSERT_GT(full.bisections, 0u) << "the caps should make the segmentation bisect";
  const auto keys = face_position_keys(mesh, kTolerance);
  const FacePartitionRecord record = make_partition_record(keys, full.face_label, "opts");
  EXPECT_EQ(record.keys.size(), mesh.n_faces());
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    const TriMesh other = to_trimesh(seed == 0 ? input : shuffled(input, seed));
    const auto other_keys = face_position_keys(other, kTolerance);
    const IncrementalSegmentationResult inc = segment_incrementally(other, other_keys, record, o);
    EXPECT_EQ(inc.matched_faces, other.n_faces()) << "seed " << seed;
    EXPECT_EQ(inc.changed_faces, 0u);
    EXPECT_EQ(inc.kept_submeshes, static_cast<std::size_t>(full.submesh_count));
    EXPECT_EQ(inc.segmentation.submesh_count, full.submesh_count);
    EXPECT_EQ(extents(other_keys, inc.segmentation.face_label), extents(keys, full.face_label)) << "seed " << seed;
    expect_bounded_discs(other, inc.segmentation, o);
    if (seed == 0) {
      EXPECT_EQ(inc.segmentation.face_label, full.face_label);
    }
  }
}

// The median-sized submesh of a labelling, and the input vertex nearest its faces' centroid.
Vec3 middle_of_median_submesh(const IndexedMesh& input, const std::vector<int>& label) {
  std::map<int, std::vector<std::size_t>> faces;
  for (std::size_t f = 0; f < label.size(); ++f) faces[label[f]].push_back(f);
  std::vector<std::pair<std::size_t, int>> by_size;
  for (const auto& [l, fs] : faces) by_size.emplace_back(fs.size(), l);
  std::sort(by_size.begin(), by_size.end());
  const int median = by_size[by_size.size() / 2].second;
  Vec3 centre = Vec3::Zero();
  for (auto f : faces[median]) centre += input.points[input.face_begin(f)[0]];
  centre /= static_cast<double>(faces[median].size());
  Vec3 best = input.points.front();
  for (const auto& p : input.points)
    if ((p - centre).squaredNorm() < (best - centre).squaredNorm()) best = p;
  return best;
}

TEST(IncrementalSegmentation, AnEditKeepsEveryUntouchedSubmeshWhole) {
  for (const std::string name : {"1002_tray_bottom.STL", "fandisk.off"}) {
    if (!testing::mesh_exists(name)) continue;
    const IndexedMesh input = repair_mesh(read_mesh(testing::mesh_path(name))).mesh;
    const TriMesh mesh = to_trimesh(input);
    const FeatureSegmentationOptions o = segmentation_caps(mesh, 40);
    const SegmentationResult full = segment_by_features(mesh, o);
    const auto keys = face_position_keys(mesh, kTolerance);
    const FacePartitionRecord record = make_partition_record(keys, full.face_label, "opts");
    double area = 0;
    for (auto f : mesh.faces()) area += mesh.calc_face_area(f);
    const double h = std::sqrt(area / 3000);
    const IndexedMesh edited_input =
        repair_mesh(bump(input, middle_of_median_submesh(input, full.face_label), 3 * h, 0.3 * h)).mesh;
    const TriMesh edited = to_trimesh(edited_input);
    const auto edited_keys = face_position_keys(edited, kTolerance);
    const IncrementalSegmentationResult inc = segment_incrementally(edited, edited_keys, record, o);
    ASSERT_GT(inc.changed_faces, 0u) << name;
    EXPECT_EQ(inc.matched_faces + inc.changed_faces, edited.n_faces());
    expect_bounded_discs(edited, inc.segmentation, o);
    // Every previous submesh none of whose faces changed is a submesh of the new partition.
    const std::set<std::uint64_t> edited_key_set(edited_keys.begin(), edited_keys.end());
    const auto before = extents(keys, full.face_label), after = extents(edited_keys, inc.segmentation.face_label);
    std::size_t untouched = 0;
    for (const auto& extent : before) {
      if (!std::all_of(extent.begin(), extent.end(), [&](std::uint64_t k) { return edited_key_set.count(k) > 0; }))
        continue;
      ++untouched;
      EXPECT_TRUE(after.count(extent)) << name << ": an untouched submesh of " << extent.size()
                                       << " faces was re-segmented";
    }
    EXPECT_EQ(untouched, inc.kept_submeshes) << name;
    EXPECT_GT(untouched, before.size() / 2) << name << ": the edit should be local";
    // Deterministic.
    EXPECT_EQ(segment_incrementally(edited, edited_keys, record, o).segmentation.face_label,
              inc.segmentation.face_label);
  }
}

TEST(IncrementalSegmentation, NewFeaturesWalledOffBySharpEdgesBecomeNewSubmeshes) {
  // A flat grid with a raised square (a new box-shaped boss): the boss's walls and top are
  // reached from the flat part only across sharp edges.
  const IndexedMesh flat = testing::make_grid(12, 12, true);
  const TriMesh flat_mesh = to_trimesh(flat);
  FeatureSegmentationOptions o;
  const SegmentationResult full = segment_by_features(flat_mesh, o);
  ASSERT_EQ(full.submesh_count, 1);
  const FacePartitionRecord record =
      make_partition_record(face_position_keys(flat_mesh, kTolerance), full.face_label, "opts");
  IndexedMesh raised = flat;
  const Vec3 lo = flat.points.front();
  Vec3 hi = lo;
  for (const auto& p : flat.points) hi = hi.cwiseMax(p);
  const double step = (hi.x() - lo.x()) / 12;
  for (auto& p : raised.points) {
    const double u = (p.x() - lo.x()) / step, v = (p.y() - lo.y()) / step;
    if (u > 3.5 && u < 8.5 && v > 3.5 && v < 8.5) p.z() += step;  // vertices 4..8: a 4x4-cell plateau
  }
  const TriMesh mesh = to_trimesh(raised);
  const auto keys = face_position_keys(mesh, kTolerance);
  const IncrementalSegmentationResult inc = segment_incrementally(mesh, keys, record, o);
  EXPECT_GT(inc.changed_faces, 0u);
  EXPECT_EQ(inc.changed_submeshes, 1u);
  EXPECT_GE(inc.new_regions, 1u);
  EXPECT_GT(inc.segmentation.submesh_count, 1) << "the plateau is walled off by sharp edges";
  expect_bounded_discs(mesh, inc.segmentation, o);
  // No submesh crosses a sharp edge between a face of the plateau's top and the flat part.
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const auto f0 = mesh.face_handle(mesh.halfedge_handle(e, 0)), f1 = mesh.face_handle(mesh.halfedge_handle(e, 1));
    if (OpenMesh::dot(mesh.calc_face_normal(f0), mesh.calc_face_normal(f1)) < std::cos(60 * 3.14159265358979 / 180)) {
      EXPECT_NE(inc.segmentation.face_label[f0.idx()], inc.segmentation.face_label[f1.idx()]);
    }
  }
}

TEST(ResultCache, APartitionRecordRoundTripsAndADamagedOneIsAMiss) {
  const auto dir = testing::make_temp_dir("dcquad", "cache-partition");
  ResultCache cache({dir});
  const FacePartitionRecord record = make_partition_record({5, 3, 9, 3, 7}, {0, 1, 1, 2, 0}, "opts");
  EXPECT_EQ(record.keys, (std::vector<std::uint64_t>{5, 7, 9}));  // key 3 is shared: left out
  EXPECT_EQ(record.labels, (std::vector<std::int32_t>{0, 0, 1}));
  const auto key = cache.put_partition(record);
  ASSERT_TRUE(key);
  EXPECT_EQ(*key, partition_record_digest(record));
  const auto back = cache.get_partition(*key);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->keys, record.keys);
  EXPECT_EQ(back->labels, record.labels);
  EXPECT_EQ(back->options, record.options);
  EXPECT_FALSE(cache.get_partition(std::string(32, '0')));
  EXPECT_THROW(cache.get_partition("not a key"), Error);
  // One flipped byte: a miss, counted as damaged.
  const auto path = dir / (*key + ".partition");
  std::string bytes = testing::read_bytes(path);
  bytes[bytes.size() / 2] ^= 1;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  const std::size_t damaged = cache.stats().damaged;
  EXPECT_FALSE(cache.get_partition(*key));
  EXPECT_EQ(cache.stats().damaged, damaged + 1);
  std::filesystem::remove_all(dir);
}

TEST_F(Incremental, AFullRunIsTheSameWithOrWithoutACache) {
  const IndexedMesh input = testing::make_cube(8, true);
  RemeshOptions no_cache = options_;
  no_cache.cache.reset();
  const RunOutput with = run(input, options_, std::nullopt), without = run(input, no_cache, std::nullopt);
  EXPECT_EQ(with.result.mesh.points, without.result.mesh.points);
  EXPECT_EQ(with.result.mesh.face_vertices, without.result.mesh.face_vertices);
  EXPECT_EQ(with.result.report.reuse.segmentation, "full");
  ASSERT_TRUE(with.result.report.reuse.partition);
  EXPECT_EQ(with.previous.partition, with.result.report.reuse.partition);
  EXPECT_FALSE(without.result.report.reuse.partition);
}

TEST_F(Incremental, ThePreviousPartitionIsUsedOnlyWithTheSameSegmentationOptionsAndIntact) {
  const IndexedMesh input = testing::make_cube(8, true);
  const RunOutput first = run(input, options_, std::nullopt);
  ASSERT_TRUE(first.previous.partition);
  const RunOutput same = run(input, options_, first.previous);
  EXPECT_EQ(same.result.report.reuse.segmentation, "incremental");
  EXPECT_EQ(same.result.report.reuse.changed_faces, 0u);
  EXPECT_EQ(same.result.report.reuse.kept_submeshes, first.result.report.submeshes.size());
  // A segmentation option changed: the previous partition does not apply.
  RemeshOptions changed = options_;
  changed.min_region_quads = 2 * options_.min_region_quads;
  EXPECT_EQ(run(input, changed, first.previous).result.report.reuse.segmentation, "full");
  // The partition record damaged, or not named by the report: a full segmentation, still valid.
  PreviousRun unnamed = first.previous;
  unnamed.partition.reset();
  EXPECT_EQ(run(input, options_, unnamed).result.report.reuse.segmentation, "full");
  std::ofstream(dir_ / (*first.previous.partition + ".partition"), std::ios::binary | std::ios::trunc) << "garbage";
  const RunOutput damaged = run(input, options_, first.previous);
  EXPECT_EQ(damaged.result.report.reuse.segmentation, "full");
  EXPECT_EQ(damaged.result.report.reuse.reused, damaged.result.report.submeshes.size());
  expect_valid(damaged.result);
}

// The input vertex nearest the centre of the median-sized submesh (by output quads) of `result`:
// where the benchmark's median edit puts its bump.
Vec3 middle_of_median_submesh(const RemeshResult& result, const IndexedMesh& input) {
  const auto& subs = result.report.submeshes;
  std::vector<int> by_size(subs.size());
  for (std::size_t k = 0; k < subs.size(); ++k) by_size[k] = static_cast<int>(k);
  std::stable_sort(by_size.begin(), by_size.end(), [&](int a, int b) { return subs[a].quads < subs[b].quads; });
  const int median = by_size[by_size.size() / 2];
  Vec3 centre = Vec3::Zero();
  double n = 0;
  for (std::size_t f = 0; f < result.mesh.num_faces(); ++f)
    if (result.face_submesh[f] == median) {
      centre += result.mesh.points[result.mesh.face_begin(f)[0]];
      n += 1;
    }
  centre /= n;
  Vec3 best = input.points.front();
  for (const auto& p : input.points)
    if ((p - centre).squaredNorm() < (best - centre).squaredNorm()) best = p;
  return best;
}

TEST_F(Incremental, TheTrayEditKeepsTheSegmentationAndReMeshesOnlyNearTheEdit) {
  // Regression (issue 13): the median edit of 1002_tray_bottom changed the whole segmentation
  // (region merging and bisection are not local), so almost nothing was reused.
  if (!testing::mesh_exists("1002_tray_bottom.STL")) GTEST_SKIP() << "1002_tray_bottom.STL is missing";
  const IndexedMesh input = read_mesh(testing::mesh_path("1002_tray_bottom.STL"));
  const RunOutput first = run(input, options_, std::nullopt);
  expect_valid(first.result);
  const auto& subs0 = first.result.report.submeshes;
  // The bump in the middle of the median-sized submesh (by output quads), as the benchmark does.
  const Vec3 best = middle_of_median_submesh(first.result, input);
  const double h = first.result.report.target_edge_length;
  const IndexedMesh edited = bump(input, best, 3 * h, 0.3 * h);
  const RunOutput second = run(edited, options_, first.previous);
  expect_valid(second.result);
  const auto& rep = second.result.report;
  EXPECT_EQ(rep.reuse.segmentation, "incremental");
  EXPECT_GT(rep.reuse.changed_faces, 0u);
  // Every submesh is either reused (identical quads) or a changed one or next to one.
  std::map<std::string, int> first_by_hash;
  for (const auto& s : subs0) first_by_hash[s.hash] = s.id;
  std::set<int> changed;
  for (const auto& s : rep.submeshes)
    if (!first_by_hash.count(s.hash)) changed.insert(s.id);
  std::set<int> allowed = changed;
  for (const auto& c : rep.curves)
    if (changed.count(c.submeshes[0]) || changed.count(c.submeshes[1]))
      for (int side : c.submeshes)
        if (side >= 0) allowed.insert(side);
  for (const auto& s : rep.submeshes) {
    if (!s.reused) {
      EXPECT_TRUE(allowed.count(s.id)) << "submesh " << s.id << " re-meshed: " << s.reuse_reason;
      continue;
    }
    EXPECT_EQ(quads_of(second.result, s.id), quads_of(first.result, first_by_hash.at(s.hash))) << "submesh " << s.id;
  }
  // The untouched submeshes keep their extents, so at most the changed ones and a ring around
  // them are re-meshed: far fewer than all.
  EXPECT_GE(rep.reuse.reused + allowed.size(), rep.submeshes.size());
  EXPECT_GE(4 * rep.reuse.kept_submeshes, 3 * subs0.size()) << "most previous submeshes should be untouched";
  EXPECT_LE(4 * rep.reuse.remeshed, rep.submeshes.size()) << "a local edit should re-mesh a small part";
  // The same incremental run again (from the same previous run, after the first one rewrote the
  // re-meshed entries) reuses the same submeshes and gives the same output.
  const RunOutput again = run(edited, options_, first.previous);
  EXPECT_EQ(again.result.report.reuse.reused, rep.reuse.reused);
  EXPECT_EQ(again.result.mesh.points, second.result.mesh.points);
  EXPECT_EQ(again.result.mesh.face_vertices, second.result.mesh.face_vertices);
}

TEST_F(Incremental, RepeatedInstancesAreReusedConsistentlyAcrossIncrementalRuns) {
  // A part with repeated submeshes (flange: its bolt holes; their instances take the
  // representative's quads), edited in its median submesh: every incremental run from the same
  // previous run reuses the same set and finds no foreign cache entry.
  if (!testing::mesh_exists("flange.stl")) GTEST_SKIP() << "flange.stl is missing";
  const IndexedMesh input = read_mesh(testing::mesh_path("flange.stl"));
  options_.target_quads.reset();  // the default target, as the benchmark runs it
  const RunOutput first = run(input, options_, std::nullopt);
  std::size_t instances = 0;
  for (const auto& s : first.result.report.submeshes) instances += s.representative && *s.representative != s.id;
  ASSERT_GT(instances, 0u) << "flange has repeated parts (its bolt holes): find_repeats found none";
  const Vec3 best = middle_of_median_submesh(first.result, input);
  const double h = first.result.report.target_edge_length;
  const IndexedMesh edited = bump(input, best, 3 * h, 0.3 * h);
  const RunOutput a = run(edited, options_, first.previous);
  const RunOutput b = run(edited, options_, first.previous);
  expect_valid(a.result);
  EXPECT_EQ(b.result.report.reuse.reused, a.result.report.reuse.reused);
  for (std::size_t s = 0; s < b.result.report.submeshes.size(); ++s)
    EXPECT_NE(b.result.report.submeshes[s].reuse_reason, "cache entry is not the previous run's") << "submesh " << s;
  EXPECT_EQ(b.result.mesh.points, a.result.mesh.points);
}

TEST(Reuse, ReportsWithoutHashesAreRefused) {
  EXPECT_THROW(previous_run_from_json(nlohmann::json::parse(R"({"target": {"quads": 1}})")), Error);
  EXPECT_THROW(previous_run_from_json(nlohmann::json::array()), Error);
  const auto old = nlohmann::json::parse(
      R"({"target": {"quads": 10, "edge_length": 0.1}, "submeshes": [{"id": 0}], "curves": []})");
  EXPECT_THROW(previous_run_from_json(old), Error);
}

#ifdef DCQUAD_INCREMENTAL_SERVICE_TEST
// ---- the server: reuse_job_id ------------------------------------------------------------------
}  // namespace
}  // namespace dcquad

#include <sstream>

#include "server/job_store.h"

namespace dcquad {
namespace {

// Submits and waits for the job to end; returns its id.
std::string run_job(server::JobStore& store, const v1::JobSpec& spec, const std::string& payload,
                    const IndexedMesh& mesh) {
  auto slot = store.reserve();
  EXPECT_TRUE(slot);
  const std::string id = store.submit(std::move(*slot), spec, payload, mesh);
  std::uint64_t seq = 0;
  for (int round = 0; round < 100; ++round) {
    const auto batch =
        store.wait_events(id, seq, std::chrono::milliseconds(testing::scaled_time(std::chrono::seconds(5))));
    if (!batch) break;
    seq = batch->last_seq;
    if (batch->terminal) break;
  }
  return id;
}

TEST(IncrementalService, ReuseJobIdReusesTheSubmeshesOfAFinishedJob) {
  const auto spool = testing::make_temp_dir("dcquad", "incremental-spool");
  const IndexedMesh cube = testing::make_cube(6, true);
  std::ostringstream obj;
  write_mesh(obj, MeshFormat::kObj, cube);
  v1::JobSpec spec;
  spec.mutable_mesh()->set_format(v1::MESH_FORMAT_OBJ);
  spec.mutable_options()->set_target_quads(800);
  server::JobStoreOptions store_options;
  store_options.spool_dir = spool;
  store_options.max_concurrent = 1;
  store_options.threads_per_job = 2;
  std::string first, second;
  {
    server::JobStore store(store_options);
    first = run_job(store, spec, obj.str(), cube);
    const auto a = store.outcome(first);
    ASSERT_TRUE(a);
    ASSERT_EQ(a->stage, v1::STAGE_DONE) << a->error_message;
    v1::JobSpec again = spec;
    again.set_reuse_job_id(first);
    second = run_job(store, again, obj.str(), cube);
    const auto b = store.outcome(second);
    ASSERT_TRUE(b);
    ASSERT_EQ(b->stage, v1::STAGE_DONE) << b->error_message;
    const auto report = nlohmann::json::parse(b->report_json);
    EXPECT_TRUE(report["reuse"]["requested"].get<bool>());
    EXPECT_EQ(report["reuse"]["reused"].get<std::size_t>(), report["submeshes"].size());
    EXPECT_EQ(report["reuse"]["remeshed"].get<std::size_t>(), 0u);
    // Same input, every submesh reused: the same result bytes.
    EXPECT_EQ(store.read_result(second), store.read_result(first));
    // An unknown job, or one that is not DONE, is refused at Submit with the reason.
    v1::JobSpec unknown = spec;
    unknown.set_reuse_job_id("no-such-job");
    auto slot = store.reserve();
    ASSERT_TRUE(slot);
    try {
      store.submit(std::move(*slot), unknown, obj.str(), cube);
      FAIL() << "an unknown reuse_job_id was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
      EXPECT_NE(std::string(e.what()).find("reuse_job_id"), std::string::npos);
    }
  }
  // The shared cache lives under the spool and is not mistaken for a job after a restart.
  EXPECT_TRUE(std::filesystem::is_directory(spool / "result-cache"));
  {
    server::JobStore store(store_options);
    EXPECT_EQ(store.list().size(), 2u);
    const auto a = store.outcome(first);
    ASSERT_TRUE(a);
    EXPECT_EQ(a->stage, v1::STAGE_DONE);
  }
  std::filesystem::remove_all(spool);
}
#endif

}  // namespace
}  // namespace dcquad
