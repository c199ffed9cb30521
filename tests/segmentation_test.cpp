// Segmentation and partition: sharp-feature regions, disc bisection, the curve network.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "core/fields/size_field.h"
#include "core/mesh/io.h"
#include "core/mesh/mesh_types.h"
#include "core/mesh/partition.h"
#include "core/mesh/repair.h"
#include "segmentation/classify.h"
#include "segmentation/feature_segmentation.h"
#include "segmentation/repeats.h"
#include "segmentation/segment.h"
#include "segmentation/submesh_extract.h"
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

// ---- CAD segmentation, classification, repeats, interfaces (issue 3, part A) ----------------

constexpr double kPi = 3.14159265358979323846;

// A closed cylinder of radius 1 and height h: the open side (nu x nv) plus two caps, each a ring
// at radius 0.5 and a fan to the centre.
IndexedMesh make_capped_cylinder(int nu, int nv, double height) {
  IndexedMesh m = testing::make_open_cylinder(nu, nv, height);
  auto rim = [&](int i, int j) { return static_cast<std::uint32_t>(j * nu + (i % nu)); };
  for (int cap = 0; cap < 2; ++cap) {
    const double z = cap == 0 ? 0.0 : height;
    const int j = cap == 0 ? 0 : nv;
    const auto inner0 = static_cast<std::uint32_t>(m.points.size());
    for (int i = 0; i < nu; ++i) m.points.emplace_back(0.5 * std::cos(2 * kPi * i / nu), 0.5 * std::sin(2 * kPi * i / nu), z);
    const auto centre = static_cast<std::uint32_t>(m.points.size());
    m.points.emplace_back(0, 0, z);
    auto inner = [&](int i) { return inner0 + static_cast<std::uint32_t>(i % nu); };
    for (int i = 0; i < nu; ++i) {
      std::array<std::array<std::uint32_t, 3>, 3> tris{{{rim(i, j), rim(i + 1, j), inner(i + 1)},
                                                         {rim(i, j), inner(i + 1), inner(i)},
                                                         {centre, inner(i), inner(i + 1)}}};
      for (auto t : tris) {
        if (cap == 0) std::swap(t[1], t[2]);  // the bottom cap faces -z
        m.add_face({t[0], t[1], t[2]});
      }
    }
  }
  return m;
}


struct Analysis {
  SegmentationResult segmentation;
  Partition partition;
  ClassificationResult classes;
  RepeatResult repeats;
};

// The partition, classes and repeats of a.segmentation's labels.
void analyse_labels(const TriMesh& mesh, Analysis& a) {
  a.partition = build_partition(mesh, a.segmentation.face_label);
  a.classes = classify_submeshes(mesh, a.partition);
  a.repeats = find_repeats(mesh, a.partition);
}

Analysis analyse(const TriMesh& mesh, const FeatureSegmentationOptions& options) {
  Analysis a;
  a.segmentation = segment_by_features(mesh, options);
  analyse_labels(mesh, a);
  return a;
}

// The open cylinders of `a` (the hole walls of a plate, in submesh order) and the repeated group
// they form: nullptr unless there are exactly `holes` of them and the first represents the others.
const RepeatGroup* hole_wall_group(const Analysis& a, int holes, std::vector<int>* walls) {
  walls->clear();
  for (std::size_t s = 0; s < a.partition.submeshes.size(); ++s)
    if (a.classes.submeshes[s].kind == TemplateKind::kCylinder) walls->push_back(static_cast<int>(s));
  EXPECT_EQ(walls->size(), static_cast<std::size_t>(holes));
  if (walls->size() != static_cast<std::size_t>(holes)) return nullptr;
  for (const auto& g : a.repeats.groups)
    if (g.representative == walls->front()) {
      EXPECT_EQ(g.instances.size(), static_cast<std::size_t>(holes - 1));
      return g.instances.size() == static_cast<std::size_t>(holes - 1) ? &g : nullptr;
    }
  ADD_FAILURE() << "the first hole wall represents no repeated group";
  return nullptr;
}

// Every face in exactly one submesh, the partition's lists agree with the labels.
void expect_faces_partitioned(const TriMesh& mesh, const Partition& p) {
  std::vector<int> seen(mesh.n_faces(), 0);
  for (std::size_t s = 0; s < p.submeshes.size(); ++s)
    for (auto f : p.submeshes[s].faces) {
      ++seen[f];
      EXPECT_EQ(p.face_label[f], static_cast<int>(s));
    }
  for (std::size_t f = 0; f < seen.size(); ++f) EXPECT_EQ(seen[f], 1) << "face " << f;
}

// Both sides of every interface see the same curves: the chain has a on its left and b on its
// right edge by edge, and each submesh's loops use the curve in the matching direction.
void expect_interfaces_consistent(const TriMesh& mesh, const Partition& p) {
  const auto interfaces = build_interfaces(p);
  std::set<std::uint32_t> listed;
  for (const auto& face : interfaces) {
    const int a = face.submeshes[0], b = face.submeshes[1];
    ASSERT_LT(a, b);
    ASSERT_EQ(face.chains.size(), face.curves.size());
    for (std::size_t k = 0; k < face.curves.size(); ++k) {
      listed.insert(face.curves[k]);
      const auto& chain = face.chains[k];
      ASSERT_GE(chain.size(), 2u);
      EXPECT_EQ(face.ends[k][0], chain.front());
      EXPECT_EQ(face.ends[k][1], chain.back());
      for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
        const auto h = mesh.find_halfedge(mesh.vertex_handle(static_cast<int>(chain[i])),
                                          mesh.vertex_handle(static_cast<int>(chain[i + 1])));
        ASSERT_TRUE(h.is_valid());
        ASSERT_TRUE(mesh.face_handle(h).is_valid());
        EXPECT_EQ(p.face_label[mesh.face_handle(h).idx()], a);
        EXPECT_EQ(p.face_label[mesh.opposite_face_handle(h).idx()], b);
      }
      // a walks the curve with a on the left: forward iff the curve's left is a.
      const bool a_is_left = p.curves[face.curves[k]].submeshes[0] == a;
      int uses_a = 0, uses_b = 0;
      for (const auto& loop : p.submeshes[a].loops)
        for (const auto& u : loop)
          if (u.curve == face.curves[k]) {
            ++uses_a;
            EXPECT_EQ(u.reversed, !a_is_left);
          }
      for (const auto& loop : p.submeshes[b].loops)
        for (const auto& u : loop)
          if (u.curve == face.curves[k]) {
            ++uses_b;
            EXPECT_EQ(u.reversed, a_is_left);
          }
      EXPECT_EQ(uses_a, 1);
      EXPECT_EQ(uses_b, 1);
    }
  }
  for (std::uint32_t c = 0; c < p.curves.size(); ++c)
    if (p.curves[c].submeshes[1] != kOpenBoundary && p.curves[c].submeshes[0] != p.curves[c].submeshes[1]) {
      EXPECT_EQ(listed.count(c), 1u) << "curve " << c << " is in no interface";
    }
}

// Extracted submeshes keep their maps and their topology (loops = boundary loops).
void expect_extraction_consistent(const TriMesh& mesh, const Partition& p) {
  for (std::size_t s = 0; s < p.submeshes.size(); ++s) {
    const ExtractedSubmesh sub = extract_submesh(mesh, p.submeshes[s].faces);
    ASSERT_EQ(sub.mesh.n_faces(), p.submeshes[s].faces.size());
    ASSERT_EQ(sub.mesh.n_vertices(), sub.vertex_to_parent.size());
    for (auto f : sub.mesh.faces()) {
      const auto parent = mesh.face_handle(static_cast<int>(sub.face_to_parent[f.idx()]));
      EXPECT_EQ(p.face_label[parent.idx()], static_cast<int>(s));
      std::vector<int> lv, pv;
      for (auto v : sub.mesh.fv_range(f)) lv.push_back(static_cast<int>(sub.vertex_to_parent[v.idx()]));
      for (auto v : mesh.fv_range(parent)) pv.push_back(v.idx());
      EXPECT_EQ(lv, pv);  // same corners in the same order: the orientation is kept
    }
    std::size_t boundary_loops = 0;
    std::vector<char> seen(sub.mesh.n_halfedges(), 0);
    for (auto h : sub.mesh.halfedges()) {
      if (!sub.mesh.is_boundary(h) || seen[h.idx()]) continue;
      ++boundary_loops;
      for (auto g = h; !seen[g.idx()]; g = sub.mesh.next_halfedge_handle(g)) seen[g.idx()] = 1;
    }
    EXPECT_EQ(boundary_loops, p.submeshes[s].loops.size()) << "submesh " << s;
  }
}

TEST(Classify, CubeGivesSixRectanglesWithTheCubeCornersAndOneRepeatedGroup) {
  const TriMesh mesh = to_trimesh(testing::make_cube(4, true));
  const Analysis a = analyse(mesh, {});
  ASSERT_EQ(a.partition.submeshes.size(), 6u);
  EXPECT_EQ(a.classes.rectangles, 6u);
  for (std::size_t s = 0; s < 6; ++s) {
    const auto& shape = a.classes.submeshes[s];
    ASSERT_EQ(shape.kind, TemplateKind::kRectangle);
    ASSERT_EQ(shape.corners.size(), 4u);
    ASSERT_EQ(shape.sides.size(), 4u);
    EXPECT_EQ(*std::min_element(shape.corners.begin(), shape.corners.end()), shape.corners.front());
    for (std::size_t i = 0; i < 4; ++i) {
      const auto p = mesh.point(mesh.vertex_handle(static_cast<int>(shape.corners[i])));
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(p[k] == 0.0 || p[k] == 1.0);  // a cube corner
      // Side i runs from corner i to corner i+1.
      ASSERT_EQ(shape.sides[i].size(), 1u);
      const auto& use = shape.sides[i].front();
      const auto& vs = a.partition.curves[use.curve].vertices;
      EXPECT_EQ(use.reversed ? vs.back() : vs.front(), shape.corners[i]);
      EXPECT_EQ(use.reversed ? vs.front() : vs.back(), shape.corners[(i + 1) % 4]);
    }
    EXPECT_EQ(submesh_class(shape.kind, a.repeats.representative[s] >= 0), ReportClass::kMatched);
  }
  ASSERT_EQ(a.repeats.groups.size(), 1u);
  EXPECT_EQ(a.repeats.groups[0].representative, 0);
  EXPECT_EQ(a.repeats.groups[0].instances.size(), 5u);
  for (const auto& inst : a.repeats.groups[0].instances) {
    EXPECT_LT(inst.error, 1e-6);
    EXPECT_NEAR(inst.rotation.determinant(), 1.0, 1e-9);
  }
  expect_faces_partitioned(mesh, a.partition);
  expect_interfaces_consistent(mesh, a.partition);
  expect_extraction_consistent(mesh, a.partition);
}

TEST(Classify, CappedCylinderIsOneOpenCylinderAndTwoDiscsWithKeepCylinders) {
  const TriMesh mesh = to_trimesh(make_capped_cylinder(24, 4, 2.0));
  FeatureSegmentationOptions options;
  options.keep_cylinders = true;
  const Analysis a = analyse(mesh, options);
  ASSERT_EQ(a.partition.submeshes.size(), 3u);
  EXPECT_EQ(a.classes.cylinders, 1u);
  EXPECT_EQ(a.classes.discs, 2u);
  for (std::size_t s = 0; s < 3; ++s) {
    const auto& shape = a.classes.submeshes[s];
    EXPECT_TRUE(shape.corners.empty());
    if (shape.kind == TemplateKind::kCylinder) {
      ASSERT_EQ(shape.sides.size(), 2u);
      for (const auto& side : shape.sides) {
        ASSERT_EQ(side.size(), 1u);
        EXPECT_TRUE(a.partition.curves[side[0].curve].closed);
      }
    }
  }
  // The two caps are one repeated group (a rotation by pi maps one onto the other).
  ASSERT_EQ(a.repeats.groups.size(), 1u);
  EXPECT_EQ(a.repeats.groups[0].instances.size(), 1u);
  expect_faces_partitioned(mesh, a.partition);
  expect_interfaces_consistent(mesh, a.partition);
  expect_extraction_consistent(mesh, a.partition);

  // Without keep_cylinders (the pipeline default) every submesh is a disc.
  const Analysis discs = analyse(mesh, {});
  EXPECT_EQ(discs.classes.cylinders, 0u);
  for (const auto& s : discs.partition.submeshes) EXPECT_EQ(s.loops.size(), 1u);
}

TEST(Repeats, PlateHoleWallsAreOneRepeatedGroupOfN) {
  constexpr int kHoles = 4;
  const TriMesh mesh = to_trimesh(testing::make_plate_with_holes(kHoles, 2));
  FeatureSegmentationOptions options;
  options.keep_cylinders = true;
  const Analysis a = analyse(mesh, options);
  // The hole walls: cylinders whose points all lie at distance 0.25 from a hole axis.
  std::vector<int> walls;
  const RepeatGroup* group = hole_wall_group(a, kHoles, &walls);
  ASSERT_NE(group, nullptr);
  for (std::size_t i = 0; i < group->instances.size(); ++i) {
    const auto& inst = group->instances[i];
    EXPECT_EQ(inst.submesh, walls[i + 1]);
    EXPECT_EQ(a.repeats.representative[static_cast<std::size_t>(inst.submesh)], walls.front());
    EXPECT_LT(inst.error, 1e-3);
    // Every wall vertex maps onto a representative vertex under the stored motion.
    ASSERT_EQ(inst.vertices.size(), inst.matched.size());
    for (std::size_t k = 0; k < inst.vertices.size(); ++k) {
      const Vec3 x = to_eigen(mesh.point(mesh.vertex_handle(static_cast<int>(inst.vertices[k]))));
      const Vec3 y = to_eigen(mesh.point(mesh.vertex_handle(static_cast<int>(inst.matched[k]))));
      EXPECT_LT((inst.rotation * x + inst.translation - y).norm(), 1e-3);
    }
  }
  for (const auto& g : a.repeats.groups)  // no other group holds a wall
    if (&g != group) {
      for (const auto& inst : g.instances)
        EXPECT_NE(a.classes.submeshes[static_cast<std::size_t>(inst.submesh)].kind, TemplateKind::kCylinder);
    }
  expect_faces_partitioned(mesh, a.partition);
  expect_interfaces_consistent(mesh, a.partition);
  expect_extraction_consistent(mesh, a.partition);
}

TEST(Repeats, DifferentShapesAreNotGrouped) {
  // Two cylinders of different heights side by side would pass no signature; here one mesh of a
  // cylinder and its caps: the caps (discs) and the side (annulus) must never share a group.
  const TriMesh mesh = to_trimesh(make_capped_cylinder(16, 3, 1.0));
  FeatureSegmentationOptions options;
  options.keep_cylinders = true;
  const Analysis a = analyse(mesh, options);
  for (const auto& g : a.repeats.groups)
    for (const auto& inst : g.instances)
      EXPECT_EQ(a.classes.submeshes[static_cast<std::size_t>(inst.submesh)].kind,
                a.classes.submeshes[static_cast<std::size_t>(g.representative)].kind);
}

TEST(Segmentation, MergeListJoinsTheNamedSubmeshes) {
  const TriMesh mesh = to_trimesh(testing::make_cube(3, true));
  FeatureSegmentationOptions options;
  const auto plain = segment_by_features(mesh, options);
  ASSERT_EQ(plain.submesh_count, 6);
  // Find two adjacent faces of the cube (share a curve) and merge them.
  const Partition p = build_partition(mesh, plain.face_label);
  const auto& c = p.curves.front();
  options.merge_groups = {{c.submeshes[0], c.submeshes[1]}};
  const auto merged = segment_by_features(mesh, options);
  EXPECT_EQ(merged.submesh_count, 5);
  // The faces of both named submeshes now share one label, the others keep theirs apart.
  std::set<int> labels;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
    if (plain.face_label[f] == c.submeshes[0] || plain.face_label[f] == c.submeshes[1]) labels.insert(merged.face_label[f]);
  EXPECT_EQ(labels.size(), 1u);
  options.merge_groups = {{0, 9}};
  EXPECT_THROW(segment_by_features(mesh, options), Error);
  // The same merge on the finished labels of the unmerged run.
  const auto after = apply_merge_list(mesh, plain.face_label, {{c.submeshes[0], c.submeshes[1]}});
  EXPECT_EQ(after.face_label, merged.face_label);
  EXPECT_THROW(apply_merge_list(mesh, plain.face_label, {{0, 6}}), Error);
}

// A 12x12 grid with a V groove (depth 0.5, one vertex wide: 53 degree valley, 27 degree rims)
// along x = 6 over the rows j in `rows`.
TriMesh make_grooved_grid(const std::vector<int>& rows) {
  IndexedMesh m = testing::make_grid(12, 12, true);
  for (int j : rows) m.points[static_cast<std::size_t>(j * 13 + 6)].z() = -0.5;
  return to_trimesh(m);
}

TEST(Segmentation, ShortFeatureGapIsClosed) {
  // Groove from the bottom edge to row 4 and from row 7 to the top edge: a gap of two rows.
  const TriMesh mesh = make_grooved_grid({0, 1, 2, 3, 4, 7, 8, 9, 10, 11, 12});
  FeatureSegmentationOptions options;
  options.max_gap_edges = 0;
  const auto open = segment_by_features(mesh, options);
  EXPECT_EQ(open.gaps_closed, 0u);
  EXPECT_EQ(open.dangling_spurs, 2u);
  EXPECT_EQ(open.feature_regions, 1u);  // the faces still connect through the gap
  options.max_gap_edges = 4;
  const auto closed = segment_by_features(mesh, options);
  EXPECT_EQ(closed.gaps_closed, 1u);
  EXPECT_EQ(closed.dangling_spurs, 0u);
  EXPECT_EQ(closed.feature_regions, 2u);  // the closed line cuts the grid in two
  const Partition p = build_partition(mesh, closed.face_label);
  expect_interfaces_consistent(mesh, p);
}

TEST(Segmentation, DanglingSpurStaysInsideItsRegion) {
  // Groove from the bottom edge to the centre: its end is far from everything.
  const TriMesh mesh = make_grooved_grid({0, 1, 2, 3, 4, 5, 6});
  const auto seg = segment_by_features(mesh);
  EXPECT_EQ(seg.gaps_closed, 0u);
  EXPECT_EQ(seg.dangling_spurs, 1u);
  EXPECT_EQ(seg.submesh_count, 1);
  std::size_t internal = 0;
  for (auto e : mesh.edges()) internal += seg.sharp_edge[e.idx()] && !mesh.is_boundary(e);
  EXPECT_GT(internal, 0u);  // the spur's sharp edges are there, inside the one region
  const Partition p = build_partition(mesh, seg.face_label);
  ASSERT_EQ(p.submeshes.size(), 1u);
  EXPECT_EQ(p.submeshes[0].loops.size(), 1u);
  for (const auto& c : p.curves) EXPECT_EQ(c.submeshes[1], kOpenBoundary);  // no curve along the spur
}

// Regions are bounded exactly by feature curves: on fandisk (CAD, creases), with caps that never
// bisect, an edge between two submeshes is always a feature edge, and a feature edge inside a
// submesh only occurs on a dangling spur.
TEST(Segmentation, FandiskRegionsAreBoundedExactlyByFeatureCurves) {
  if (!testing::mesh_exists("fandisk.off")) GTEST_SKIP() << "fandisk.off not present";
  const RepairResult repaired = repair_mesh(read_mesh(testing::mesh_path("fandisk.off")));
  const TriMesh mesh = to_trimesh(repaired.mesh);
  FeatureSegmentationOptions options;
  options.max_submesh_faces = mesh.n_faces();
  const auto seg = segment_by_features(mesh, options);
  ASSERT_EQ(seg.bisections, 0u);
  ASSERT_EQ(seg.sharp_edge.size(), mesh.n_edges());
  std::size_t internal_feature_edges = 0;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const int a = seg.face_label[mesh.face_handle(mesh.halfedge_handle(e, 0)).idx()];
    const int b = seg.face_label[mesh.face_handle(mesh.halfedge_handle(e, 1)).idx()];
    if (a != b) {
      EXPECT_TRUE(seg.sharp_edge[e.idx()]) << "edge " << e.idx() << " separates " << a << "|" << b;
    }
    if (a == b && seg.sharp_edge[e.idx()]) ++internal_feature_edges;
  }
  if (seg.dangling_spurs == 0) {
    EXPECT_EQ(internal_feature_edges, 0u);
  }
  EXPECT_GE(seg.submesh_count, 10);  // fandisk has more than ten smooth patches
  const Partition p = build_partition(mesh, seg.face_label);
  for (const auto& c : p.curves) EXPECT_TRUE(c.feature);
  expect_faces_partitioned(mesh, p);
  expect_interfaces_consistent(mesh, p);
}

// Every shared mesh: segmentation as the pipeline sets it up (caps from the size field), with
// annuli kept; every submesh is a disc or an annulus within the caps; classification and the
// repeat search run; faces are partitioned and interfaces agree.
TEST(Segmentation, EverySharedMeshGivesDiscsOrAnnuliWithinTheCaps) {
  const std::string dir = DCQUAD_MESH_DIR;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".STL") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  std::size_t segmented = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    RepairResult repaired;
    try {
      repaired = repair_mesh(read_mesh(file));
    } catch (const Error& e) {  // the input policy refuses it (e.g. non-manifold): not segmented
      ASSERT_TRUE(e.kind() == ErrorKind::kTopology || e.kind() == ErrorKind::kInvalidInput) << e.what();
      std::cout << "[ refused  ] " << file << ": " << e.what() << "\n";
      continue;
    }
    ++segmented;
    const TriMesh mesh = to_trimesh(repaired.mesh);
    const SizeField size = compute_size_field(repaired.mesh);
    const double h = size.edge_length;
    FeatureSegmentationOptions options;
    options.min_region_area = 0.5 * h * h;
    options.max_submesh_area = 2500 * h * h;
    options.keep_cylinders = true;
    const auto seg = segment_by_features(mesh, options);
    const Partition p = build_partition(mesh, seg.face_label);
    for (std::size_t s = 0; s < p.submeshes.size(); ++s) {
      const auto& info = p.submeshes[s];
      const bool disc = info.loops.size() == 1 && info.euler_characteristic == 1;
      const bool annulus = info.loops.size() == 2 && info.euler_characteristic == 0;
      EXPECT_TRUE(disc || annulus) << "submesh " << s << ": " << info.loops.size() << " loops, chi " << info.euler_characteristic;
      if (info.faces.size() > 1) {
        EXPECT_LE(info.faces.size(), options.max_submesh_faces);
        EXPECT_LE(info.area, *options.max_submesh_area * (1 + 1e-9));
      }
    }
    const auto classes = classify_submeshes(mesh, p);
    EXPECT_EQ(classes.rectangles + classes.discs + classes.cylinders + classes.unmatched, p.submeshes.size());
    const auto repeats = find_repeats(mesh, p);
    for (const auto& g : repeats.groups)
      for (const auto& inst : g.instances) EXPECT_LE(inst.error, RepeatOptions{}.max_alignment_error);
    expect_faces_partitioned(mesh, p);
  }
  EXPECT_GT(segmented, files.size() / 2);
}

// ---- The Done-when answers through segment_mesh (what `dcquad segment` and remesh callers use) --

Analysis analyse_segment_mesh(const TriMesh& mesh, const SegmentOptions& options) {
  Analysis a;
  a.segmentation = segment_mesh(mesh, options);
  analyse_labels(mesh, a);
  return a;
}

void expect_partition_sound(const TriMesh& mesh, const Partition& p) {
  expect_faces_partitioned(mesh, p);
  expect_interfaces_consistent(mesh, p);
  expect_extraction_consistent(mesh, p);
}

TEST(SegmentMeshAnswers, CubeGivesSixRectangles) {
  const TriMesh mesh = to_trimesh(testing::make_cube(6, true));
  for (auto method : {SegmentationMethod::kAuto, SegmentationMethod::kFeatures}) {
    SegmentOptions options;
    options.method = method;
    const Analysis a = analyse_segment_mesh(mesh, options);
    EXPECT_EQ(a.segmentation.method, SegmentationMethod::kFeatures) << a.segmentation.method_reason;
    ASSERT_EQ(a.partition.submeshes.size(), 6u);
    EXPECT_EQ(a.classes.rectangles, 6u);
    ASSERT_EQ(a.repeats.groups.size(), 1u);
    EXPECT_EQ(a.repeats.groups[0].instances.size(), 5u);
    expect_partition_sound(mesh, a.partition);
  }
}

// Regression: the balance pass used to split the annulus that segment_by_features kept, so
// segment_mesh gave discs only even with keep_cylinders.
TEST(SegmentMeshAnswers, CappedCylinderIsOneOpenCylinderAndTwoDiscs) {
  const TriMesh mesh = to_trimesh(make_capped_cylinder(48, 12, 2.0));
  for (int variant = 0; variant < 3; ++variant) {
    SCOPED_TRACE(variant);
    SegmentOptions options;
    if (variant == 0) options.keep_cylinders = true;           // the segment_mesh switch
    if (variant == 1) options.features.keep_cylinders = true;  // the feature method's own switch
    if (variant == 2) {  // through the proxy: segmented on a decimated copy, mapped back
      options.keep_cylinders = true;
      options.proxy_above_faces_features = 1000;
      options.proxy_faces_features = 600;
    }
    const Analysis a = analyse_segment_mesh(mesh, options);
    EXPECT_EQ(a.segmentation.method, SegmentationMethod::kFeatures);
    EXPECT_EQ(a.segmentation.proxy_faces > 0, variant == 2);
    ASSERT_EQ(a.partition.submeshes.size(), 3u);
    EXPECT_EQ(a.classes.cylinders, 1u);
    EXPECT_EQ(a.classes.discs, 2u);
    expect_partition_sound(mesh, a.partition);
  }
  // Without it every submesh is a disc; with it, an annulus over the size cap is still split.
  const Analysis discs = analyse_segment_mesh(mesh, {});
  EXPECT_EQ(discs.classes.cylinders, 0u);
  for (const auto& s : discs.partition.submeshes) EXPECT_EQ(s.loops.size(), 1u);
  SegmentOptions capped;
  capped.keep_cylinders = true;
  capped.max_submesh_faces = mesh.n_faces() / 4;
  const Analysis split = analyse_segment_mesh(mesh, capped);
  for (const auto& s : split.partition.submeshes) EXPECT_LE(s.faces.size(), capped.max_submesh_faces);
  EXPECT_EQ(split.classes.cylinders, 0u);
}

// The SDF method keeps an annulus too: an open tube of uniform thickness is one SDF part.
TEST(SegmentMeshAnswers, SdfKeepsAnOpenCylinderWhole) {
  const TriMesh mesh = to_trimesh(testing::make_open_cylinder(48, 24, 2.0));
  SegmentOptions options;
  options.method = SegmentationMethod::kSdf;
  options.keep_cylinders = true;
  const Analysis a = analyse_segment_mesh(mesh, options);
  EXPECT_EQ(a.segmentation.method, SegmentationMethod::kSdf);
  for (const auto& s : a.partition.submeshes) {
    const bool disc = s.loops.size() == 1 && s.euler_characteristic == 1;
    const bool annulus = s.loops.size() == 2 && s.euler_characteristic == 0;
    EXPECT_TRUE(disc || annulus);
  }
  ASSERT_EQ(a.partition.submeshes.size(), 1u);
  EXPECT_EQ(a.classes.cylinders, 1u);
  expect_partition_sound(mesh, a.partition);
  options.keep_cylinders = false;
  for (const auto& s : analyse_segment_mesh(mesh, options).partition.submeshes) EXPECT_EQ(s.loops.size(), 1u);
}

TEST(SegmentMeshAnswers, PlateHoleWallsAreOneRepeatedGroupOfN) {
  constexpr int kHoles = 5;
  const TriMesh mesh = to_trimesh(testing::make_plate_with_holes(kHoles, 3));
  SegmentOptions options;
  options.keep_cylinders = true;
  const Analysis a = analyse_segment_mesh(mesh, options);
  EXPECT_EQ(a.segmentation.method, SegmentationMethod::kFeatures);
  std::vector<int> walls;
  const RepeatGroup* group = hole_wall_group(a, kHoles, &walls);
  ASSERT_NE(group, nullptr);
  for (std::size_t i = 0; i < group->instances.size(); ++i) EXPECT_EQ(group->instances[i].submesh, walls[i + 1]);
  expect_partition_sound(mesh, a.partition);
}

TEST(SegmentMeshAnswers, FandiskRegionsAreBoundedExactlyByFeatureCurves) {
  if (!testing::mesh_exists("fandisk.off")) GTEST_SKIP() << "fandisk.off not present";
  const TriMesh mesh = to_trimesh(repair_mesh(read_mesh(testing::mesh_path("fandisk.off"))).mesh);
  SegmentOptions options;  // auto: fandisk is CAD-like
  options.max_submesh_faces = mesh.n_faces();
  const Analysis a = analyse_segment_mesh(mesh, options);
  const auto& seg = a.segmentation;
  ASSERT_EQ(seg.method, SegmentationMethod::kFeatures) << seg.method_reason;
  ASSERT_EQ(seg.bisections + seg.balanced_splits, 0u);
  ASSERT_EQ(seg.sharp_edge.size(), mesh.n_edges());
  std::size_t internal_feature_edges = 0;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const int x = seg.face_label[mesh.face_handle(mesh.halfedge_handle(e, 0)).idx()];
    const int y = seg.face_label[mesh.face_handle(mesh.halfedge_handle(e, 1)).idx()];
    if (x != y) {
      EXPECT_TRUE(seg.sharp_edge[e.idx()]) << "edge " << e.idx();
    }
    if (x == y && seg.sharp_edge[e.idx()]) ++internal_feature_edges;
  }
  if (seg.dangling_spurs == 0) {
    EXPECT_EQ(internal_feature_edges, 0u);
  }
  EXPECT_GE(seg.submesh_count, 10);
  for (const auto& c : a.partition.curves) EXPECT_TRUE(c.feature);
  expect_partition_sound(mesh, a.partition);
}

// ---- rectangle_rows: the stitching rows of rectangles whose sides are chains of curves --------

SubmeshShape rectangle_shape(const std::vector<std::vector<std::uint32_t>>& sides) {
  SubmeshShape shape;
  shape.kind = TemplateKind::kRectangle;
  for (const auto& side : sides) {
    shape.sides.emplace_back();
    for (auto c : side) shape.sides.back().push_back({c, false});
  }
  return shape;
}

// kappa per curve for strip values sigma: sum of the strips its row names.
std::map<std::uint32_t, int> kappa_of(const RectangleRows& rows, const std::vector<int>& sigma) {
  std::map<std::uint32_t, int> kappa;
  for (const auto& mc : rows.curves)
    for (const auto& u : mc.strips) kappa[mc.curve] += u.multiplicity * sigma.at(u.strip);
  return kappa;
}

TEST(RectangleRows, SingleCurveSidesGiveOneStripPerDirection) {
  const auto rows = rectangle_rows(rectangle_shape({{0}, {1}, {2}, {3}}), {10, 6, 12, 7});
  ASSERT_TRUE(rows);
  EXPECT_EQ(rows->n_strips, 2u);
  ASSERT_EQ(rows->curves.size(), 4u);
  for (const auto& mc : rows->curves) EXPECT_EQ(mc.strips.size(), 1u);
  EXPECT_EQ(rows->curves[0].strips[0].strip, rows->curves[2].strips[0].strip);
  EXPECT_EQ(rows->curves[1].strips[0].strip, rows->curves[3].strips[0].strip);
  EXPECT_NE(rows->curves[0].strips[0].strip, rows->curves[1].strips[0].strip);
}

TEST(RectangleRows, ChainsTieTheSumsOfOppositeSidesAndKeepTheNodesOrder) {
  // Side 0: curves 0, 1 (node at 0.6 across); side 2 walked back from corner 3: curves 5, 4, 3
  // (nodes at 0.4 and 0.8). Sides 1 and 3 single curves.
  const std::vector<double> targets{6, 4, 8, 2, 4, 4, 8};
  const auto rows = rectangle_rows(rectangle_shape({{0, 1}, {2}, {3, 4, 5}, {6}}), targets);
  ASSERT_TRUE(rows);
  EXPECT_EQ(rows->n_strips, 5u);  // 4 strips across sides 0/2 (3 node lines), 1 across sides 1/3
  // Whatever positive strip values, opposite sides' sums agree and every curve is positive.
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<int> sigma(rows->n_strips);
    for (std::size_t k = 0; k < sigma.size(); ++k) sigma[k] = 1 + static_cast<int>((7 * trial + 3 * k * k + k) % 9);
    const auto kappa = kappa_of(*rows, sigma);
    ASSERT_EQ(kappa.size(), 7u);
    for (const auto& [c, k] : kappa) EXPECT_GE(k, 1) << "curve " << c;
    EXPECT_EQ(kappa.at(0) + kappa.at(1), kappa.at(3) + kappa.at(4) + kappa.at(5));
    EXPECT_EQ(kappa.at(2), kappa.at(6));
  }
  // The order of the nodes across the rectangle: 5 (0 - 0.4) < 0 (0 - 0.6) < 5 + 4 (0 - 0.8).
  std::vector<int> ones(rows->n_strips, 1);
  const auto kappa = kappa_of(*rows, ones);
  EXPECT_LT(kappa.at(5), kappa.at(0));
  EXPECT_LT(kappa.at(0), kappa.at(5) + kappa.at(4));
}

TEST(RectangleRows, NodesLessThanAnEdgeApartShareAStripLine) {
  // Side 0 node at 0.5, side 2 (walked back: curves 3, 2) node at 0.48: one line, so curve 0
  // equals curve 3 and curve 1 equals curve 2.
  const auto rows = rectangle_rows(rectangle_shape({{0, 1}, {4}, {2, 3}, {5}}), {5, 5, 5.2, 4.8, 6, 6});
  ASSERT_TRUE(rows);
  EXPECT_EQ(rows->n_strips, 3u);
  for (int trial = 0; trial < 10; ++trial) {
    const std::vector<int> sigma{1 + trial, 2 + 2 * trial % 5, 3};
    const auto kappa = kappa_of(*rows, sigma);
    EXPECT_EQ(kappa.at(0), kappa.at(3));
    EXPECT_EQ(kappa.at(1), kappa.at(2));
  }
}

TEST(RectangleRows, RefusesWhatItCannotTie) {
  // A chain opposite a side twice as long (in continuous counts): not tied.
  EXPECT_FALSE(rectangle_rows(rectangle_shape({{0, 1}, {2}, {3}, {4}}), {5, 5, 6, 20, 6}));
  // Two single curves have their own, looser bound (the one-quad template of a trapezoid).
  EXPECT_TRUE(rectangle_rows(rectangle_shape({{0}, {1}, {2}, {3}}), {5, 6, 6, 6}));
  EXPECT_FALSE(rectangle_rows(rectangle_shape({{0}, {1}, {2}, {3}}), {5, 6, 10, 6}));
  RectangleRowsOptions loose;
  loose.max_single_curve_ratio = 2.5;
  EXPECT_TRUE(rectangle_rows(rectangle_shape({{0}, {1}, {2}, {3}}), {5, 6, 10, 6}, loose));
  // A curve on two sides, a non-positive target, a shape that is not a rectangle.
  EXPECT_FALSE(rectangle_rows(rectangle_shape({{0}, {1}, {0}, {2}}), {5, 5, 5}));
  EXPECT_FALSE(rectangle_rows(rectangle_shape({{0}, {1}, {2}, {3}}), {5, 0, 5, 5}));
  SubmeshShape disc = rectangle_shape({{0, 1, 2, 3}});
  disc.kind = TemplateKind::kDisc;
  EXPECT_FALSE(rectangle_rows(disc, {5, 5, 5, 5}));
  EXPECT_FALSE(rectangle_rows(rectangle_shape({{0}, {1}, {2}}), {5, 5, 5}));
}

// ---- cylinder_rows: the ring template's rows (its two loops equal) ---------------------------

// For any positive strip values, both loops of a cylinder sum to the same count, every curve is
// crossed by at least one strip, and each strip is used once per loop.
TEST(CylinderRows, BothLoopsSumToTheSameCountForAnyStripValues) {
  struct Case {
    std::vector<std::vector<std::uint32_t>> loops;
    std::vector<double> targets;
  };
  const std::vector<Case> cases{
      {{{0}, {1}}, {12, 12.5}},               // two closed curves: one strip
      {{{0, 1}, {2}}, {6, 6, 11}},            // one loop split in two
      {{{0, 1, 2}, {3, 4}}, {3, 5, 4, 7, 6}},  // both split, at different places
  };
  for (const auto& c : cases) {
    SubmeshShape shape = rectangle_shape(c.loops);
    shape.kind = TemplateKind::kCylinder;
    const auto rows = cylinder_rows(shape, c.targets);
    ASSERT_TRUE(rows.has_value());
    std::size_t curves = 0;
    for (const auto& loop : c.loops) curves += loop.size();
    ASSERT_EQ(rows->curves.size(), curves);
    const std::size_t junctions = (c.loops[0].size() > 1 ? c.loops[0].size() : 0) + (c.loops[1].size() > 1 ? c.loops[1].size() : 0);
    EXPECT_EQ(rows->n_strips, std::max<std::size_t>(1, junctions));
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<int> sigma(rows->n_strips);
      for (std::size_t k = 0; k < sigma.size(); ++k) sigma[k] = 1 + static_cast<int>((k * 7 + trial * 3) % 5);
      const auto kappa = kappa_of(*rows, sigma);
      std::array<int, 2> sum{0, 0};
      for (std::size_t l = 0; l < 2; ++l)
        for (auto curve : c.loops[l]) {
          ASSERT_TRUE(kappa.count(curve));
          EXPECT_GE(kappa.at(curve), 1);
          sum[l] += kappa.at(curve);
        }
      EXPECT_EQ(sum[0], sum[1]);
    }
    for (std::size_t l = 0, at = 0; l < 2; ++l) {  // every strip once per loop
      std::vector<int> uses(rows->n_strips, 0);
      for (std::size_t j = 0; j < c.loops[l].size(); ++j, ++at)
        for (const auto& u : rows->curves[at].strips) uses[u.strip] += u.multiplicity;
      for (int u : uses) EXPECT_EQ(u, 1);
    }
  }
}

TEST(CylinderRows, RefusesWhatItCannotTie) {
  SubmeshShape shape = rectangle_shape({{0}, {1}});
  shape.kind = TemplateKind::kCylinder;
  EXPECT_TRUE(cylinder_rows(shape, {10, 11}));
  EXPECT_FALSE(cylinder_rows(shape, {10, 20}));       // loops too different for the ratio
  EXPECT_TRUE(cylinder_rows(shape, {10, 20}, 2.5));   // unless the ratio allows it
  EXPECT_FALSE(cylinder_rows(shape, {10, 0}));        // a target that is not positive
  EXPECT_FALSE(cylinder_rows(rectangle_shape({{0}, {0}}), {10}));  // not a cylinder
  SubmeshShape twice = rectangle_shape({{0, 1}, {1}});
  twice.kind = TemplateKind::kCylinder;
  EXPECT_FALSE(cylinder_rows(twice, {5, 5}));  // a curve used twice
}


// ---- Repeat search with the pipeline's options (remesh.cpp) on the shared meshes (issue #9) ----

// Per mesh: the groups, the alignments tried and the CPU time of find_repeats with the options
// remesh() uses, printed so that a change to the search can be compared before and after (the
// groups must stay the same). Asserts the result's invariants and that it is reproducible.
TEST(Repeats, PipelineOptionsOnSharedMeshesGiveConsistentReproducibleGroups) {
  const std::string dir = DCQUAD_MESH_DIR;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".STL") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  RepeatOptions pipeline;  // as in remesh()
  pipeline.max_candidates = 2;
  pipeline.coarse_iterations = 3;
  pipeline.fine_iterations = 15;
  pipeline.spectrum_size = 0;
  pipeline.start_exit_rms = 0.1;
  pipeline.refined_starts = 6;
  pipeline.converged_rms_ratio = 1e-3;
  pipeline.error_samples = 4000;
  pipeline.max_samples = 150;
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    RepairResult repaired;
    try {
      repaired = repair_mesh(read_mesh(file));
    } catch (const Error&) {  // refused by the input policy: no submeshes to compare
      continue;
    }
    const TriMesh mesh = to_trimesh(repaired.mesh);
    const double h = compute_size_field(repaired.mesh).edge_length;
    FeatureSegmentationOptions options;
    options.min_region_area = 0.5 * h * h;
    options.max_submesh_area = 2500 * h * h;
    const Partition p = build_partition(mesh, segment_by_features(mesh, options).face_label);
    const std::clock_t start = std::clock();
    const RepeatResult r = find_repeats(mesh, p, pipeline);
    const double cpu_ms = 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    std::size_t instances = 0;
    double error_sum = 0;  // with the motions: equal before and after a change that keeps results
    std::uint64_t fingerprint = 1469598103934665603ull;  // FNV-1a over (representative, instance) ids
    auto mix = [&](int v) { fingerprint = (fingerprint ^ static_cast<std::uint64_t>(v + 1)) * 1099511628211ull; };
    ASSERT_EQ(r.representative.size(), p.submeshes.size());
    for (const auto& g : r.groups) {
      ASSERT_FALSE(g.instances.empty());
      EXPECT_EQ(r.representative[static_cast<std::size_t>(g.representative)], g.representative);
      mix(g.representative);
      int previous = g.representative;
      for (const auto& inst : g.instances) {
        EXPECT_GT(inst.submesh, previous);
        previous = inst.submesh;
        EXPECT_EQ(r.representative[static_cast<std::size_t>(inst.submesh)], g.representative);
        EXPECT_LE(inst.error, pipeline.max_alignment_error);
        EXPECT_NEAR(inst.rotation.determinant(), 1.0, 1e-9);
        EXPECT_EQ(inst.vertices.size(), inst.matched.size());
        mix(inst.submesh);
        error_sum += inst.error + inst.rotation.sum() + inst.translation.sum();
        ++instances;
      }
    }
    EXPECT_LE(r.alignments, pipeline.max_candidates * p.submeshes.size());
    // Pairs are confirmed concurrently: one thread gives the same groups and motions.
    RepeatResult again;
    tbb::task_arena(1).execute([&] { again = find_repeats(mesh, p, pipeline); });
    EXPECT_EQ(again.alignments, r.alignments);
    EXPECT_EQ(again.representative, r.representative);
    ASSERT_EQ(again.groups.size(), r.groups.size());
    for (std::size_t g = 0; g < r.groups.size(); ++g) {
      ASSERT_EQ(again.groups[g].instances.size(), r.groups[g].instances.size());
      for (std::size_t i = 0; i < r.groups[g].instances.size(); ++i) {
        EXPECT_EQ(again.groups[g].instances[i].submesh, r.groups[g].instances[i].submesh);
        EXPECT_EQ(again.groups[g].instances[i].rotation, r.groups[g].instances[i].rotation);
        EXPECT_EQ(again.groups[g].instances[i].error, r.groups[g].instances[i].error);
        EXPECT_EQ(again.groups[g].instances[i].translation, r.groups[g].instances[i].translation);
      }
    }
    std::printf("[ repeats  ] %-24s submeshes %4zu groups %3zu instances %4zu alignments %4zu rejected %4zu fp %016llx sum %.17g cpu %8.1f ms\n",
                std::filesystem::path(file).filename().string().c_str(), p.submeshes.size(), r.groups.size(), instances,
                r.alignments, r.rejected_alignment, static_cast<unsigned long long>(fingerprint), error_sum, cpu_ms);
  }
}

}  // namespace
}  // namespace dcquad
