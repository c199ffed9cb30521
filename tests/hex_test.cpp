// Tests of core/hex: the hex-dominant volume mesher (issue 11).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/hex/closed_surface.h"
#include "core/hex/hex_mesh.h"
#include "core/hex/io_msh_volume.h"
#include "core/hex/point_insertion.h"
#include "core/hex/recombine.h"
#include "core/hex/tetrahedralize.h"
#include "core/hex/volume_mesh.h"
#include "core/mesh/io.h"
#include "core/mesh/repair.h"
#include "core/pipeline/hex_boundary.h"

namespace dcquad {
namespace {

// Closed triangulated box [0, nx*h] x [0, ny*h] x [0, nz*h], a regular grid of n x n squares per
// face (each split in 2), consistently oriented outward. Coordinates are i*h exactly, so that the
// copies of a vertex on several faces are bit-identical (repair welds them). With quads, each
// square is one quad instead of two triangles.
IndexedMesh grid_box(int nx, int ny, int nz, double h, bool quads = false) {
  IndexedMesh m;
  const int n[3] = {nx, ny, nz};
  auto quad_face = [&](int axis, bool top) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const std::uint32_t base = static_cast<std::uint32_t>(m.points.size());
    for (int j = 0; j <= n[v]; ++j)
      for (int i = 0; i <= n[u]; ++i) {
        Vec3 p;
        p[axis] = top ? n[axis] * h : 0.0;
        p[u] = i * h;
        p[v] = j * h;
        m.points.push_back(p);
      }
    auto id = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (n[u] + 1) + i); };
    for (int j = 0; j < n[v]; ++j)
      for (int i = 0; i < n[u]; ++i) {
        const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
        if (quads) {
          if (top)
            m.add_face({a, b, c, d});
          else
            m.add_face({a, d, c, b});
        } else if (top) {
          m.add_face({a, b, c});
          m.add_face({a, c, d});
        } else {
          m.add_face({a, c, b});
          m.add_face({a, d, c});
        }
      }
  };
  for (int axis = 0; axis < 3; ++axis) {
    quad_face(axis, false);
    quad_face(axis, true);
  }
  return m;
}

std::vector<Vec3> unit_cube() {
  return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
}

double tet_volume(const std::vector<Vec3>& p, const Tetrahedron& t) {
  return (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).dot(p[t[3]] - p[t[0]]) / 6;
}

// Orients each tetrahedron positively.
std::vector<Tetrahedron> oriented(const std::vector<Vec3>& p, std::vector<Tetrahedron> tets) {
  for (Tetrahedron& t : tets)
    if (tet_volume(p, t) < 0) std::swap(t[2], t[3]);
  return tets;
}


// Closed surface of a union of voxels [i, i+1] x [j, j+1] x [k, k+1] * s: every face between a
// filled and an empty voxel as 2 triangles, outward; coordinates are exact multiples of s.
IndexedMesh voxel_surface(const std::set<std::array<int, 3>>& filled, const Vec3& s) {
  IndexedMesh m;
  std::map<std::array<int, 3>, std::uint32_t> ids;
  const auto id = [&](std::array<int, 3> c) {
    const auto it = ids.find(c);
    if (it != ids.end()) return it->second;
    const auto n = static_cast<std::uint32_t>(m.points.size());
    m.points.push_back(Vec3(c[0], c[1], c[2]).cwiseProduct(s));
    ids[c] = n;
    return n;
  };
  for (const auto& v : filled)
    for (int axis = 0; axis < 3; ++axis)
      for (const int side : {0, 1}) {
        std::array<int, 3> nb = v;
        nb[static_cast<std::size_t>(axis)] += side ? 1 : -1;
        if (filled.count(nb)) continue;
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        std::array<std::uint32_t, 4> q{};
        for (int c = 0; c < 4; ++c) {
          std::array<int, 3> p = v;
          p[static_cast<std::size_t>(axis)] += side;
          p[static_cast<std::size_t>(u)] += (c == 1 || c == 2) ? 1 : 0;
          p[static_cast<std::size_t>(w)] += (c >= 2) ? 1 : 0;
          q[static_cast<std::size_t>(c)] = id(p);
        }
        // (u, w) counter-clockwise seen from +axis is outward for side 1.
        if (side) {
          m.add_face({q[0], q[1], q[2]});
          m.add_face({q[0], q[2], q[3]});
        } else {
          m.add_face({q[0], q[2], q[1]});
          m.add_face({q[0], q[3], q[2]});
        }
      }
  return m;
}

std::vector<std::array<std::uint32_t, 3>> triangles_of(const IndexedMesh& m) {
  std::vector<std::array<std::uint32_t, 3>> t(m.num_faces());
  for (std::size_t f = 0; f < m.num_faces(); ++f) std::copy(m.face_begin(f), m.face_begin(f) + 3, t[f].begin());
  return t;
}

// Every face of `tets` is shared by two of them or is one triangle of `boundary`, and every
// boundary triangle is a face of exactly one tetrahedron, lying on its inner side.
void expect_conforming(const std::vector<Vec3>& p, const std::vector<Tetrahedron>& tets,
                       const std::vector<std::array<std::uint32_t, 3>>& boundary) {
  std::map<std::array<std::uint32_t, 3>, int> uses;
  for (const Tetrahedron& t : tets) {
    ASSERT_GT(tet_volume(p, t), 0);
    for (int k = 0; k < 4; ++k) {
      std::array<std::uint32_t, 3> f{t[static_cast<std::size_t>((k + 1) % 4)], t[static_cast<std::size_t>((k + 2) % 4)],
                                     t[static_cast<std::size_t>((k + 3) % 4)]};
      std::sort(f.begin(), f.end());
      ++uses[f];
    }
  }
  std::set<std::array<std::uint32_t, 3>> on_boundary;
  for (auto f : boundary) {
    std::sort(f.begin(), f.end());
    on_boundary.insert(f);
    EXPECT_EQ(uses[f], 1) << "a boundary triangle must be a face of exactly one inside tetrahedron";
  }
  std::size_t open = 0;
  for (const auto& [f, n] : uses)
    if (n == 1 && !on_boundary.count(f)) ++open;
  EXPECT_EQ(open, 0u) << "faces used once that are not boundary triangles";
}

TEST(ClosedSurface, InsideOutsideAndVolumeOfABox) {
  const ClosedSurface box(grid_box(2, 3, 4, 0.5));
  EXPECT_NEAR(box.enclosed_volume(), 1.0 * 1.5 * 2.0, 1e-12);
  // Points on the grid's vertical lines hit edges and vertices of the surface: the perturbation
  // must count exactly one crossing.
  EXPECT_TRUE(box.inside({0.5, 0.5, 0.5}));
  EXPECT_TRUE(box.inside({0.5, 1.0, 1.5}));
  EXPECT_TRUE(box.inside({0.25, 0.75, 0.1}));
  EXPECT_FALSE(box.inside({0.5, 0.5, 2.5}));
  EXPECT_FALSE(box.inside({0.5, 0.5, -0.5}));
  EXPECT_FALSE(box.inside({1.5, 0.5, 0.5}));
}

TEST(ScaledJacobian, IdealElementsAreOneAndInvertedElementsAreDetected) {
  const std::vector<Vec3> c = unit_cube();
  EXPECT_NEAR(scaled_jacobian(ElementType::kHexahedron, c.data()), 1.0, 1e-12);
  const Vec3 tet[4] = {{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0}, {0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3)}};
  EXPECT_NEAR(scaled_jacobian(ElementType::kTetrahedron, tet), 1.0, 1e-12);

  VolumeMesh mesh;
  mesh.points = c;
  VolumeElement good;
  good.type = ElementType::kHexahedron;
  for (std::uint32_t i = 0; i < 8; ++i) good.v[i] = i;
  mesh.elements.push_back(good);
  EXPECT_EQ(find_inverted_elements(mesh).count, 0u);
  EXPECT_NEAR(element_volume(mesh, good), 1.0, 1e-12);
  // Top and bottom swapped: inverted at every corner.
  VolumeElement flipped = good;
  for (std::uint32_t i = 0; i < 4; ++i) std::swap(flipped.v[i], flipped.v[i + 4]);
  mesh.elements.push_back(flipped);
  // A hexahedron with one corner pushed through the opposite face: inverted at that corner only.
  mesh.points.push_back({0.5, 0.5, 1.5});
  VolumeElement dented = good;
  dented.v[0] = 8;
  mesh.elements.push_back(dented);
  const InvertedElements inv = find_inverted_elements(mesh);
  EXPECT_EQ(inv.count, 2u);
  ASSERT_EQ(inv.first.size(), 2u);
  EXPECT_EQ(inv.first[0], 1u);
  EXPECT_EQ(inv.first[1], 2u);
}

// The hex patterns: each hand-built tet set of the unit cube is recognised as one hexahedron made
// of exactly those tets, with positive corners.
void expect_one_hex(const std::vector<Vec3>& p, const std::vector<Tetrahedron>& tets, std::size_t tet_count) {
  double v = 0;
  for (const Tetrahedron& t : tets) v += tet_volume(p, t);
  ASSERT_NEAR(v, 1.0, 1e-12) << "the hand-built set must tile the cube";
  const auto hexes = enumerate_hexahedra(p, tets, 0.3);
  ASSERT_EQ(hexes.size(), 1u);
  EXPECT_EQ(hexes[0].tets.size(), tet_count);
  EXPECT_GT(hexes[0].quality, 0.99);
  EXPECT_EQ(hexes[0].boundary.size(), 12u);
  VolumeMesh m;
  m.points = p;
  m.elements.push_back(hexes[0].element);
  EXPECT_EQ(find_inverted_elements(m).count, 0u);
  EXPECT_NEAR(element_volume(m, hexes[0].element), 1.0, 1e-12);
  const RecombineResult r = recombine_tetrahedra(p, tets);
  ASSERT_EQ(r.mesh.elements.size(), 1u);
  EXPECT_EQ(r.mesh.elements[0].type, ElementType::kHexahedron);
}

TEST(Recombine, FiveTetPattern) {
  const auto p = unit_cube();
  // Four corner tetrahedra at 1, 3, 4, 6 and the regular central one on 0, 2, 5, 7.
  expect_one_hex(p, oriented(p, {{1, 0, 2, 5}, {3, 0, 2, 7}, {4, 0, 5, 7}, {6, 2, 5, 7}, {0, 2, 5, 7}}), 5);
}

TEST(Recombine, SixTetPatternAroundADiagonal) {
  const auto p = unit_cube();
  expect_one_hex(p, oriented(p, {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}}), 6);
}

TEST(Recombine, SixTetPatternOfTwoPrisms) {
  const auto p = unit_cube();
  // The cube cut into two prisms by the plane through 0, 2, 6, 4; each prism in 3 tets.
  expect_one_hex(p, oriented(p, {{0, 1, 2, 5}, {0, 2, 6, 5}, {0, 6, 4, 5}, {0, 2, 3, 7}, {0, 2, 7, 6}, {0, 6, 7, 4}}), 6);
}

TEST(Recombine, TetSetsThatAreNotAHexAreRejected) {
  auto p = unit_cube();
  // Five of the six tets around the diagonal: the boundary is not the cube's 12 triangles.
  const auto partial = oriented(p, {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}});
  EXPECT_TRUE(enumerate_hexahedra(p, partial, 0.3).empty());
  // A hex too distorted for the quality threshold.
  p[6] = {3, 3, 3};
  const auto distorted = oriented(p, {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}});
  EXPECT_TRUE(enumerate_hexahedra(p, distorted, 0.6).empty());
}

TEST(Recombine, TwoCubesShareAMatchingQuad) {
  // Two unit cubes side by side (x in [0,2]), each in 6 tets around its own diagonal.
  std::vector<Vec3> p = unit_cube();
  for (int i = 0; i < 8; ++i) p.push_back(p[static_cast<std::size_t>(i)] + Vec3(1, 0, 0));
  // Cube A on 0..7; cube B on 8..15 whose left face (8,11,15,12) is A's right face (1,2,6,5):
  // weld by mapping 8->1, 11->2, 15->6, 12->5.
  std::vector<Tetrahedron> a = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  std::vector<Tetrahedron> tets = a;
  const std::uint32_t weld[16] = {0, 1, 2, 3, 4, 5, 6, 7, 1, 9, 10, 2, 5, 13, 14, 6};
  // Cube B around its diagonal 9-15 (B's corner 1 to corner 7) so that its left face diagonal is
  // 8-15 = 1-6, the same as A's right face diagonal 1-6.
  for (Tetrahedron t : {Tetrahedron{9, 10, 11, 15}, Tetrahedron{9, 11, 8, 15}, Tetrahedron{9, 8, 12, 15},
                        Tetrahedron{9, 12, 13, 15}, Tetrahedron{9, 13, 14, 15}, Tetrahedron{9, 14, 10, 15}}) {
    for (auto& v : t) v = weld[v];
    tets.push_back(t);
  }
  tets = oriented(p, tets);
  double v = 0;
  for (const auto& t : tets) v += tet_volume(p, t);
  ASSERT_NEAR(v, 2.0, 1e-12);
  const RecombineResult r = recombine_tetrahedra(p, tets);
  ASSERT_EQ(r.mesh.elements.size(), 2u);
  for (const auto& e : r.mesh.elements) EXPECT_EQ(e.type, ElementType::kHexahedron);
  EXPECT_EQ(r.nonconforming_quad_faces, 0u);
}

ElementCandidate fake(std::vector<std::uint32_t> tets, std::vector<std::pair<TriangleKey, FaceKey>> boundary) {
  ElementCandidate c;
  c.element.type = ElementType::kHexahedron;
  c.tets = std::move(tets);
  c.boundary = std::move(boundary);
  return c;
}

TEST(Recombine, CompatibilityRules) {
  const TriangleKey t012{0, 1, 2}, t023{0, 2, 3};
  const FaceKey q0123{0, 1, 2, 3}, q0124{0, 1, 2, 4}, tri012{0, 1, 2, kNoVertex};
  std::vector<ElementCandidate> ranked;
  ranked.push_back(fake({0, 1}, {{t012, q0123}, {t023, q0123}}));  // taken
  ranked.push_back(fake({1, 2}, {{{5, 6, 7}, {5, 6, 7, 8}}}));     // shares tet 1: refused
  ranked.push_back(fake({3}, {{t012, q0124}}));                     // other quad on triangle 012: refused
  ranked.push_back(fake({4}, {{t012, tri012}}));                    // triangle face against a quad: refused
  ranked.push_back(fake({5, 6}, {{t012, q0123}, {t023, q0123}}));   // the same quad: matches, taken
  std::vector<char> used(7, 0);
  FaceRegistry faces;
  const auto selected = select_compatible(ranked, used, faces);
  ASSERT_EQ(selected, (std::vector<std::size_t>{0, 4}));
  EXPECT_EQ(faces.by_triangle.at(t012).uses, 2u);
  EXPECT_TRUE(used[0] && used[1] && used[5] && used[6]);
  EXPECT_FALSE(used[2] || used[3] || used[4]);
}

TEST(HexMesh, CubeWithADividingSizeIsAllHexahedra) {
  const double h = 0.25;
  const IndexedMesh box = grid_box(4, 4, 4, h);
  HexMeshOptions options;
  options.size = h;
  options.frame = VolumeFrameKind::kPrincipalNormals;  // a cube: falls back to the world axes
  const HexMeshResult r = hex_dominant_mesh(box, options);
  EXPECT_EQ(r.mesh.points.size(), 125u);
  EXPECT_EQ(r.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].count, 64u);
  EXPECT_EQ(r.mesh.elements.size(), 64u);
  EXPECT_NEAR(r.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].min_scaled_jacobian, 1.0, 1e-9);
  EXPECT_EQ(r.inverted.count, 0u);
  EXPECT_LT(r.volume_error, 1e-9);
  EXPECT_EQ(r.nonconforming_quad_faces, 0u);
  // With the boundary pass (lattice nodes on the faces coincide with the surface vertices).
  options.project_to_surface = true;
  const HexMeshResult p = hex_dominant_mesh(box, options);
  EXPECT_EQ(p.mesh.points.size(), 125u);
  EXPECT_EQ(p.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].count, 64u);
  EXPECT_EQ(p.mesh.elements.size(), 64u);
  // The same cube given as quads (as `dcquad remesh` writes them): split into triangles first.
  const HexMeshResult q = hex_dominant_mesh(grid_box(4, 4, 4, h, true), options);
  EXPECT_EQ(q.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].count, 64u);
  EXPECT_EQ(q.mesh.elements.size(), 64u);
  options.project_to_surface = false;
  // A non-cubic box too.
  options.size = 0.5;
  const HexMeshResult b = hex_dominant_mesh(grid_box(2, 3, 5, 0.5), options);
  EXPECT_EQ(b.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].count, 30u);
  EXPECT_EQ(b.mesh.elements.size(), 30u);
}

// Two boxes 1e-6 h apart (an assembly of parts that touch): each is meshed on its own, so the gap
// costs nothing and both are all hexahedra; a box with a box-shaped cavity stays one solid.
TEST(HexMesh, SeparateSolidsAreMeshedOneByOne) {
  const double h = 0.25;
  IndexedMesh two = grid_box(4, 4, 4, h);
  const IndexedMesh other = grid_box(2, 4, 4, h);
  const auto offset = static_cast<std::uint32_t>(two.points.size());
  for (const Vec3& p : other.points) two.points.push_back(p + Vec3(1 + 1e-6 * h, 0, 0));
  for (std::size_t f = 0; f < other.num_faces(); ++f) {
    std::vector<std::uint32_t> face(other.face_begin(f), other.face_begin(f) + other.face_degree(f));
    for (std::uint32_t& v : face) v += offset;
    two.add_face(face.begin(), face.end());
  }
  HexMeshOptions options;
  options.size = h;
  const HexMeshResult r = hex_dominant_mesh(two, options);
  EXPECT_EQ(r.bodies, 2u);
  EXPECT_EQ(r.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].count, 64u + 32u);
  EXPECT_EQ(r.mesh.elements.size(), 96u);
  EXPECT_EQ(r.inverted.count, 0u);
  EXPECT_LT(r.volume_error, 1e-9);
  EXPECT_NEAR(r.enclosed_volume, 1.5, 1e-9);
  EXPECT_EQ(r.steiner_points, 0u);
  // A 1 x 1 x 1 box with a 0.5 x 0.5 x 0.5 cavity (the inner surface reversed): one solid.
  IndexedMesh hollow = grid_box(4, 4, 4, h);
  const IndexedMesh inner = grid_box(2, 2, 2, h);
  const auto base = static_cast<std::uint32_t>(hollow.points.size());
  for (const Vec3& p : inner.points) hollow.points.push_back(p + Vec3(h, h, h));
  for (std::size_t f = 0; f < inner.num_faces(); ++f) {
    std::vector<std::uint32_t> face(inner.face_begin(f), inner.face_begin(f) + inner.face_degree(f));
    std::reverse(face.begin(), face.end());
    for (std::uint32_t& v : face) v += base;
    hollow.add_face(face.begin(), face.end());
  }
  const HexMeshResult c = hex_dominant_mesh(hollow, options);
  EXPECT_EQ(c.bodies, 1u);
  EXPECT_NEAR(c.enclosed_volume, 1 - 0.125, 1e-9);
  EXPECT_LT(c.volume_error, 1e-9);
  EXPECT_EQ(c.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].count, 64u - 8u);
  EXPECT_EQ(c.inverted.count, 0u);
}

TEST(HexMesh, SameResultForAnyThreadCount) {
  const IndexedMesh mesh = read_mesh(std::string(DCQUAD_MESH_DIR) + "/fandisk.off");
  HexMeshOptions options;
  options.size = 0.35;
  options.recombine.threads = 1;
  const HexMeshResult one = hex_dominant_mesh(mesh, options);
  options.recombine.threads = 2;
  const HexMeshResult two = hex_dominant_mesh(mesh, options);
  ASSERT_EQ(one.mesh.elements.size(), two.mesh.elements.size());
  for (std::size_t i = 0; i < one.mesh.elements.size(); ++i) {
    ASSERT_EQ(one.mesh.elements[i].type, two.mesh.elements[i].type);
    ASSERT_EQ(one.mesh.elements[i].v, two.mesh.elements[i].v);
  }
}

TEST(HexMesh, ClosedCadMeshVolumeAndValidity) {
  const IndexedMesh mesh = read_mesh(std::string(DCQUAD_MESH_DIR) + "/fandisk.off");
  HexMeshOptions options;
  options.size = 0.25;
  const HexMeshResult r = hex_dominant_mesh(mesh, options);
  EXPECT_EQ(r.inverted.count, 0u);
  EXPECT_LT(r.volume_error, 1e-3) << "meshed " << r.meshed_volume << " enclosed " << r.enclosed_volume;
  EXPECT_GT(r.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].count, 0u);
  double total = 0;
  for (const auto& s : r.by_type) total += s.volume;
  EXPECT_NEAR(total, r.meshed_volume, 1e-9 * r.meshed_volume);
  // The report has the slides' columns.
  const auto j = hex_mesh_report_json(r);
  EXPECT_EQ(j["vertices"].get<std::size_t>(), r.mesh.points.size());
  double pct = 0;
  for (const char* t : {"hexahedron", "prism", "pyramid", "tetrahedron"}) pct += j["elements"][t]["percent_volume"].get<double>();
  EXPECT_NEAR(pct, 100.0, 1e-6);
}

// An L-shaped block of 3 coarse voxels (12 x 2 triangles on its boundary, a concave edge) filled
// with a fine lattice: the Delaunay tetrahedra do not contain the long boundary triangles, so the
// recovery must split and flip them; the kept tetrahedra then tile exactly the enclosed volume.
TEST(Tetrahedralize, BoundedKeepsTheBoundaryAndTheEnclosedVolume) {
  const IndexedMesh surface = voxel_surface({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, Vec3(1, 1, 1));
  const ClosedSurface domain(surface);
  ASSERT_NEAR(domain.enclosed_volume(), 3.0, 1e-12);
  std::vector<Vec3> points = surface.points;
  const std::size_t surface_count = points.size();
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 5; ++k) {
        const Vec3 q(0.1 + 0.2 * i + 0.013 * j, 0.1 + 0.2 * j + 0.007 * k, 0.1 + 0.2 * k + 0.011 * i);
        if (domain.inside(q)) points.push_back(q);
      }
  ASSERT_GT(points.size(), surface_count + 100);
  const BoundedTetrahedralization r =
      tetrahedralize_bounded(points, triangles_of(surface), {}, [&](const Vec3& c) { return domain.inside(c); });
  EXPECT_EQ(r.missing_triangles, 0u);
  EXPECT_EQ(r.inconsistent_faces, 0u);
  EXPECT_GT(r.steiner_points + r.flips, 0u) << "the coarse boundary is not Delaunay: recovery had work to do";
  double v = 0;
  for (const Tetrahedron& t : r.tets) v += tet_volume(r.points, t);
  EXPECT_NEAR(v, 3.0, 1e-9);
  expect_conforming(r.points, r.tets, r.boundary);
  // Points inserted into the boundary (step 0) are kept as boundary vertices.
  std::vector<Vec3> with_extra = points;
  with_extra.push_back({0.5, 0.3, 0.0});  // on the bottom face, inside triangle (0,0,0)-(1,1,0)-(1,0,0)
  std::vector<BoundaryPoint> extra;
  const auto tris = triangles_of(surface);
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    const Vec3 &a = surface.points[tris[t][0]], &b = surface.points[tris[t][1]], &c = surface.points[tris[t][2]];
    const Vec3 q = with_extra.back();
    const Vec3 n = (b - a).cross(c - a);
    const bool in = n.dot((b - a).cross(q - a)) > 0 && n.dot((c - b).cross(q - b)) > 0 && n.dot((a - c).cross(q - c)) > 0;
    if (std::abs(n.normalized().dot(q - a)) < 1e-12 && in) extra.push_back({static_cast<std::uint32_t>(with_extra.size() - 1), t});
  }
  ASSERT_EQ(extra.size(), 1u);
  const BoundedTetrahedralization e = tetrahedralize_bounded(with_extra, tris, extra, [&](const Vec3& c) { return domain.inside(c); });
  EXPECT_EQ(e.missing_triangles, 0u);
  v = 0;
  for (const Tetrahedron& t : e.tets) v += tet_volume(e.points, t);
  EXPECT_NEAR(v, 3.0, 1e-9);
  expect_conforming(e.points, e.tets, e.boundary);
  bool used = false;
  for (const auto& t : e.boundary) used = used || std::find(t.begin(), t.end(), extra[0].point) != t.end();
  EXPECT_TRUE(used);
}

// Interior points that encroach the coarse boundary triangles: removing them (max_removal_radius)
// recovers the boundary with fewer Steiner points than splitting alone, the volume stays exact and
// the removed points are in no tetrahedron.
TEST(Tetrahedralize, RecoveryByRemovalNeedsFewerSteinerPoints) {
  const IndexedMesh surface = voxel_surface({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, Vec3(1, 1, 1));
  const ClosedSurface domain(surface);
  std::vector<Vec3> points = surface.points;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 5; ++k) {
        const Vec3 q(0.1 + 0.2 * i + 0.013 * j, 0.1 + 0.2 * j + 0.007 * k, 0.1 + 0.2 * k + 0.011 * i);
        if (domain.inside(q)) points.push_back(q);
      }
  const auto inside = [&](const Vec3& c) { return domain.inside(c); };
  const BoundedTetrahedralization split = tetrahedralize_bounded(points, triangles_of(surface), {}, inside);
  BoundedTetrahedralizationOptions options;
  options.max_removal_radius = 0.8;  // the unit squares' triangles have circumradius sqrt(2)/2
  const BoundedTetrahedralization removed = tetrahedralize_bounded(points, triangles_of(surface), {}, inside, options);
  EXPECT_EQ(removed.missing_triangles, 0u);
  EXPECT_GT(removed.removed_points, 0u);
  EXPECT_LT(removed.steiner_points, split.steiner_points);
  ASSERT_EQ(removed.removed.size(), removed.points.size());
  for (const Tetrahedron& t : removed.tets)
    for (const std::uint32_t v : t) EXPECT_FALSE(removed.removed[v]) << "a removed point is in a tetrahedron";
  double v = 0;
  for (const Tetrahedron& t : removed.tets) v += tet_volume(removed.points, t);
  EXPECT_NEAR(v, 3.0, 1e-9);
  expect_conforming(removed.points, removed.tets, removed.boundary);
}

// Edge sampling (boundary_edge_spacing): every input edge of length l gets round(l / s) - 1
// points, shared by its two triangles; the refined surface encloses the same volume and the
// tetrahedra conform to it.
TEST(Tetrahedralize, EdgeSamplingRefinesTheBoundaryConformingly) {
  const IndexedMesh surface = voxel_surface({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, Vec3(1, 1, 1));
  const ClosedSurface domain(surface);
  const auto tris = triangles_of(surface);
  // Edges between two planar regions (here: the two triangles' normals differ) are sampled, the
  // unit ones at their midpoint; edges inside a planar face (the diagonals, the unit edges
  // between coplanar squares) are not: each face is retriangulated as a whole.
  const double spacing = 0.45;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<Vec3>> normals;
  for (const auto& t : tris) {
    const Vec3 n = (surface.points[t[1]] - surface.points[t[0]]).cross(surface.points[t[2]] - surface.points[t[0]]).normalized();
    for (int k = 0; k < 3; ++k)
      normals[std::minmax(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)])].push_back(n);
  }
  std::size_t expected = 0;
  for (const auto& [e, n] : normals) {
    ASSERT_EQ(n.size(), 2u);
    if (n[0].dot(n[1]) > 0.5) continue;
    expected += static_cast<std::size_t>(std::round((surface.points[e.first] - surface.points[e.second]).norm() / spacing)) - 1;
  }
  ASSERT_GT(expected, 0u);
  BoundedTetrahedralizationOptions options;
  options.boundary_edge_spacing = spacing;
  const BoundedTetrahedralization r =
      tetrahedralize_bounded(surface.points, tris, {}, [&](const Vec3& c) { return domain.inside(c); }, options);
  EXPECT_EQ(r.split_edges, expected);
  EXPECT_EQ(r.missing_triangles, 0u);
  double area_volume = 0, v = 0;
  std::set<std::uint32_t> used;
  for (const auto& t : r.boundary) {
    area_volume += r.points[t[0]].dot(r.points[t[1]].cross(r.points[t[2]])) / 6;
    used.insert(t.begin(), t.end());
  }
  EXPECT_NEAR(area_volume, 3.0, 1e-12);
  EXPECT_EQ(used.size(), surface.points.size() + expected) << "every edge sample is a boundary vertex";
  for (const Tetrahedron& t : r.tets) v += tet_volume(r.points, t);
  EXPECT_NEAR(v, 3.0, 1e-9);
  expect_conforming(r.points, r.tets, r.boundary);
}

TEST(Tetrahedralize, SplitLongEdgesKeepsTheSurface) {
  const IndexedMesh surface = voxel_surface({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, Vec3(1, 1, 1));
  std::vector<Vec3> p = surface.points;
  auto tris = triangles_of(surface);
  const std::size_t added = split_long_edges(p, tris, 0.3);
  EXPECT_EQ(p.size(), surface.points.size() + added);
  double volume = 0;
  for (const auto& t : tris) {
    volume += p[t[0]].dot(p[t[1]].cross(p[t[2]])) / 6;
    for (int k = 0; k < 3; ++k) EXPECT_LE((p[t[static_cast<std::size_t>(k)]] - p[t[static_cast<std::size_t>((k + 1) % 3)]]).norm(), 0.3);
  }
  EXPECT_NEAR(volume, 3.0, 1e-12);
}

// Regression (1002_tray_bottom at 0 % hexahedra): a plate 2.3 h thick held at most one layer of
// interior lattice points (>= h/2 from both faces), and one layer makes no hexahedron. The boundary
// pass moves the lattice nodes near the faces onto them: layers of hexahedra through the plate.
TEST(HexMesh, ThinPlateGetsHexahedra) {
  const double h = 1.0;
  const IndexedMesh surface = voxel_surface({{0, 0, 0}}, Vec3(9.2, 2.3, 9.2) * h);  // 12 triangles
  HexMeshOptions options;
  options.size = h;
  options.frame = VolumeFrameKind::kAxisAligned;
  options.project_to_surface = true;
  const HexMeshResult r = hex_dominant_mesh(surface, options);
  EXPECT_EQ(r.missing_boundary_triangles, 0u);
  EXPECT_LT(r.volume_error, 1e-9) << "meshed " << r.meshed_volume << " enclosed " << r.enclosed_volume;
  EXPECT_EQ(r.inverted.count, 0u);
  const ElementTypeStats& hex = r.by_type[static_cast<std::size_t>(ElementType::kHexahedron)];
  EXPECT_GT(hex.volume, 0.2 * r.enclosed_volume);
  options.project_to_surface = false;
  const HexMeshResult old = hex_dominant_mesh(surface, options);
  EXPECT_LT(old.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].volume, hex.volume);
}

// The lattice fitted to the planar faces: along each axis a step d / m (d a face distance) nearest
// to h, so that every face lies on a lattice plane.
TEST(LatticeFit, StepsPutEveryFaceOfABoxOnALatticePlane) {
  const IndexedMesh box = voxel_surface({{0, 0, 0}}, Vec3(1.0, 1.0, 0.3));
  const LatticeFit fit = fit_lattice_to_planes(box, Eigen::Matrix3d::Identity(), 0.17);
  EXPECT_NEAR(fit.step.x(), 1.0 / 6, 1e-12);  // 1 / 6 is the d / m nearest to 0.17
  EXPECT_NEAR(fit.step.y(), 1.0 / 6, 1e-12);
  EXPECT_NEAR(fit.step.z(), 0.15, 1e-12);  // two layers: 0.3 / 1 is beyond the step ratio
  EXPECT_NEAR(fit.fitted_area, fit.axis_area, 1e-12);
  EXPECT_NEAR(fit.axis_area, 2 * (1.0 + 0.3 + 0.3), 1e-12);
  // A step ratio of 1 allows h only: the faces at 0.3 and 1.0 are off the lattice through 0.
  const LatticeFit rigid = fit_lattice_to_planes(box, Eigen::Matrix3d::Identity(), 0.17, 1.0);
  EXPECT_NEAR(rigid.step.z(), 0.17, 1e-12);
  EXPECT_LT(rigid.fitted_area, fit.axis_area);
  EXPECT_THROW(fit_lattice_to_planes(box, Eigen::Matrix3d::Identity(), 0.0), Error);
  EXPECT_THROW(fit_lattice_to_planes(box, Eigen::Matrix3d::Identity(), 0.17, 0.5), Error);
}

// A plate given by its 12 triangles: with a size that divides it, hexahedra only (the faces'
// diagonals are not sampled, the lattice nodes on them are kept); with sides that are no multiple
// of h, the fitted lattice (steps 9.2 / 9, 2.3 / 2, 9.2 / 9) still fills it with hexahedra (up to
// rounding: the edge samples and lattice nodes differ in the last bits) where the lattice at step
// h leaves prisms and tetrahedra along the faces.
TEST(HexMesh, FittedLatticeMeshesAPlateWithHexahedra) {
  HexMeshOptions options;
  options.size = 1.0;
  options.frame = VolumeFrameKind::kAxisAligned;
  const HexMeshResult exact = hex_dominant_mesh(voxel_surface({{0, 0, 0}}, Vec3(9, 2, 9)), options);
  EXPECT_EQ(exact.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].count, 9u * 2u * 9u);
  EXPECT_EQ(exact.mesh.elements.size(), 9u * 2u * 9u);
  EXPECT_NEAR(exact.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].min_scaled_jacobian, 1.0, 1e-9);

  const IndexedMesh surface = voxel_surface({{0, 0, 0}}, Vec3(9.2, 2.3, 9.2));
  const HexMeshResult r = hex_dominant_mesh(surface, options);
  EXPECT_NEAR(r.lattice_step.x(), 9.2 / 9, 1e-12);
  EXPECT_NEAR(r.lattice_step.y(), 1.15, 1e-12);
  EXPECT_NEAR(r.fitted_plane_area, r.axis_plane_area, 1e-9);
  const ElementTypeStats& hex = r.by_type[static_cast<std::size_t>(ElementType::kHexahedron)];
  EXPECT_GT(hex.volume, 0.97 * r.enclosed_volume);
  EXPECT_GT(hex.min_scaled_jacobian, 0.99);
  EXPECT_LT(r.volume_error, 1e-9);
  EXPECT_EQ(r.inverted.count, 0u);
  options.fit_planes = false;
  const HexMeshResult unfitted = hex_dominant_mesh(surface, options);
  EXPECT_LT(unfitted.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].volume, 0.9 * hex.volume);
}

// A coarse CAD tessellation (t13_data: long thin triangles, concave edges) lost 21.8 % of its
// volume when tetrahedra were kept by their centroid; the recovered boundary keeps all of it.
TEST(HexMesh, CoarseCadTessellationKeepsItsVolume) {
  if (!std::filesystem::exists(std::string(DCQUAD_MESH_DIR) + "/t13_data.stl")) GTEST_SKIP() << "t13_data.stl not available";
  const IndexedMesh mesh = read_mesh(std::string(DCQUAD_MESH_DIR) + "/t13_data.stl");
  HexMeshOptions options;
  options.size = 4.0;
  const HexMeshResult r = hex_dominant_mesh(mesh, options);
  EXPECT_EQ(r.missing_boundary_triangles, 0u);
  EXPECT_LT(r.volume_error, 1e-3) << "meshed " << r.meshed_volume << " enclosed " << r.enclosed_volume;
  EXPECT_EQ(r.inverted.count, 0u);
}

TEST(HexMesh, OpenOrNonManifoldSurfacesAreRefused) {
  IndexedMesh open = grid_box(2, 2, 2, 0.5);
  open.face_offsets.pop_back();  // drop the last triangle
  open.face_vertices.resize(open.face_offsets.back());
  try {
    hex_dominant_mesh(open);
    FAIL() << "an open surface must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kTopology);
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos);
  }
  // Two boxes touching at one vertex: a non-manifold vertex.
  IndexedMesh pinched = grid_box(1, 1, 1, 1.0);
  const IndexedMesh other = grid_box(1, 1, 1, 1.0);
  const auto base = static_cast<std::uint32_t>(pinched.points.size());
  for (const Vec3& q : other.points) pinched.points.push_back(q + Vec3(1, 1, 1));
  for (std::size_t f = 0; f < other.num_faces(); ++f) {
    const std::uint32_t* v = other.face_begin(f);
    pinched.add_face({v[0] + base, v[1] + base, v[2] + base});
  }
  EXPECT_THROW(hex_dominant_mesh(pinched), Error);
  HexMeshOptions bad;
  bad.size = -1;
  EXPECT_THROW(hex_dominant_mesh(grid_box(1, 1, 1, 1.0), bad), Error);
}

TEST(Tetrahedralize, FindsSelfIntersections) {
  const IndexedMesh box = repair_mesh(grid_box(2, 2, 2, 0.5)).mesh;  // the faces' copies of a vertex welded
  EXPECT_EQ(find_self_intersections(box.points, triangles_of(box)).pairs, 0u);
  // A box whose top-centre vertex is pushed down through its bottom face.
  IndexedMesh folded = box;
  std::size_t moved = 0;
  for (Vec3& p : folded.points)
    if (p == Vec3(0.5, 0.5, 1.0)) {
      p = Vec3(0.5, 0.5, -0.5);
      ++moved;
    }
  ASSERT_EQ(moved, 1u);
  const SelfIntersections s = find_self_intersections(folded.points, triangles_of(folded));
  EXPECT_GT(s.pairs, 0u);
  EXPECT_LT(s.first.z(), 1.0);
}

// The boundary remeshed by the surface pipeline first (HexBoundary::kRemesh): a cube given as 12
// long triangles (no vertex where the hexahedra need one) becomes 4 x 4 template quads per face at
// h = 1/4, and the volume inside is the regular grid, every remeshed quad a face of a hexahedron.
TEST(HexMesh, RemeshedBoundaryOfACubeIsAllHexahedra) {
  const double h = 0.25;
  const IndexedMesh cube = voxel_surface({{0, 0, 0}}, Vec3(1, 1, 1));
  ASSERT_EQ(cube.num_faces(), 12u);
  HexMeshOptions options;
  options.size = h;
  options.boundary = HexBoundary::kRemesh;
  options.boundary_mesher = surface_pipeline_boundary_mesher(1);
  const HexMeshResult r = hex_dominant_mesh(cube, options);
  EXPECT_EQ(r.boundary.method, HexBoundary::kRemesh);
  EXPECT_EQ(r.boundary.quads, 96u);
  EXPECT_EQ(r.boundary.triangles, 0u);
  EXPECT_EQ(r.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].count, 64u);
  EXPECT_EQ(r.mesh.elements.size(), 64u);
  EXPECT_EQ(r.mesh.points.size(), 125u);
  EXPECT_EQ(r.boundary.quads_as_hex_faces, 96u);
  EXPECT_EQ(r.inverted.count, 0u);
  EXPECT_LT(r.volume_error, 1e-3) << "meshed " << r.meshed_volume << " enclosed " << r.enclosed_volume;
  EXPECT_NEAR(r.boundary.input_enclosed_volume, 1.0, 1e-12);
  EXPECT_NEAR(r.enclosed_volume, 1.0, 1e-6);
  const auto j = hex_mesh_report_json(r);
  EXPECT_EQ(j["boundary"]["method"], "remesh");
  EXPECT_EQ(j["boundary"]["pipeline"]["quads"].get<std::size_t>(), 96u);
  EXPECT_TRUE(j["boundary"]["pipeline"].contains("hausdorff"));
  EXPECT_GT(j["timings_ms"]["boundary"].get<double>(), 0.0);
  // The refined boundary of the same 12 triangles at the same size, for comparison: also a grid.
  options.boundary = HexBoundary::kRefine;
  const HexMeshResult refined = hex_dominant_mesh(cube, options);
  EXPECT_EQ(refined.boundary.quads, 0u);
  EXPECT_EQ(hex_mesh_report_json(refined)["boundary"]["method"], "refine");
  EXPECT_NEAR(refined.boundary.input_enclosed_volume, refined.enclosed_volume, 1e-12);
}

// A boundary mesher that returns quads the lattice cannot meet: the counter of remeshed quads that
// are hexahedron faces sees it (a 3 x 3 grid per face at h = 1/4), while the quads of a 4 x 4 grid
// (the same cube) are all hexahedron faces; the volume stays the remeshed surface's either way.
TEST(HexMesh, RemeshedQuadsAreCountedAsHexFacesOnlyWhenTheyAre) {
  const double h = 0.25;
  HexMeshOptions options;
  options.size = h;
  options.boundary = HexBoundary::kRemesh;
  int calls = 0;
  int n = 4;
  options.boundary_mesher = [&](const IndexedMesh& surface, double size, const RunContext&) {
    ++calls;
    EXPECT_EQ(size, h);
    EXPECT_GT(surface.num_faces(), 0u);
    RemeshedBoundary b;
    b.mesh = grid_box(n, n, n, 1.0 / n, true);
    b.summary = {{"grid", n}};
    return b;
  };
  const HexMeshResult four = hex_dominant_mesh(grid_box(2, 2, 2, 0.5), options);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(four.boundary.quads, 96u);
  EXPECT_EQ(four.boundary.quads_as_hex_faces, 96u);
  EXPECT_EQ(four.by_type[static_cast<std::size_t>(ElementType::kHexahedron)].count, 64u);
  EXPECT_EQ(hex_mesh_report_json(four)["boundary"]["pipeline"]["grid"], 4);
  n = 3;
  const HexMeshResult three = hex_dominant_mesh(grid_box(2, 2, 2, 0.5), options);
  EXPECT_EQ(three.boundary.quads, 54u);
  EXPECT_LT(three.boundary.quads_as_hex_faces, 54u);
  EXPECT_LT(three.volume_error, 1e-9);
  EXPECT_EQ(three.inverted.count, 0u);
}

// The remeshed boundary of a curved CAD part: a valid mesh filling the remeshed surface's volume,
// with remeshed quads as hexahedron faces, and a remeshed volume near the input's.
TEST(HexMesh, RemeshedBoundaryOfACadPartKeepsItsVolume) {
  const IndexedMesh mesh = read_mesh(std::string(DCQUAD_MESH_DIR) + "/fandisk.off");
  HexMeshOptions options;
  options.size = 0.35;
  options.boundary = HexBoundary::kRemesh;
  options.boundary_mesher = surface_pipeline_boundary_mesher(2);
  const HexMeshResult r = hex_dominant_mesh(mesh, options);
  EXPECT_EQ(r.inverted.count, 0u);
  EXPECT_EQ(r.missing_boundary_triangles, 0u);
  EXPECT_LT(r.volume_error, 1e-3) << "meshed " << r.meshed_volume << " enclosed " << r.enclosed_volume;
  EXPECT_LT(std::abs(r.enclosed_volume - r.boundary.input_enclosed_volume), 0.01 * r.boundary.input_enclosed_volume);
  EXPECT_GT(r.boundary.quads, 0u);
  EXPECT_GT(r.boundary.quads_as_hex_faces, 0u);
  EXPECT_LE(r.boundary.quads_as_hex_faces + r.boundary.quads_as_prism_faces, r.boundary.quads);
  EXPECT_EQ(r.boundary_points, 0u);     // the lattice's boundary pass is off: the quads stay whole
  EXPECT_EQ(r.split_input_edges, 0u);   // no edge sampling either (edges of ~h, none over 3 h)
  // The same mesh on one thread (the surface pipeline's pool and the recombination's).
  options.boundary_mesher = surface_pipeline_boundary_mesher(1);
  options.recombine.threads = 1;
  const HexMeshResult one = hex_dominant_mesh(mesh, options);
  ASSERT_EQ(one.mesh.elements.size(), r.mesh.elements.size());
  ASSERT_EQ(one.mesh.points.size(), r.mesh.points.size());
  for (std::size_t i = 0; i < r.mesh.elements.size(); ++i) {
    ASSERT_EQ(one.mesh.elements[i].type, r.mesh.elements[i].type);
    ASSERT_EQ(one.mesh.elements[i].v, r.mesh.elements[i].v);
  }
  EXPECT_EQ(one.boundary.quads_as_hex_faces, r.boundary.quads_as_hex_faces);
}

TEST(HexMesh, RemeshedBoundaryRefusals) {
  HexMeshOptions options;
  options.size = 0.5;
  options.boundary = HexBoundary::kRemesh;
  try {  // no boundary mesher
    hex_dominant_mesh(grid_box(2, 2, 2, 0.5), options);
    FAIL() << "kRemesh without a boundary mesher must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
    EXPECT_NE(std::string(e.what()).find("boundary mesher"), std::string::npos);
  }
  bool called = false;
  options.boundary_mesher = [&](const IndexedMesh&, double, const RunContext&) {
    called = true;
    RemeshedBoundary b;
    b.mesh = grid_box(2, 2, 2, 0.5, true);
    b.mesh.face_offsets.pop_back();  // an open remeshed surface: one quad missing
    b.mesh.face_vertices.resize(b.mesh.face_offsets.back());
    return b;
  };
  IndexedMesh open = grid_box(2, 2, 2, 0.5);
  open.face_offsets.pop_back();
  open.face_vertices.resize(open.face_offsets.back());
  try {  // an open input is refused before the boundary is remeshed
    hex_dominant_mesh(open, options);
    FAIL() << "an open surface must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kTopology);
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos);
  }
  EXPECT_FALSE(called);
  try {  // an open remeshed surface is refused and named
    hex_dominant_mesh(grid_box(2, 2, 2, 0.5), options);
    FAIL() << "an open remeshed boundary must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kTopology);
    EXPECT_NE(std::string(e.what()).find("remeshed boundary (23 quads, 0 triangles) is refused"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos);
  }
  EXPECT_TRUE(called);
  // A remeshed surface that passes through itself (two cubes overlapping, as the pipeline's folds
  // near features do) is refused and named.
  IndexedMesh overlapping = grid_box(2, 2, 2, 0.5, true);
  const IndexedMesh other = grid_box(2, 2, 2, 0.5, true);
  const auto base = static_cast<std::uint32_t>(overlapping.points.size());
  for (const Vec3& p : other.points) overlapping.points.push_back(p + Vec3(0.3, 0.3, 0.3));
  for (std::size_t f = 0; f < other.num_faces(); ++f) {
    std::vector<std::uint32_t> face(other.face_begin(f), other.face_begin(f) + other.face_degree(f));
    for (std::uint32_t& v : face) v += base;
    overlapping.add_face(face.begin(), face.end());
  }
  options.boundary_mesher = [&](const IndexedMesh&, double, const RunContext&) {
    RemeshedBoundary b;
    b.mesh = overlapping;
    return b;
  };
  try {
    hex_dominant_mesh(grid_box(2, 2, 2, 0.5), options);
    FAIL() << "a self-intersecting remeshed boundary must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kTopology);
    EXPECT_NE(std::string(e.what()).find("remeshed boundary (48 quads) intersects itself"), std::string::npos)
        << e.what();
  }
  // Cancellation reaches the surface pipeline: the mesher's own poll after validation passes, the
  // next ones (inside remesh()) ask to stop.
  options.boundary_mesher = surface_pipeline_boundary_mesher(1);
  RunContext cancelled;
  int polls = 0;
  cancelled.is_cancelled = [&] { return ++polls > 1; };
  try {
    hex_dominant_mesh(voxel_surface({{0, 0, 0}}, Vec3(1, 1, 1)), options, cancelled);
    FAIL() << "a cancelled run must throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kCancelled);
    EXPECT_NE(std::string(e.what()).find("remesh cancelled"), std::string::npos) << e.what();
  }
}

TEST(VolumeMsh, WritesEveryBlock) {
  VolumeMesh m;
  m.points = unit_cube();
  m.points.push_back({0.5, 0.5, 2});
  VolumeElement hex;
  hex.type = ElementType::kHexahedron;
  for (std::uint32_t i = 0; i < 8; ++i) hex.v[i] = i;
  VolumeElement pyr;
  pyr.type = ElementType::kPyramid;
  pyr.v = {4, 5, 6, 7, 8, 0, 0, 0};
  m.elements = {hex, pyr};
  std::ostringstream out;
  write_volume_msh(out, m);
  const std::string s = out.str();
  EXPECT_NE(s.find("$MeshFormat\n4.1 0 8\n"), std::string::npos);
  EXPECT_NE(s.find("2 2 1 2\n"), std::string::npos);  // 2 blocks, 2 elements, tags 1..2
  EXPECT_NE(s.find("3 1 5 1\n1 1 2 3 4 5 6 7 8\n"), std::string::npos);
  EXPECT_NE(s.find("3 1 7 1\n2 5 6 7 8 9\n"), std::string::npos);
  EXPECT_EQ(find_inverted_elements(m).count, 0u);
}

}  // namespace
}  // namespace dcquad
