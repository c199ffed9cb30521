#include "core/quad/template_quad.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <memory>
#include <queue>
#include <string>
#include <utility>


#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/geometry/triangle_bvh.h"
#include "core/param/harmonic_map.h"

namespace dcquad {
namespace {

[[noreturn]] void fail(ErrorKind kind, const std::string& what) {
  throw Error(kind, "quadrangulate_template: " + what);
}

const char* kind_name(QuadTemplate kind) {
  switch (kind) {
    case QuadTemplate::kRectangle: return "rectangle";
    case QuadTemplate::kDisc: return "disc";
    case QuadTemplate::kOpenCylinder: return "cylinder";
  }
  return "?";
}

// ---- boundary loops and arc length ----------------------------------------------------------

// The directed edges of an all-triangle mesh with their face (edge a -> b of face f, the face on
// its left), as rows per start vertex a sorted by b: the vertex adjacency in CSR form, built by a
// counting sort in O(#F) (no global sort, no tree), so lookups scan one short row.
class DirectedEdges {
 public:
  explicit DirectedEdges(const IndexedMesh& mesh) : start_(mesh.num_vertices() + 1, 0) {
    const std::size_t nf = mesh.num_faces(), nv = mesh.num_vertices();
    for (std::size_t f = 0; f < nf; ++f) {
      if (mesh.face_degree(f) != 3) fail(ErrorKind::kInvalidInput, "face " + std::to_string(f) + " is not a triangle");
      const std::uint32_t* v = mesh.face_begin(f);
      for (int k = 0; k < 3; ++k) {
        if (v[k] >= nv) fail(ErrorKind::kInvalidInput, "a face index is out of range");
        ++start_[v[k] + 1];
      }
    }
    for (std::size_t a = 0; a < nv; ++a) start_[a + 1] += start_[a];
    target_.resize(3 * nf);
    face_.resize(3 * nf);
    corner_slot_.resize(3 * nf);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t f = 0; f < nf; ++f) {
      const std::uint32_t* v = mesh.face_begin(f);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t slot = fill[v[k]]++;
        target_[slot] = v[(k + 1) % 3];
        face_[slot] = static_cast<std::uint32_t>(3 * f + static_cast<std::size_t>(k));  // the corner, for now
      }
    }
    for (std::size_t a = 0; a < nv; ++a) {  // insertion sort of each (short) row by target
      for (std::uint32_t i = start_[a] + 1; i < start_[a + 1]; ++i) {
        const std::uint32_t t = target_[i], c = face_[i];
        std::uint32_t j = i;
        for (; j > start_[a] && target_[j - 1] > t; --j) {
          target_[j] = target_[j - 1];
          face_[j] = face_[j - 1];
        }
        target_[j] = t;
        face_[j] = c;
      }
      for (std::uint32_t i = start_[a] + 1; i < start_[a + 1]; ++i)
        if (target_[i] == target_[i - 1]) fail(ErrorKind::kTopology, "an edge is used twice in the same direction");
    }
    for (std::uint32_t slot = 0; slot < face_.size(); ++slot) {
      corner_slot_[face_[slot]] = slot;
      face_[slot] /= 3;
    }
  }
  std::size_t size() const { return target_.size(); }
  // The slot of edge a -> b, if there is one.
  std::optional<std::uint32_t> slot(std::uint32_t a, std::uint32_t b) const {
    if (a + 1 >= start_.size()) return std::nullopt;
    for (std::uint32_t i = start_[a]; i < start_[a + 1]; ++i)
      if (target_[i] == b) return i;
    return std::nullopt;
  }
  std::optional<std::uint32_t> face(std::uint32_t a, std::uint32_t b) const {
    const auto i = slot(a, b);
    if (!i) return std::nullopt;
    return face_[*i];
  }
  // Slots [row_begin(a), row_end(a)) are the edges out of a, by increasing target.
  std::uint32_t row_begin(std::uint32_t a) const { return start_[a]; }
  std::uint32_t row_end(std::uint32_t a) const { return start_[a + 1]; }
  std::uint32_t target(std::uint32_t slot) const { return target_[slot]; }
  std::uint32_t face_at(std::uint32_t slot) const { return face_[slot]; }
  // The slot of face f's edge from its corner k to corner k + 1.
  std::uint32_t corner_slot(std::size_t f, int k) const { return corner_slot_[3 * f + static_cast<std::size_t>(k)]; }
  // Calls f(a, b, face) for every directed edge, in (a, b) order.
  template <class F>
  void for_each(F&& f) const {
    for (std::uint32_t a = 0; a + 1 < start_.size(); ++a)
      for (std::uint32_t i = start_[a]; i < start_[a + 1]; ++i) f(a, target_[i], face_[i]);
  }

 private:
  std::vector<std::uint32_t> start_;        // #V + 1 row offsets
  std::vector<std::uint32_t> target_;       // per slot: b
  std::vector<std::uint32_t> face_;         // per slot: the face on the left
  std::vector<std::uint32_t> corner_slot_;  // per face corner (3 f + k): its edge's slot
};

// A map from vertex ids to values kept as a vector of (id, value) sorted by id: built in
// increasing id order (or sorted once), looked up by binary search; no node allocations.
template <class T>
class FlatMap {
 public:
  using Item = std::pair<std::uint32_t, T>;
  using const_iterator = typename std::vector<Item>::const_iterator;
  // Appends (key, value); keys must come in increasing order (checked).
  bool append(std::uint32_t key, T value) {
    if (!items_.empty() && items_.back().first >= key) return false;
    items_.emplace_back(key, std::move(value));
    return true;
  }
  void assign_unsorted(std::vector<Item> items) {
    items_ = std::move(items);
    std::sort(items_.begin(), items_.end(), [](const Item& a, const Item& b) { return a.first < b.first; });
  }
  const_iterator find(std::uint32_t key) const {
    const auto it = std::lower_bound(items_.begin(), items_.end(), key,
                                     [](const Item& item, std::uint32_t k) { return item.first < k; });
    return it != items_.end() && it->first == key ? it : items_.end();
  }
  std::size_t count(std::uint32_t key) const { return find(key) != items_.end() ? 1 : 0; }
  const T& at(std::uint32_t key) const {
    const auto it = find(key);
    if (it == items_.end()) fail(ErrorKind::kInternal, "a boundary vertex lookup failed");
    return it->second;
  }
  const_iterator begin() const { return items_.begin(); }
  const_iterator end() const { return items_.end(); }
  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }

 private:
  std::vector<Item> items_;
};

using BoundaryNext = FlatMap<std::uint32_t>;

// next[a] = b for every boundary edge a -> b (the surface on its left).
BoundaryNext boundary_next(const DirectedEdges& edges) {
  BoundaryNext next;
  edges.for_each([&](std::uint32_t a, std::uint32_t b, std::uint32_t) {
    if (edges.face(b, a)) return;
    if (!next.append(a, b))  // for_each runs in (a, b) order: a repeated a has two boundary edges
      fail(ErrorKind::kTopology, "boundary vertex " + std::to_string(a) + " has two outgoing boundary edges");
  });
  return next;
}

// A triangle mesh with its edge rows and boundary, built once and handed on to the Domain.
struct EdgedMesh {
  IndexedMesh mesh;
  DirectedEdges edges;
  BoundaryNext next;  // boundary_next(edges)
  explicit EdgedMesh(IndexedMesh m) : mesh(std::move(m)), edges(mesh), next(boundary_next(edges)) {}
};

// Number of boundary loops.
std::size_t count_loops(const BoundaryNext& next) {
  std::vector<char> seen(next.size(), 0);  // per entry of next
  std::size_t loops = 0;
  for (auto start = next.begin(); start != next.end(); ++start) {
    if (seen[static_cast<std::size_t>(start - next.begin())]) continue;
    ++loops;
    auto it = start;
    for (std::size_t guard = 0; !seen[static_cast<std::size_t>(it - next.begin())] && guard <= next.size(); ++guard) {
      seen[static_cast<std::size_t>(it - next.begin())] = 1;
      it = next.find(it->second);
      if (it == next.end()) fail(ErrorKind::kTopology, "a boundary does not close into a loop");
    }
  }
  return loops;
}

// One boundary loop walked from a start vertex, with the arc length at each vertex.
struct LoopArc {
  std::vector<std::uint32_t> seq;  // vertices in loop order, seq[0] = start
  std::vector<double> cum;         // #seq + 1: arc length at seq[i]; cum.back() = loop length
  FlatMap<std::size_t> index;      // position in seq of each loop vertex

  double length() const { return cum.back(); }
  void reindex() {
    std::vector<std::pair<std::uint32_t, std::size_t>> items(seq.size());
    for (std::size_t i = 0; i < seq.size(); ++i) items[i] = {seq[i], i};
    index.assign_unsorted(std::move(items));
  }
};

LoopArc loop_arc(const IndexedMesh& mesh, const BoundaryNext& next, std::uint32_t start) {
  LoopArc arc;
  if (!next.count(start)) fail(ErrorKind::kInvalidInput, "a sample's edge is not on the surface boundary");
  std::uint32_t v = start;
  arc.cum.push_back(0);
  do {
    arc.seq.push_back(v);
    const std::uint32_t w = next.at(v);
    arc.cum.push_back(arc.cum.back() + (mesh.points[w] - mesh.points[v]).norm());
    v = w;
    if (arc.seq.size() > next.size()) fail(ErrorKind::kTopology, "a boundary does not close into a loop");
  } while (v != start);
  arc.reindex();
  if (!(arc.length() > 0)) fail(ErrorKind::kInvalidInput, "a boundary loop has zero length");
  return arc;
}

double wrap(double s, double period) { return s - period * std::floor(s / period); }

// Segment i (seq[i] -> seq[i+1]) holding arc position s in [0, L).
std::size_t segment_at(const LoopArc& arc, double s) {
  const auto it = std::upper_bound(arc.cum.begin(), arc.cum.end(), s);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - arc.cum.begin())) - 1;
  return std::min(i, arc.seq.size() - 1);
}

double sample_arc(const LoopArc& arc, const BoundarySample& s) {
  const auto it = arc.index.find(s.from);
  if (it == arc.index.end()) fail(ErrorKind::kInvalidInput, "a sample lies off its boundary loop");
  const std::size_t i = it->second;
  if (arc.seq[(i + 1) % arc.seq.size()] != s.to) fail(ErrorKind::kInvalidInput, "a sample's edge is not a boundary edge");
  if (!(s.t >= 0 && s.t < 1)) fail(ErrorKind::kInvalidInput, "a sample's parameter is outside [0, 1)");
  return arc.cum[i] + s.t * (arc.cum[i + 1] - arc.cum[i]);
}

// Arc position (unwrapped, in [s0, s1]) of the loop point nearest to p within that arc range.
double arc_between(const LoopArc& arc, const IndexedMesh& mesh, const Vec3& p, double s0, double s1) {
  const double length = arc.length();
  const std::size_t n = arc.seq.size();
  double best_s = s0, best_d2 = std::numeric_limits<double>::max();
  const double lap0 = length * std::floor(s0 / length);
  std::size_t i = segment_at(arc, s0 - lap0);
  double lap = lap0;
  for (std::size_t steps = 0; steps <= n + 1; ++steps) {
    const double lo = arc.cum[i] + lap, hi = arc.cum[i + 1] + lap;
    if (lo > s1) break;
    const Vec3& a = mesh.points[arc.seq[i]];
    const Vec3& b = mesh.points[arc.seq[(i + 1) % n]];
    const double seg = hi - lo;
    if (seg > 0) {
      const double t_lo = std::max(0.0, (s0 - lo) / seg), t_hi = std::min(1.0, (s1 - lo) / seg);
      if (t_lo <= t_hi) {
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), t_lo, t_hi);
        const double d2 = (a + t * (b - a) - p).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best_s = lo + t * seg;
        }
      }
    }
    if (++i == n) {
      i = 0;
      lap += length;
    }
  }
  return best_s;
}

// The output boundary of one loop: samples and midpoints interleaved (2 per gap), with their arc
// positions along the loop, unwrapped and strictly increasing from sample 0.
struct OutputLoop {
  std::vector<Vec3> position;
  std::vector<std::uint32_t> global_id;
  std::vector<double> arc;
  std::size_t size() const { return position.size(); }
};

OutputLoop output_loop(const SubmeshTask& task, std::size_t l, const LoopArc& arc, const IndexedMesh& mesh) {
  const auto& samples = task.loops[l];
  const auto& mids = task.midpoints[l];
  const std::size_t g = samples.size();
  const double length = arc.length();
  std::vector<double> s(g + 1);
  for (std::size_t k = 0; k < g; ++k) {
    s[k] = sample_arc(arc, samples[k]);
    if (k > 0)
      while (s[k] <= s[k - 1]) s[k] += length;
  }
  s[g] = s[0] + length;
  if (g > 1 && s[g - 1] >= s[g]) fail(ErrorKind::kInvalidInput, "loop " + std::to_string(l) + ": samples out of loop order");
  OutputLoop out;
  for (std::size_t k = 0; k < g; ++k) {
    out.position.push_back(samples[k].point.position);
    out.global_id.push_back(samples[k].point.global_id);
    out.arc.push_back(s[k]);
    out.position.push_back(mids[k].position);
    out.global_id.push_back(mids[k].global_id);
    out.arc.push_back(arc_between(arc, mesh, mids[k].position, s[k], s[k + 1]));
  }
  for (std::size_t k = 1; k < out.size(); ++k)
    if (!(out.arc[k] > out.arc[k - 1]))
      fail(ErrorKind::kInvalidInput, "loop " + std::to_string(l) + ": a midpoint does not lie between its samples");
  if (!(out.arc.back() < out.arc.front() + length))
    fail(ErrorKind::kInvalidInput, "loop " + std::to_string(l) + ": the last midpoint passes sample 0");
  return out;
}

// Splits the boundary edge holding arc position s (mod L) with a new vertex, unless s is within
// a relative 1e-9 of an end of the edge; returns the vertex there. Keeps `arc` up to date.
std::uint32_t boundary_vertex_at(IndexedMesh& mesh, LoopArc& arc, double s) {
  s = wrap(s, arc.length());
  const std::size_t n = arc.seq.size();
  const std::size_t i = segment_at(arc, s);
  const double seg = arc.cum[i + 1] - arc.cum[i];
  const double t = seg > 0 ? (s - arc.cum[i]) / seg : 0;
  const std::uint32_t a = arc.seq[i], b = arc.seq[(i + 1) % n];
  if (t < 1e-9) return a;
  if (t > 1 - 1e-9) return b;
  const std::uint32_t p = static_cast<std::uint32_t>(mesh.points.size());
  mesh.points.push_back(mesh.points[a] + t * (mesh.points[b] - mesh.points[a]));
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    std::uint32_t* v = mesh.face_vertices.data() + mesh.face_offsets[f];
    for (int r = 0; r < 3; ++r) {
      if (v[r] == a && v[(r + 1) % 3] == b) {
        const std::uint32_t x = v[(r + 2) % 3];
        v[(r + 1) % 3] = p;
        mesh.add_face({p, b, x});
        arc.seq.insert(arc.seq.begin() + static_cast<std::ptrdiff_t>(i + 1), p);
        arc.cum.insert(arc.cum.begin() + static_cast<std::ptrdiff_t>(i + 1), s);
        arc.reindex();
        return p;
      }
    }
  }
  fail(ErrorKind::kInternal, "a boundary edge has no face");
}

// ---- the subdivided template in the parameter domain ---------------------------------------

struct Layout {
  std::vector<Vec2> uv;                         // per vertex (unwrapped for the cylinder)
  std::vector<std::int64_t> boundary;           // per vertex: flat output boundary index, or -1
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::vector<Vec2> quad_uv;                    // per quad: centroid in uv (unwrapped)
  std::vector<std::array<Vec2, 4>> corner_uv;   // per quad: its corners' uv as seen from its patch

  std::uint32_t add(const Vec2& p, std::int64_t b = -1) {
    uv.push_back(p);
    boundary.push_back(b);
    return static_cast<std::uint32_t>(uv.size() - 1);
  }
};

// A patch side: vertex ids and their uv as seen from the patch (the cylinder's seam appears
// with two uv, one per side of the periodic domain).
struct Side {
  std::vector<std::uint32_t> ids;
  std::vector<Vec2> uv;
};

Side reversed(Side s) {
  std::reverse(s.ids.begin(), s.ids.end());
  std::reverse(s.uv.begin(), s.uv.end());
  return s;
}

// n edges on the segment a -> b, with n - 1 new vertices.
Side straight_side(Layout& layout, std::uint32_t a, std::uint32_t b, int n) {
  Side side;
  const Vec2 ua = layout.uv[a], ub = layout.uv[b];
  side.ids.push_back(a);
  side.uv.push_back(ua);
  for (int k = 1; k < n; ++k) {
    const Vec2 p = ua + (static_cast<double>(k) / n) * (ub - ua);
    side.ids.push_back(layout.add(p));
    side.uv.push_back(p);
  }
  side.ids.push_back(b);
  side.uv.push_back(ub);
  return side;
}

// One subdivided template quad: sides bottom and top left to right, left and right bottom to
// top (counter-clockwise in uv); interior vertices by discrete Coons interpolation.
void add_patch(Layout& layout, const Side& bottom, const Side& right, const Side& top, const Side& left) {
  const std::size_t nu = bottom.ids.size() - 1, nv = left.ids.size() - 1;
  if (top.ids.size() != nu + 1 || right.ids.size() != nv + 1 || nu < 1 || nv < 1 || bottom.ids[0] != left.ids[0] ||
      bottom.ids[nu] != right.ids[0] || top.ids[0] != left.ids[nv] || top.ids[nu] != right.ids[nv])
    fail(ErrorKind::kInternal, "template patch sides do not close");
  std::vector<std::uint32_t> id((nu + 1) * (nv + 1));
  std::vector<Vec2> uv((nu + 1) * (nv + 1));
  auto at = [&](std::size_t i, std::size_t j) { return j * (nu + 1) + i; };
  const Vec2 c00 = bottom.uv[0], c10 = bottom.uv[nu], c01 = top.uv[0], c11 = top.uv[nu];
  for (std::size_t j = 0; j <= nv; ++j) {
    for (std::size_t i = 0; i <= nu; ++i) {
      const std::size_t k = at(i, j);
      if (j == 0) {
        id[k] = bottom.ids[i], uv[k] = bottom.uv[i];
      } else if (j == nv) {
        id[k] = top.ids[i], uv[k] = top.uv[i];
      } else if (i == 0) {
        id[k] = left.ids[j], uv[k] = left.uv[j];
      } else if (i == nu) {
        id[k] = right.ids[j], uv[k] = right.uv[j];
      } else {
        const double s = static_cast<double>(i) / static_cast<double>(nu);
        const double t = static_cast<double>(j) / static_cast<double>(nv);
        uv[k] = (1 - t) * bottom.uv[i] + t * top.uv[i] + (1 - s) * left.uv[j] + s * right.uv[j] -
                ((1 - s) * (1 - t) * c00 + s * (1 - t) * c10 + (1 - s) * t * c01 + s * t * c11);
        id[k] = layout.add(uv[k]);
      }
    }
  }
  for (std::size_t j = 0; j < nv; ++j) {
    for (std::size_t i = 0; i < nu; ++i) {
      layout.quads.push_back({id[at(i, j)], id[at(i + 1, j)], id[at(i + 1, j + 1)], id[at(i, j + 1)]});
      const std::array<Vec2, 4> corners{uv[at(i, j)], uv[at(i + 1, j)], uv[at(i + 1, j + 1)], uv[at(i, j + 1)]};
      layout.quad_uv.push_back(0.25 * (corners[0] + corners[1] + corners[2] + corners[3]));
      layout.corner_uv.push_back(corners);
    }
  }
}

// Output boundary vertices first + c .. + c + n (cyclic) of a loop, as a side.
Side boundary_side(const Layout& layout, std::uint32_t offset, std::size_t loop_size, std::size_t first,
                   std::size_t count) {
  Side side;
  for (std::size_t k = 0; k <= count; ++k) {
    const std::uint32_t v = offset + static_cast<std::uint32_t>((first + k) % loop_size);
    side.ids.push_back(v);
    side.uv.push_back(layout.uv[v]);
  }
  return side;
}

// ---- the parameterised surface ------------------------------------------------------------

// tan(theta / 2) of a triangle's angle theta between edges of lengths l1 and l2 with dot product
// `cosine_scaled` = l1 l2 cos(theta), given twice the triangle's area (= l1 l2 sin(theta)):
// sin / (1 + cos), no trigonometric call.
double half_angle_tangent(double twice_area, double cosine_scaled, double l1, double l2) {
  const double lengths = l1 * l2, denominator = lengths + cosine_scaled;
  if (denominator > 1e-12 * lengths) return twice_area / denominator;
  return std::tan(0.5 * std::atan2(twice_area, cosine_scaled));  // theta near pi (or a zero edge)
}

// uv of every vertex with the boundary fixed and the interior solving sum_j w_ij (u_j - u_i) = 0
// with w_ij = m_ij + m_ji, Floater's mean-value weights symmetrised: positive, so the map is a
// bijection onto the convex boundary polygon (Tutte-Floater), and symmetric, so the interior
// system is positive definite: one sparse Cholesky factorisation (solve_spd(), harmonic_map.h)
// solves it for both coordinates. The matrix is assembled straight into compressed form from the
// edge rows (no triplets, no sort): w_ij is the sum over the (one or two) faces of edge ij of
// (tan(a_i / 2) + tan(a_j / 2)) / |x_i - x_j|, with a_i, a_j the face's angles at i and j. \pre every boundary vertex is in `loop` (one boundary loop).
std::vector<Vec2> symmetric_mean_value_map(const IndexedMesh& mesh, const DirectedEdges& edges,
                                           const std::vector<std::uint32_t>& loop,
                                           const std::vector<Vec2>& boundary_uv_by_vertex) {
  const std::size_t n = mesh.num_vertices();
  std::vector<Vec2> uv(n, Vec2::Zero());
  std::vector<int> unknown(n, 0);
  for (auto v : loop) {
    unknown[v] = -1;
    uv[v] = boundary_uv_by_vertex[v];
  }
  int m = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (unknown[v] >= 0) unknown[v] = m++;
  if (m == 0) return uv;
  const std::size_t mm = static_cast<std::size_t>(m);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
  // The full symmetric matrix over the unknowns, column c (vertex v) sorted by row: -w_vb for
  // the unknown neighbours b and the diagonal sum_b w_vb; the fixed neighbours go to the
  // right-hand side. Built in place (counts, then values): fresh memory costs page faults.
  Eigen::SparseMatrix<double> full(m, m);
  {
    int* outer = full.outerIndexPtr();
    outer[0] = 0;
    for (std::uint32_t v = 0; v < n; ++v) {
      const int c = unknown[v];
      if (c < 0) continue;
      int count = 1;
      for (std::uint32_t s = edges.row_begin(v); s < edges.row_end(v); ++s) count += unknown[edges.target(s)] >= 0;
      outer[c + 1] = outer[c] + count;
    }
    full.resizeNonZeros(outer[mm]);
  }
  {
    // Each face's share of the weight of its three edges, per directed edge slot.
    std::vector<double> share(edges.size(), 0.0);
    for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
      const std::uint32_t* t = mesh.face_begin(f);
      const Vec3& p0 = mesh.points[t[0]];
      const Vec3& p1 = mesh.points[t[1]];
      const Vec3& p2 = mesh.points[t[2]];
      const Vec3 e01 = p1 - p0, e12 = p2 - p1, e20 = p0 - p2;
      const double l01 = e01.norm(), l12 = e12.norm(), l20 = e20.norm(), twice_area = e01.cross(e20).norm();
      const double h0 = half_angle_tangent(twice_area, -e01.dot(e20), l01, l20),
                   h1 = half_angle_tangent(twice_area, -e12.dot(e01), l12, l01),
                   h2 = half_angle_tangent(twice_area, -e20.dot(e12), l20, l12);
      share[edges.corner_slot(f, 0)] = (h0 + h1) / std::max(l01, 1e-300);
      share[edges.corner_slot(f, 1)] = (h1 + h2) / std::max(l12, 1e-300);
      share[edges.corner_slot(f, 2)] = (h2 + h0) / std::max(l20, 1e-300);
    }
    int* inner = full.innerIndexPtr();
    double* values = full.valuePtr();
    for (std::uint32_t v = 0; v < n; ++v) {
      const int c = unknown[v];
      if (c < 0) continue;
      int k = full.outerIndexPtr()[c], diagonal = -1;
      double sum = 0;
      for (std::uint32_t s = edges.row_begin(v); s < edges.row_end(v); ++s) {
        const std::uint32_t b = edges.target(s);
        const auto twin = edges.slot(b, v);
        if (!twin) fail(ErrorKind::kInternal, "an interior vertex lies on a boundary edge");
        const double w = share[s] + share[*twin];
        sum += w;
        if (unknown[b] < 0) {
          rhs.row(c) += w * uv[b].transpose();
          continue;
        }
        if (diagonal < 0 && unknown[b] > c) {
          diagonal = k;
          inner[k++] = c;
        }
        inner[k] = unknown[b];
        values[k++] = -w;
      }
      if (diagonal < 0) {
        diagonal = k;
        inner[k++] = c;
      }
      values[diagonal] = sum;
    }
  }
  Eigen::MatrixXd x;
  try {
    x = solve_spd(std::move(full), rhs);
  } catch (const Error& e) {
    fail(ErrorKind::kSolver, std::string("the harmonic system: ") + e.what() + " (a disconnected surface?)");
  }
  for (std::size_t v = 0; v < n; ++v)
    if (unknown[v] >= 0) uv[v] = x.row(unknown[v]).transpose();
  return uv;
}

// The surface (with the cylinder cut open) mapped to [0, width] x [0, height], and the lift of
// uv points back to it. The cylinder's u is periodic. A point is located by walking across the
// triangles from the last located one (towards the edge of the most negative barycentric
// coordinate), so the template's vertices, lifted in layout order, each take a few steps and no
// search structure is built; a walk that leaves the domain or runs long falls back to a
// UvLocator built then. Not thread-safe (the walk's start is state): one Domain per call.
class Domain {
 public:
  Domain(EdgedMesh surface, const std::vector<Vec2>& boundary_uv_by_vertex, double width, double height, bool periodic,
         TemplateMapWeights weights)
      : mesh_(std::move(surface.mesh)), edges_(std::move(surface.edges)), width_(width), height_(height),
        periodic_(periodic) {
    // The order of disc_boundary_loop(): from the lowest boundary vertex, the mesh on the left.
    const auto& next = surface.next;
    if (next.empty()) fail(ErrorKind::kInternal, "the mapped surface has no boundary");
    std::vector<std::uint32_t> loop;
    for (std::uint32_t v = next.begin()->first; loop.empty() || v != loop.front(); v = next.at(v)) {
      loop.push_back(v);
      if (loop.size() > next.size()) fail(ErrorKind::kInternal, "the mapped surface's boundary does not close");
    }
    if (weights == TemplateMapWeights::kSymmetricMeanValue) {
      uv_ = symmetric_mean_value_map(mesh_, edges_, loop, boundary_uv_by_vertex);
    } else {
      DiscParamOptions options;
      std::vector<Vec2> fixed;
      fixed.reserve(loop.size());
      for (auto v : loop) fixed.push_back(boundary_uv_by_vertex[v]);
      options.boundary_uv = std::move(fixed);
      uv_ = parameterize_disc(mesh_, options).uv;
    }
    if (mesh_.num_faces() == 0) fail(ErrorKind::kInternal, "the mapped surface has no face");
    walk_limit_ = 64 + static_cast<std::size_t>(8 * std::sqrt(static_cast<double>(mesh_.num_faces())));
    hint_.assign(static_cast<std::size_t>(kHints) * kHints, kNoFace);
  }
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;

  struct Lifted {
    Vec3 point;
    Vec3 normal;         // of the input triangle it lies on (unit)
    std::uint32_t face;  // that triangle
  };
  Lifted lift(Vec2 p) const {
    if (periodic_) p.x() = wrap(p.x(), width_);
    const std::size_t cell = hint_cell(p);
    // The walk starts from whichever of the cell's hint and the last located face lies nearer to
    // p (by the centroid in uv): consecutive points are usually neighbours, a new row is not.
    std::uint32_t start = last_face_;
    if (hint_[cell] != kNoFace && hint_[cell] != last_face_ &&
        (centroid(hint_[cell]) - p).squaredNorm() < (centroid(last_face_) - p).squaredNorm())
      start = hint_[cell];
    std::optional<UvLocation> location = walk(p, start);
    if (!location) {
      if (!locator_) locator_.emplace(mesh_, uv_);
      location = locator_->locate(p);
    }
    if (!location) {
      const UvLocation nearest = locator_->locate_nearest(p);
      const std::uint32_t* t = mesh_.face_begin(nearest.face);
      const Vec2 q = nearest.barycentric[0] * uv_[t[0]] + nearest.barycentric[1] * uv_[t[1]] +
                     nearest.barycentric[2] * uv_[t[2]];
      if ((q - p).norm() > 1e-6 * (width_ + height_))
        fail(ErrorKind::kSolver, "a template vertex falls outside the parameter domain");
      location = nearest;
    }
    last_face_ = hint_[cell] = location->face;
    const std::uint32_t* t = mesh_.face_begin(location->face);
    const Vec3 &a = mesh_.points[t[0]], &b = mesh_.points[t[1]], &c = mesh_.points[t[2]];
    const Eigen::Vector3d& w = location->barycentric;
    return {w[0] * a + w[1] * b + w[2] * c, (b - a).cross(c - a).normalized(), location->face};
  }
  // Squared distance from p to triangle `face` of the mapped surface: an upper bound of its
  // distance to the surface (the mapped triangles are the input's, or parts of them).
  double squared_distance_to(const Vec3& p, std::uint32_t face) const {
    const std::uint32_t* t = mesh_.face_begin(face);
    return closest_point_on_triangle(p, mesh_.points[t[0]], mesh_.points[t[1]], mesh_.points[t[2]]).squared_distance;
  }
  // 3D length of the lifted segment a -> b (sampled).
  double lifted_length(const Vec2& a, const Vec2& b, int samples = 16) const {
    double length = 0;
    Vec3 prev = lift(a).point;
    for (int k = 1; k <= samples; ++k) {
      const Vec3 p = lift(a + (static_cast<double>(k) / samples) * (b - a)).point;
      length += (p - prev).norm();
      prev = p;
    }
    return length;
  }

 private:
  static double signed_area(const Vec2& a, const Vec2& b, const Vec2& c) {
    return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  }
  Vec2 centroid(std::uint32_t f) const {
    const std::uint32_t* t = mesh_.face_begin(f);
    return (uv_[t[0]] + uv_[t[1]] + uv_[t[2]]) / 3.0;
  }

  // The cell of p in a kHints x kHints grid over the domain: a walk starts from the last face
  // located in p's cell or the last one overall, whichever is nearer, so a jump (the next row of
  // the template, the cylinder's wrap) does not cross the whole domain.
  std::size_t hint_cell(const Vec2& p) const {
    auto index = [](double t) {
      return static_cast<std::size_t>(std::clamp(std::isfinite(t) ? t * kHints : 0.0, 0.0, kHints - 1.0));
    };
    return index(p.y() / height_) * kHints + index(p.x() / width_);
  }

  // The triangle holding p (barycentric coordinates >= -1e-10, as UvLocator::locate), found by
  // walking from face f; nullopt when the walk leaves the domain, meets a degenerate triangle
  // or takes more than walk_limit_ steps.
  std::optional<UvLocation> walk(const Vec2& p, std::uint32_t f) const {
    if (!p.allFinite()) return std::nullopt;
    for (std::size_t step = 0; step < walk_limit_; ++step) {
      const std::uint32_t* t = mesh_.face_begin(f);
      const Vec2 &a = uv_[t[0]], &b = uv_[t[1]], &c = uv_[t[2]];
      const double area = signed_area(a, b, c);
      if (std::abs(area) < 1e-300) return std::nullopt;
      const double l0 = signed_area(p, b, c) / area, l1 = signed_area(a, p, c) / area;
      const Eigen::Vector3d bc(l0, l1, 1 - l0 - l1);
      int k = 0;
      for (int j = 1; j < 3; ++j)
        if (bc[j] < bc[k]) k = j;
      if (bc[k] >= -1e-10) {
        Eigen::Vector3d clamped = bc.cwiseMax(0.0);
        clamped /= clamped.sum();
        return UvLocation{f, clamped};
      }
      // Across the edge opposite corner k, into the neighbour.
      const auto next = edges_.face(t[(k + 2) % 3], t[(k + 1) % 3]);
      if (!next) return std::nullopt;
      f = *next;
    }
    return std::nullopt;
  }

  IndexedMesh mesh_;
  DirectedEdges edges_;
  double width_, height_;
  bool periodic_;
  std::vector<Vec2> uv_;
  std::size_t walk_limit_ = 0;
  static constexpr int kHints = 32;
  static constexpr std::uint32_t kNoFace = std::numeric_limits<std::uint32_t>::max();
  mutable std::uint32_t last_face_ = 0;
  mutable std::vector<std::uint32_t> hint_;  // per cell: the last face located there, or kNoFace
  mutable std::optional<UvLocator> locator_;
};

double mean_edge(const std::vector<OutputLoop>& loops) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& l : loops)
    for (std::size_t k = 0; k < l.size(); ++k, ++n) sum += (l.position[(k + 1) % l.size()] - l.position[k]).norm();
  return n > 0 ? sum / static_cast<double>(n) : 1;
}

int edges_across(double length, double h) {
  return std::max(1, static_cast<int>(std::lround(length / h)));
}

// ---- rectangle and disc: the surface mapped to a rectangle ----------------------------------

struct RectangleMap {
  std::unique_ptr<Domain> domain;
  OutputLoop out;
  std::vector<Vec2> out_uv;  // per output boundary vertex
  double width = 0, height = 0;
};

// Corners at output boundary indices corner_out (into the 2G samples and midpoints of loop 0);
// side k (corner k -> k + 1) goes to the rectangle's side k by arc length.
RectangleMap map_to_rectangle(const SubmeshTask& task, const std::array<std::size_t, 4>& corner_out,
                              TemplateMapWeights weights) {
  RectangleMap map;
  EdgedMesh surface(task.surface);
  IndexedMesh& mesh = surface.mesh;
  const auto& next = surface.next;
  if (count_loops(next) != 1) fail(ErrorKind::kTopology, "the surface is not a disc");
  LoopArc arc = loop_arc(mesh, next, task.loops[0][0].from);
  map.out = output_loop(task, 0, arc, mesh);
  const double length = arc.length();
  std::array<double, 5> c{};
  for (int k = 0; k < 4; ++k) c[k] = map.out.arc[corner_out[k]];
  c[4] = c[0] + length;
  std::array<std::uint32_t, 4> corner_vertex{};
  const std::size_t unsplit = mesh.num_vertices();
  for (int k = 0; k < 4; ++k) corner_vertex[k] = boundary_vertex_at(mesh, arc, c[k]);
  if (mesh.num_vertices() != unsplit) surface = EdgedMesh(std::move(mesh));  // a corner split an edge
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < k; ++j)
      if (corner_vertex[k] == corner_vertex[j]) fail(ErrorKind::kInvalidInput, "two corners fall on one input vertex");
  map.width = 0.5 * ((c[1] - c[0]) + (c[3] - c[2]));
  map.height = 0.5 * ((c[2] - c[1]) + (c[4] - c[3]));
  const std::array<Vec2, 4> corner_uv{Vec2(0, 0), Vec2(map.width, 0), Vec2(map.width, map.height),
                                      Vec2(0, map.height)};
  auto side_uv = [&](double s) {
    s = c[0] + wrap(s - c[0], length);
    int k = 0;
    while (k < 3 && s >= c[k + 1]) ++k;
    const double f = std::clamp((s - c[k]) / (c[k + 1] - c[k]), 0.0, 1.0);
    return Vec2(corner_uv[k] + f * (corner_uv[(k + 1) % 4] - corner_uv[k]));
  };
  std::vector<Vec2> boundary_uv(mesh.num_vertices(), Vec2::Zero());
  for (std::size_t i = 0; i < arc.seq.size(); ++i) boundary_uv[arc.seq[i]] = side_uv(arc.cum[i]);
  for (int k = 0; k < 4; ++k) boundary_uv[corner_vertex[k]] = corner_uv[k];
  for (std::size_t k = 0; k < map.out.size(); ++k) map.out_uv.push_back(side_uv(map.out.arc[k]));
  for (int k = 0; k < 4; ++k) map.out_uv[corner_out[k]] = corner_uv[k];
  map.domain = std::make_unique<Domain>(std::move(surface), boundary_uv, map.width, map.height, false, weights);
  return map;
}

// ---- cylinder: the annulus cut along a seam and mapped to a periodic rectangle ---------------

struct CylinderMap {
  std::unique_ptr<Domain> domain;
  std::array<OutputLoop, 2> out;
  std::array<std::vector<double>, 2> out_u;  // u in [0, width] per output boundary vertex
  double width = 0, height = 0;
};

CylinderMap map_to_periodic_rectangle(const SubmeshTask& task, TemplateMapWeights weights) {
  CylinderMap map;
  const IndexedMesh& mesh = task.surface;
  const DirectedEdges face_of(mesh);
  const auto next = boundary_next(face_of);
  if (count_loops(next) != 2) fail(ErrorKind::kTopology, "the surface is not an annulus");
  const std::size_t n = mesh.num_vertices();
  const LoopArc probe0 = loop_arc(mesh, next, task.loops[0][0].from);
  const LoopArc probe1 = loop_arc(mesh, next, task.loops[1][0].from);
  if (probe0.index.count(task.loops[1][0].from))
    fail(ErrorKind::kInvalidInput, "both task loops lie on the same boundary loop");

  // The seam: a shortest interior edge path from loop 0 to loop 1 (Dijkstra, ties by vertex id).
  // Interior edges of v: v -> w whose twin w -> v exists, by increasing w.
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::int64_t> prev(n, -1);
  std::vector<char> on_loop1(n, 0);
  for (auto v : probe1.seq) on_loop1[v] = 1;
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (auto v : probe0.seq) {
    dist[v] = 0;
    queue.push({0, v});
  }
  std::int64_t end = -1;
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    if (on_loop1[v]) {
      end = v;
      break;
    }
    for (std::uint32_t slot = face_of.row_begin(v); slot < face_of.row_end(v); ++slot) {
      const std::uint32_t w = face_of.target(slot);
      if (!face_of.slot(w, v)) continue;  // a boundary edge
      const double length = (mesh.points[v] - mesh.points[w]).norm();
      if (d + length < dist[w]) {
        dist[w] = d + length;
        prev[w] = v;
        queue.push({dist[w], w});
      }
    }
  }
  if (end < 0) fail(ErrorKind::kTopology, "the two loops are not connected");
  std::vector<std::uint32_t> seam;
  for (std::int64_t v = end; v >= 0; v = prev[static_cast<std::size_t>(v)]) seam.push_back(static_cast<std::uint32_t>(v));
  std::reverse(seam.begin(), seam.end());
  const std::size_t k_end = seam.size() - 1;

  // Cut: every seam vertex gets a copy (id n + i), used by the faces on the right of the seam.
  std::map<std::pair<std::uint32_t, std::uint32_t>, bool> seam_edge;
  for (std::size_t i = 0; i < k_end; ++i) {
    seam_edge[{seam[i], seam[i + 1]}] = true;
    seam_edge[{seam[i + 1], seam[i]}] = true;
  }
  // The faces at v: one per edge out of v (the face on its left), by increasing face id.
  auto faces_at = [&](std::uint32_t v) {
    std::vector<std::uint32_t> faces;
    for (std::uint32_t slot = face_of.row_begin(v); slot < face_of.row_end(v); ++slot) faces.push_back(face_of.face_at(slot));
    std::sort(faces.begin(), faces.end());
    return faces;
  };
  IndexedMesh cut = mesh;
  std::map<std::uint32_t, std::size_t> seam_index;
  for (std::size_t i = 0; i <= k_end; ++i) seam_index[seam[i]] = i;
  for (std::size_t i = 0; i <= k_end; ++i) {
    const std::uint32_t v = seam[i];
    cut.points.push_back(mesh.points[v]);
    const std::uint32_t copy = static_cast<std::uint32_t>(n + i);
    // Fans of the faces around v, joined across non-seam interior edges at v.
    const std::vector<std::uint32_t> fan = faces_at(v);
    std::map<std::uint32_t, std::uint32_t> parent;
    for (auto f : fan) parent[f] = f;
    std::function<std::uint32_t(std::uint32_t)> find = [&](std::uint32_t f) {
      return parent[f] == f ? f : parent[f] = find(parent[f]);
    };
    for (auto f : fan) {
      const std::uint32_t* t = mesh.face_begin(f);
      for (int k = 0; k < 3; ++k) {
        if (t[k] != v) continue;
        const std::uint32_t w = t[(k + 1) % 3];  // edge v -> w of f; its twin w -> v
        if (seam_edge.count({v, w})) continue;
        if (const auto twin = face_of.face(w, v)) parent[find(f)] = find(*twin);
      }
    }
    std::vector<std::uint32_t> right;
    if (i > 0) right.push_back(face_of.face(seam[i], seam[i - 1]).value());
    if (i < k_end) right.push_back(face_of.face(seam[i + 1], seam[i]).value());
    for (auto f : fan) {
      bool on_right = false;
      for (auto r : right) on_right = on_right || find(f) == find(r);
      if (!on_right) continue;
      std::uint32_t* t = cut.face_vertices.data() + cut.face_offsets[f];
      for (int k = 0; k < 3; ++k)
        if (t[k] == v) t[k] = copy;
    }
  }

  const LoopArc arc0 = loop_arc(mesh, next, seam[0]);
  const LoopArc arc1 = loop_arc(mesh, next, seam[k_end]);
  const double l0 = arc0.length(), l1 = arc1.length();
  std::vector<double> seam_cum(k_end + 1, 0);
  for (std::size_t i = 1; i <= k_end; ++i)
    seam_cum[i] = seam_cum[i - 1] + (mesh.points[seam[i]] - mesh.points[seam[i - 1]]).norm();
  map.width = 0.5 * (l0 + l1);
  map.height = seam_cum[k_end];
  const double w = map.width, h = map.height;

  // Boundary uv along the cut loop: loop 0 (v = 0), the seam at u = w, loop 1 (v = h), the seam at u = 0.
  EdgedMesh cut_surface(std::move(cut));
  const auto& cut_next = cut_surface.next;
  auto original = [&](std::uint32_t v) { return v < n ? v : seam[v - n]; };
  std::uint32_t start = seam[0];
  for (std::uint32_t candidate : {seam[0], static_cast<std::uint32_t>(n)}) {
    auto it = cut_next.find(candidate);
    if (it != cut_next.end() && original(it->second) != seam[0] && arc0.index.count(original(it->second)) &&
        !seam_index.count(original(it->second)))
      start = candidate;
  }
  std::vector<Vec2> boundary_uv(cut_surface.mesh.num_vertices(), Vec2::Zero());
  int phase = 0;
  std::size_t visited = 0;
  std::uint32_t v = start;
  do {
    const std::uint32_t o = original(v);
    Vec2 uv;
    if (phase == 0) {
      if (v != start && o == seam[0]) {
        uv = Vec2(w, 0);
        phase = 1;
      } else {
        uv = Vec2(w * arc0.cum[arc0.index.at(o)] / l0, 0);
      }
    } else if (phase == 1) {
      if (o == seam[k_end]) {
        uv = Vec2(w, h);
        phase = 2;
      } else {
        uv = Vec2(w, seam_cum[seam_index.at(o)]);
      }
    } else if (phase == 2) {
      if (o == seam[k_end]) {
        uv = Vec2(0, h);
        phase = 3;
      } else {
        uv = Vec2(w * (1 - arc1.cum[arc1.index.at(o)] / l1), h);
      }
    } else {
      uv = Vec2(0, seam_cum[seam_index.at(o)]);
    }
    boundary_uv[v] = uv;
    auto it = cut_next.find(v);
    if (it == cut_next.end() || ++visited > cut_next.size()) fail(ErrorKind::kInternal, "the cut annulus is not a disc");
    v = it->second;
  } while (v != start);
  if (phase != 3 || visited != cut_next.size()) fail(ErrorKind::kInternal, "the cut annulus is not a disc");

  map.out[0] = output_loop(task, 0, arc0, mesh);
  map.out[1] = output_loop(task, 1, arc1, mesh);
  for (double s : map.out[0].arc) map.out_u[0].push_back(w * wrap(s, l0) / l0);
  for (double s : map.out[1].arc) map.out_u[1].push_back(w * (1 - wrap(s, l1) / l1));
  map.domain = std::make_unique<Domain>(std::move(cut_surface), boundary_uv, w, h, true, weights);
  return map;
}

// ---- checks -------------------------------------------------------------------------------------

void check_task(const SubmeshTask& task, std::size_t loops) {
  if (task.loops.size() != loops || task.midpoints.size() != loops)
    fail(ErrorKind::kInvalidInput, "the template needs " + std::to_string(loops) + " boundary loop(s), the task has " +
                                       std::to_string(task.loops.size()));
  for (std::size_t l = 0; l < loops; ++l) {
    if (task.loops[l].empty()) fail(ErrorKind::kInvalidInput, "loop " + std::to_string(l) + " has no sample");
    if (task.midpoints[l].size() != task.loops[l].size())
      fail(ErrorKind::kInvalidInput, "loop " + std::to_string(l) + " has not one midpoint per sample gap");
    for (const auto& s : task.loops[l])
      if (s.from >= task.surface.num_vertices() || s.to >= task.surface.num_vertices())
        fail(ErrorKind::kInvalidInput, "a sample names a vertex out of range");
  }
  for (const auto& p : task.surface.points)
    if (!p.allFinite()) fail(ErrorKind::kInvalidInput, "a surface point is not finite");
}

bool no_corners(const TemplateSpec& spec) {
  for (const auto& c : spec.corners)
    if (!c.empty()) return false;
  return true;
}

// The subdivided template laid out in the parameter domain, with the surface it lifts to.
struct Mapped {
  Layout layout;
  std::vector<OutputLoop> outs;  // the output boundary, loop by loop (flat indices in layout)
  std::unique_ptr<Domain> domain;
};

// kRectangle: one patch on the 4 sides. kDisc: corners chosen by count, a centre patch and a
// ring of 4 patches whose inner corners sit at the ring fraction of the rectangle.
Mapped layout_rectangle_or_disc(const SubmeshTask& task, const TemplateSpec& spec, const TemplateOptions& options) {
  Mapped mapped;
  Layout& layout = mapped.layout;
  const std::size_t g0 = task.loops[0].size();
  std::array<std::size_t, 4> corner_out{};
  std::array<std::size_t, 4> side_edges{};
  if (spec.kind == QuadTemplate::kRectangle) {
    if (spec.corners.size() != 1 || spec.corners[0].size() != 4)
      fail(ErrorKind::kInvalidInput, "a rectangle needs 4 corners on loop 0");
    const auto& c = spec.corners[0];
    for (int k = 0; k < 4; ++k)
      if (c[k] >= g0 || (k > 0 && c[k] <= c[k - 1]))
        fail(ErrorKind::kInvalidInput, "rectangle corners must be increasing sample indices of loop 0");
    std::vector<int> gaps(4);
    for (int k = 0; k < 4; ++k) gaps[k] = static_cast<int>((c[(k + 1) % 4] + g0 - c[k] - 1) % g0 + 1);
    template_strips(spec, {gaps});
    for (int k = 0; k < 4; ++k) {
      corner_out[k] = 2 * c[k];
      side_edges[k] = 2 * static_cast<std::size_t>(gaps[k]);
    }
  } else {
    if (!no_corners(spec)) fail(ErrorKind::kInvalidInput, "a disc takes no corners (they are chosen by count)");
    const TemplateStrips strips = template_strips(spec, {{static_cast<int>(g0)}});
    const std::size_t a = static_cast<std::size_t>(*strips.sigma[0]), b = static_cast<std::size_t>(*strips.sigma[1]);
    corner_out = {0, a, a + b, 2 * a + b};
    side_edges = {a, b, a, b};
  }
  RectangleMap rect = map_to_rectangle(task, corner_out, options.map_weights);
  mapped.domain = std::move(rect.domain);
  mapped.outs.push_back(std::move(rect.out));
  const OutputLoop& out = mapped.outs[0];
  const std::size_t n = out.size();
  for (std::size_t k = 0; k < n; ++k) layout.add(rect.out_uv[k], static_cast<std::int64_t>(k));
  std::array<Side, 4> outer;
  for (int k = 0; k < 4; ++k) outer[k] = boundary_side(layout, 0, n, corner_out[k], side_edges[k]);
  if (spec.kind == QuadTemplate::kRectangle) {
    add_patch(layout, outer[0], outer[1], reversed(outer[2]), reversed(outer[3]));
    return mapped;
  }
  // The 5-quad disc: inner corners at the ring fraction d of the rectangle.
  const double d = options.disc_ring_fraction, w = rect.width, h = rect.height;
  const std::array<Vec2, 4> inner_uv{Vec2(d * w, d * h), Vec2((1 - d) * w, d * h), Vec2((1 - d) * w, (1 - d) * h),
                                     Vec2(d * w, (1 - d) * h)};
  std::array<std::uint32_t, 4> inner{}, outer_corner{};
  for (int k = 0; k < 4; ++k) {
    inner[k] = layout.add(inner_uv[k]);
    outer_corner[k] = static_cast<std::uint32_t>(corner_out[k]);
  }
  int ring = 1;
  if (options.disc_ring_depth) {
    ring = *options.disc_ring_depth;
  } else {
    const double edge = task.edge_length > 0 ? task.edge_length : mean_edge(mapped.outs);
    double across = 0;
    for (int k = 0; k < 4; ++k) across += 0.25 * mapped.domain->lifted_length(layout.uv[outer_corner[k]], inner_uv[k]);
    ring = edges_across(across, edge);
  }
  std::array<Side, 4> radial, inner_side;
  for (int k = 0; k < 4; ++k) radial[k] = straight_side(layout, outer_corner[k], inner[k], ring);
  for (int k = 0; k < 4; ++k)
    inner_side[k] = straight_side(layout, inner[k], inner[(k + 1) % 4], static_cast<int>(side_edges[k]));
  for (int k = 0; k < 4; ++k) add_patch(layout, outer[k], radial[(k + 1) % 4], inner_side[k], radial[k]);
  add_patch(layout, inner_side[0], inner_side[1], reversed(inner_side[2]), reversed(inner_side[3]));
  return mapped;
}

// kOpenCylinder: one patch on the periodic rectangle; its left and right sides are the same
// column of vertices (the seam of the template, not of the cut).
Mapped layout_cylinder(const SubmeshTask& task, const TemplateSpec& spec, const TemplateOptions& options) {
  Mapped mapped;
  Layout& layout = mapped.layout;
  const std::size_t g0 = task.loops[0].size();
  if (!no_corners(spec)) fail(ErrorKind::kInvalidInput, "a cylinder takes no corners");
  template_strips(spec, {{static_cast<int>(g0)}, {static_cast<int>(task.loops[1].size())}});
  CylinderMap cyl = map_to_periodic_rectangle(task, options.map_weights);
  mapped.domain = std::move(cyl.domain);
  const std::size_t n = cyl.out[0].size();
  const double w = cyl.width, h = cyl.height;
  for (std::size_t k = 0; k < n; ++k) layout.add(Vec2(cyl.out_u[0][k], 0), static_cast<std::int64_t>(k));
  for (std::size_t k = 0; k < n; ++k) layout.add(Vec2(cyl.out_u[1][k], h), static_cast<std::int64_t>(n + k));
  // Bottom row: loop 0 from its vertex 0, unwrapped; top row: loop 1 backwards from the vertex
  // nearest in u to the bottom's first (least twist).
  Side bottom, top;
  const double b0 = cyl.out_u[0][0];
  std::size_t j0 = 0;
  double best = std::numeric_limits<double>::max();
  for (std::size_t m = 0; m < n; ++m) {
    const double du = std::abs(wrap(cyl.out_u[1][m] - b0 + 0.5 * w, w) - 0.5 * w);
    if (du < best) best = du, j0 = m;
  }
  const double t0 = b0 + wrap(cyl.out_u[1][j0] - b0 + 0.5 * w, w) - 0.5 * w;
  for (std::size_t i = 0; i <= n; ++i) {
    bottom.ids.push_back(static_cast<std::uint32_t>(i % n));
    bottom.uv.push_back(Vec2(i == n ? b0 + w : b0 + wrap(cyl.out_u[0][i] - b0, w), 0));
    const std::size_t m = (j0 + n - i % n) % n;
    top.ids.push_back(static_cast<std::uint32_t>(n + m));
    top.uv.push_back(Vec2(i == n ? t0 + w : t0 + wrap(cyl.out_u[1][m] - cyl.out_u[1][j0], w), h));
  }
  int rows = 1;
  if (options.cylinder_height) {
    rows = *options.cylinder_height;
  } else {
    const double edge = task.edge_length > 0 ? task.edge_length : mean_edge({cyl.out[0], cyl.out[1]});
    double across = 0;
    for (int q = 0; q < 8; ++q) {
      const double u = b0 + w * q / 8.0;
      across += mapped.domain->lifted_length(Vec2(u, 0), Vec2(u, h)) / 8;
    }
    rows = edges_across(across, edge);
  }
  Side left, right;
  left.ids.push_back(bottom.ids[0]);
  left.uv.push_back(bottom.uv[0]);
  for (int j = 1; j < rows; ++j) {
    const Vec2 p = bottom.uv[0] + (static_cast<double>(j) / rows) * (top.uv[0] - bottom.uv[0]);
    left.ids.push_back(layout.add(p));
    left.uv.push_back(p);
  }
  left.ids.push_back(top.ids[0]);
  left.uv.push_back(top.uv[0]);
  right = left;
  for (auto& p : right.uv) p.x() += w;
  add_patch(layout, bottom, right, top, left);
  mapped.outs = {std::move(cyl.out[0]), std::move(cyl.out[1])};
  return mapped;
}

// The deviation check of quad q (task.max_deviation > 0): its centre and edge midpoints within
// the allowed distance of the surface. The distance from a point to any one triangle of the
// surface bounds its distance to the surface from above, so a point within the limit of one
// triangle is within it. Tried in turn: the triangle that last passed (quads come in layout
// order, neighbours share triangles), then the triangle the point's uv lifts to (the facing
// check's centroid for the centre, the edge's uv midpoint as seen from the quad's patch for a
// midpoint); only a point within neither is measured exactly, with a tree over the task's
// surface built at the first such point. The decision is the exact one; the tree is rarely
// built (a surface that bends away between a template's vertices).
class DeviationCheck {
 public:
  DeviationCheck(const SubmeshTask& task, const Domain& domain)
      : task_(task), domain_(domain), limit2_(task.max_deviation * task.max_deviation) {}
  // The worst squared distance over quad q's five points (exact when above the limit).
  double worst(const std::array<Vec3, 4>& corner, const std::array<Vec2, 4>& corner_uv, std::uint32_t centre_face) {
    const Vec3 centre = 0.25 * (corner[0] + corner[1] + corner[2] + corner[3]);
    double worst = measure(centre, [&] { return centre_face; });
    for (int k = 0; k < 4; ++k) {
      const int n = (k + 1) % 4;
      const Vec3 mid = 0.5 * (corner[k] + corner[n]);
      worst = std::max(worst, measure(mid, [&] { return domain_.lift(0.5 * (corner_uv[k] + corner_uv[n])).face; }));
    }
    return worst;
  }
  double limit2() const { return limit2_; }

 private:
  template <class LiftedFace>
  double measure(const Vec3& p, LiftedFace&& lifted_face) {
    double bound = std::numeric_limits<double>::infinity();
    if (last_ != kNone) {
      bound = domain_.squared_distance_to(p, last_);
      if (bound <= limit2_) return bound;
    }
    const std::uint32_t face = lifted_face();
    if (face != last_) {
      bound = std::min(bound, domain_.squared_distance_to(p, face));
      if (bound <= limit2_) {
        last_ = face;
        return bound;
      }
    }
    if (!tree_) tree_.emplace(task_.surface);
    const ClosestPoint c = tree_->closest_point(p, hint_);
    hint_ = c.triangle;
    return std::min(bound, c.squared_distance);
  }

  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  const SubmeshTask& task_;
  const Domain& domain_;
  double limit2_;
  std::uint32_t last_ = kNone;  // the mapped surface's triangle that last passed
  std::optional<TriangleBVH> tree_;
  std::optional<std::uint32_t> hint_;
};

// Template vertices lifted to the surface (boundary vertices: the task's points exactly), and
// the validity check of every quad.
SubmeshQuads lift_and_check(const SubmeshTask& task, Mapped& mapped, QuadTemplate kind, const TemplateOptions& options) {
  Layout& layout = mapped.layout;
  std::vector<std::size_t> offset{0};
  for (const auto& o : mapped.outs) offset.push_back(offset.back() + o.size());
  SubmeshQuads result;
  result.points.resize(layout.uv.size());
  result.global_id.assign(layout.uv.size(), -1);
  for (std::size_t v = 0; v < layout.uv.size(); ++v) {
    const std::int64_t b = layout.boundary[v];
    if (b < 0) {
      result.points[v] = mapped.domain->lift(layout.uv[v]).point;
      continue;
    }
    std::size_t l = 0;
    while (static_cast<std::size_t>(b) >= offset[l + 1]) ++l;
    const std::size_t k = static_cast<std::size_t>(b) - offset[l];
    result.points[v] = mapped.outs[l].position[k];
    result.global_id[v] = mapped.outs[l].global_id[k];
  }
  result.quads = std::move(layout.quads);
  std::optional<DeviationCheck> deviation;
  if (task.max_deviation > 0) deviation.emplace(task, *mapped.domain);
  for (std::size_t q = 0; q < result.quads.size(); ++q) {
    const auto& f = result.quads[q];
    const Vec3 &a = result.points[f[0]], &b = result.points[f[1]], &c = result.points[f[2]], &d = result.points[f[3]];
    const double sj = quad_scaled_jacobian(a, b, c, d);
    if (!(sj > options.min_scaled_jacobian))
      fail(ErrorKind::kSolver, std::string(kind_name(kind)) + " template: quad " + std::to_string(q) +
                                   " has scaled Jacobian " + std::to_string(sj) + " (at most " +
                                   std::to_string(options.min_scaled_jacobian) + ")");
    const Domain::Lifted centre = mapped.domain->lift(layout.quad_uv[q]);
    if ((c - a).cross(d - b).dot(centre.normal) <= 0)
      fail(ErrorKind::kSolver, std::string(kind_name(kind)) + " template: quad " + std::to_string(q) +
                                   " faces against the surface");
    if (deviation) {
      const double worst = deviation->worst({a, b, c, d}, layout.corner_uv[q], centre.face);
      if (worst > deviation->limit2())
        fail(ErrorKind::kSolver, std::string(kind_name(kind)) + " template: quad " + std::to_string(q) + " lies " +
                                     std::to_string(std::sqrt(worst)) + " from the surface (allowed " +
                                     std::to_string(task.max_deviation) + ")");
    }
  }
  if (options.max_angle_rsd) {
    double sum = 0, sum2 = 0;
    std::size_t n = 0;
    for (const auto& f : result.quads)
      for (int k = 0; k < 4; ++k) {
        const Vec3 u = result.points[f[(k + 3) % 4]] - result.points[f[k]];
        const Vec3 v = result.points[f[(k + 1) % 4]] - result.points[f[k]];
        const double a = std::atan2(u.cross(v).norm(), u.dot(v));
        sum += a;
        sum2 += a * a;
        ++n;
      }
    const double mean = n > 0 ? sum / static_cast<double>(n) : 0;
    const double rsd = mean > 0 ? std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - mean * mean)) / mean : 0;
    if (rsd > *options.max_angle_rsd)
      fail(ErrorKind::kSolver, std::string(kind_name(kind)) + " template: corner-angle RSD " + std::to_string(rsd) +
                                   " above " + std::to_string(*options.max_angle_rsd) + " (too skewed)");
  }
  result.method = std::string("template-") + kind_name(kind);
  return result;
}

}  // namespace

TemplateStrips template_strips(const TemplateSpec& spec, const std::vector<std::vector<int>>& side_gaps) {
  auto bad = [](const std::string& what) { throw Error(ErrorKind::kInvalidInput, "template_strips: " + what); };
  for (const auto& loop : side_gaps)
    for (int g : loop)
      if (g < 1) bad("a side has no sample gap");
  TemplateStrips strips;
  switch (spec.kind) {
    case QuadTemplate::kRectangle: {
      if (side_gaps.size() != 1 || side_gaps[0].size() != 4) bad("a rectangle has 4 sides on one loop");
      const auto& g = side_gaps[0];
      if (g[0] != g[2] || g[1] != g[3])
        bad("opposite rectangle sides differ: " + std::to_string(g[0]) + ", " + std::to_string(g[1]) + ", " +
            std::to_string(g[2]) + ", " + std::to_string(g[3]) + " gaps");
      strips.n_strips = 2;
      strips.sides = {{{{0, 1}}, {{1, 1}}, {{0, 1}}, {{1, 1}}}};
      strips.sigma = {2 * g[0], 2 * g[1]};
      break;
    }
    case QuadTemplate::kDisc: {
      if (side_gaps.size() != 1 || side_gaps[0].size() != 1) bad("a disc has one loop taken as one side");
      const int g = side_gaps[0][0];
      if (g < 2) bad("a disc needs at least 2 sample gaps");
      strips.n_strips = 3;
      strips.sides = {{{{0, 2}, {1, 2}}}};
      strips.sigma = {(g + 1) / 2, g / 2, std::nullopt};
      break;
    }
    case QuadTemplate::kOpenCylinder: {
      if (side_gaps.size() != 2 || side_gaps[0].size() != 1 || side_gaps[1].size() != 1)
        bad("a cylinder has two loops, each one side");
      if (side_gaps[0][0] != side_gaps[1][0])
        bad("the cylinder's loops differ: " + std::to_string(side_gaps[0][0]) + " and " +
            std::to_string(side_gaps[1][0]) + " gaps");
      strips.n_strips = 2;
      strips.sides = {{{{0, 1}}}, {{{0, 1}}}};
      strips.sigma = {2 * side_gaps[0][0], std::nullopt};
      break;
    }
  }
  return strips;
}

SubmeshQuads quadrangulate_template(const SubmeshTask& task, const TemplateSpec& spec, const TemplateOptions& options) {
  if (!(options.min_scaled_jacobian >= -1 && options.min_scaled_jacobian < 1))
    fail(ErrorKind::kInvalidInput, "min_scaled_jacobian outside [-1, 1)");
  if (!(options.disc_ring_fraction > 0 && options.disc_ring_fraction < 0.5))
    fail(ErrorKind::kInvalidInput, "disc_ring_fraction outside (0, 0.5)");
  if ((options.disc_ring_depth && *options.disc_ring_depth < 1) || (options.cylinder_height && *options.cylinder_height < 1))
    fail(ErrorKind::kInvalidInput, "a free strip needs at least 1 edge");
  check_task(task, spec.kind == QuadTemplate::kOpenCylinder ? 2 : 1);

  if (options.max_angle_rsd && !(*options.max_angle_rsd > 0)) fail(ErrorKind::kInvalidInput, "max_angle_rsd must be > 0");
  Mapped mapped = spec.kind == QuadTemplate::kOpenCylinder ? layout_cylinder(task, spec, options)
                                                             : layout_rectangle_or_disc(task, spec, options);
  return lift_and_check(task, mapped, spec.kind, options);
}

}  // namespace dcquad
