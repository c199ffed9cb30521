#include "segmentation/proxy.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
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

std::uint64_t cell_key(const OpenMesh::Vec3d& p, const OpenMesh::Vec3d& lo, double cell) {
  const auto d = (p - lo) / cell;
  return (static_cast<std::uint64_t>(d[0]) << 42) | (static_cast<std::uint64_t>(d[1]) << 21) |
         static_cast<std::uint64_t>(d[2]);
}

// The grid cell side for kClusterThenQuadricRounds, or std::nullopt when clustering does not
// apply (the input has fewer than 2 x kClusterFactor x target_faces faces, or is too elongated for
// 21-bit cell indices). A surface binned with cells of side h has about 1.5 area / h^2 occupied
// cells (the mean over orientations), and a triangle mesh twice as many faces as vertices.
constexpr double kClusterFactor = 8;

std::optional<double> cluster_cell(const TriMesh& mesh, std::size_t target_faces, OpenMesh::Vec3d* lo) {
  const double wanted = kClusterFactor * static_cast<double>(target_faces);
  if (static_cast<double>(mesh.n_faces()) < 2 * wanted) return std::nullopt;
  double area = 0;
  for (auto f : mesh.faces()) area += mesh.calc_face_area(f);
  if (!(area > 0)) return std::nullopt;
  const double cell = std::sqrt(3 * area / wanted);
  OpenMesh::Vec3d hi(-std::numeric_limits<double>::infinity());
  *lo = OpenMesh::Vec3d(std::numeric_limits<double>::infinity());
  for (auto v : mesh.vertices()) {
    lo->minimize(mesh.point(v));
    hi.maximize(mesh.point(v));
  }
  if (!((hi - *lo).max() / cell < static_cast<double>((1 << 21) - 1))) return std::nullopt;
  return cell;
}

// Boundary edges: a plane through the edge, perpendicular to its face, keeps the outline.
void add_boundary_quadrics(const TriMesh& mesh, std::vector<Quadric>& quadric) {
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
}

// Plane quadrics of every vertex: the area-weighted planes of its faces, plus the boundary planes.
std::vector<Quadric> vertex_quadrics(const TriMesh& mesh) {
  std::vector<Quadric> quadric(mesh.n_vertices());
  for (auto f : mesh.faces()) {
    auto n = mesh.calc_face_normal(f);
    const double area = mesh.calc_face_area(f);
    const double d = -OpenMesh::dot(n, mesh.point(*mesh.cfv_begin(f)));
    for (auto v : mesh.fv_range(f)) quadric[v.idx()].add_plane(n, d, area);
  }
  add_boundary_quadrics(mesh, quadric);
  return quadric;
}

// Quadric-error halfedge collapses in rounds (see the header); marks elements deleted. `quadric`
// holds one quadric per vertex (vertex_quadrics, or those a clustering accumulated).
void decimate_in_rounds(TriMesh& mesh, std::size_t target_faces, std::vector<Quadric> quadric) {
  std::size_t faces = mesh.n_faces();
  // Faces removed by collapsing h: the ones on either side of the edge.
  auto removed_by = [&](OpenMesh::HalfedgeHandle h) -> std::size_t {
    return (mesh.is_boundary(h) ? 0 : 1) + (mesh.is_boundary(mesh.opposite_halfedge_handle(h)) ? 0 : 1);
  };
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
      quadric[to.idx()].add(quadric[from.idx()]);
      faces -= removed_by(h);
      mesh.collapse(h);
      touched[to.idx()] = 1;
      ++collapsed;
    }
    if (collapsed == 0) break;
  }
}

// Vertex clustering by legal edge collapses, on plain arrays (no half-edge structure: ~10x
// cheaper per collapse than OpenMesh's). Every edge whose endpoints lie in the same grid cell is
// collapsed, faces visited in index order, into the endpoint of lower summed quadric error, when
// (a) the link condition holds (the endpoints' common neighbours are exactly the edge's opposite
// vertices), (b) a boundary vertex is only removed along a boundary edge, and (c) no surviving
// face turns by more than 60° or becomes a sliver. Passes repeat while they make progress.
// Returns the compacted mesh (vertices and faces in input order) and its vertices' quadrics.
struct ClusteredMesh {
  IndexedMesh mesh;
  std::vector<Quadric> quadric;
};

class CellCollapser {
 public:
  CellCollapser(const TriMesh& mesh, double cell, const OpenMesh::Vec3d& lo)
      : pos_(mesh.n_vertices()), key_(mesh.n_vertices()), boundary_(mesh.n_vertices()), vf_(mesh.n_vertices()),
        stamp_(mesh.n_vertices(), 0), quadric_(mesh.n_vertices()) {
    for (auto v : mesh.vertices()) {
      pos_[v.idx()] = mesh.point(v);
      key_[v.idx()] = cell_key(mesh.point(v), lo, cell);
      boundary_[v.idx()] = mesh.is_boundary(v);
    }
    tri_.reserve(mesh.n_faces());
    std::vector<std::uint32_t> degree(mesh.n_vertices(), 0);
    for (auto f : mesh.faces()) {
      std::array<std::uint32_t, 3> t;
      int i = 0;
      for (auto v : mesh.fv_range(f)) t[i++] = static_cast<std::uint32_t>(v.idx());
      for (auto v : t) ++degree[v];
      tri_.push_back(t);
    }
    for (std::size_t v = 0; v < degree.size(); ++v) vf_[v].reserve(degree[v]);
    // The quadrics of vertex_quadrics, from the arrays (same planes and weights).
    for (std::size_t f = 0; f < tri_.size(); ++f) {
      const auto& t = tri_[f];
      for (auto v : t) vf_[v].push_back(static_cast<std::uint32_t>(f));
      const auto n2 = OpenMesh::cross(pos_[t[1]] - pos_[t[0]], pos_[t[2]] - pos_[t[0]]);
      const double len = n2.norm();
      if (!(len > 0)) continue;
      const auto n = n2 / len;
      const double d = -OpenMesh::dot(n, pos_[t[0]]);
      for (auto v : t) quadric_[v].add_plane(n, d, 0.5 * len);
    }
    add_boundary_quadrics(mesh, quadric_);
    alive_.assign(tri_.size(), 1);
    faces_ = tri_.size();
  }

  void run(std::size_t min_faces) {
    for (int pass = 0; pass < 8 && faces_ > min_faces; ++pass) {
      std::size_t collapsed = 0;
      for (std::size_t f = 0; f < tri_.size() && faces_ > min_faces; ++f) {
        for (int k = 0; k < 3 && alive_[f]; ++k) {
          const std::uint32_t a = tri_[f][k], b = tri_[f][(k + 1) % 3];
          if (key_[a] == key_[b] && try_collapse(a, b)) ++collapsed;
        }
      }
      if (collapsed == 0) break;
    }
  }

  ClusteredMesh result() const {
    ClusteredMesh out;
    std::vector<std::uint32_t> index(pos_.size(), kNone);
    std::vector<std::uint32_t> order;
    for (std::size_t f = 0; f < tri_.size(); ++f)
      if (alive_[f])
        for (auto v : tri_[f]) index[v] = 0;
    for (std::size_t v = 0; v < pos_.size(); ++v)
      if (index[v] == 0) {
        index[v] = static_cast<std::uint32_t>(out.mesh.points.size());
        out.mesh.points.push_back(to_eigen(pos_[v]));
        out.quadric.push_back(quadric_[v]);
      }
    for (std::size_t f = 0; f < tri_.size(); ++f)
      if (alive_[f]) out.mesh.add_face({index[tri_[f][0]], index[tri_[f][1]], index[tri_[f][2]]});
    return out;
  }

 private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  static bool has(const std::array<std::uint32_t, 3>& t, std::uint32_t v) { return t[0] == v || t[1] == v || t[2] == v; }

  // Drops dead faces from v's list.
  void prune(std::uint32_t v) {
    auto& list = vf_[v];
    list.erase(std::remove_if(list.begin(), list.end(), [&](std::uint32_t f) { return !alive_[f]; }), list.end());
  }

  // Collapses the edge {a, b} in one of its directions if that is legal (see above).
  bool try_collapse(std::uint32_t a, std::uint32_t b) {
    prune(a);
    prune(b);
    // Faces on the edge and their opposite vertices.
    std::array<std::uint32_t, 2> opposite{kNone, kNone};
    int shared = 0;
    for (auto f : vf_[a]) {
      if (!has(tri_[f], b)) continue;
      if (shared == 2) return false;  // a non-manifold edge: leave it
      for (auto v : tri_[f])
        if (v != a && v != b) opposite[shared] = v;
      ++shared;
    }
    if (shared == 0) return false;
    const bool boundary_edge = shared == 1;
    if (boundary_[a] && boundary_[b] && !boundary_edge) return false;
    // Link condition: the common neighbours of a and b are exactly the opposite vertices.
    ++tick_;
    for (auto f : vf_[a])
      for (auto v : tri_[f]) stamp_[v] = tick_;
    const unsigned marked = tick_;
    ++tick_;
    int common = 0;
    for (auto f : vf_[b])
      for (auto v : tri_[f]) {
        if (v == a || v == b || stamp_[v] != marked) continue;
        stamp_[v] = tick_;  // counted once
        if (v != opposite[0] && v != opposite[1]) return false;
        ++common;
      }
    if (common != shared) return false;
    // Direction: a boundary vertex survives; otherwise the endpoint of lower error.
    Quadric q = quadric_[a];
    q.add(quadric_[b]);
    std::uint32_t from = a, to = b;
    if (boundary_[a] != boundary_[b]) {
      if (boundary_[a]) std::swap(from, to);
      if (!keeps_normals(from, to)) return false;
    } else {
      if (q.error(pos_[a]) < q.error(pos_[b])) std::swap(from, to);  // keep a (ties keep b)
      if (!keeps_normals(from, to)) {
        std::swap(from, to);
        if (!keeps_normals(from, to)) return false;
      }
    }
    for (auto f : vf_[from]) {
      if (has(tri_[f], to)) {
        alive_[f] = 0;
        --faces_;
        continue;
      }
      for (auto& v : tri_[f])
        if (v == from) v = to;
      vf_[to].push_back(f);
    }
    std::vector<std::uint32_t>().swap(vf_[from]);
    quadric_[to] = q;
    return true;
  }

  // collapse_keeps_normals on the arrays: the faces of `from` that survive stay well shaped and
  // turn by less than 60° when `from` moves onto `to`.
  bool keeps_normals(std::uint32_t from, std::uint32_t to) const {
    for (auto f : vf_[from]) {
      const auto& t = tri_[f];
      if (has(t, to)) continue;
      std::array<OpenMesh::Vec3d, 3> p, q;
      for (int i = 0; i < 3; ++i) {
        p[i] = pos_[t[i]];
        q[i] = t[i] == from ? pos_[to] : p[i];
      }
      const auto n_old = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
      const auto n_new = OpenMesh::cross(q[1] - q[0], q[2] - q[0]);
      const double len = n_new.norm(), old_len = n_old.norm();
      if (!(len > 0) || !(old_len > 0) || OpenMesh::dot(n_new, n_old) < 0.5 * len * old_len) return false;
      const double edges = (q[1] - q[0]).sqrnorm() + (q[2] - q[1]).sqrnorm() + (q[0] - q[2]).sqrnorm();
      if (!(2 * std::sqrt(3.0) * len >= 0.15 * edges)) return false;
    }
    return true;
  }

  std::vector<OpenMesh::Vec3d> pos_;
  std::vector<std::uint64_t> key_;
  std::vector<char> boundary_;
  std::vector<std::vector<std::uint32_t>> vf_;  // faces of each vertex (dead ones pruned lazily)
  std::vector<unsigned> stamp_;
  unsigned tick_ = 0;
  std::vector<Quadric> quadric_;
  std::vector<std::array<std::uint32_t, 3>> tri_;
  std::vector<char> alive_;
  std::size_t faces_ = 0;
};

}  // namespace

TriMesh decimate_copy(const TriMesh& mesh, std::size_t target_faces, ProxyDecimator decimator) {
  if (target_faces < 100) throw Error(ErrorKind::kInvalidInput, "decimate_copy: target_faces must be >= 100");
  if (mesh.n_faces() <= target_faces) return TriMesh(mesh);
  if (decimator == ProxyDecimator::kClusterThenQuadricRounds) {
    OpenMesh::Vec3d lo(0, 0, 0);
    if (const std::optional<double> cell = cluster_cell(mesh, target_faces, &lo)) {
      ClusteredMesh clustered;
      {
        CellCollapser collapser(mesh, *cell, lo);
        collapser.run(target_faces);
        clustered = collapser.result();
      }
      try {
        TriMesh proxy = to_trimesh(clustered.mesh);
        decimate_in_rounds(proxy, target_faces, std::move(clustered.quadric));
        proxy.garbage_collection();
        return proxy;
      } catch (const Error&) {
        // OpenMesh refused a face of the clustered mesh (cannot happen for a manifold input, the
        // collapses being legal): decimate the input itself.
      }
    }
  }
  TriMesh proxy(mesh);
  if (decimator != ProxyDecimator::kOpenMeshDecimater) {
    decimate_in_rounds(proxy, target_faces, vertex_quadrics(proxy));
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
  caps.keep_cylinders = options.keep_cylinders;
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
