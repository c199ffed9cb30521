// Tests of core/mesh/repair.h: each repair and each refusal on small synthetic soups, then the
// real meshes of shared/data (defects listed in shared/data/MANIFEST.md).

#include "core/mesh/repair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/error.h"
#include "core/mesh/io.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

using testing::make_cube;
using testing::make_grid;
using testing::make_icosphere;
using testing::make_open_cylinder;
using testing::mesh_exists;
using testing::mesh_path;

std::size_t repair_count(const RepairResult& r, const std::string& kind) {
  for (const Repair& rep : r.repairs)
    if (rep.kind == kind) return rep.count;
  return 0;
}

// Runs repair_mesh and returns the Error it must throw (fails the test if it does not).
Error refusal(const IndexedMesh& mesh, const RepairOptions& options = {}) {
  try {
    repair_mesh(mesh, options);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "repair_mesh did not refuse the mesh";
  return Error(ErrorKind::kInternal, "");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Independent invariant checks (a std::map is fine at test sizes).
struct Topology {
  std::size_t non_manifold_edges = 0;
  std::size_t same_direction_edges = 0;  // an interior edge traversed twice the same way
  std::size_t non_manifold_vertices = 0;
  std::size_t boundary_edges = 0;
};

Topology topology(const IndexedMesh& m) {
  Topology t;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (std::uint32_t i = 0; i < m.face_degree(f); ++i) {
      const std::uint32_t a = m.face_begin(f)[i], b = m.face_begin(f)[(i + 1) % m.face_degree(f)];
      edges[{a, b}].push_back(f);
    }
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> undirected;
  for (const auto& [e, faces] : edges) {
    if (faces.size() > 1) ++t.same_direction_edges;
    undirected[std::minmax(e.first, e.second)] += faces.size();
  }
  for (const auto& [e, n] : undirected) {
    if (n > 2) ++t.non_manifold_edges;
    if (n == 1) ++t.boundary_edges;
  }
  // Fans: per vertex, union its incident faces that share an edge through the vertex.
  std::vector<std::vector<std::size_t>> faces_of(m.num_vertices());
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (std::uint32_t i = 0; i < m.face_degree(f); ++i) faces_of[m.face_begin(f)[i]].push_back(f);
  auto has_edge = [&](std::size_t f, std::uint32_t a, std::uint32_t b) {
    const std::uint32_t n = m.face_degree(f);
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t x = m.face_begin(f)[i], y = m.face_begin(f)[(i + 1) % n];
      if ((x == a && y == b) || (x == b && y == a)) return true;
    }
    return false;
  };
  for (std::uint32_t v = 0; v < m.num_vertices(); ++v) {
    const auto& fs = faces_of[v];
    std::vector<std::size_t> comp(fs.size());
    for (std::size_t i = 0; i < fs.size(); ++i) comp[i] = i;
    for (std::size_t i = 0; i < fs.size(); ++i)
      for (std::size_t j = i + 1; j < fs.size(); ++j) {
        bool share = false;
        for (std::uint32_t k = 0; k < m.face_degree(fs[i]) && !share; ++k) {
          const std::uint32_t w = m.face_begin(fs[i])[k];
          share = w != v && has_edge(fs[i], v, w) && has_edge(fs[j], v, w);
        }
        if (!share) continue;
        const std::size_t from = comp[j], to = comp[i];
        for (auto& c : comp)
          if (c == from) c = to;
      }
    std::sort(comp.begin(), comp.end());
    if (std::unique(comp.begin(), comp.end()) - comp.begin() > 1) ++t.non_manifold_vertices;
  }
  return t;
}

double signed_volume(const IndexedMesh& m) {
  double v = 0.0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const std::uint32_t* p = m.face_begin(f);
    for (std::uint32_t i = 1; i + 1 < m.face_degree(f); ++i)
      v += m.points[p[0]].dot(m.points[p[i]].cross(m.points[p[i + 1]])) / 6.0;
  }
  return v;
}

bool same_mesh(const IndexedMesh& a, const IndexedMesh& b) {
  return a.points == b.points && a.face_offsets == b.face_offsets &&
         a.face_vertices == b.face_vertices;
}

void reverse_face(IndexedMesh& m, std::size_t f) {
  std::reverse(m.face_vertices.begin() + m.face_offsets[f] + 1,
               m.face_vertices.begin() + m.face_offsets[f + 1]);
}

// Checks the repaired mesh is valid and that repairing it again changes nothing.
void expect_valid_and_idempotent(const RepairResult& r, const RepairOptions& options = {}) {
  const Topology t = topology(r.mesh);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_EQ(t.same_direction_edges, 0u);
  const RepairResult again = repair_mesh(r.mesh, options);
  EXPECT_TRUE(again.repairs.empty()) << "second repair: " << again.repairs.front().kind << " "
                                     << again.repairs.front().count;
  EXPECT_TRUE(same_mesh(again.mesh, r.mesh));
}

// ---- clean inputs pass unchanged ----------------------------------------------------------

TEST(Repair, CleanMeshesPassUnchanged) {
  const RepairOptions polygons{/*require_triangles=*/false, /*weld_duplicates=*/true};
  for (const auto& [mesh, options] :
       std::vector<std::pair<IndexedMesh, RepairOptions>>{{make_icosphere(2), {}},
                                                           {make_cube(3, true), {}},
                                                           {make_cube(3, false), polygons},
                                                           {make_grid(4, 3, true), {}},
                                                           {make_grid(4, 3, false), polygons},
                                                           {make_open_cylinder(8, 3, 2.0), {}}}) {
    const RepairResult r = repair_mesh(mesh, options);
    EXPECT_TRUE(r.repairs.empty()) << r.repairs.front().kind;
    EXPECT_TRUE(same_mesh(r.mesh, mesh));
  }
}

// ---- each repair ----------------------------------------------------------------------------

TEST(Repair, RemovesUnreferencedVertices) {
  IndexedMesh m = make_grid(2, 2, true);
  m.points.insert(m.points.begin(), Vec3(9, 9, 9));  // v0 unused, the rest shifted by one
  for (auto& v : m.face_vertices) ++v;
  m.points.emplace_back(std::numeric_limits<double>::quiet_NaN(), 0, 0);  // unused NaN is fine
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(repair_count(r, "unreferenced_vertices"), 2u);
  EXPECT_EQ(r.repairs.size(), 1u);
  EXPECT_TRUE(same_mesh(r.mesh, make_grid(2, 2, true)));
}

TEST(Repair, WeldsBitIdenticalVerticesLowestIndexFirst) {
  // Two triangles of a square, each with its own copy of the shared diagonal, one copy at -0.0.
  IndexedMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-0.0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.add_face({0, 1, 2});
  m.add_face({3, 4, 5});
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(repair_count(r, "welded_vertices"), 2u);
  ASSERT_EQ(r.mesh.num_vertices(), 4u);
  EXPECT_EQ(r.mesh.points[3], Vec3(0, 1, 0));  // order of first appearance
  EXPECT_EQ(r.mesh.face_vertices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(topology(r.mesh).boundary_edges, 4u);
  expect_valid_and_idempotent(r);

  const RepairResult unwelded = repair_mesh(m, {true, /*weld_duplicates=*/false});
  EXPECT_TRUE(unwelded.repairs.empty());
  EXPECT_EQ(unwelded.mesh.num_vertices(), 6u);
}

TEST(Repair, WeldsAnUnweldedCubeIntoAClosedSurface) {
  const IndexedMesh cube = make_cube(2, true);
  IndexedMesh soup;  // every triangle with its own three vertices
  for (std::size_t f = 0; f < cube.num_faces(); ++f) {
    const auto first = static_cast<std::uint32_t>(soup.points.size());
    for (int i = 0; i < 3; ++i) soup.points.push_back(cube.points[cube.face_begin(f)[i]]);
    soup.add_face({first, first + 1, first + 2});
  }
  const RepairResult r = repair_mesh(soup);
  EXPECT_EQ(repair_count(r, "welded_vertices"), soup.num_vertices() - cube.num_vertices());
  EXPECT_EQ(r.mesh.num_vertices(), cube.num_vertices());
  EXPECT_EQ(topology(r.mesh).boundary_edges, 0u);
  expect_valid_and_idempotent(r);
}

TEST(Repair, DropsDegenerateFaces) {
  IndexedMesh m = make_grid(2, 1, true);  // 4 triangles, vertices 0..5
  m.add_face({0, 1, 1});                  // repeated vertex
  m.points.emplace_back(0.5, 0, 0);       // v6 on the edge (0, 1): zero area (collinear)
  m.add_face({0, 6, 1});
  m.points.emplace_back(1, 0, 0);         // v7 == v1: repeated after welding
  m.add_face({7, 1, 4});
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(repair_count(r, "degenerate_faces"), 3u);
  EXPECT_EQ(r.mesh.num_faces(), 4u);
  EXPECT_EQ(r.mesh.num_vertices(), 6u);
  // v6 and v7 are orphaned by their dropped faces (v7's position lives on as v1).
  EXPECT_EQ(repair_count(r, "unreferenced_vertices"), 2u);
  EXPECT_EQ(repair_count(r, "welded_vertices"), 0u);
  expect_valid_and_idempotent(r);
}

TEST(Repair, DropsNearlyZeroAreaFaceButKeepsThinOnes) {
  IndexedMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1e-17, 0}, {0.5, 1e-9, 1}};
  m.add_face({0, 1, 2});  // height/length 1e-17: below 1e-14
  m.add_face({0, 1, 3});  // thin but real
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(repair_count(r, "degenerate_faces"), 1u);
  EXPECT_EQ(r.mesh.num_faces(), 1u);
}

TEST(Repair, DropsDuplicateFacesKeepingTheFirst) {
  IndexedMesh m = make_grid(2, 2, true);
  const std::size_t nf = m.num_faces();
  m.add_face({m.face_begin(1)[0], m.face_begin(1)[1], m.face_begin(1)[2]});  // same
  m.add_face({m.face_begin(2)[0], m.face_begin(2)[2], m.face_begin(2)[1]});  // reversed
  m.add_face({m.face_begin(3)[1], m.face_begin(3)[2], m.face_begin(3)[0]});  // rotated
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(repair_count(r, "duplicate_faces"), 3u);
  EXPECT_EQ(r.repairs.size(), 1u);
  EXPECT_EQ(r.mesh.num_faces(), nf);
  EXPECT_TRUE(same_mesh(r.mesh, make_grid(2, 2, true)));
}

TEST(Repair, DropsDuplicatePolygons) {
  IndexedMesh m = make_grid(2, 1, false);
  m.add_face({4, 5, 2, 1});  // face 1 (1, 2, 5, 4) reversed
  const RepairResult r = repair_mesh(m, {/*require_triangles=*/false, true});
  EXPECT_EQ(repair_count(r, "duplicate_faces"), 1u);
  EXPECT_EQ(r.mesh.num_faces(), 2u);
}

TEST(Repair, SplitsBowTieVertexIntoTwo) {
  IndexedMesh m;  // two triangles touching at v0 only
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  m.add_face({0, 1, 2});
  m.add_face({0, 3, 4});
  ASSERT_EQ(topology(m).non_manifold_vertices, 1u);
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(repair_count(r, "split_nonmanifold_vertices"), 1u);
  EXPECT_EQ(r.repairs.size(), 1u);
  ASSERT_EQ(r.mesh.num_vertices(), 6u);
  EXPECT_EQ(r.mesh.points[5], r.mesh.points[0]);  // the new fan's copy is appended
  EXPECT_EQ(r.mesh.face_vertices, (std::vector<std::uint32_t>{0, 1, 2, 5, 3, 4}));
  expect_valid_and_idempotent(r);
}

TEST(Repair, SplitsPinchedDoubleCone) {
  // Two cones of a closed surface meeting at one apex (like the teapot's pinched poles).
  IndexedMesh m;
  const int n = 6;
  m.points.emplace_back(0, 0, 0);  // shared apex
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.14159265358979 * i / n, z = side == 0 ? 1.0 : -1.0;
      m.points.emplace_back(std::cos(a), std::sin(a), z);
    }
  m.points.emplace_back(0, 0, 1);   // cap centres
  m.points.emplace_back(0, 0, -1);
  const std::uint32_t top = 2 * n + 1, bottom = 2 * n + 2;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    m.add_face({0, 1 + j, 1 + i});            // upper cone, outward
    m.add_face({top, 1 + i, 1 + j});          // upper cap
    m.add_face({0, 1 + n + i, 1 + n + j});    // lower cone
    m.add_face({bottom, 1 + n + j, 1 + n + i});
  }
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(repair_count(r, "split_nonmanifold_vertices"), 1u);
  EXPECT_EQ(repair_count(r, "flipped_faces"), 0u);
  EXPECT_EQ(r.mesh.num_vertices(), m.num_vertices() + 1);
  EXPECT_GT(signed_volume(r.mesh), 0.0);
  expect_valid_and_idempotent(r);
}

TEST(Repair, ReorientsAFlippedFaceOfACube) {
  IndexedMesh m = make_cube(2, true);
  reverse_face(m, 5);
  ASSERT_GT(topology(m).same_direction_edges, 0u);
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(repair_count(r, "flipped_faces"), 1u);
  EXPECT_EQ(r.repairs.size(), 1u);
  EXPECT_EQ(topology(r.mesh).same_direction_edges, 0u);
  EXPECT_NEAR(signed_volume(r.mesh), 1.0, 1e-12);
  expect_valid_and_idempotent(r);
}

TEST(Repair, FlipsInsideOutSphereOutward) {
  IndexedMesh m = make_icosphere(2);
  ASSERT_GT(signed_volume(m), 0.0);
  for (std::size_t f = 0; f < m.num_faces(); ++f) reverse_face(m, f);
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(repair_count(r, "flipped_faces"), m.num_faces());
  EXPECT_GT(signed_volume(r.mesh), 0.0);
  EXPECT_TRUE(same_mesh(r.mesh, make_icosphere(2)));
  expect_valid_and_idempotent(r);
}

TEST(Repair, OrientsEachComponentOnItsOwn) {
  // An outward sphere and an inside-out cube (shifted): only the cube's faces flip.
  IndexedMesh m = make_icosphere(1);
  const IndexedMesh cube = make_cube(1, true);
  const auto base = static_cast<std::uint32_t>(m.points.size());
  for (const Vec3& p : cube.points) m.points.push_back(p + Vec3(5, 0, 0));
  for (std::size_t f = 0; f < cube.num_faces(); ++f) {
    const std::uint32_t* v = cube.face_begin(f);
    m.add_face({base + v[0], base + v[2], base + v[1]});
  }
  // An open component whose first face is kept as it is: a reversed-then-mixed strip.
  IndexedMesh strip = make_grid(3, 1, true);
  reverse_face(strip, 2);
  const auto base2 = static_cast<std::uint32_t>(m.points.size());
  for (const Vec3& p : strip.points) m.points.push_back(p + Vec3(0, 5, 0));
  for (std::size_t f = 0; f < strip.num_faces(); ++f) {
    const std::uint32_t* v = strip.face_begin(f);
    m.add_face({base2 + v[0], base2 + v[1], base2 + v[2]});
  }
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(repair_count(r, "flipped_faces"), cube.num_faces() + 1);
  expect_valid_and_idempotent(r);
}

// ---- each refusal ---------------------------------------------------------------------------

TEST(Repair, RefusesEmptyMesh) {
  IndexedMesh m;
  m.points = {{0, 0, 0}};
  const Error e = refusal(m);
  EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  EXPECT_EQ(std::string(e.what()), "empty mesh: 0 faces");
}

TEST(Repair, RefusesMeshWithOnlyDegenerateFaces) {
  IndexedMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  m.add_face({0, 1, 2});
  const Error e = refusal(m);
  EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  EXPECT_TRUE(contains(e.what(), "empty mesh after repair")) << e.what();
}

TEST(Repair, RefusesMalformedOffsets) {
  IndexedMesh m = make_grid(1, 1, true);
  m.face_offsets.back() = 2;
  EXPECT_EQ(refusal(m).kind(), ErrorKind::kInvalidInput);
}

TEST(Repair, RefusesFaceWithFewerThanThreeVertices) {
  IndexedMesh m = make_grid(2, 1, true);
  m.add_face({0, 1});
  const Error e = refusal(m);
  EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  EXPECT_TRUE(contains(e.what(), "fewer than 3")) << e.what();
  EXPECT_TRUE(contains(e.what(), "1 face;")) << e.what();
  EXPECT_TRUE(contains(e.what(), "face f4")) << e.what();
}

TEST(Repair, RefusesIndexOutOfRange) {
  IndexedMesh m = make_grid(2, 1, true);
  m.add_face({0, 1, 17});
  m.add_face({0, 18, 19});
  const Error e = refusal(m);
  EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  EXPECT_TRUE(contains(e.what(), "out of range: 3 face corners")) << e.what();
  EXPECT_TRUE(contains(e.what(), "face f4 refers to v17")) << e.what();
}

TEST(Repair, RefusesNaNAndInfCoordinates) {
  IndexedMesh m = make_grid(2, 2, true);
  m.points[4].y() = std::numeric_limits<double>::quiet_NaN();
  m.points[7].z() = std::numeric_limits<double>::infinity();
  const Error e = refusal(m);
  EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  EXPECT_TRUE(contains(e.what(), "non-finite coordinates: 2 vertices")) << e.what();
  EXPECT_TRUE(contains(e.what(), "first: v4 at (1, nan, 0)")) << e.what();
}

TEST(Repair, RefusesPolygonsWhenTrianglesAreRequired) {
  const IndexedMesh m = make_grid(3, 2, false);
  const Error e = refusal(m);
  EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  EXPECT_TRUE(contains(e.what(), "6 faces")) << e.what();
  EXPECT_TRUE(contains(e.what(), "first: face f0 with 4 vertices")) << e.what();
  EXPECT_NO_THROW(repair_mesh(m, {/*require_triangles=*/false, true}));
}

TEST(Repair, RefusesThreeFacesOnAnEdge) {
  IndexedMesh m;  // a "book" of three pages on the edge (v0, v1)
  m.points = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, -1, 0}};
  m.add_face({0, 1, 2});
  m.add_face({1, 0, 3});
  m.add_face({0, 1, 4});
  const Error e = refusal(m);
  EXPECT_EQ(e.kind(), ErrorKind::kTopology);
  EXPECT_TRUE(contains(e.what(), "non-manifold edges: 1 edge is shared by 3 or more faces; "
                                 "first: edge (v0, v1) at (0, 0, 0.5)"))
      << e.what();
}

TEST(Repair, NonManifoldEdgeNamesOriginalVertexIndices) {
  IndexedMesh m;  // the same book, the shared edge given by duplicated vertices 5, 6
  m.points = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, -1, 0}, {0, 0, 0}, {0, 0, 1}};
  m.add_face({5, 6, 2});
  m.add_face({1, 0, 3});
  m.add_face({0, 6, 4});
  const Error e = refusal(m);
  EXPECT_EQ(e.kind(), ErrorKind::kTopology);
  EXPECT_TRUE(contains(e.what(), "first: edge (v0, v1)")) << e.what();
}

TEST(Repair, RefusesMoebiusStrip) {
  IndexedMesh m;
  const int n = 12;
  const double kPi = 3.14159265358979323846;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n;
    for (const double s : {-0.3, 0.3}) {
      const double r = 1 + s * std::cos(t / 2);
      m.points.emplace_back(r * std::cos(t), r * std::sin(t), s * std::sin(t / 2));
    }
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t a = 2 * i, b = 2 * i + 1;
    // The last quad glues (a, b) to the first column with a half twist: (1, 0).
    const std::uint32_t c = i + 1 < n ? 2 * i + 2 : 1, d = i + 1 < n ? 2 * i + 3 : 0;
    m.add_face({a, c, d});
    m.add_face({a, d, b});
  }
  ASSERT_EQ(topology(m).non_manifold_edges, 0u);
  const Error e = refusal(m);
  EXPECT_EQ(e.kind(), ErrorKind::kTopology);
  EXPECT_TRUE(contains(e.what(), "non-orientable component: 1 component of 1")) << e.what();
}

// ---- real meshes ----------------------------------------------------------------------------

class RepairRealMesh : public ::testing::Test {
 protected:
  static IndexedMesh read(const std::string& name) {
    if (!mesh_exists(name)) return {};
    return read_mesh(mesh_path(name));
  }
};

TEST_F(RepairRealMesh, TeapotIsRepairedToAValidMesh) {
  if (!mesh_exists("teapot.obj")) GTEST_SKIP() << "teapot.obj not available";
  const IndexedMesh in = read("teapot.obj");
  const RepairResult r = repair_mesh(in);
  EXPECT_GT(repair_count(r, "welded_vertices"), 0u);
  EXPECT_GT(repair_count(r, "split_nonmanifold_vertices"), 0u);
  const Topology t = topology(r.mesh);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.same_direction_edges, 0u);
  expect_valid_and_idempotent(r);
}

TEST_F(RepairRealMesh, CycloidalIsRefusedForNonManifoldEdges) {
  if (!mesh_exists("cycloidal.ply")) GTEST_SKIP() << "cycloidal.ply not available";
  const Error e = refusal(read("cycloidal.ply"));
  EXPECT_EQ(e.kind(), ErrorKind::kTopology);
  EXPECT_TRUE(contains(e.what(), "non-manifold")) << e.what();
  EXPECT_TRUE(contains(e.what(), "242 edges")) << e.what();
}

TEST_F(RepairRealMesh, StanfordBunnyLosesItsUnreferencedVertices) {
  if (!mesh_exists("stanford-bunny.obj")) GTEST_SKIP() << "stanford-bunny.obj not available";
  const IndexedMesh in = read("stanford-bunny.obj");
  const RepairResult r = repair_mesh(in);
  ASSERT_EQ(r.repairs.size(), 1u) << r.repairs.back().kind;
  EXPECT_EQ(repair_count(r, "unreferenced_vertices"), 1113u);
  EXPECT_EQ(r.mesh.num_vertices(), in.num_vertices() - 1113);
  EXPECT_EQ(r.mesh.face_offsets, in.face_offsets);
  expect_valid_and_idempotent(r);
}

// horse.ply is closed and consistently oriented, but inside out: its signed volume is negative
// and the normals stored in the file point inward too (at the vertex of largest x, nx < 0).
TEST_F(RepairRealMesh, HorseIsInsideOutAndIsFlippedOutward) {
  if (!mesh_exists("horse.ply")) GTEST_SKIP() << "horse.ply not available";
  const IndexedMesh in = read("horse.ply");
  ASSERT_LT(signed_volume(in), 0.0);
  const RepairResult r = repair_mesh(in);
  ASSERT_EQ(r.repairs.size(), 1u) << r.repairs.front().kind;
  EXPECT_EQ(repair_count(r, "flipped_faces"), in.num_faces());
  EXPECT_GT(signed_volume(r.mesh), 0.0);
  EXPECT_EQ(r.mesh.points, in.points);
  expect_valid_and_idempotent(r);
}

TEST_F(RepairRealMesh, CleanFilesPassUnchanged) {
  for (const char* name :
       {"bunny.off", "fertility.off", "amo.off", "fandisk.off", "rocker-arm.obj",
        "t13_data.stl", "cheese.off", "counter.unitsmm.STL", "1002_tray_bottom.STL", "flange.stl",
        "face.obj", "aneurysm_data.stl"}) {
    if (!mesh_exists(name)) continue;
    SCOPED_TRACE(name);
    const IndexedMesh in = read(name);
    const RepairResult r = repair_mesh(in);
    EXPECT_TRUE(r.repairs.empty()) << r.repairs.front().kind << " " << r.repairs.front().count;
    EXPECT_TRUE(same_mesh(r.mesh, in));
  }
}

}  // namespace
}  // namespace dcquad
