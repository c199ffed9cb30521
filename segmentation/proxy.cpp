#include "segmentation/proxy.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <string>

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include "core/error.h"
#include "core/geometry/triangle_bvh.h"
#include "segmentation/label_ops.h"

namespace dcquad {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void validate(const TriMesh& mesh, const ProxyOptions& o) {
  auto bad = [](const std::string& what) { throw Error(ErrorKind::kInvalidInput, "proxy segmentation: " + what); };
  if (mesh.n_faces() == 0) bad("the mesh has no face");
  if (o.target_faces < 100) bad("target_faces must be >= 100");
  if (o.boundary_smoothing_passes < 0) bad("boundary_smoothing_passes must be >= 0");
  if (o.max_submesh_faces < 1) bad("max_submesh_faces must be >= 1");
  if (o.max_submesh_area && !(*o.max_submesh_area > 0)) bad("max_submesh_area must be > 0");
}

// Symmetric 4x4 quadric of Garland and Heckbert, stored as its 10 upper-triangle entries.
struct Quadric {
  std::array<double, 10> q{};
  void add_plane(const OpenMesh::Vec3d& n, double d, double w) {
    const double a = n[0], b = n[1], c = n[2];
    const std::array<double, 10> p = {a * a, a * b, a * c, a * d, b * b, b * c, b * d, c * c, c * d, d * d};
    for (int i = 0; i < 10; ++i) q[i] += w * p[i];
  }
  void add(const Quadric& o) {
    for (int i = 0; i < 10; ++i) q[i] += o.q[i];
  }
  double error(const OpenMesh::Vec3d& v) const {
    const double x = v[0], y = v[1], z = v[2];
    return q[0] * x * x + 2 * q[1] * x * y + 2 * q[2] * x * z + 2 * q[3] * x + q[4] * y * y + 2 * q[5] * y * z +
           2 * q[6] * y + q[7] * z * z + 2 * q[8] * z + q[9];
  }
};

// True if moving `from` onto `to` (halfedge collapse from -> to) keeps every surviving face
// around `from` well shaped and turned by less than 60 degrees.
bool collapse_keeps_normals(const TriMesh& mesh, OpenMesh::VertexHandle from, OpenMesh::VertexHandle to) {
  const auto target = mesh.point(to);
  for (auto f : mesh.vf_range(from)) {
    std::array<OpenMesh::Vec3d, 3> p;
    bool has_to = false;
    int i = 0;
    for (auto v : mesh.fv_range(f)) {
      has_to = has_to || v == to;
      p[i++] = v == from ? target : mesh.point(v);
    }
    if (has_to) continue;  // removed by the collapse
    const auto n_new = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
    const auto n_old = mesh.calc_face_normal(f);
    const double len = n_new.norm();
    const double old_len = n_old.norm();
    if (!(len > 0) || !(old_len > 0) || OpenMesh::dot(n_new, n_old) < 0.5 * len * old_len) return false;
    // Shape: 2·sqrt(3)·area / (sum of squared edges) is 1 for an equilateral triangle; no slivers.
    const double edges = (p[1] - p[0]).sqrnorm() + (p[2] - p[1]).sqrnorm() + (p[0] - p[2]).sqrnorm();
    if (!(2 * std::sqrt(3.0) * len >= 0.15 * edges)) return false;
  }
  return true;
}

// Quadric-error halfedge collapses in rounds (see the header); marks elements deleted.
void decimate_in_rounds(TriMesh& mesh, std::size_t target_faces) {
  std::vector<Quadric> quadric(mesh.n_vertices());
  for (auto f : mesh.faces()) {
    auto n = mesh.calc_face_normal(f);
    const double area = mesh.calc_face_area(f);
    const double d = -OpenMesh::dot(n, mesh.point(*mesh.fv_begin(f)));
    for (auto v : mesh.fv_range(f)) quadric[v.idx()].add_plane(n, d, area);
  }
  // Boundary edges: a plane through the edge, perpendicular to its face, keeps the outline.
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h)) continue;
    const auto opp = mesh.opposite_halfedge_handle(h);
    const auto a = mesh.point(mesh.from_vertex_handle(h)), b = mesh.point(mesh.to_vertex_handle(h));
    auto n = OpenMesh::cross(b - a, mesh.calc_face_normal(mesh.face_handle(opp)));
    const double len = n.norm();
    if (!(len > 0)) continue;
    n /= len;
    const double d = -OpenMesh::dot(n, a);
    const double w = 10 * (b - a).sqrnorm();
    quadric[mesh.from_vertex_handle(h).idx()].add_plane(n, d, w);
    quadric[mesh.to_vertex_handle(h).idx()].add_plane(n, d, w);
  }
  std::size_t faces = mesh.n_faces();
  std::vector<std::pair<double, int>> candidates;
  std::vector<char> touched(mesh.n_vertices(), 0);
  while (faces > target_faces) {
    candidates.clear();
    for (auto e : mesh.edges()) {
      if (mesh.status(e).deleted()) continue;
      const auto h0 = mesh.halfedge_handle(e, 0), h1 = mesh.halfedge_handle(e, 1);
      const auto v0 = mesh.to_vertex_handle(h0), v1 = mesh.to_vertex_handle(h1);
      Quadric q = quadric[v0.idx()];
      q.add(quadric[v1.idx()]);
      const double e0 = q.error(mesh.point(v0)), e1 = q.error(mesh.point(v1));  // collapse into v0 / v1
      candidates.emplace_back(std::min(e0, e1), e0 <= e1 ? h0.idx() : h1.idx());
    }
    std::sort(candidates.begin(), candidates.end());
    std::fill(touched.begin(), touched.end(), 0);
    std::size_t collapsed = 0;
    for (const auto& [cost, hi] : candidates) {
      if (faces <= target_faces) break;
      const OpenMesh::HalfedgeHandle h(hi);
      if (mesh.status(mesh.edge_handle(h)).deleted()) continue;
      const auto from = mesh.from_vertex_handle(h), to = mesh.to_vertex_handle(h);
      if (touched[from.idx()]) continue;  // its quadric grew this round: its cost is stale
      if (!mesh.is_collapse_ok(h) || !collapse_keeps_normals(mesh, from, to)) continue;
      // Faces removed: the ones on either side of the edge.
      const std::size_t removed = (mesh.is_boundary(h) ? 0 : 1) + (mesh.is_boundary(mesh.opposite_halfedge_handle(h)) ? 0 : 1);
      quadric[to.idx()].add(quadric[from.idx()]);
      mesh.collapse(h);
      faces -= removed;
      touched[to.idx()] = 1;
      ++collapsed;
    }
    if (collapsed == 0) break;
  }
}

}  // namespace

TriMesh decimate_copy(const TriMesh& mesh, std::size_t target_faces, ProxyDecimator decimator) {
  if (target_faces < 100) throw Error(ErrorKind::kInvalidInput, "decimate_copy: target_faces must be >= 100");
  TriMesh proxy(mesh);
  if (proxy.n_faces() <= target_faces) return proxy;
  if (decimator == ProxyDecimator::kQuadricRounds) {
    decimate_in_rounds(proxy, target_faces);
    proxy.garbage_collection();
    return proxy;
  }
  proxy.request_face_normals();
  proxy.update_face_normals();
  using Decimater = OpenMesh::Decimater::DecimaterT<TriMesh>;
  Decimater om_decimater(proxy);
  OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<TriMesh>::Handle no_flips;
  om_decimater.add(quadric);
  om_decimater.add(no_flips);
  om_decimater.module(quadric).unset_max_err();
  om_decimater.initialize();
  om_decimater.decimate_to_faces(0, target_faces);
  proxy.garbage_collection();
  proxy.release_face_normals();
  return proxy;
}

std::vector<int> transfer_labels(const TriMesh& from, const std::vector<int>& from_labels, const TriMesh& to) {
  if (from_labels.size() != from.n_faces() || from.n_faces() == 0)
    throw Error(ErrorKind::kInvalidInput, "transfer_labels: one label per source face is needed");
  const IndexedMesh soup = to_indexed(from);
  const TriangleBVH bvh(soup);
  std::vector<int> labels(to.n_faces());
  std::optional<std::uint32_t> hint;
  for (auto f : to.faces()) {
    const auto c = to.calc_face_centroid(f);
    const ClosestPoint q = bvh.closest_point(Vec3(c[0], c[1], c[2]), hint);
    hint = q.triangle;
    labels[f.idx()] = from_labels[bvh.triangle_to_face(q.triangle)];
  }
  return labels;
}

ProxySegmentationResult segment_with_proxy(const TriMesh& mesh, const ProxySegmenter& segment,
                                           const ProxyOptions& options, const RunContext& context) {
  validate(mesh, options);
  ProxySegmentationResult out;
  context.throw_if_cancelled();

  auto t = Clock::now();
  const TriMesh proxy = decimate_copy(mesh, options.target_faces, options.decimator);
  out.timings_ms.decimate = ms_since(t);
  context.throw_if_cancelled();

  t = Clock::now();
  const double scale = static_cast<double>(proxy.n_faces()) / static_cast<double>(mesh.n_faces());
  const auto proxy_cap =
      std::max<std::size_t>(1, static_cast<std::size_t>(static_cast<double>(options.max_submesh_faces) * scale));
  const SegmentationResult on_proxy = segment(proxy, proxy_cap);
  if (on_proxy.face_label.size() != proxy.n_faces())
    throw Error(ErrorKind::kInvalidInput, "proxy segmentation: the segmenter returned a label count that is not the proxy's");
  out.timings_ms.segment = ms_since(t);
  context.throw_if_cancelled();

  t = Clock::now();
  std::vector<int> labels = transfer_labels(proxy, on_proxy.face_label, mesh);
  out.timings_ms.map_back = ms_since(t);
  context.throw_if_cancelled();

  t = Clock::now();
  IslandReassignment connected = reassign_islands(mesh, labels);
  out.islands = connected.islands;
  out.timings_ms.connect = ms_since(t);

  t = Clock::now();
  if (options.boundary_smoothing_passes > 0) {
    BoundarySmoothingOptions smoothing;
    smoothing.passes = options.boundary_smoothing_passes;
    BoundarySmoothingResult smoothed = smooth_label_boundaries(mesh, std::move(connected.face_label), smoothing);
    out.smoothed_faces = smoothed.moved;
    connected = reassign_islands(mesh, smoothed.face_label);
    out.islands += connected.islands;
  }
  out.timings_ms.smooth = ms_since(t);
  context.throw_if_cancelled();

  t = Clock::now();
  FeatureSegmentationOptions caps;
  caps.max_submesh_faces = options.max_submesh_faces;
  caps.max_submesh_area = options.max_submesh_area;
  SegmentationResult discs;
  if (options.make_discs) {
    discs = split_into_bounded_discs(mesh, std::move(connected.face_label), caps, context);
  } else {
    discs.face_label = std::move(connected.face_label);
    discs.submesh_count = connected.count;
  }
  out.timings_ms.discs = ms_since(t);

  out.segmentation = on_proxy;
  out.segmentation.face_label = std::move(discs.face_label);
  out.segmentation.submesh_count = discs.submesh_count;
  out.segmentation.bisections += discs.bisections;
  out.segmentation.proxy_faces = proxy.n_faces();
  return out;
}

}  // namespace dcquad
