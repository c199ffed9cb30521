#include "core/quad/blossom_quad.h"

#include <algorithm>
#include <cmath>

#include <lemon/list_graph.h>
#include <lemon/matching.h>

namespace dcquad {

double quad_quality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  constexpr double kHalfPi = 1.57079632679489661923;
  const Vec3 p[4] = {a, b, c, d};
  const Vec3 normal = (c - a).cross(d - b);
  if (normal.squaredNorm() == 0) return 0;
  double worst = 0;
  for (int k = 0; k < 4; ++k) {
    const Vec3 e_next = p[(k + 1) % 4] - p[k], e_prev = p[(k + 3) % 4] - p[k];
    const double ln = e_next.norm(), lp = e_prev.norm();
    if (ln == 0 || lp == 0) return 0;
    if (e_next.cross(e_prev).dot(normal) <= 0) return 0;  // reflex or flat corner
    const double angle = std::acos(std::clamp(e_next.dot(e_prev) / (ln * lp), -1.0, 1.0));
    worst = std::max(worst, std::abs(kHalfPi - angle));
  }
  return std::max(0.0, 1.0 - worst / kHalfPi);
}

BlossomQuadResult blossom_quad(const TriMesh& mesh, const BlossomQuadOptions& options) {
  lemon::ListGraph graph;
  std::vector<lemon::ListGraph::Node> node(mesh.n_faces());
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) node[f] = graph.addNode();
  lemon::ListGraph::EdgeMap<long long> weight(graph);
  std::vector<double> quality_of_edge;  // by LEMON edge id
  // Candidate pairs: every interior edge whose quad is convex.
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const auto h0 = mesh.halfedge_handle(e, 0), h1 = mesh.halfedge_handle(e, 1);
    const Vec3 a = to_eigen(mesh.point(mesh.to_vertex_handle(h1)));  // from(h0)
    const Vec3 b = to_eigen(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h1))));
    const Vec3 c = to_eigen(mesh.point(mesh.to_vertex_handle(h0)));
    const Vec3 d = to_eigen(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h0))));
    const double eta = quad_quality(a, b, c, d);
    if (eta <= 0 || eta < options.min_quality) continue;
    const auto ge = graph.addEdge(node[mesh.face_handle(h0).idx()], node[mesh.face_handle(h1).idx()]);
    weight[ge] = options.pair_weight + std::llround(options.quality_weight * eta);
    if (static_cast<std::size_t>(graph.id(ge)) >= quality_of_edge.size()) quality_of_edge.resize(graph.id(ge) + 1);
    quality_of_edge[graph.id(ge)] = eta;
  }
  lemon::MaxWeightedMatching<lemon::ListGraph, lemon::ListGraph::EdgeMap<long long>> matching(graph, weight);
  matching.run();

  // The matched pairs, as the mesh edges they remove.
  std::vector<char> removed(mesh.n_edges(), 0);
  std::vector<double> eta_of_edge(mesh.n_edges(), 0);
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const auto f0 = mesh.face_handle(mesh.halfedge_handle(e, 0)), f1 = mesh.face_handle(mesh.halfedge_handle(e, 1));
    const auto mate = matching.mate(node[f0.idx()]);
    if (mate == lemon::INVALID || graph.id(mate) != f1.idx()) continue;
    removed[e.idx()] = 1;
    const lemon::ListGraph::Edge matched = matching.matching(node[f0.idx()]);  // an arc: take its edge
    eta_of_edge[e.idx()] = quality_of_edge[graph.id(matched)];
  }
  // An interior vertex left with two polygons would become a valence-2 vertex between two flat
  // quads after refinement, and a boundary vertex on a straight stretch left with one polygon a
  // 180-degree quad corner: split back the worst pair at such a vertex until none is left.
  std::vector<int> required(mesh.n_vertices(), 3);
  for (auto v : mesh.vertices()) {
    if (!mesh.is_boundary(v)) continue;
    double angle = 0;  // the submesh's interior angle at v
    for (auto h : mesh.voh_range(v)) {
      if (mesh.is_boundary(h)) continue;
      const Vec3 p = to_eigen(mesh.point(v));
      const Vec3 a = to_eigen(mesh.point(mesh.to_vertex_handle(h))) - p;
      const Vec3 b = to_eigen(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)))) - p;
      angle += std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
    }
    required[v.idx()] = angle > options.min_corner_split_deg * 3.14159265358979323846 / 180.0 ? 2 : 1;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (auto v : mesh.vertices()) {
      int polygons = 0;
      OpenMesh::EdgeHandle worst;
      for (auto h : mesh.voh_range(v)) {
        if (!mesh.is_boundary(h)) ++polygons;  // one face per outgoing halfedge with a face
        const auto e = mesh.edge_handle(h);
        if (removed[e.idx()]) {
          --polygons;
          if (!worst.is_valid() || eta_of_edge[e.idx()] < eta_of_edge[worst.idx()]) worst = e;
        }
      }
      if (polygons >= required[v.idx()] || !worst.is_valid()) continue;
      removed[worst.idx()] = 0;
      changed = true;
    }
  }

  BlossomQuadResult result;
  std::vector<char> done(mesh.n_faces(), 0);
  double quality_sum = 0;
  for (auto f : mesh.faces()) {
    if (done[f.idx()]) continue;
    for (auto h : mesh.fh_range(f)) {
      if (!removed[mesh.edge_handle(h).idx()]) continue;
      // f = (u, w, x) with h: u -> w; the mate contributes y opposite to h. Quad (u, y, w, x).
      const auto u = mesh.from_vertex_handle(h), w = mesh.to_vertex_handle(h);
      const auto x = mesh.to_vertex_handle(mesh.next_halfedge_handle(h));
      const auto y = mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h)));
      result.polygons.push_back({static_cast<std::uint32_t>(u.idx()), static_cast<std::uint32_t>(y.idx()),
                                 static_cast<std::uint32_t>(w.idx()), static_cast<std::uint32_t>(x.idx())});
      quality_sum += eta_of_edge[mesh.edge_handle(h).idx()];
      done[f.idx()] = done[mesh.opposite_face_handle(h).idx()] = 1;
      ++result.quads;
      break;
    }
  }
  for (auto f : mesh.faces()) {
    if (done[f.idx()]) continue;
    std::vector<std::uint32_t> tri;
    for (auto v : mesh.fv_range(f)) tri.push_back(static_cast<std::uint32_t>(v.idx()));
    result.polygons.push_back(std::move(tri));
    ++result.triangles;
  }
  result.mean_quad_quality = result.quads ? quality_sum / static_cast<double>(result.quads) : 0;
  return result;
}

}  // namespace dcquad
