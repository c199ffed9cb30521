#include "core/pipeline/patch_remesh.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/geometry/triangle_bvh.h"

namespace dcquad {
namespace {

using Quad = std::array<std::uint32_t, 4>;
constexpr double kDegree = 3.14159265358979323846 / 180;

std::uint64_t undirected(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}
std::uint64_t directed(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

[[noreturn]] void refuse(const std::string& why) { throw Error(ErrorKind::kInternal, why); }

// A refusal a grown hole may cure: the general path failed, or the patch's quality is too low.
class QualityRefusal : public Error {
 public:
  explicit QualityRefusal(const std::string& why) : Error(ErrorKind::kInternal, why) {}
};

// The previous quads around each vertex and each edge.
struct Adjacency {
  std::vector<std::vector<std::uint32_t>> of_vertex;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> of_edge;  // lookups only, never iterated

  Adjacency(const std::vector<Quad>& quads, std::size_t n_points) : of_vertex(n_points) {
    for (std::uint32_t q = 0; q < quads.size(); ++q)
      for (int k = 0; k < 4; ++k) {
        of_vertex[quads[q][k]].push_back(q);
        of_edge[undirected(quads[q][k], quads[q][(k + 1) % 4])].push_back(q);
      }
  }
  // The quad across edge (a, b) from q, or -1.
  std::int64_t across(std::uint32_t q, std::uint32_t a, std::uint32_t b) const {
    const auto it = of_edge.find(undirected(a, b));
    for (auto other : it->second)
      if (other != q) return other;
    return -1;
  }
};

// Edge-connected components of the quads with selected[q] == want (label per quad, -1 elsewhere).
std::size_t components(const std::vector<Quad>& quads, const Adjacency& adj, const std::vector<char>& selected,
                       char want, std::vector<std::int64_t>& label) {
  label.assign(quads.size(), -1);
  std::size_t count = 0;
  for (std::uint32_t seed = 0; seed < quads.size(); ++seed) {
    if (selected[seed] != want || label[seed] >= 0) continue;
    std::deque<std::uint32_t> queue{seed};
    label[seed] = static_cast<std::int64_t>(count);
    while (!queue.empty()) {
      const std::uint32_t q = queue.front();
      queue.pop_front();
      for (int k = 0; k < 4; ++k) {
        const std::int64_t o = adj.across(q, quads[q][k], quads[q][(k + 1) % 4]);
        if (o < 0 || selected[static_cast<std::size_t>(o)] != want || label[static_cast<std::size_t>(o)] >= 0) continue;
        label[static_cast<std::size_t>(o)] = static_cast<std::int64_t>(count);
        queue.push_back(static_cast<std::uint32_t>(o));
      }
    }
    ++count;
  }
  return count;
}

// The undirected edges used by exactly one of `quads`.
std::set<std::uint64_t> open_edges(const std::vector<Quad>& quads) {
  std::map<std::uint64_t, int> uses;
  for (const auto& q : quads)
    for (int k = 0; k < 4; ++k) ++uses[undirected(q[k], q[(k + 1) % 4])];
  std::set<std::uint64_t> open;
  for (const auto& [e, n] : uses)
    if (n == 1) open.insert(e);
  return open;
}

// `rings` rings of quads sharing a corner with the removed ones; with `off_curves`, a quad with a
// corner on the submesh's boundary curves is not added (a retry grows the hole away from them).
// Returns whether a quad was added.
bool grow_rings(const CacheEntry& previous, const Adjacency& adj, int rings, bool off_curves, std::vector<char>& removed) {
  const auto& quads = previous.quads;
  bool any = false;
  for (int r = 0; r < rings; ++r) {
    std::vector<char> grown = removed;
    for (std::size_t q = 0; q < quads.size(); ++q)
      if (removed[q])
        for (auto v : quads[q])
          for (auto o : adj.of_vertex[v]) {
            if (grown[o]) continue;
            bool on_curve = false;
            for (auto w : quads[o]) on_curve = on_curve || previous.refs[w].curve >= 0;
            if (off_curves && on_curve) continue;
            grown[o] = 1;
            any = true;
          }
    removed = std::move(grown);
  }
  return any;
}

// Step 1's seeds (a corner within the margin of a moved vertex, or off the new surface) and its
// rings. (Corners only: the old corners lie on the old surface, a quad's centre lies off any
// curved one.)
std::vector<char> seed_quads(const CacheEntry& previous, const Adjacency& adj, const std::vector<Vec3>& moved,
                             const TriangleBVH& whole, const TriangleBVH& changed, double keep_deviation,
                             const PatchRemeshOptions& options) {
  const auto& quads = previous.quads;
  const auto& points = previous.points;
  const double reach2 = std::pow(options.margin * options.edge_length, 2);
  const double keep2 = keep_deviation * keep_deviation;
  const double smoothing2 = options.smooth.max_deviation * options.smooth.max_deviation;
  std::vector<char> near(points.size(), 0);
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (adj.of_vertex[v].empty()) continue;
    // Off the new surface: beyond the smoothing's bound anywhere; within it, only near the
    // changed faces (elsewhere the surface is the previous one, and a previous corner off it,
    // left there by the untangling, was so already; such corners made far holes, e.g. in a
    // 6-degree sliver along a curve of t13_data, where no patch reaches the bound).
    const double d2 = whole.closest_point(points[v]).squared_distance;
    near[v] = d2 > keep2 && (d2 > smoothing2 || changed.closest_point(points[v]).squared_distance < reach2);
    for (std::size_t m = 0; m < moved.size() && !near[v]; ++m) near[v] = (points[v] - moved[m]).squaredNorm() < reach2;
  }
  std::vector<char> removed(quads.size(), 0);
  bool any = false;
  for (std::size_t q = 0; q < quads.size(); ++q) {
    const auto& f = quads[q];
    if (near[f[0]] || near[f[1]] || near[f[2]] || near[f[3]]) {
      removed[q] = 1;
      any = true;
    }
  }
  if (!any) refuse("no previous quad lies near the changed faces or off the new surface");
  grow_rings(previous, adj, options.rings, false, removed);
  return removed;
}

// The end of step 1 (notches) and step 2: the removed set made a union of discs, in place.
void make_discs(const CacheEntry& previous, const Adjacency& adj, const PatchRemeshOptions& options,
                std::vector<char>& removed) {
  const auto& quads = previous.quads;
  const auto& points = previous.points;
  const auto on_boundary = [&](std::uint32_t v) { return previous.refs[v].curve >= 0; };
  // Notches: a kept quad with two or more sides on the hole goes too (a rounder hole has fewer
  // reflex corners for the patch's coarse triangulation), unless it touches the boundary.
  for (int round = 0; round < options.notch_rounds; ++round) {
    std::vector<std::uint32_t> fill;
    for (std::uint32_t q = 0; q < quads.size(); ++q) {
      if (removed[q]) continue;
      const auto& f = quads[q];
      int sides = 0;
      bool boundary = false;
      for (int k = 0; k < 4; ++k) {
        const std::int64_t o = adj.across(q, f[k], f[(k + 1) % 4]);
        sides += o >= 0 && removed[static_cast<std::size_t>(o)];
        boundary = boundary || on_boundary(f[k]);
      }
      if (sides >= 2 && !boundary) fill.push_back(q);
    }
    if (fill.empty()) break;
    for (auto q : fill) removed[q] = 1;
  }
  for (int round = 0;; ++round) {
    for (std::size_t q = 0; q < quads.size() && options.keep_off_boundary; ++q)
      if (removed[q])
        for (auto v : quads[q])
          if (on_boundary(v)) refuse("the edit reaches the submesh's boundary curves");
    if (round == options.max_grow_rounds)
      refuse("the quads around the edit are not a disc after " + std::to_string(round) + " rounds of growth");
    bool grew = false;
    // Kept islands (no corner on the boundary) are holes in the removed set: remove them too.
    std::vector<std::int64_t> label;
    const std::size_t n = components(quads, adj, removed, 0, label);
    std::vector<char> touches(n, 0);
    for (std::size_t q = 0; q < quads.size(); ++q)
      if (label[q] >= 0)
        for (auto v : quads[q])
          if (on_boundary(v)) touches[static_cast<std::size_t>(label[q])] = 1;
    for (std::size_t q = 0; q < quads.size(); ++q)
      if (label[q] >= 0 && !touches[static_cast<std::size_t>(label[q])]) {
        removed[q] = 1;
        grew = true;
      }
    // Acute corners: a vertex of the hole's boundary where the removed quads' angles sum to less
    // than min_corner_angle (a sliver of the hole between kept quads, or between a kept quad and
    // a curve): the patch would need a quad of that angle there. Its kept quads go.
    for (std::size_t v = 0; v < points.size(); ++v) {
      double angle = 0;
      bool kept = false;
      for (auto q : adj.of_vertex[v]) {
        if (!removed[q]) {
          kept = true;
          continue;
        }
        const auto& f = quads[q];
        const int k = static_cast<int>(std::find(f.begin(), f.end(), static_cast<std::uint32_t>(v)) - f.begin());
        const Vec3 a = points[f[(k + 1) % 4]] - points[v], b = points[f[(k + 3) % 4]] - points[v];
        angle += std::atan2(a.cross(b).norm(), a.dot(b));
      }
      if (!kept || angle == 0 || angle >= options.min_corner_angle * kDegree) continue;
      for (auto q : adj.of_vertex[v])
        if (!removed[q]) {
          removed[q] = 1;
          grew = true;
        }
    }
    // Pinches: a vertex where the removed quads' boundary passes more than once; its quads go.
    for (std::size_t v = 0; v < points.size(); ++v) {
      std::size_t n_removed = 0, border = 0;
      for (auto q : adj.of_vertex[v]) {
        if (!removed[q]) continue;
        ++n_removed;
        const auto& f = quads[q];
        const int k = static_cast<int>(std::find(f.begin(), f.end(), static_cast<std::uint32_t>(v)) - f.begin());
        for (const std::uint32_t w : {f[(k + 1) % 4], f[(k + 3) % 4]}) {
          const std::int64_t o = adj.across(q, static_cast<std::uint32_t>(v), w);
          if (o < 0 || !removed[static_cast<std::size_t>(o)]) ++border;
        }
      }
      if (n_removed == 0 || n_removed == adj.of_vertex[v].size() || border == 2) continue;
      for (auto q : adj.of_vertex[v])
        if (!removed[q]) {
          removed[q] = 1;
          grew = true;
        }
    }
    if (!grew) break;
  }
}

// One hole (the removed quads with in[q]): its boundary loop (returned in `loop`, previous point
// indices), the patch task (its quads split into triangles, interior points on the new surface,
// the loop's even points as samples and its odd points as midpoints), and the general path.
SubmeshQuads fill_hole(const CacheEntry& previous, const Adjacency& adj, const std::vector<char>& in,
                       const TriangleBVH& whole, const PatchRemeshOptions& options, std::vector<std::uint32_t>& loop) {
  const auto& quads = previous.quads;
  const auto& points = previous.points;
  std::size_t faces = 0;
  for (auto r : in) faces += r != 0;
  {
    std::set<std::uint32_t> vs;
    std::set<std::uint64_t> es;
    for (std::size_t q = 0; q < quads.size(); ++q)
      if (in[q])
        for (int k = 0; k < 4; ++k) {
          vs.insert(quads[q][k]);
          es.insert(undirected(quads[q][k], quads[q][(k + 1) % 4]));
        }
    const auto euler = static_cast<long>(vs.size()) - static_cast<long>(es.size()) + static_cast<long>(faces);
    if (euler != 1) refuse("the removed quads have Euler characteristic " + std::to_string(euler) + ", not a disc");
  }
  // Step 3: the hole's boundary loop (the removed quads' half-edges whose other side is kept).
  std::map<std::uint32_t, std::uint32_t> next;
  for (std::uint32_t q = 0; q < quads.size(); ++q) {
    if (!in[q]) continue;
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t a = quads[q][k], b = quads[q][(k + 1) % 4];
      const std::int64_t o = adj.across(q, a, b);
      if (o >= 0 && in[static_cast<std::size_t>(o)]) continue;
      if (!next.emplace(a, b).second) refuse("the hole's boundary passes twice through a point");
    }
  }
  loop = {next.begin()->first};
  for (std::uint32_t v = next.at(loop.front()); v != loop.front(); v = next.at(v)) {
    if (loop.size() > next.size() || !next.count(v)) refuse("the hole's boundary is not one loop");
    loop.push_back(v);
  }
  if (loop.size() != next.size()) refuse("the hole's boundary is not one loop");
  if (loop.size() % 2 != 0 || loop.size() < 6)
    refuse("the hole's boundary has " + std::to_string(loop.size()) + " edges (an even count >= 6 is needed)");

  // The patch task: the removed quads split into triangles, interior points on the new surface.
  SubmeshTask task;
  task.id = options.id;
  task.edge_length = options.coarse_half_edge;
  task.max_deviation = options.max_deviation;
  const std::set<std::uint32_t> on_loop(loop.begin(), loop.end());
  std::map<std::uint32_t, std::uint32_t> local;  // previous point -> task vertex, in point order
  for (std::size_t q = 0; q < quads.size(); ++q)
    if (in[q])
      for (auto v : quads[q]) local.emplace(v, 0);
  for (auto& [v, l] : local) {
    l = static_cast<std::uint32_t>(task.surface.points.size());
    task.surface.points.push_back(on_loop.count(v) ? points[v] : whole.closest_point(points[v]).point);
  }
  for (std::size_t q = 0; q < quads.size(); ++q) {
    if (!in[q]) continue;
    const auto& f = quads[q];
    const auto& p = task.surface.points;
    const std::uint32_t a = local.at(f[0]), b = local.at(f[1]), c = local.at(f[2]), d = local.at(f[3]);
    if ((p[a] - p[c]).squaredNorm() <= (p[b] - p[d]).squaredNorm()) {
      task.surface.add_face({a, b, c});
      task.surface.add_face({a, c, d});
    } else {
      task.surface.add_face({a, b, d});
      task.surface.add_face({b, c, d});
    }
  }
  std::vector<BoundarySample> samples;
  std::vector<SharedPoint> mids;
  for (std::size_t i = 0; i < loop.size(); i += 2) {
    const std::uint32_t v = loop[i], w = loop[i + 1];
    samples.push_back({{points[v], v}, local.at(v), local.at(w), 0.0});
    mids.push_back({points[w], w});
  }
  task.loops.push_back(std::move(samples));
  task.midpoints.push_back(std::move(mids));
  SubmeshQuadOptions quad = options.quad;
  quad.placement = Placement::kIsotropic;
  quad.unmatched = UnmatchedMethod::kBlossom;
  quad.quad_dominant = false;
  SubmeshQuads patch;
  try {
    patch = quadrangulate_submesh(task, quad, whole);
  } catch (const Error& first) {
    quad.remesh_iterations *= 2;
    try {
      patch = quadrangulate_submesh(task, quad, whole);
    } catch (const Error& second) {
      throw QualityRefusal(std::string("the general path failed on the patch: ") + second.what());
    }
  }

  return patch;
}

// Steps 3-5 on one removed set: each edge-connected piece is one hole, filled by the general
// path; the patches are spliced through the holes' loop points (the previous point indices),
// checked, smoothed on their own points and measured. Throws QualityRefusal when a grown hole may
// do better (the general path failed, the worst quad is too low; `forced`: always, for tests),
// refuse() otherwise.
PatchRemeshResult fill_and_splice(const CacheEntry& previous, const Adjacency& adj, const std::vector<char>& removed,
                                  const TriangleBVH& whole, const PatchRemeshOptions& options, bool forced) {
  const auto& quads = previous.quads;
  const auto& points = previous.points;
  std::vector<std::int64_t> label;
  const std::size_t pieces = components(quads, adj, removed, 1, label);
  std::vector<Vec3> all_points = points;
  std::vector<Quad> all_quads;
  for (std::size_t q = 0; q < quads.size(); ++q)
    if (!removed[q]) all_quads.push_back(quads[q]);
  const std::size_t kept = all_quads.size();
  std::size_t loop_edges = 0;
  std::vector<std::uint32_t> loop_points;
  for (std::size_t piece = 0; piece < pieces; ++piece) {
    std::vector<char> in(quads.size(), 0);
    for (std::size_t q = 0; q < quads.size(); ++q) in[q] = label[q] == static_cast<std::int64_t>(piece);
    std::vector<std::uint32_t> loop;
    const SubmeshQuads patch = fill_hole(previous, adj, in, whole, options, loop);
    loop_edges += loop.size();
    loop_points.insert(loop_points.end(), loop.begin(), loop.end());
    const std::set<std::uint32_t> on_loop(loop.begin(), loop.end());
    std::vector<std::uint32_t> index(patch.points.size());
    std::set<std::uint32_t> seen_loop;
    for (std::size_t i = 0; i < patch.points.size(); ++i) {
      if (patch.global_id[i] >= 0) {
        const auto g = static_cast<std::uint32_t>(patch.global_id[i]);
        if (!on_loop.count(g)) refuse("the patch has a shared point off the hole's boundary");
        index[i] = g;
        seen_loop.insert(g);
      } else {
        index[i] = static_cast<std::uint32_t>(all_points.size());
        all_points.push_back(patch.points[i]);
      }
    }
    if (seen_loop.size() != on_loop.size()) refuse("the patch does not use every point of the hole's boundary");
    if (patch.quads.empty() || !patch.triangles.empty()) refuse("the patch is not all quads");
    for (const auto& f : patch.quads) all_quads.push_back({index[f[0]], index[f[1]], index[f[2]], index[f[3]]});
  }
  const auto np = static_cast<std::uint32_t>(points.size());
  {
    std::set<std::uint64_t> half;
    for (const auto& f : all_quads)
      for (int k = 0; k < 4; ++k)
        if (f[k] == f[(k + 1) % 4] || !half.insert(directed(f[k], f[(k + 1) % 4])).second)
          refuse("the spliced quads use an edge twice in one direction (not manifold, or flipped)");
    if (open_edges(all_quads) != open_edges(quads)) refuse("the spliced quads' open edges are not the submesh's boundary");
  }
  // Compact: drop the removed interior points; kept points keep their order and refs.
  std::vector<std::int64_t> compact(all_points.size(), -1);
  for (const auto& f : all_quads)
    for (auto v : f) compact[v] = 0;
  PatchRemeshResult result;
  std::vector<int> owner;
  for (std::size_t v = 0; v < all_points.size(); ++v) {
    if (compact[v] < 0) continue;
    compact[v] = static_cast<std::int64_t>(result.points.size());
    result.points.push_back(all_points[v]);
    result.refs.push_back(v < np ? previous.refs[v] : CachedPointRef{});
    owner.push_back(v < np ? -1 : 0);
  }
  IndexedMesh spliced;
  spliced.points = result.points;
  for (const auto& f : all_quads) {
    const Quad g = {static_cast<std::uint32_t>(compact[f[0]]), static_cast<std::uint32_t>(compact[f[1]]),
                    static_cast<std::uint32_t>(compact[f[2]]), static_cast<std::uint32_t>(compact[f[3]])};
    result.quads.push_back(g);
    spliced.add_face({g[0], g[1], g[2], g[3]});
  }
  // Step 5: smooth the patch's own points only.
  const SmoothResult smoothed = smooth_quad_mesh(spliced, owner, {&whole}, options.smooth);
  for (std::size_t v = 0; v < result.points.size(); ++v) {
    if (owner[v] < 0 && smoothed.mesh.points[v] != result.points[v]) refuse("smoothing moved a kept point");
    result.points[v] = smoothed.mesh.points[v];
  }
  result.min_scaled_jacobian = 1;
  for (std::size_t q = kept; q < result.quads.size(); ++q) {
    const auto& f = result.quads[q];
    const double sj = quad_scaled_jacobian(result.points[f[0]], result.points[f[1]], result.points[f[2]], result.points[f[3]]);
    result.min_scaled_jacobian = std::min(result.min_scaled_jacobian, sj);
  }
  double replaced_min = 1;  // the worst of the quads the patch replaces
  std::size_t n_removed = 0;
  for (std::size_t q = 0; q < quads.size(); ++q)
    if (removed[q]) {
      ++n_removed;
      replaced_min = std::min(replaced_min, quad_scaled_jacobian(points[quads[q][0]], points[quads[q][1]],
                                                                 points[quads[q][2]], points[quads[q][3]]));
    }
  const double floor = std::min(options.min_scaled_jacobian, replaced_min);
  if (result.min_scaled_jacobian < floor)
    throw QualityRefusal("a patch quad has scaled Jacobian " + std::to_string(result.min_scaled_jacobian) +
                         " (below " + std::to_string(floor) + ", the bound or the worst quad it replaces)");
  if (forced) throw QualityRefusal("refused by forced_refusals (a test of the retry)");
  result.kept_quads = kept;
  result.removed_quads = n_removed;
  result.loop_edges = loop_edges;
  for (auto v : loop_points) result.touches_boundary = result.touches_boundary || previous.refs[v].curve >= 0;
  return result;
}

}  // namespace

PatchRemeshResult remesh_patch(const CacheEntry& previous, const IndexedMesh& surface,
                               const std::vector<std::uint32_t>& changed_faces, const PatchRemeshOptions& options) {
  const auto& quads = previous.quads;
  const auto& points = previous.points;
  if (!(options.edge_length > 0) || !(options.coarse_half_edge > 0))
    throw Error(ErrorKind::kInvalidInput, "patch: the edge lengths must be positive");
  if (options.retries < 0 || options.retry_rings < 1 || options.forced_refusals < 0)
    throw Error(ErrorKind::kInvalidInput, "patch: retries and forced_refusals must be >= 0, retry_rings >= 1");
  if (previous.refs.size() != points.size()) throw Error(ErrorKind::kInvalidInput, "patch: one ref per point is needed");
  for (const auto& q : quads)
    for (auto v : q)
      if (v >= points.size()) throw Error(ErrorKind::kInvalidInput, "patch: a quad indexes no point");
  if (changed_faces.empty()) throw Error(ErrorKind::kInvalidInput, "patch: no changed face");
  for (auto f : changed_faces)
    if (f >= surface.num_faces() || surface.face_degree(f) != 3)
      throw Error(ErrorKind::kInvalidInput, "patch: a changed face is not a triangle of the surface");
  const double h = options.edge_length;
  const TriangleBVH whole(surface);
  const Adjacency adj(quads, points.size());
  // Moved (or new) vertices: those whose every face changed.
  std::vector<char> unchanged_vertex(surface.num_vertices(), 0), is_changed(surface.num_faces(), 0);
  for (auto f : changed_faces) is_changed[f] = 1;
  for (std::uint32_t f = 0; f < surface.num_faces(); ++f)
    if (!is_changed[f])
      for (std::uint32_t k = 0; k < surface.face_degree(f); ++k) unchanged_vertex[surface.face_begin(f)[k]] = 1;
  std::vector<Vec3> moved;
  std::vector<char> seen(surface.num_vertices(), 0);
  for (auto f : changed_faces)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t v = surface.face_begin(f)[k];
      if (!unchanged_vertex[v] && !seen[v]) moved.push_back(surface.points[v]);
      seen[v] = 1;
    }
  const double keep_deviation =
      options.max_deviation > 0 ? options.keep_deviation * options.max_deviation : 1e-5 * h;

  // Steps 1-2: the removed discs; then steps 3-5, retried on a grown hole after a quality refusal.
  std::vector<std::uint32_t> changed_triangles;
  for (auto f : changed_faces)
    for (std::uint32_t k = 0; k < 3; ++k) changed_triangles.push_back(surface.face_begin(f)[k]);
  const TriangleBVH changed(surface.points, changed_triangles);
  std::vector<char> removed = seed_quads(previous, adj, moved, whole, changed, keep_deviation, options);
  make_discs(previous, adj, options, removed);
  PatchRemeshResult result;
  std::string first_refusal;
  for (int attempt = 1;; ++attempt) {
    std::size_t n_removed = 0;
    for (auto r : removed) n_removed += r != 0;
    const std::string after = attempt == 1 ? "" : " (attempt " + std::to_string(attempt) + ", after: " + first_refusal + ")";
    if (static_cast<double>(n_removed) > options.max_removed_fraction * static_cast<double>(quads.size()))
      refuse("the patch would take " + std::to_string(n_removed) + " of " + std::to_string(quads.size()) + " quads" + after);
    try {
      result = fill_and_splice(previous, adj, removed, whole, options, attempt <= options.forced_refusals);
      result.attempt = attempt;
      result.grown_rings = (attempt - 1) * options.retry_rings;
      if (attempt > 1) result.first_refusal = first_refusal;
      break;
    } catch (const QualityRefusal& e) {
      if (attempt == 1) first_refusal = e.what();
      if (attempt > options.retries) refuse(e.what() + after);
    } catch (const Error& e) {
      refuse(e.what() + after);
    }
    // Grow the hole away from the curves; a hole that cannot grow is refused.
    if (!grow_rings(previous, adj, options.retry_rings, true, removed))
      refuse(first_refusal + " (the hole cannot grow off the curves)");
    make_discs(previous, adj, options, removed);
  }
  // The input under the patches: the changed faces, and those with a corner within h of a patch quad.
  IndexedMesh patch_quads;
  patch_quads.points = result.points;
  for (std::size_t q = result.kept_quads; q < result.quads.size(); ++q) {
    const auto& f = result.quads[q];
    patch_quads.add_face({f[0], f[1], f[2], f[3]});
  }
  const TriangleBVH under(patch_quads);
  std::vector<char> near_patch(surface.num_vertices(), 0);
  for (std::uint32_t v = 0; v < surface.num_vertices(); ++v)
    near_patch[v] = under.closest_point(surface.points[v]).squared_distance < h * h;
  for (std::uint32_t f = 0; f < surface.num_faces(); ++f) {
    bool in = is_changed[f] != 0;
    for (std::uint32_t k = 0; k < surface.face_degree(f) && !in; ++k) in = near_patch[surface.face_begin(f)[k]] != 0;
    if (in) result.input_faces.push_back(f);
  }
  return result;
}

}  // namespace dcquad
