#include "core/mesh/partition.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint32_t kNone = ~0u;

class PartitionBuilder {
 public:
  PartitionBuilder(const TriMesh& mesh, std::vector<int> labels, const PartitionOptions& options)
      : mesh_(mesh), options_(options) {
    result_.face_label = std::move(labels);
  }

  Partition run() {
    if (result_.face_label.size() != mesh_.n_faces())
      throw Error(ErrorKind::kInternal, "partition: one label per face expected");
    int n = 0;
    for (int l : result_.face_label) n = std::max(n, l + 1);
    result_.submeshes.resize(n);
    classify_edges();
    find_nodes();
    trace_curves();
    describe_submeshes();
    return std::move(result_);
  }

 private:
  int label_of(OpenMesh::HalfedgeHandle h) const {
    const auto f = mesh_.face_handle(h);
    return f.is_valid() ? result_.face_label[f.idx()] : kOpenBoundary;
  }

  void classify_edges() {
    const double cos_threshold = std::cos(options_.feature_angle_deg * kPi / 180.0);
    is_curve_.assign(mesh_.n_edges(), 0);
    is_sharp_.assign(mesh_.n_edges(), 0);
    std::vector<OpenMesh::Vec3d> normal(mesh_.n_faces());
    for (auto f : mesh_.faces()) normal[f.idx()] = mesh_.calc_face_normal(f);
    for (auto e : mesh_.edges()) {
      const auto h0 = mesh_.halfedge_handle(e, 0), h1 = mesh_.halfedge_handle(e, 1);
      if (mesh_.is_boundary(e)) {
        is_curve_[e.idx()] = is_sharp_[e.idx()] = 1;
        continue;
      }
      is_curve_[e.idx()] = label_of(h0) != label_of(h1);
      is_sharp_[e.idx()] = OpenMesh::dot(normal[mesh_.face_handle(h0).idx()], normal[mesh_.face_handle(h1).idx()]) <
                           cos_threshold;
    }
  }

  std::pair<int, int> pair_key(OpenMesh::EdgeHandle e) const {
    const int a = label_of(mesh_.halfedge_handle(e, 0)), b = label_of(mesh_.halfedge_handle(e, 1));
    return std::minmax(a, b);
  }

  void find_nodes() {
    const double cos_corner = std::cos(options_.corner_angle_deg * kPi / 180.0);
    is_node_.assign(mesh_.n_vertices(), 0);
    for (auto v : mesh_.vertices()) {
      std::vector<OpenMesh::HalfedgeHandle> out;
      for (auto h : mesh_.voh_range(v))
        if (is_curve_[mesh_.edge_handle(h).idx()]) out.push_back(h);
      if (out.empty()) continue;
      if (out.size() != 2) {
        is_node_[v.idx()] = 1;
        continue;
      }
      const auto e0 = mesh_.edge_handle(out[0]), e1 = mesh_.edge_handle(out[1]);
      if (pair_key(e0) != pair_key(e1)) {
        is_node_[v.idx()] = 1;
        continue;
      }
      if (is_sharp_[e0.idx()] && is_sharp_[e1.idx()]) {
        const auto p = mesh_.point(v);
        auto d0 = p - mesh_.point(mesh_.to_vertex_handle(out[0]));  // incoming direction
        auto d1 = mesh_.point(mesh_.to_vertex_handle(out[1])) - p;  // outgoing direction
        const double l0 = d0.norm(), l1 = d1.norm();
        if (l0 > 0 && l1 > 0 && OpenMesh::dot(d0, d1) / (l0 * l1) < cos_corner) is_node_[v.idx()] = 1;
      }
    }
  }

  // The curve halfedge out of `v` other than the reverse of `in`.
  OpenMesh::HalfedgeHandle continue_from(OpenMesh::VertexHandle v, OpenMesh::HalfedgeHandle in) const {
    const auto e_in = mesh_.edge_handle(in);
    for (auto h : mesh_.voh_range(v)) {
      const auto e = mesh_.edge_handle(h);
      if (e != e_in && is_curve_[e.idx()]) return OpenMesh::HalfedgeHandle(h);
    }
    return OpenMesh::HalfedgeHandle();
  }

  void walk(OpenMesh::HalfedgeHandle h, bool closed) {
    Curve curve;
    const auto first = mesh_.from_vertex_handle(h);
    curve.vertices.push_back(first.idx());
    curve.closed = closed;
    curve.feature = true;
    curve.submeshes = {label_of(h), label_of(mesh_.opposite_halfedge_handle(h))};
    const std::uint32_t id = static_cast<std::uint32_t>(result_.curves.size());
    while (true) {
      const auto e = mesh_.edge_handle(h);
      if (curve_of_edge_[e.idx()] != kNone)
        throw Error(ErrorKind::kInternal, "partition: curve edge visited twice");
      curve_of_edge_[e.idx()] = id;
      curve.feature = curve.feature && is_sharp_[e.idx()];
      curve.length += mesh_.calc_edge_length(e);
      const auto w = mesh_.to_vertex_handle(h);
      curve.vertices.push_back(w.idx());
      if (is_node_[w.idx()]) break;
      h = continue_from(w, h);
      if (!h.is_valid()) throw Error(ErrorKind::kInternal, "partition: curve chain broken");
    }
    // Orient open-boundary curves with their submesh on the left.
    if (curve.submeshes[0] == kOpenBoundary) {
      std::reverse(curve.vertices.begin(), curve.vertices.end());
      std::swap(curve.submeshes[0], curve.submeshes[1]);
    }
    result_.curves.push_back(std::move(curve));
  }

  void trace_curves() {
    curve_of_edge_.assign(mesh_.n_edges(), kNone);
    for (auto v : mesh_.vertices()) {
      if (!is_node_[v.idx()]) continue;
      for (auto h : mesh_.voh_range(v))
        if (is_curve_[mesh_.edge_handle(h).idx()] && curve_of_edge_[mesh_.edge_handle(h).idx()] == kNone)
          walk(h, false);
    }
    // Closed chains without a node: start at the lowest vertex, walking so that the lower-labelled
    // submesh is on the left.
    for (auto e : mesh_.edges()) {
      if (!is_curve_[e.idx()] || curve_of_edge_[e.idx()] != kNone) continue;
      // Find the lowest vertex of this chain.
      const OpenMesh::HalfedgeHandle h = mesh_.halfedge_handle(e, 0);
      OpenMesh::VertexHandle lowest = mesh_.from_vertex_handle(h);
      for (OpenMesh::HalfedgeHandle cur = h;;) {
        const OpenMesh::VertexHandle w = mesh_.to_vertex_handle(cur);
        if (w.idx() < lowest.idx()) lowest = w;
        cur = continue_from(w, cur);
        if (!cur.is_valid()) throw Error(ErrorKind::kInternal, "partition: closed chain broken");
        if (cur == h) break;
      }
      is_node_[lowest.idx()] = 1;
      OpenMesh::HalfedgeHandle start;
      for (auto out : mesh_.voh_range(lowest)) {
        if (!is_curve_[mesh_.edge_handle(out).idx()]) continue;
        const int left = label_of(out), right = label_of(mesh_.opposite_halfedge_handle(out));
        if (left != kOpenBoundary && (right == kOpenBoundary || left < right)) {
          start = out;
          break;
        }
      }
      if (!start.is_valid()) throw Error(ErrorKind::kInternal, "partition: closed chain has no start");
      walk(start, true);
    }
  }

  void describe_submeshes() {
    auto& subs = result_.submeshes;
    for (auto f : mesh_.faces()) {
      auto& s = subs[result_.face_label[f.idx()]];
      s.faces.push_back(f.idx());
      s.area += mesh_.calc_face_area(f);
    }
    // Euler characteristic per submesh.
    std::vector<int> stamp(mesh_.n_vertices(), -1);
    for (std::size_t s = 0; s < subs.size(); ++s) {
      long v = 0, e = 0;
      for (auto fi : subs[s].faces) {
        for (auto h : mesh_.fh_range(mesh_.face_handle(fi))) {
          const auto vh = mesh_.to_vertex_handle(h);
          if (stamp[vh.idx()] != static_cast<int>(s)) {
            stamp[vh.idx()] = static_cast<int>(s);
            ++v;
          }
          const auto opp = mesh_.opposite_halfedge_handle(h);
          if (label_of(opp) != static_cast<int>(s) || h.idx() < opp.idx()) ++e;
        }
      }
      subs[s].euler_characteristic = static_cast<int>(v - e + static_cast<long>(subs[s].faces.size()));
    }
    // Loops: chain the curve uses of each submesh by their end vertices.
    std::vector<std::vector<CurveUse>> uses(subs.size());
    for (std::uint32_t c = 0; c < result_.curves.size(); ++c) {
      const auto& curve = result_.curves[c];
      if (curve.submeshes[0] != kOpenBoundary) uses[curve.submeshes[0]].push_back({c, false});
      if (curve.submeshes[1] != kOpenBoundary) uses[curve.submeshes[1]].push_back({c, true});
    }
    for (std::size_t s = 0; s < subs.size(); ++s) {
      const auto& u = uses[s];
      std::vector<char> used(u.size(), 0);
      auto start_of = [&](const CurveUse& cu) {
        const auto& vs = result_.curves[cu.curve].vertices;
        return cu.reversed ? vs.back() : vs.front();
      };
      auto end_of = [&](const CurveUse& cu) {
        const auto& vs = result_.curves[cu.curve].vertices;
        return cu.reversed ? vs.front() : vs.back();
      };
      for (std::size_t i = 0; i < u.size(); ++i) {
        if (used[i]) continue;
        std::vector<CurveUse> loop{u[i]};
        used[i] = 1;
        const std::uint32_t loop_start = start_of(u[i]);
        std::uint32_t at = end_of(u[i]);
        while (at != loop_start) {
          std::size_t next = u.size();
          for (std::size_t j = 0; j < u.size(); ++j)
            if (!used[j] && start_of(u[j]) == at) {
              next = j;
              break;
            }
          if (next == u.size())
            throw Error(ErrorKind::kInternal,
                        "partition: boundary of submesh " + std::to_string(s) + " is not a closed loop");
          used[next] = 1;
          loop.push_back(u[next]);
          at = end_of(u[next]);
        }
        subs[s].loops.push_back(std::move(loop));
      }
    }
  }

  const TriMesh& mesh_;
  PartitionOptions options_;
  Partition result_;
  std::vector<char> is_curve_, is_sharp_, is_node_;
  std::vector<std::uint32_t> curve_of_edge_;
};

}  // namespace

double dihedral_angle_deg(const TriMesh& mesh, OpenMesh::EdgeHandle edge) {
  if (mesh.is_boundary(edge)) return 0;
  const auto n0 = mesh.calc_face_normal(mesh.face_handle(mesh.halfedge_handle(edge, 0)));
  const auto n1 = mesh.calc_face_normal(mesh.face_handle(mesh.halfedge_handle(edge, 1)));
  return std::acos(std::clamp(OpenMesh::dot(n0, n1), -1.0, 1.0)) * 180.0 / kPi;
}

Partition build_partition(const TriMesh& mesh, std::vector<int> face_label, const PartitionOptions& options) {
  return PartitionBuilder(mesh, std::move(face_label), options).run();
}

}  // namespace dcquad
