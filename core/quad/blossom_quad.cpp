#include "core/quad/blossom_quad.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <unordered_map>

#include <lemon/list_graph.h>
#include <lemon/matching.h>

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Rounds of matching again without the pairs that starved a vertex (pair_triangles()).
constexpr int kRematchRounds = 8;
// The flip search's budget, in faces matched (sum over its trial matchings, per mesh), and at
// most kFlipSearchTrials trial matchings (small meshes would otherwise spend thousands).
constexpr std::size_t kFlipSearchWork = 200000;
constexpr std::size_t kFlipSearchTrials = 200;
constexpr double kMinFlipAngle = 10 * kPi / 180;
// A kept flip search step makes no quad below this (or below the worst quad before it). 0.25
// rather than 0.5: on the CAD meshes the stricter guard kept a third more triangles (issue 7).
constexpr double kFlipQuadQuality = 0.25;

using VH = OpenMesh::VertexHandle;
using EH = OpenMesh::EdgeHandle;
using HH = OpenMesh::HalfedgeHandle;

Vec3 point(const TriMesh& mesh, VH v) { return to_eigen(mesh.point(v)); }

// The smallest corner angle of triangle (a, b, c), in radians.
double min_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 p[3] = {a, b, c};
  double best = kPi;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = p[(k + 1) % 3] - p[k], w = p[(k + 2) % 3] - p[k];
    best = std::min(best, std::atan2(u.cross(w).norm(), u.dot(w)));
  }
  return best;
}

// A flip of interior edge e takes one triangle from each of its ends: refused when that leaves an
// end with fewer triangles than it needs (`required`: 1 or 2 at a boundary vertex, by its angle;
// 3 inside), since no pairing could then give it the polygons it needs (a boundary vertex on a
// straight stretch left with one triangle becomes a 180-degree quad corner after refinement).
bool flip_keeps_polygons(const TriMesh& mesh, EH e, const std::vector<int>& required) {
  for (int k = 0; k < 2; ++k) {
    const VH v = mesh.to_vertex_handle(mesh.halfedge_handle(e, k));
    const int faces = static_cast<int>(mesh.valence(v)) - (mesh.is_boundary(v) ? 1 : 0);
    if (faces - 1 < (mesh.is_boundary(v) ? required[v.idx()] : 3)) return false;
  }
  return true;
}

// Edge flips before matching (the coarse triangulation is kept otherwise). An interior vertex
// of degree 3 makes every pair of its triangles reflex there, so the three triangles can only
// pair outwards, and a triangle whose other two vertices are on the boundary is then left alone:
// the edge opposite the vertex in one of its triangles is flipped (the best-shaped convex flip),
// which gives it degree 4. Returns the number of flips.
std::size_t flip_degree3_vertices(TriMesh& mesh, const std::vector<int>& required) {
  std::size_t flips = 0;
  for (int round = 0; round < 4; ++round) {
    std::size_t this_round = 0;
    for (auto c : mesh.vertices()) {
      if (mesh.is_boundary(c) || mesh.valence(c) != 3) continue;
      EH best;
      double best_angle = kMinFlipAngle;
      for (auto h : mesh.voh_range(c)) {
        // Triangle (c, p, q) with h: c -> p; its edge (p, q) is flipped to (c, s).
        const HH pq = mesh.next_halfedge_handle(h);
        const EH e = mesh.edge_handle(pq);
        if (mesh.is_boundary(e) || !mesh.is_flip_ok(e) || !flip_keeps_polygons(mesh, e, required)) continue;
        const VH p = mesh.to_vertex_handle(h), q = mesh.to_vertex_handle(pq);
        const VH s = mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(pq)));
        const Vec3 pc = point(mesh, c), pp = point(mesh, p), pqv = point(mesh, q), ps = point(mesh, s);
        const Vec3 n_old = (pp - pc).cross(pqv - pc) + (pqv - ps).cross(pp - ps);
        // New triangles (c, p, s) and (c, s, q), oriented as the old pair.
        if ((pp - pc).cross(ps - pc).dot(n_old) <= 0 || (ps - pc).cross(pqv - pc).dot(n_old) <= 0) continue;
        const double worst = std::min(min_angle(pc, pp, ps), min_angle(pc, ps, pqv));
        if (worst > best_angle) {
          best_angle = worst;
          best = e;
        }
      }
      if (!best.is_valid()) continue;
      mesh.flip(best);
      ++this_round;
    }
    flips += this_round;
    if (this_round == 0) break;
  }
  return flips;
}

// The quad of the two triangles beside interior halfedge h (f = (u, w, x) with h: u -> w; the
// mate contributes y opposite to h): (u, y, w, x).
std::array<VH, 4> quad_of(const TriMesh& mesh, HH h) {
  return {mesh.from_vertex_handle(h),
          mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h))),
          mesh.to_vertex_handle(h), mesh.to_vertex_handle(mesh.next_halfedge_handle(h))};
}

}  // namespace

double quad_quality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  constexpr double kHalfPi = kPi / 2;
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


namespace {

// Per vertex, the polygons it needs after recombination: an interior vertex left with two
// polygons would become a valence-2 vertex between two flat quads after refinement, and a
// boundary vertex wider than min_corner_split_deg left with one polygon a flat quad corner.
// The boundary angle is the sum of the corners there, whatever the triangulation.
std::vector<int> required_polygons(const TriMesh& mesh, const BlossomQuadOptions& options) {
  std::vector<int> required(mesh.n_vertices(), 3);
  for (auto v : mesh.vertices()) {
    if (!mesh.is_boundary(v)) continue;
    double angle = 0;  // the submesh's interior angle at v
    for (auto h : mesh.voh_range(v)) {
      if (mesh.is_boundary(h)) continue;
      const Vec3 p = point(mesh, v);
      const Vec3 a = point(mesh, mesh.to_vertex_handle(h)) - p;
      const Vec3 b = point(mesh, mesh.to_vertex_handle(mesh.next_halfedge_handle(h))) - p;
      angle += std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
    }
    required[v.idx()] = angle > options.min_corner_split_deg * kPi / 180.0 ? 2 : 1;
  }
  return required;
}

// One recombination of a fixed triangulation.
struct Pairing {
  std::vector<char> removed;       // per mesh edge: the diagonal of a quad
  std::vector<double> eta;         // per mesh edge: quality of its quad (candidates)
  std::size_t triangles = 0;       // left unpaired
  double quality = 0;              // sum of the quads' eta
  std::size_t forbidden_pairs = 0;
  std::size_t split_back = 0;
};

Pairing pair_triangles(const TriMesh& mesh, const std::vector<int>& required, const BlossomQuadOptions& options) {
  Pairing out;
  // Candidate pairs: every interior edge whose quad is convex, of quality at least min_quality,
  // and that does not leave a boundary vertex of two triangles below its requirement.
  out.eta.assign(mesh.n_edges(), 0);
  std::vector<char> candidate(mesh.n_edges(), 0);
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const auto q = quad_of(mesh, mesh.halfedge_handle(e, 0));
    const double eta = quad_quality(point(mesh, q[0]), point(mesh, q[1]), point(mesh, q[2]), point(mesh, q[3]));
    if (eta <= 0 || eta < options.min_quality) continue;
    bool starves = false;
    for (const VH end : {q[0], q[2]})  // the ends of the removed edge
      if (mesh.is_boundary(end) && mesh.valence(end) == 3 && required[end.idx()] >= 2) starves = true;
    if (starves) continue;
    out.eta[e.idx()] = eta;
    candidate[e.idx()] = 1;
  }
  // Maximum-weight matching over the candidates (LEMON, exact).
  out.removed.assign(mesh.n_edges(), 0);
  auto match = [&] {
    lemon::ListGraph graph;
    std::vector<lemon::ListGraph::Node> node(mesh.n_faces());
    for (std::size_t f = 0; f < mesh.n_faces(); ++f) node[f] = graph.addNode();
    lemon::ListGraph::EdgeMap<long long> weight(graph);
    // kPairsFirst: a pair outweighs the quality of all the quads a matching can have.
    const long long per_pair = options.priority == PairingPriority::kPairsFirst
                                   ? static_cast<long long>(std::max(options.quality_weight, 1)) *
                                         static_cast<long long>(mesh.n_faces() / 2 + 1)
                                   : static_cast<long long>(options.pair_weight);
    std::vector<int> edge_of;  // mesh edge by LEMON edge id
    for (auto e : mesh.edges()) {
      if (!candidate[e.idx()]) continue;
      const auto f0 = mesh.face_handle(mesh.halfedge_handle(e, 0)), f1 = mesh.face_handle(mesh.halfedge_handle(e, 1));
      const auto ge = graph.addEdge(node[f0.idx()], node[f1.idx()]);
      weight[ge] = per_pair + std::llround(options.quality_weight * out.eta[e.idx()]);
      if (static_cast<std::size_t>(graph.id(ge)) >= edge_of.size()) edge_of.resize(graph.id(ge) + 1);
      edge_of[graph.id(ge)] = e.idx();
    }
    lemon::MaxWeightedMatching<lemon::ListGraph, lemon::ListGraph::EdgeMap<long long>> matching(graph, weight);
    matching.run();
    std::fill(out.removed.begin(), out.removed.end(), 0);
    for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
      const lemon::ListGraph::Edge matched = matching.matching(node[f]);
      if (matched != lemon::INVALID) out.removed[edge_of[graph.id(matched)]] = 1;
    }
  };
  // Per vertex left with fewer polygons than it needs, its worst removed edge (vertex order).
  auto starved = [&] {
    std::vector<EH> bad;
    for (auto v : mesh.vertices()) {
      int polygons = 0;
      EH worst;
      for (auto h : mesh.voh_range(v)) {
        if (!mesh.is_boundary(h)) ++polygons;  // one face per outgoing halfedge with a face
        const auto e = mesh.edge_handle(h);
        if (out.removed[e.idx()]) {
          --polygons;
          if (!worst.is_valid() || out.eta[e.idx()] < out.eta[worst.idx()]) worst = e;
        }
      }
      if (polygons < required[v.idx()] && worst.is_valid()) bad.push_back(worst);
    }
    return bad;
  };
  // Such pairs stop being candidates and the matching runs again, for a bounded number of
  // rounds; what is left then is split back, one pair at a time (one may satisfy the next vertex).
  for (int round = 0;; ++round) {
    match();
    const std::vector<EH> bad = starved();
    if (bad.empty() || round >= kRematchRounds) break;
    for (const EH e : bad) candidate[e.idx()] = 0;
    out.forbidden_pairs += bad.size();
  }
  for (std::vector<EH> bad = starved(); !bad.empty(); bad = starved()) {
    out.removed[bad.front().idx()] = 0;
    ++out.split_back;
  }
  std::size_t pairs = 0;
  for (auto e : mesh.edges())
    if (out.removed[e.idx()]) {
      ++pairs;
      out.quality += out.eta[e.idx()];
    }
  out.triangles = mesh.n_faces() - 2 * pairs;
  return out;
}

// The lowest quality eta of a pairing's quads (1 with none).
double worst_quad(const TriMesh& mesh, const Pairing& pairing) {
  double worst = 1;
  for (auto e : mesh.edges())
    if (pairing.removed[e.idx()]) worst = std::min(worst, pairing.eta[e.idx()]);
  return worst;
}

// Is flipping interior edge e acceptable: neither end starved (flip_keeps_polygons), both new
// triangles oriented as the old pair, none
// sharper than kMinFlipAngle?
bool good_flip(const TriMesh& mesh, EH e, const std::vector<int>& required) {
  if (mesh.is_boundary(e) || !mesh.is_flip_ok(e) || !flip_keeps_polygons(mesh, e, required)) return false;
  const auto q = quad_of(mesh, mesh.halfedge_handle(e, 0));  // (u, y, w, x), diagonal u-w
  const Vec3 a = point(mesh, q[0]), b = point(mesh, q[1]), c = point(mesh, q[2]), d = point(mesh, q[3]);
  const Vec3 n_old = (b - a).cross(c - a) + (c - a).cross(d - a);
  // New diagonal y-x: triangles (y, w, x) and (x, u, y).
  if ((c - b).cross(d - b).dot(n_old) <= 0 || (a - d).cross(b - d).dot(n_old) <= 0) return false;
  return std::min(min_angle(b, c, d), min_angle(d, a, b)) > kMinFlipAngle;
}

// Local re-triangulation where the matching leaves triangles: the interior edges of the unpaired
// triangles and of their neighbours are flipped, one and then two at a time, and the flips are
// kept when the recombination of the flipped mesh leaves fewer triangles (the count only: the
// matching's weights still choose the quads). Bounded by kFlipSearchWork faces matched per mesh
// and kFlipSearchTrials trial matchings.
// Returns the flips kept.
std::size_t flip_search(TriMesh& mesh, const std::vector<int>& required, const BlossomQuadOptions& options,
                        Pairing& best) {
  std::size_t kept = 0;
  const std::size_t cost = std::max<std::size_t>(mesh.n_faces(), 1);
  std::size_t budget = std::min(kFlipSearchWork, kFlipSearchTrials * cost);
  const std::size_t parity = mesh.n_faces() % 2;  // an odd count keeps one triangle
  for (bool improved = true; improved && best.triangles > parity && budget >= cost;) {
    improved = false;
    // The candidate edges, in edge order: around the unpaired triangles, two rings deep.
    std::vector<char> paired(mesh.n_faces(), 0);
    for (auto e : mesh.edges())
      if (best.removed[e.idx()])
        for (int k = 0; k < 2; ++k) paired[mesh.face_handle(mesh.halfedge_handle(e, k)).idx()] = 1;
    std::vector<char> near(mesh.n_faces(), 0);
    for (auto f : mesh.faces()) {
      if (paired[f.idx()]) continue;
      near[f.idx()] = 1;
      for (auto g : mesh.ff_range(f)) near[g.idx()] = 1;
    }
    std::vector<EH> edges;
    for (auto e : mesh.edges()) {
      if (mesh.is_boundary(e)) continue;
      if (near[mesh.face_handle(mesh.halfedge_handle(e, 0)).idx()] ||
          near[mesh.face_handle(mesh.halfedge_handle(e, 1)).idx()])
        edges.push_back(e);
    }
    // One flip, then (when no single flip helps) two, each kept only if the pairing improves.
    for (int depth = 1; depth <= 2 && !improved; ++depth) {
      for (std::size_t i = 0; i < edges.size() && !improved && budget >= cost; ++i) {
        const EH e = edges[i];
        if (!good_flip(mesh, e, required)) continue;
        mesh.flip(e);
        for (std::size_t j = depth == 1 ? i : i + 1; j < edges.size() && !improved && budget >= cost; ++j) {
          const EH e2 = edges[j];
          if (depth == 2 && !good_flip(mesh, e2, required)) continue;
          if (depth == 2) mesh.flip(e2);
          budget -= cost;
          Pairing trial = pair_triangles(mesh, required, options);
          // Fewer triangles, and no quad worse than the worst one so far (or than kFlipQuadQuality):
          // the flips must not buy a pairing with a flat quad.
          if (trial.triangles < best.triangles &&
              worst_quad(mesh, trial) >= std::min(worst_quad(mesh, best), kFlipQuadQuality)) {
            best = std::move(trial);
            kept += static_cast<std::size_t>(depth);
            improved = true;  // the unpaired set changed: gather the edges again
          } else if (depth == 2) {
            mesh.flip(e2);  // undo (a flip of the new diagonal restores the old triangles)
          }
          if (depth == 1) break;
        }
        if (!improved) mesh.flip(e);
      }
    }
  }
  return kept;
}

// Re-quadrangulation of small regions around the triangles left (issue 7). A region is the
// union of two unpaired triangles and the quads of a shortest dual path between them (through
// at most max_region_quads quads), or of two adjacent triangles and one quad beside them; when
// every vertex of the region lies on its boundary (a polygon of 2k + 4 vertices for k quads), a
// dynamic program over its diagonals finds its quadrangulation with the best worst quad (then the
// best quality sum) among the tilings without a new vertex. It replaces the region when its worst
// quad is at least region_min_quality, every quad faces the surface normals at its corners, no
// new edge duplicates one outside the region, and no vertex is left with fewer polygons than it
// needs (required_polygons; 3 inside). Without such a tiling, a hexagon or an octagon becomes a
// star of quads around a new vertex (RegionRecombiner::star). The flip search only reaches a
// tiling of a triangle, a quad and a triangle in a row with three flips or more.
class RegionRecombiner {
 public:
  RegionRecombiner(const TriMesh& mesh, const std::vector<int>& required, const BlossomQuadOptions& options,
                   std::vector<std::vector<std::uint32_t>>& polygons, const ProjectToSurface& project)
      : mesh_(mesh), required_(required), options_(options), polygons_(polygons), project_(project) {
    normal_.assign(mesh.n_vertices(), Vec3::Zero());
    for (auto f : mesh.faces()) {
      Vec3 p[3];
      int k = 0;
      for (auto v : mesh.fv_range(f)) p[k++] = point(mesh, v);
      const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);  // area-weighted
      for (auto v : mesh.fv_range(f)) normal_[v.idx()] += n;
    }
    count_.assign(mesh.n_vertices(), 0);
    for (std::size_t i = 0; i < polygons_.size(); ++i) add(i);
  }

  // Returns the pairs of triangles the regions removed.
  std::size_t run() {
    std::size_t removed = 0;
    for (int pass = 0; pass < 3; ++pass) {
      std::size_t this_pass = 0;
      for (std::size_t t = 0; t < polygons_.size(); ++t)
        if (polygons_[t].size() == 3 && eliminate(t)) ++this_pass;
      removed += this_pass;
      if (this_pass == 0) break;
    }
    polygons_.erase(std::remove_if(polygons_.begin(), polygons_.end(), [](const auto& p) { return p.empty(); }),
                    polygons_.end());
    return removed;
  }

  // The star centres added, numbered from mesh.n_vertices() on.
  const std::vector<Vec3>& added() const { return added_; }

 private:
  static std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

  void add(std::size_t i) {
    const auto& p = polygons_[i];
    for (std::size_t k = 0; k < p.size(); ++k) {
      owner_[key(p[k], p[(k + 1) % p.size()])] = i;
      ++count_[p[k]];
    }
  }
  void remove(std::size_t i) {
    auto& p = polygons_[i];
    for (std::size_t k = 0; k < p.size(); ++k) {
      owner_.erase(key(p[k], p[(k + 1) % p.size()]));
      --count_[p[k]];
    }
    p.clear();
  }
  // The polygon across directed edge a -> b (the owner of b -> a), or -1.
  long across(std::uint32_t a, std::uint32_t b) const {
    const auto it = owner_.find(key(b, a));
    return it == owner_.end() ? -1 : static_cast<long>(it->second);
  }
  Vec3 at(std::uint32_t v) const {
    return v < mesh_.n_vertices() ? point(mesh_, VH(static_cast<int>(v))) : added_[v - mesh_.n_vertices()];
  }

  bool eliminate(std::size_t t1) {
    // Breadth-first over quads from t1; the first paths that reach another triangle are tried.
    std::unordered_map<std::size_t, std::size_t> parent{{t1, t1}};
    std::vector<std::pair<std::size_t, int>> queue{{t1, 0}};
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const auto [p, depth] = queue[head];
      const auto& poly = polygons_[p];
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const long q = across(poly[k], poly[(k + 1) % poly.size()]);
        if (q < 0 || parent.count(static_cast<std::size_t>(q))) continue;
        const auto qi = static_cast<std::size_t>(q);
        if (polygons_[qi].size() == 3) {
          std::vector<std::size_t> region{qi};
          for (std::size_t r = p; r != t1; r = parent.at(r)) region.push_back(r);
          region.push_back(t1);
          if (region.size() == 2) {  // adjacent triangles: with one quad beside them
            for (const std::size_t tri : {t1, qi})
              for (std::size_t j = 0; j < 3; ++j) {
                const long n = across(polygons_[tri][j], polygons_[tri][(j + 1) % 3]);
                if (n < 0 || polygons_[static_cast<std::size_t>(n)].size() != 4) continue;
                region.push_back(static_cast<std::size_t>(n));
                if (replace(region)) return true;
                region.pop_back();
              }
          } else if (replace(region)) {
            return true;
          }
          continue;
        }
        if (depth >= options_.max_region_quads) continue;
        parent[qi] = p;
        queue.push_back({qi, depth + 1});
      }
    }
    return false;
  }

  // The best quadrangulation of the region's boundary polygon, committed if acceptable.
  bool replace(const std::vector<std::size_t>& region) {
    // The boundary cycle: the region's directed edges whose reverse is not in it.
    std::unordered_map<std::uint64_t, char> inside;
    std::unordered_map<std::uint32_t, std::uint32_t> next;
    std::unordered_map<std::uint32_t, int> old_count;
    for (const std::size_t r : region) {
      const auto& p = polygons_[r];
      for (std::size_t k = 0; k < p.size(); ++k) {
        inside[key(p[k], p[(k + 1) % p.size()])] = 1;
        ++old_count[p[k]];
      }
    }
    std::size_t boundary_edges = 0;
    for (const auto& [e, flag] : inside) {
      const auto a = static_cast<std::uint32_t>(e >> 32), b = static_cast<std::uint32_t>(e & 0xffffffffu);
      if (inside.count(key(b, a))) continue;
      if (next.count(a)) return false;  // the boundary touches itself
      next[a] = b;
      ++boundary_edges;
    }
    if (boundary_edges != old_count.size() || boundary_edges < 4 || boundary_edges > kMaxRegionVertices) return false;
    std::vector<std::uint32_t> cycle{next.begin()->first};
    while (cycle.size() <= boundary_edges) {
      const std::uint32_t v = next.at(cycle.back());
      if (v == cycle.front()) break;
      cycle.push_back(v);
    }
    if (cycle.size() != boundary_edges) return false;  // several cycles, or a vertex inside
    const int n = static_cast<int>(cycle.size());
    // An edge between two region vertices that is not the region's own would be doubled.
    auto edge_elsewhere = [&](std::uint32_t a, std::uint32_t b) {
      return (owner_.count(key(a, b)) && !inside.count(key(a, b))) ||
             (owner_.count(key(b, a)) && !inside.count(key(b, a)));
    };
    auto quad_eta = [&](int i, int a, int b, int j) {
      const std::uint32_t q[4] = {cycle[i], cycle[a], cycle[b], cycle[j]};
      if (edge_elsewhere(q[0], q[2]) || edge_elsewhere(q[1], q[3])) return 0.0;
      const Vec3 p[4] = {at(q[0]), at(q[1]), at(q[2]), at(q[3])};
      const Vec3 normal = (p[2] - p[0]).cross(p[3] - p[1]);
      for (const auto v : q)
        if (normal.dot(normal_[v]) <= 0) return 0.0;
      return quad_quality(p[0], p[1], p[2], p[3]);
    };
    auto chord_ok = [&](int i, int j) {
      return j == i + 1 || (i == 0 && j == n - 1) || !edge_elsewhere(cycle[i], cycle[j]);
    };
    // best[i][j]: the sub-polygon i, i+1, ..., j closed by the chord (i, j), j - i odd.
    struct Score {
      double worst = -1;  // -1: no tiling
      double sum = 0;
      int a = -1, b = -1;
    };
    std::vector<std::vector<Score>> best(n, std::vector<Score>(n));
    for (int i = 0; i + 1 < n; ++i) best[i][i + 1] = {2.0, 0.0, -1, -1};  // an edge: nothing to tile
    for (int len = 3; len < n; len += 2)
      for (int i = 0; i + len < n; ++i) {
        const int j = i + len;
        if (!chord_ok(i, j)) continue;
        Score& s = best[i][j];
        for (int a = i + 1; a < j; a += 2)
          for (int b = a + 1; b < j; b += 2) {
            const Score &l = best[i][a], &m = best[a][b], &r = best[b][j];
            if (l.worst < 0 || m.worst < 0 || r.worst < 0) continue;
            const double eta = quad_eta(i, a, b, j);
            if (eta < options_.region_min_quality || eta <= 0) continue;
            const double worst = std::min({eta, l.worst, m.worst, r.worst});
            const double sum = eta + l.sum + m.sum + r.sum;
            if (worst > s.worst + 1e-12 || (std::abs(worst - s.worst) <= 1e-12 && sum > s.sum)) s = {worst, sum, a, b};
          }
      }
    std::vector<std::vector<std::uint32_t>> quads;
    if (best[0][n - 1].worst < 0) return star(region, cycle, old_count);
    std::vector<std::pair<int, int>> stack{{0, n - 1}};
    while (!stack.empty()) {
      const auto [i, j] = stack.back();
      stack.pop_back();
      if (j == i + 1) continue;
      const int a = best[i][j].a, b = best[i][j].b;
      quads.push_back({cycle[i], cycle[a], cycle[b], cycle[j]});
      stack.push_back({i, a});
      stack.push_back({a, b});
      stack.push_back({b, j});
    }
    return commit(region, old_count, quads);
  }

  // Without a tiling of the region's own vertices: a new vertex c at the region's centroid
  // (projected onto the surface) joined to every other boundary vertex, quads (v_2i, v_2i+1,
  // v_2i+2, c), for a hexagon (c of valence 3) or an octagon (valence 4), when every quad has
  // eta >= region_min_quality; the better of the two choices of every other vertex.
  bool star(const std::vector<std::size_t>& region, const std::vector<std::uint32_t>& cycle,
            const std::unordered_map<std::uint32_t, int>& old_count) {
    const std::size_t n = cycle.size();
    if (!project_ || n > kMaxStarVertices) return false;
    Vec3 centre = Vec3::Zero(), up = Vec3::Zero();
    for (const auto v : cycle) {
      centre += at(v);
      up += normal_[v];
    }
    centre = project_(centre / static_cast<double>(n));
    const auto c = static_cast<std::uint32_t>(mesh_.n_vertices() + added_.size());
    double best_worst = options_.region_min_quality;
    std::vector<std::vector<std::uint32_t>> best;
    for (std::size_t offset = 0; offset < 2; ++offset) {
      std::vector<std::vector<std::uint32_t>> quads;
      double worst = 1;
      for (std::size_t i = 0; i < n / 2; ++i) {
        const std::uint32_t q[4] = {cycle[(offset + 2 * i) % n], cycle[(offset + 2 * i + 1) % n],
                                    cycle[(offset + 2 * i + 2) % n], c};
        const Vec3 p[4] = {at(q[0]), at(q[1]), at(q[2]), centre};
        const Vec3 normal = (p[2] - p[0]).cross(p[3] - p[1]);
        bool facing = normal.dot(up) > 0;
        for (int k = 0; k < 3; ++k) facing = facing && normal.dot(normal_[q[k]]) > 0;
        worst = std::min(worst, facing ? quad_quality(p[0], p[1], p[2], p[3]) : 0.0);
        quads.push_back({q[0], q[1], q[2], q[3]});
      }
      if (worst >= best_worst) {
        best_worst = worst;
        best = std::move(quads);
      }
    }
    if (best.empty()) return false;
    added_.push_back(centre);
    normal_.push_back(up);
    count_.push_back(0);
    if (!commit(region, old_count, best)) {
      added_.pop_back();
      normal_.pop_back();
      count_.pop_back();
      return false;
    }
    return true;
  }

  // Replaces the region by `quads` unless a region vertex is left with fewer polygons than it
  // needs (and than it has).
  bool commit(const std::vector<std::size_t>& region, const std::unordered_map<std::uint32_t, int>& old_count,
              std::vector<std::vector<std::uint32_t>>& quads) {
    std::unordered_map<std::uint32_t, int> new_count;
    for (const auto& q : quads)
      for (const auto v : q) ++new_count[v];
    for (const auto& [v, c] : old_count) {
      const int after = count_[v] - c + new_count[v];
      const bool boundary = v < mesh_.n_vertices() && mesh_.is_boundary(VH(static_cast<int>(v)));  // centres: inside
      const int need = boundary ? required_[v] : 3;
      if (after < need && after < count_[v]) return false;
    }
    for (const std::size_t r : region) remove(r);
    for (std::size_t k = 0; k < quads.size(); ++k) {
      // k + 1 quads (no new vertex) or n / 2 (a star) for the region's polygons: extra slots
      // are appended, unused ones stay empty.
      std::size_t slot = k < region.size() ? region[k] : polygons_.size();
      if (slot == polygons_.size()) polygons_.emplace_back();
      polygons_[slot] = std::move(quads[k]);
      add(slot);
    }
    return true;
  }

  static constexpr std::size_t kMaxRegionVertices = 16;
  static constexpr std::size_t kMaxStarVertices = 8;
  const TriMesh& mesh_;
  const std::vector<int>& required_;
  const BlossomQuadOptions& options_;
  std::vector<std::vector<std::uint32_t>>& polygons_;     // emptied polygons are removed by run()
  std::vector<Vec3> normal_;                              // per vertex: area-weighted normal
  std::vector<int> count_;                                // per vertex: polygons around it
  std::unordered_map<std::uint64_t, std::size_t> owner_;  // directed edge -> polygon
  const ProjectToSurface& project_;                       // empty: no star centres
  std::vector<Vec3> added_;                               // star centres, after the mesh's vertices
};

}  // namespace

BlossomQuadResult blossom_quad(const TriMesh& input, const BlossomQuadOptions& options) {
  BlossomQuadResult result;
  TriMesh mesh = input;  // flips change the connectivity only: vertex indices stay
  // A boundary vertex's angle is the sum of its triangles' angles there: flips do not change it.
  const std::vector<int> required = required_polygons(mesh, options);
  result.flips = flip_degree3_vertices(mesh, required);
  Pairing pairing = pair_triangles(mesh, required, options);
  result.flips += flip_search(mesh, required, options, pairing);
  result.forbidden_pairs = pairing.forbidden_pairs;
  result.split_back = pairing.split_back;

  std::vector<char> done(mesh.n_faces(), 0);
  double quality_sum = 0;
  for (auto f : mesh.faces()) {
    if (done[f.idx()]) continue;
    for (auto h : mesh.fh_range(f)) {
      if (!pairing.removed[mesh.edge_handle(h).idx()]) continue;
      const auto q = quad_of(mesh, h);
      result.polygons.push_back({static_cast<std::uint32_t>(q[0].idx()), static_cast<std::uint32_t>(q[1].idx()),
                                 static_cast<std::uint32_t>(q[2].idx()), static_cast<std::uint32_t>(q[3].idx())});
      quality_sum += pairing.eta[mesh.edge_handle(h).idx()];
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

std::vector<Vec3> recombine_regions(const TriMesh& mesh, BlossomQuadResult& recombined,
                                    const BlossomQuadOptions& options, const ProjectToSurface& project) {
  if (options.max_region_quads <= 0 || recombined.triangles <= mesh.n_faces() % 2) return {};
  const std::vector<int> required = required_polygons(mesh, options);
  RegionRecombiner regions(mesh, required, options, recombined.polygons, project);
  recombined.region_pairs += regions.run();
  std::stable_partition(recombined.polygons.begin(), recombined.polygons.end(),
                        [](const auto& p) { return p.size() == 4; });
  const std::vector<Vec3>& added = regions.added();
  auto at = [&](std::uint32_t v) {
    return v < mesh.n_vertices() ? point(mesh, VH(static_cast<int>(v))) : added[v - mesh.n_vertices()];
  };
  recombined.quads = recombined.triangles = 0;
  double quality_sum = 0;
  for (const auto& p : recombined.polygons) {
    if (p.size() == 3) {
      ++recombined.triangles;
      continue;
    }
    ++recombined.quads;
    quality_sum += quad_quality(at(p[0]), at(p[1]), at(p[2]), at(p[3]));
  }
  recombined.mean_quad_quality = recombined.quads ? quality_sum / static_cast<double>(recombined.quads) : 0;
  return added;
}

}  // namespace dcquad

namespace dcquad {
namespace {

// The tiling program of retile_polygon() over the polygon p (face order, indices mod n), per
// sub-polygon i, i+1, ..., i+len closed by the chord (i, i+len): the fewest triangles, then the
// highest quality sum.
class PolygonTiler {
 public:
  PolygonTiler(const TriMesh& mesh, const std::vector<VH>& loop, const std::vector<int>& required,
               const BlossomQuadOptions& options, const SurfaceQuery& surface, double max_deviation,
               double max_chord_factor)
      : mesh_(mesh), loop_(loop), required_(required), options_(options), surface_(surface),
        max_deviation_(max_deviation), n_(static_cast<int>(loop.size())) {
    for (const VH v : loop) p_.push_back(point(mesh, v));
    for (const Vec3& x : p_) corner_normal_.push_back(surface_(x).normal);
    double longest = 0;
    for (auto e : mesh.edges()) longest = std::max(longest, static_cast<double>(mesh.calc_edge_length(e)));
    max_chord_ = max_chord_factor * longest;
    valid_.assign(static_cast<std::size_t>(n_) * n_, 0);
    for (int i = 0; i < n_; ++i)
      for (int j = i + 1; j < n_; ++j) valid_[index(i, j)] = valid_[index(j, i)] = chord_valid(i, j);
    solve();
  }

  struct Tiling {
    std::vector<std::vector<std::uint32_t>> polygons;  // quads, then triangles
    std::size_t triangles = 0;
  };

  // The best tiling without a new vertex, or nothing if there is none.
  std::optional<Tiling> plain() const {
    const Score& all = best_[index(0, n_ - 1)];
    if (!all.tiled()) return std::nullopt;
    Tiling t;
    std::vector<std::vector<std::uint32_t>> tris;
    collect(0, n_ - 1, t.polygons, tris);
    finish(t, tris);
    return t;
  }

 private:
  struct Score {
    int triangles = -1;  // -1: no tiling
    double quality = 0;
    int a = -1, b = -1;  // offsets of the face on the chord: triangle (i, a, j) or quad (i, a, b, j)
    bool tiled() const { return triangles >= 0; }
    void offer(int t, double q, int a_, int b_) {
      if (!tiled() || t < triangles || (t == triangles && q > quality + 1e-12)) *this = {t, q, a_, b_};
    }
  };

  std::size_t index(int i, int j) const { return static_cast<std::size_t>(i) * static_cast<std::size_t>(n_) + j; }
  std::uint32_t id(int k) const { return static_cast<std::uint32_t>(loop_[static_cast<std::size_t>(k)].idx()); }

  // best_[index(i, len)] for len in [1, n - 1].
  void solve() {
    best_.assign(static_cast<std::size_t>(n_) * n_, Score{});
    for (int i = 0; i < n_; ++i) best_[index(i, 1)] = {0, 0, -1, -1};
    for (int len = 2; len < n_; ++len)
      for (int i = 0; i < n_; ++i) {
        const int j = (i + len) % n_;
        if (!valid_[index(i, j)]) continue;
        Score& s = best_[index(i, len)];
        for (int a = 1; a < len; ++a) {
          const Score& left = best_[index(i, a)];
          if (!left.tiled()) continue;
          const int va = (i + a) % n_;
          const Score& right = best_[index(va, len - a)];
          if (right.tiled() && triangle_ok(i, va, j))
            s.offer(left.triangles + right.triangles + 1, left.quality + right.quality, a, -1);
          for (int b = a + 1; b < len; ++b) {
            const int vb = (i + b) % n_;
            const Score& middle = best_[index(va, b - a)];
            const Score& last = best_[index(vb, len - b)];
            if (!middle.tiled() || !last.tiled()) continue;
            const int t = left.triangles + middle.triangles + last.triangles;
            if (s.tiled() && t > s.triangles) continue;
            const double eta = quad_eta(i, va, vb, j);
            if (eta <= 0) continue;
            s.offer(t, left.quality + middle.quality + last.quality + eta, a, b);
          }
        }
      }
  }

  void collect(int i, int len, std::vector<std::vector<std::uint32_t>>& quads,
               std::vector<std::vector<std::uint32_t>>& tris) const {
    std::vector<std::pair<int, int>> stack{{i, len}};
    while (!stack.empty()) {
      const auto [u, l] = stack.back();
      stack.pop_back();
      if (l == 1) continue;
      const Score& s = best_[index(u, l)];
      const int va = (u + s.a) % n_, j = (u + l) % n_;
      if (s.b < 0) {
        tris.push_back({id(u), id(va), id(j)});
        stack.push_back({u, s.a});
        stack.push_back({va, l - s.a});
      } else {
        const int vb = (u + s.b) % n_;
        quads.push_back({id(u), id(va), id(vb), id(j)});
        stack.push_back({u, s.a});
        stack.push_back({va, s.b - s.a});
        stack.push_back({vb, l - s.b});
      }
    }
  }

  static void finish(Tiling& t, std::vector<std::vector<std::uint32_t>>& tris) {
    t.triangles = tris.size();
    for (auto& tri : tris) t.polygons.push_back(std::move(tri));
  }

  bool segment_valid(const Vec3& a, const Vec3& b) const {
    if ((b - a).norm() > max_chord_) return false;
    for (const double t : {0.25, 0.5, 0.75}) {
      const Vec3 x = (1 - t) * a + t * b;
      if ((surface_(x).point - x).norm() > max_deviation_) return false;
    }
    return true;
  }

  bool chord_valid(int i, int j) const {
    if (j == i + 1 || (i == 0 && j == n_ - 1)) return true;  // a boundary edge
    if (mesh_.find_halfedge(loop_[static_cast<std::size_t>(i)], loop_[static_cast<std::size_t>(j)]).is_valid())
      return true;  // an edge of the coarse triangulation
    return segment_valid(p_[i], p_[j]);
  }

  // Would a face with these polygon vertices in order leave a vertex that needs two
  // polygons alone (both of its boundary edges in this face)?
  bool starves(std::initializer_list<int> face) const {
    const std::vector<int> f(face);
    const int m = static_cast<int>(f.size());
    for (int k = 0; k < m; ++k) {
      const int v = f[k], prev = f[(k + m - 1) % m], next = f[(k + 1) % m];
      if (prev == (v + n_ - 1) % n_ && next == (v + 1) % n_ &&
          required_[loop_[static_cast<std::size_t>(v)].idx()] >= 2)
        return true;
    }
    return false;
  }

  // Does a new face with normal `normal` and centroid `centre` face the surface, close to it?
  bool on_surface(const Vec3& normal, const Vec3& centre) const {
    const SurfaceSample at = surface_(centre);
    return normal.dot(at.normal) > 0 && (at.point - centre).norm() <= max_deviation_;
  }

  bool triangle_ok(int i, int a, int j) const {
    if (starves({i, a, j})) return false;
    const HH h = mesh_.find_halfedge(loop_[static_cast<std::size_t>(i)], loop_[static_cast<std::size_t>(a)]);
    if (h.is_valid() && !mesh_.is_boundary(h) &&
        mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h)) == loop_[static_cast<std::size_t>(j)])
      return true;  // a triangle of the coarse mesh
    return on_surface((p_[a] - p_[i]).cross(p_[j] - p_[i]), (p_[i] + p_[a] + p_[j]) / 3.0);
  }

  // eta of the quad (q0, q1, q2, q3) if acceptable (region_min_quality, facing the normals at its
  // corners and centroid), else 0.
  double accept(const Vec3 (&q)[4], const Vec3* (&normals)[4]) const {
    const double eta = quad_quality(q[0], q[1], q[2], q[3]);
    if (eta <= 0 || eta < options_.region_min_quality) return 0;
    const Vec3 normal = (q[2] - q[0]).cross(q[3] - q[1]);
    for (const Vec3* n : normals)
      if (normal.dot(*n) <= 0) return 0;
    return on_surface(normal, (q[0] + q[1] + q[2] + q[3]) / 4.0) ? eta : 0;
  }

  double quad_eta(int i, int a, int b, int j) const {
    if (starves({i, a, b, j})) return 0;
    const Vec3 q[4] = {p_[i], p_[a], p_[b], p_[j]};
    const Vec3* normals[4] = {&corner_normal_[i], &corner_normal_[a], &corner_normal_[b], &corner_normal_[j]};
    return accept(q, normals);
  }

  const TriMesh& mesh_;
  const std::vector<VH>& loop_;
  const std::vector<int>& required_;
  const BlossomQuadOptions& options_;
  const SurfaceQuery& surface_;
  const double max_deviation_;
  const int n_;
  double max_chord_ = 0;
  std::vector<Vec3> p_;              // per polygon vertex: position
  std::vector<Vec3> corner_normal_;  // per polygon vertex: the surface normal there
  std::vector<char> valid_;          // per chord (i, j): may be an edge of the tiling
  std::vector<Score> best_;          // per (i, len)
};

}  // namespace

bool retile_polygon(const TriMesh& mesh, BlossomQuadResult& recombined, const BlossomQuadOptions& options,
                    const SurfaceQuery& surface, double max_deviation, double max_chord_factor) {
  if (!surface || recombined.triangles <= mesh.n_faces() % 2) return false;
  const std::size_t n = mesh.n_vertices();
  if (n < 4 || n > kMaxTilingPolygon) return false;
  HH start;
  for (auto h : mesh.halfedges())
    if (mesh.is_boundary(h)) {
      start = h;
      break;
    }
  if (!start.is_valid()) return false;
  // The boundary halfedges run against the faces: walked backwards, the loop is in face order.
  std::vector<VH> loop;
  for (HH h = start; loop.size() <= n;) {
    loop.push_back(mesh.from_vertex_handle(h));
    h = mesh.prev_halfedge_handle(h);
    if (h == start) break;
  }
  if (loop.size() != n) return false;  // an interior vertex, or several loops
  std::size_t boundary_halfedges = 0;
  for (auto h : mesh.halfedges()) boundary_halfedges += mesh.is_boundary(h);
  if (boundary_halfedges != n) return false;
  const std::vector<int> required = required_polygons(mesh, options);
  PolygonTiler tiler(mesh, loop, required, options, surface, max_deviation, max_chord_factor);
  std::optional<PolygonTiler::Tiling> best = tiler.plain();
  if (!best || best->triangles >= recombined.triangles) return false;
  recombined.polygon_pairs += (recombined.triangles - best->triangles) / 2;
  recombined.polygons = std::move(best->polygons);
  recombined.triangles = best->triangles;
  recombined.quads = recombined.polygons.size() - best->triangles;
  double quality_sum = 0;
  auto at = [&](std::uint32_t v) { return point(mesh, VH(static_cast<int>(v))); };
  for (const auto& p : recombined.polygons)
    if (p.size() == 4) quality_sum += quad_quality(at(p[0]), at(p[1]), at(p[2]), at(p[3]));
  recombined.mean_quad_quality = recombined.quads ? quality_sum / static_cast<double>(recombined.quads) : 0;
  return true;
}

}  // namespace dcquad
