// Organic segmentation (SDF), the huge-input proxy, balance and the segment_mesh dispatcher.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/fields/size_field.h"
#include "core/mesh/io.h"
#include "core/mesh/mesh_types.h"
#include "core/mesh/repair.h"
#include "segmentation/balance.h"
#include "segmentation/label_ops.h"
#include "segmentation/proxy.h"
#include "segmentation/sdf_segmentation.h"
#include "segmentation/segment.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A dumbbell along x: two unit spheres centred at x = -2.5 and x = +2.5 joined by a neck of
// radius `neck` (a surface of revolution; poles are single vertices). `step` is the spacing of the
// rings along the profile, `around` the vertices per ring. Closed, genus 0, outward oriented.
IndexedMesh make_dumbbell(double neck = 0.3, double step = 0.08, int around = 32) {
  const double phi0 = kPi - std::asin(neck);     // sphere angle where its radius meets the neck
  const double x0 = -2.5 - std::cos(phi0);       // left end of the neck (about -1.55)
  std::vector<std::pair<double, double>> profile;  // (x, r), left pole excluded
  const int sphere_steps = static_cast<int>(std::ceil(phi0 / step));
  for (int i = 1; i <= sphere_steps; ++i) {
    const double phi = phi0 * i / sphere_steps;
    profile.emplace_back(-2.5 - std::cos(phi), std::sin(phi));
  }
  const int neck_steps = static_cast<int>(std::ceil(-2 * x0 / step));
  for (int i = 1; i < neck_steps; ++i) profile.emplace_back(x0 + (-2 * x0) * i / neck_steps, neck);
  for (int i = sphere_steps; i >= 1; --i) {
    const double phi = phi0 * i / sphere_steps;
    profile.emplace_back(2.5 + std::cos(phi), std::sin(phi));
  }
  IndexedMesh mesh;
  mesh.points.emplace_back(-3.5, 0, 0);
  for (const auto& [x, r] : profile)
    for (int j = 0; j < around; ++j) {
      const double a = 2 * kPi * j / around;
      mesh.points.emplace_back(x, r * std::cos(a), r * std::sin(a));
    }
  mesh.points.emplace_back(3.5, 0, 0);
  const auto rings = static_cast<std::uint32_t>(profile.size());
  const auto n = static_cast<std::uint32_t>(around);
  auto ring = [&](std::uint32_t i, std::uint32_t j) { return 1 + i * n + (j % n); };
  const std::uint32_t last = static_cast<std::uint32_t>(mesh.points.size() - 1);
  for (std::uint32_t j = 0; j < n; ++j) mesh.add_face({0, ring(0, j + 1), ring(0, j)});
  for (std::uint32_t i = 0; i + 1 < rings; ++i)
    for (std::uint32_t j = 0; j < n; ++j) {
      mesh.add_face({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      mesh.add_face({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  for (std::uint32_t j = 0; j < n; ++j) mesh.add_face({last, ring(rings - 1, j), ring(rings - 1, j + 1)});
  return mesh;
}

std::vector<std::vector<std::uint32_t>> faces_by_label(const std::vector<int>& labels, int count) {
  std::vector<std::vector<std::uint32_t>> out(static_cast<std::size_t>(count));
  for (std::size_t f = 0; f < labels.size(); ++f) {
    EXPECT_GE(labels[f], 0);
    EXPECT_LT(labels[f], count);
    if (labels[f] >= 0 && labels[f] < count) out[labels[f]].push_back(static_cast<std::uint32_t>(f));
  }
  return out;
}

// Every face labelled in 0..count-1, every label used, every submesh a disc within the caps.
void expect_bounded_discs(const TriMesh& mesh, const std::vector<int>& labels, int count, std::size_t max_faces,
                          std::optional<double> max_area = std::nullopt) {
  ASSERT_EQ(labels.size(), mesh.n_faces());
  const auto parts = faces_by_label(labels, count);
  for (int l = 0; l < count; ++l) {
    const auto& faces = parts[l];
    EXPECT_FALSE(faces.empty()) << "label " << l << " unused";
    if (faces.empty()) continue;
    EXPECT_LE(faces.size(), max_faces) << "label " << l;
    EXPECT_TRUE(faces.size() == 1 || is_topological_disc(mesh, faces)) << "label " << l << " is not a disc";
    if (max_area) {
      double a = 0;
      for (auto f : faces) a += mesh.calc_face_area(mesh.face_handle(static_cast<int>(f)));
      EXPECT_LE(a, *max_area * (1 + 1e-9)) << "label " << l;
    }
  }
}

double centroid_x(const TriMesh& mesh, std::size_t f) {
  return mesh.calc_face_centroid(mesh.face_handle(static_cast<int>(f)))[0];
}

TriMesh load(const std::string& file) { return to_trimesh(repair_mesh(read_mesh(testing::mesh_path(file))).mesh); }

TEST(SdfSegmentation, DumbbellSplitsIntoTwoBulbsAndTheNeck) {
  const TriMesh mesh = to_trimesh(make_dumbbell());
  SdfSegmentationOptions options;
  options.clusters = 2;  // two thickness levels: bulbs and neck
  const SegmentationResult seg = segment_by_sdf(mesh, options);
  EXPECT_EQ(seg.method, SegmentationMethod::kSdf);
  // Parts after the small ones are merged, before the disc split: left bulb, neck, right bulb
  // (the neck, an open cylinder, is then cut into discs).
  EXPECT_EQ(seg.feature_regions - seg.merged_regions, 3u);
  // Faces deep in each bulb share a label, the two bulbs differ, and the neck's middle has its
  // own label(s), none shared with a bulb.
  std::set<int> left, right, middle;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    const double x = centroid_x(mesh, f);
    if (x < -2.2) left.insert(seg.face_label[f]);
    if (x > 2.2) right.insert(seg.face_label[f]);
    if (std::abs(x) < 1.0) middle.insert(seg.face_label[f]);
  }
  ASSERT_EQ(left.size(), 1u);
  ASSERT_EQ(right.size(), 1u);
  EXPECT_NE(*left.begin(), *right.begin());
  EXPECT_EQ(middle.count(*left.begin()), 0u);
  EXPECT_EQ(middle.count(*right.begin()), 0u);
  // The cuts lie near the junctions (|x| = 1.55): no bulb face in the neck's middle half, no neck
  // face inside a bulb.
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    const double x = centroid_x(mesh, f);
    if (seg.face_label[f] == *left.begin()) {
      EXPECT_LT(x, -1.0) << "face " << f;
    }
    if (seg.face_label[f] == *right.begin()) {
      EXPECT_GT(x, 1.0) << "face " << f;
    }
    if (middle.count(seg.face_label[f])) {
      EXPECT_LT(std::abs(x), 2.2) << "face " << f;
    }
  }
  expect_bounded_discs(mesh, seg.face_label, seg.submesh_count, SdfSegmentationOptions{}.max_submesh_faces);
}

TEST(SdfSegmentation, SdfIsLargerInTheBulbsThanInTheNeck) {
  const TriMesh mesh = to_trimesh(make_dumbbell());
  const std::vector<double> sdf = compute_sdf_values(mesh);
  ASSERT_EQ(sdf.size(), mesh.n_faces());
  double bulb = 0, neck = 0;
  int nb = 0, nn = 0;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    EXPECT_GE(sdf[f], 0.0);
    EXPECT_LE(sdf[f], 1.0);
    const double x = std::abs(centroid_x(mesh, f));
    if (x > 2.2) bulb += sdf[f], ++nb;
    if (x < 1.0) neck += sdf[f], ++nn;
  }
  ASSERT_GT(nb, 0);
  ASSERT_GT(nn, 0);
  EXPECT_GT(bulb / nb, 2 * (neck / nn));
}

TEST(SdfSegmentation, IsDeterministic) {
  const TriMesh mesh = to_trimesh(make_dumbbell(0.35, 0.1, 24));
  SdfSegmentationOptions options;
  options.max_submesh_faces = 800;
  const auto a = segment_by_sdf(mesh, options);
  const auto b = segment_by_sdf(mesh, options);
  EXPECT_EQ(a.face_label, b.face_label);
  EXPECT_EQ(compute_sdf_values(mesh), compute_sdf_values(mesh));
  expect_bounded_discs(mesh, a.face_label, a.submesh_count, 800);
}

TEST(SdfSegmentation, RejectsBadOptions) {
  const TriMesh mesh = to_trimesh(testing::make_icosphere(1));
  SdfSegmentationOptions options;
  options.cone_angle_deg = 200;
  EXPECT_THROW(segment_by_sdf(mesh, options), Error);
  options = {};
  options.clusters = 0;
  EXPECT_THROW(segment_by_sdf(mesh, options), Error);
}

TEST(LabelOps, SmoothingShortensAZigzagCut) {
  // A grid split at x = 10 with every other boundary face pushed across: smoothing straightens it.
  const TriMesh mesh = to_trimesh(testing::make_grid(20, 10, /*triangles=*/true));
  std::vector<int> labels(mesh.n_faces());
  for (auto f : mesh.faces()) {
    const auto c = mesh.calc_face_centroid(f);
    const bool spike = std::fmod(std::floor(c[1]), 2.0) == 0 && c[0] > 10 && c[0] < 11;
    labels[f.idx()] = (c[0] < 10 || spike) ? 0 : 1;
  }
  auto cut_length = [&](const std::vector<int>& l) {
    double len = 0;
    for (auto e : mesh.edges()) {
      if (mesh.is_boundary(e)) continue;
      if (l[mesh.face_handle(mesh.halfedge_handle(e, 0)).idx()] != l[mesh.face_handle(mesh.halfedge_handle(e, 1)).idx()])
        len += mesh.calc_edge_length(e);
    }
    return len;
  };
  const auto smoothed = smooth_label_boundaries(mesh, labels);
  EXPECT_GT(smoothed.moved, 0u);
  EXPECT_LT(cut_length(smoothed.face_label), cut_length(labels));
  const auto regions = connected_regions(mesh, smoothed.face_label);
  EXPECT_EQ(regions.count, 2);
}

TEST(LabelOps, IslandsJoinTheirNeighbours) {
  const TriMesh mesh = to_trimesh(testing::make_grid(10, 10, /*triangles=*/true));
  std::vector<int> labels(mesh.n_faces());
  for (auto f : mesh.faces()) labels[f.idx()] = mesh.calc_face_centroid(f)[0] < 5 ? 0 : 1;
  // An island of label 1 inside label 0, and a stray face of label 0 inside label 1.
  for (auto f : mesh.faces()) {
    const auto c = mesh.calc_face_centroid(f);
    if (c[0] > 1 && c[0] < 2 && c[1] > 1 && c[1] < 2) labels[f.idx()] = 1;
    if (c[0] > 8 && c[0] < 9 && c[1] > 8 && c[1] < 9) labels[f.idx()] = 0;
  }
  const auto fixed = reassign_islands(mesh, labels);
  EXPECT_EQ(fixed.islands, 2u);
  EXPECT_EQ(fixed.count, 2);
  EXPECT_EQ(connected_regions(mesh, fixed.face_label).count, 2);
}

TEST(Proxy, MapBackCoversEveryFaceWithConnectedDiscsWithinTheCap) {
  const TriMesh mesh = to_trimesh(make_dumbbell(0.3, 0.02, 128));  // ~ 60K faces
  ASSERT_GT(mesh.n_faces(), 40000u);
  ProxyOptions options;
  options.target_faces = 4000;
  options.max_submesh_faces = 12000;
  std::size_t proxy_seen = 0;
  const auto result = segment_with_proxy(
      mesh,
      [&](const TriMesh& proxy, std::size_t cap) {
        proxy_seen = proxy.n_faces();
        SdfSegmentationOptions sdf;
        sdf.max_submesh_faces = cap;
        return segment_by_sdf(proxy, sdf);
      },
      options);
  EXPECT_LE(proxy_seen, 4000u);
  EXPECT_GT(proxy_seen, 3000u);
  EXPECT_EQ(result.segmentation.proxy_faces, proxy_seen);
  const auto& seg = result.segmentation;
  expect_bounded_discs(mesh, seg.face_label, seg.submesh_count, 12000);
  // Every label is one connected region.
  EXPECT_EQ(connected_regions(mesh, seg.face_label).count, seg.submesh_count);
  // The bulbs stay apart from each other on the full mesh too.
  std::set<int> left, right;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    const double x = centroid_x(mesh, f);
    if (x < -3.3) left.insert(seg.face_label[f]);
    if (x > 3.3) right.insert(seg.face_label[f]);
  }
  for (int l : left) EXPECT_EQ(right.count(l), 0u);
}

TEST(Proxy, BothDecimatorsReachTheTargetAndKeepTheTopology) {
  const TriMesh sphere = to_trimesh(testing::make_icosphere(5));  // 20480 faces, genus 0
  for (auto decimator : {ProxyDecimator::kClusterThenQuadricRounds, ProxyDecimator::kQuadricRounds,
                         ProxyDecimator::kOpenMeshDecimater}) {
    const TriMesh proxy = decimate_copy(sphere, 2000, decimator);
    EXPECT_LE(proxy.n_faces(), 2000u);
    EXPECT_GE(proxy.n_faces(), 1800u);
    const long chi = static_cast<long>(proxy.n_vertices()) - static_cast<long>(proxy.n_edges()) +
                     static_cast<long>(proxy.n_faces());
    EXPECT_EQ(chi, 2);
    double area = 0;
    for (auto f : proxy.faces()) {
      EXPECT_FALSE(proxy.is_boundary(f));
      area += proxy.calc_face_area(f);
    }
    EXPECT_NEAR(area, 4 * kPi, 0.1 * 4 * kPi);  // still a unit sphere
  }
  // A mesh already small enough is copied as is.
  EXPECT_EQ(decimate_copy(sphere, 30000).n_faces(), sphere.n_faces());
}

// Far above the target, kClusterThenQuadricRounds clusters first (array collapses within grid
// cells); the proxy is still a closed genus-0 manifold sphere at the target size, and the result
// does not depend on anything but the input.
TEST(Proxy, ClusteringDecimatorKeepsTheTopologyFarAboveTheTarget) {
  const TriMesh sphere = to_trimesh(testing::make_icosphere(6));  // 81920 faces > 16 x 2000
  const TriMesh proxy = decimate_copy(sphere, 2000, ProxyDecimator::kClusterThenQuadricRounds);
  EXPECT_LE(proxy.n_faces(), 2000u);
  EXPECT_GE(proxy.n_faces(), 1800u);
  const long chi = static_cast<long>(proxy.n_vertices()) - static_cast<long>(proxy.n_edges()) +
                   static_cast<long>(proxy.n_faces());
  EXPECT_EQ(chi, 2);
  double area = 0, worst = 0;
  for (auto f : proxy.faces()) {
    EXPECT_FALSE(proxy.is_boundary(f));
    area += proxy.calc_face_area(f);
    // Outward orientation kept: the normal points away from the centre.
    EXPECT_GT(OpenMesh::dot(proxy.calc_face_normal(f), proxy.calc_face_centroid(f)), 0);
  }
  for (auto v : proxy.vertices()) worst = std::max(worst, std::abs(proxy.point(v).norm() - 1));
  EXPECT_NEAR(area, 4 * kPi, 0.1 * 4 * kPi);
  EXPECT_LT(worst, 1e-9);  // vertices are input vertices: on the unit sphere
  const TriMesh again = decimate_copy(sphere, 2000, ProxyDecimator::kClusterThenQuadricRounds);
  ASSERT_EQ(again.n_vertices(), proxy.n_vertices());
  for (auto v : proxy.vertices()) EXPECT_EQ(again.point(v), proxy.point(v));
  // An open square (boundary): still one disc, its outline kept (boundary vertices stay on it).
  const TriMesh grid = to_trimesh(testing::make_grid(200, 200, /*triangles=*/true));
  const TriMesh square = decimate_copy(grid, 2000, ProxyDecimator::kClusterThenQuadricRounds);
  EXPECT_LE(square.n_faces(), 2000u);
  EXPECT_GE(square.n_faces(), 1800u);
  std::vector<std::uint32_t> all(square.n_faces());
  for (std::size_t f = 0; f < all.size(); ++f) all[f] = static_cast<std::uint32_t>(f);
  EXPECT_TRUE(is_topological_disc(square, all));
  double lo_x = 1e9, hi_x = -1e9;
  for (auto v : grid.vertices()) {
    lo_x = std::min(lo_x, grid.point(v)[0]);
    hi_x = std::max(hi_x, grid.point(v)[0]);
  }
  for (auto v : square.vertices()) {
    if (!square.is_boundary(v)) continue;
    const auto p = square.point(v);
    const bool on_side = p[0] == lo_x || p[0] == hi_x || p[1] == lo_x || p[1] == hi_x;
    EXPECT_TRUE(on_side) << p;
  }
}

TEST(Proxy, TransferLabelsIsIdentityOnTheSameMesh) {
  const TriMesh mesh = to_trimesh(testing::make_icosphere(3));
  std::vector<int> labels(mesh.n_faces());
  for (std::size_t f = 0; f < labels.size(); ++f) labels[f] = static_cast<int>(f % 7);
  EXPECT_EQ(transfer_labels(mesh, labels, mesh), labels);
}

TEST(Balance, MetisRespectsTheCapAndIsBalanced) {
  const TriMesh mesh = to_trimesh(testing::make_grid(60, 60, /*triangles=*/true));  // 7200 faces
  BalanceOptions options;
  options.max_faces = 1000;
  const auto result = balance_submeshes(mesh, std::vector<int>(mesh.n_faces(), 0), options);
  EXPECT_EQ(result.splitter, BalanceSplitter::kMetis);
  EXPECT_EQ(result.oversized, 1u);
  EXPECT_GE(result.submesh_count, 8);
  expect_bounded_discs(mesh, result.face_label, result.submesh_count, 1000);
  const auto parts = faces_by_label(result.face_label, result.submesh_count);
  std::size_t lo = mesh.n_faces(), hi = 0;
  for (const auto& p : parts) {
    lo = std::min(lo, p.size());
    hi = std::max(hi, p.size());
  }
  EXPECT_LE(static_cast<double>(hi), 1.25 * static_cast<double>(lo)) << "min " << lo << " max " << hi;
  // Deterministic, and a second pass has nothing left to do.
  EXPECT_EQ(balance_submeshes(mesh, std::vector<int>(mesh.n_faces(), 0), options).face_label, result.face_label);
  const auto again = balance_submeshes(mesh, result.face_label, options);
  EXPECT_EQ(again.oversized, 0u);
  EXPECT_EQ(again.submesh_count, result.submesh_count);
}

TEST(Balance, AreaCapAndGeodesicSplitter) {
  const TriMesh mesh = to_trimesh(testing::make_grid(40, 40, /*triangles=*/true));  // area 1600
  BalanceOptions options;
  options.max_faces = 100000;
  options.max_area = 300;
  for (auto splitter : {BalanceSplitter::kMetis, BalanceSplitter::kGeodesic}) {
    options.splitter = splitter;
    const auto result = balance_submeshes(mesh, std::vector<int>(mesh.n_faces(), 0), options);
    EXPECT_EQ(result.splitter, splitter);
    EXPECT_GE(result.submesh_count, 6) << balance_splitter_name(splitter);
    expect_bounded_discs(mesh, result.face_label, result.submesh_count, 100000, 300.0);
  }
}

TEST(Balance, SmallSubmeshesAreLeftAlone) {
  const TriMesh mesh = to_trimesh(testing::make_cube(6, /*triangles=*/true));
  const auto seg = segment_by_features(mesh);
  const auto result = balance_submeshes(mesh, seg.face_label);
  EXPECT_EQ(result.oversized, 0u);
  EXPECT_EQ(result.added_parts, 0u);
  EXPECT_EQ(result.face_label, seg.face_label);
}

TEST(SegmentMesh, AutoPicksFeaturesOnFandiskAndSdfOnAnOrganicMesh) {
  if (!testing::mesh_exists("fandisk.off") || !testing::mesh_exists("bunny.off")) GTEST_SKIP() << "shared meshes absent";
  const TriMesh fandisk = load("fandisk.off");
  const MethodChoice cad = choose_segmentation_method(fandisk);
  EXPECT_EQ(cad.method, SegmentationMethod::kFeatures) << cad.reason;
  const TriMesh bunny = load("bunny.off");
  const MethodChoice organic = choose_segmentation_method(bunny);
  EXPECT_EQ(organic.method, SegmentationMethod::kSdf) << organic.reason;
  EXPECT_NE(organic.reason.find("organic"), std::string::npos);

  const auto seg = segment_mesh(bunny);
  EXPECT_EQ(seg.method, SegmentationMethod::kSdf);
  EXPECT_EQ(seg.method_reason, organic.reason);
  expect_bounded_discs(bunny, seg.face_label, seg.submesh_count, SegmentOptions{}.max_submesh_faces);

  SegmentOptions requested;
  requested.method = SegmentationMethod::kSdf;
  EXPECT_EQ(choose_segmentation_method(fandisk, requested).reason, "requested");
}

TEST(SegmentMesh, ProxyIsUsedAboveTheThresholdAndCapsHold) {
  const TriMesh mesh = to_trimesh(make_dumbbell(0.3, 0.04, 64));  // ~ 15K faces
  SegmentOptions options;
  options.method = SegmentationMethod::kSdf;
  options.proxy_above_faces_sdf = 5000;
  options.proxy_faces_sdf = 3000;
  options.max_submesh_faces = 2500;
  const auto seg = segment_mesh(mesh, options);
  EXPECT_GT(seg.proxy_faces, 0u);
  EXPECT_LE(seg.proxy_faces, 3000u);
  EXPECT_GT(seg.balanced_splits, 0u);
  expect_bounded_discs(mesh, seg.face_label, seg.submesh_count, 2500);
  EXPECT_EQ(segment_mesh(mesh, options).face_label, seg.face_label);
}

// Every shared mesh that the input policy accepts segments, with the caps of `dcquad segment`
// (size-field area cap) and annuli kept, into discs or annuli within the caps.
TEST(SegmentMesh, EveryAcceptedSharedMeshSucceeds) {
  const std::vector<std::string> files = {
      "bunny.off", "fertility.off", "horse.ply", "amo.off", "stanford-bunny.obj", "fandisk.off",
      "rocker-arm.obj", "t13_data.stl", "cheese.off", "counter.unitsmm.STL", "1002_tray_bottom.STL",
      "flange.stl", "face.obj", "aneurysm_data.stl", "teapot.obj", "cycloidal.ply"};
  int accepted = 0;
  for (const auto& file : files) {
    if (!testing::mesh_exists(file)) continue;
    IndexedMesh repaired;
    try {
      repaired = repair_mesh(read_mesh(testing::mesh_path(file))).mesh;
    } catch (const Error& e) {
      if (e.kind() == ErrorKind::kTopology) continue;  // refused by the input policy, with the reason
      throw;
    }
    ++accepted;
    SCOPED_TRACE(file);
    const TriMesh mesh = to_trimesh(repaired);
    const double h = compute_size_field(repaired).edge_length;
    SegmentOptions options;  // as client/segment_command.cpp sets them up
    options.features.min_region_area = 0.5 * h * h;
    options.max_submesh_area = 2500 * h * h;
    options.keep_cylinders = true;
    const auto seg = segment_mesh(mesh, options);
    EXPECT_NE(seg.method, SegmentationMethod::kAuto);
    EXPECT_FALSE(seg.method_reason.empty());
    ASSERT_EQ(seg.face_label.size(), mesh.n_faces());
    const auto parts = faces_by_label(seg.face_label, seg.submesh_count);
    for (int l = 0; l < seg.submesh_count; ++l) {
      const auto& faces = parts[l];
      ASSERT_FALSE(faces.empty()) << "label " << l << " unused";
      if (faces.size() == 1) continue;
      EXPECT_LE(faces.size(), options.max_submesh_faces) << "label " << l;
      double area = 0;
      for (auto f : faces) area += mesh.calc_face_area(mesh.face_handle(static_cast<int>(f)));
      EXPECT_LE(area, *options.max_submesh_area * (1 + 1e-9)) << "label " << l;
      EXPECT_TRUE(is_topological_disc(mesh, faces) || is_topological_annulus(mesh, faces)) << "label " << l;
    }
  }
  if (accepted == 0) GTEST_SKIP() << "shared meshes absent";
}

}  // namespace
}  // namespace dcquad
