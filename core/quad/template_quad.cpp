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

#include <Eigen/SparseCholesky>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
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

// The directed edges of an all-triangle mesh, sorted, with their face: edge a -> b of face f.
class DirectedEdges {
 public:
  explicit DirectedEdges(const IndexedMesh& mesh) {
    edges_.reserve(3 * mesh.num_faces());
    for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
      if (mesh.face_degree(f) != 3) fail(ErrorKind::kInvalidInput, "face " + std::to_string(f) + " is not a triangle");
      const std::uint32_t* v = mesh.face_begin(f);
      for (int k = 0; k < 3; ++k) {
        if (v[k] >= mesh.num_vertices()) fail(ErrorKind::kInvalidInput, "a face index is out of range");
        edges_.push_back({key(v[k], v[(k + 1) % 3]), static_cast<std::uint32_t>(f)});
      }
    }
    std::sort(edges_.begin(), edges_.end());
    for (std::size_t i = 1; i < edges_.size(); ++i)
      if (edges_[i].first == edges_[i - 1].first) fail(ErrorKind::kTopology, "an edge is used twice in the same direction");
  }
  std::optional<std::uint32_t> face(std::uint32_t a, std::uint32_t b) const {
    const std::uint64_t k = key(a, b);
    auto it = std::lower_bound(edges_.begin(), edges_.end(), std::make_pair(k, std::uint32_t{0}));
    if (it == edges_.end() || it->first != k) return std::nullopt;
    return it->second;
  }
  // Calls f(a, b, face) for every directed edge, in (a, b) order.
  template <class F>
  void for_each(F&& f) const {
    for (const auto& [k, face] : edges_) f(static_cast<std::uint32_t>(k >> 32), static_cast<std::uint32_t>(k), face);
  }

 private:
  static std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edges_;
};

// next[a] = b for every boundary edge a -> b (the surface on its left).
std::map<std::uint32_t, std::uint32_t> boundary_next(const DirectedEdges& edges) {
  std::map<std::uint32_t, std::uint32_t> next;
  edges.for_each([&](std::uint32_t a, std::uint32_t b, std::uint32_t) {
    if (edges.face(b, a)) return;
    if (!next.emplace(a, b).second)
      fail(ErrorKind::kTopology, "boundary vertex " + std::to_string(a) + " has two outgoing boundary edges");
  });
  return next;
}
std::map<std::uint32_t, std::uint32_t> boundary_next(const IndexedMesh& mesh) { return boundary_next(DirectedEdges(mesh)); }

// Number of boundary loops.
std::size_t count_loops(const std::map<std::uint32_t, std::uint32_t>& next) {
  std::map<std::uint32_t, bool> seen;  // boundary vertices only: small
  std::size_t loops = 0;
  for (const auto& [v0, unused] : next) {
    if (seen[v0]) continue;
    ++loops;
    std::uint32_t v = v0;
    for (std::size_t guard = 0; !seen[v] && guard <= next.size(); ++guard) {
      seen[v] = true;
      auto it = next.find(v);
      if (it == next.end()) fail(ErrorKind::kTopology, "a boundary does not close into a loop");
      v = it->second;
    }
  }
  return loops;
}

// One boundary loop walked from a start vertex, with the arc length at each vertex.
struct LoopArc {
  std::vector<std::uint32_t> seq;  // vertices in loop order, seq[0] = start
  std::vector<double> cum;         // #seq + 1: arc length at seq[i]; cum.back() = loop length
  std::map<std::uint32_t, std::size_t> index;

  double length() const { return cum.back(); }
  void reindex() {
    index.clear();
    for (std::size_t i = 0; i < seq.size(); ++i) index[seq[i]] = i;
  }
};

LoopArc loop_arc(const IndexedMesh& mesh, const std::map<std::uint32_t, std::uint32_t>& next, std::uint32_t start) {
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
      layout.quad_uv.push_back(0.25 * (uv[at(i, j)] + uv[at(i + 1, j)] + uv[at(i + 1, j + 1)] + uv[at(i, j + 1)]));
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

// uv of every vertex with the boundary fixed and the interior solving sum_j w_ij (u_j - u_i) = 0
// with w_ij = m_ij + m_ji, Floater's mean-value weights symmetrised: positive, so the map is a
// bijection onto the convex boundary polygon (Tutte-Floater), and symmetric, so the interior
// system is positive definite and one sparse Cholesky factorisation (Eigen SimplicialLDLT)
// solves it, about 10x faster than the LU of the non-symmetric system on 10^4 unknowns.
std::vector<Vec2> symmetric_mean_value_map(const IndexedMesh& mesh, const std::vector<std::uint32_t>& loop,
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
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(12 * mesh.num_faces() + static_cast<std::size_t>(m));
  std::vector<double> diagonal(static_cast<std::size_t>(m), 0.0);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
  auto couple = [&](std::uint32_t i, std::uint32_t j, double w) {  // w (u_i - u_j)^2 in the energy
    const int a = unknown[i], b = unknown[j];
    if (a >= 0) diagonal[static_cast<std::size_t>(a)] += w;
    if (b >= 0) diagonal[static_cast<std::size_t>(b)] += w;
    if (a >= 0 && b >= 0) {
      triplets.emplace_back(a, b, -w);
      triplets.emplace_back(b, a, -w);
    } else if (a >= 0) {
      rhs.row(a) += w * uv[j].transpose();
    } else if (b >= 0) {
      rhs.row(b) += w * uv[i].transpose();
    }
  };
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::uint32_t* t = mesh.face_begin(f);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = t[k], j = t[(k + 1) % 3], l = t[(k + 2) % 3];
      const Vec3 e1 = mesh.points[j] - mesh.points[i], e2 = mesh.points[l] - mesh.points[i];
      const double half_tan = std::tan(0.5 * std::atan2(e1.cross(e2).norm(), e1.dot(e2)));
      couple(i, j, half_tan / std::max(e1.norm(), 1e-300));
      couple(i, l, half_tan / std::max(e2.norm(), 1e-300));
    }
  }
  for (int r = 0; r < m; ++r) triplets.emplace_back(r, r, diagonal[static_cast<std::size_t>(r)]);
  Eigen::SparseMatrix<double> a(m, m);
  a.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  if (solver.info() != Eigen::Success) fail(ErrorKind::kSolver, "the harmonic system is singular (a disconnected surface?)");
  const Eigen::MatrixXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite()) fail(ErrorKind::kSolver, "the harmonic solve failed");
  for (std::size_t v = 0; v < n; ++v)
    if (unknown[v] >= 0) uv[v] = x.row(unknown[v]).transpose();
  return uv;
}

// The surface (with the cylinder cut open) mapped to [0, width] x [0, height], and the lift of
// uv points back to it. The cylinder's u is periodic.
class Domain {
 public:
  Domain(IndexedMesh mesh, const std::vector<Vec2>& boundary_uv_by_vertex, double width, double height, bool periodic,
         TemplateMapWeights weights)
      : mesh_(std::move(mesh)), width_(width), height_(height), periodic_(periodic) {
    // The order of disc_boundary_loop(): from the lowest boundary vertex, the mesh on the left.
    const auto next = boundary_next(mesh_);
    if (next.empty()) fail(ErrorKind::kInternal, "the mapped surface has no boundary");
    std::vector<std::uint32_t> loop;
    for (std::uint32_t v = next.begin()->first; loop.empty() || v != loop.front(); v = next.at(v)) {
      loop.push_back(v);
      if (loop.size() > next.size()) fail(ErrorKind::kInternal, "the mapped surface's boundary does not close");
    }
    if (weights == TemplateMapWeights::kSymmetricMeanValue) {
      uv_ = symmetric_mean_value_map(mesh_, loop, boundary_uv_by_vertex);
    } else {
      DiscParamOptions options;
      std::vector<Vec2> fixed;
      fixed.reserve(loop.size());
      for (auto v : loop) fixed.push_back(boundary_uv_by_vertex[v]);
      options.boundary_uv = std::move(fixed);
      uv_ = parameterize_disc(mesh_, options).uv;
    }
    locator_.emplace(mesh_, uv_);
  }
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;

  struct Lifted {
    Vec3 point;
    Vec3 normal;  // of the input triangle it lies on (unit)
  };
  Lifted lift(Vec2 p) const {
    if (periodic_) p.x() = wrap(p.x(), width_);
    auto location = locator_->locate(p);
    if (!location) {
      const UvLocation nearest = locator_->locate_nearest(p);
      const std::uint32_t* t = mesh_.face_begin(nearest.face);
      const Vec2 q = nearest.barycentric[0] * uv_[t[0]] + nearest.barycentric[1] * uv_[t[1]] +
                     nearest.barycentric[2] * uv_[t[2]];
      if ((q - p).norm() > 1e-6 * (width_ + height_))
        fail(ErrorKind::kSolver, "a template vertex falls outside the parameter domain");
      location = nearest;
    }
    const std::uint32_t* t = mesh_.face_begin(location->face);
    const Vec3 n = (mesh_.points[t[1]] - mesh_.points[t[0]]).cross(mesh_.points[t[2]] - mesh_.points[t[0]]);
    return {locator_->point(*location), n.normalized()};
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
  IndexedMesh mesh_;
  double width_, height_;
  bool periodic_;
  std::vector<Vec2> uv_;
  std::optional<UvLocator> locator_;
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
  IndexedMesh mesh = task.surface;
  const auto next = boundary_next(mesh);
  if (count_loops(next) != 1) fail(ErrorKind::kTopology, "the surface is not a disc");
  LoopArc arc = loop_arc(mesh, next, task.loops[0][0].from);
  map.out = output_loop(task, 0, arc, mesh);
  const double length = arc.length();
  std::array<double, 5> c{};
  for (int k = 0; k < 4; ++k) c[k] = map.out.arc[corner_out[k]];
  c[4] = c[0] + length;
  std::array<std::uint32_t, 4> corner_vertex{};
  for (int k = 0; k < 4; ++k) corner_vertex[k] = boundary_vertex_at(mesh, arc, c[k]);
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
  map.domain = std::make_unique<Domain>(std::move(mesh), boundary_uv, map.width, map.height, false, weights);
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
  std::vector<std::vector<std::pair<std::uint32_t, double>>> adjacent(n);
  face_of.for_each([&](std::uint32_t a, std::uint32_t b, std::uint32_t) {  // interior edges once
    if (a < b && face_of.face(b, a)) {
      const double w = (mesh.points[a] - mesh.points[b]).norm();
      adjacent[a].push_back({b, w});
      adjacent[b].push_back({a, w});
    }
  });
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::int64_t> prev(n, -1);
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
    if (probe1.index.count(v)) {
      end = v;
      break;
    }
    for (const auto& [w, length] : adjacent[v]) {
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
  std::vector<std::vector<std::uint32_t>> faces_at(n);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) faces_at[mesh.face_begin(f)[k]].push_back(static_cast<std::uint32_t>(f));
  IndexedMesh cut = mesh;
  std::map<std::uint32_t, std::size_t> seam_index;
  for (std::size_t i = 0; i <= k_end; ++i) seam_index[seam[i]] = i;
  for (std::size_t i = 0; i <= k_end; ++i) {
    const std::uint32_t v = seam[i];
    cut.points.push_back(mesh.points[v]);
    const std::uint32_t copy = static_cast<std::uint32_t>(n + i);
    // Fans of the faces around v, joined across non-seam interior edges at v.
    std::map<std::uint32_t, std::uint32_t> parent;
    for (auto f : faces_at[v]) parent[f] = f;
    std::function<std::uint32_t(std::uint32_t)> find = [&](std::uint32_t f) {
      return parent[f] == f ? f : parent[f] = find(parent[f]);
    };
    for (auto f : faces_at[v]) {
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
    for (auto f : faces_at[v]) {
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
  const auto cut_next = boundary_next(cut);
  auto original = [&](std::uint32_t v) { return v < n ? v : seam[v - n]; };
  std::uint32_t start = seam[0];
  for (std::uint32_t candidate : {seam[0], static_cast<std::uint32_t>(n)}) {
    auto it = cut_next.find(candidate);
    if (it != cut_next.end() && original(it->second) != seam[0] && arc0.index.count(original(it->second)) &&
        !seam_index.count(original(it->second)))
      start = candidate;
  }
  std::vector<Vec2> boundary_uv(cut.num_vertices(), Vec2::Zero());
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
  map.domain = std::make_unique<Domain>(std::move(cut), boundary_uv, w, h, true, weights);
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

// Template vertices lifted to the surface (boundary vertices: the task's points exactly), and
// the validity check of every quad.
SubmeshQuads lift_and_check(Mapped& mapped, QuadTemplate kind, const TemplateOptions& options) {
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
  for (std::size_t q = 0; q < result.quads.size(); ++q) {
    const auto& f = result.quads[q];
    const Vec3 &a = result.points[f[0]], &b = result.points[f[1]], &c = result.points[f[2]], &d = result.points[f[3]];
    const double sj = quad_scaled_jacobian(a, b, c, d);
    if (!(sj > options.min_scaled_jacobian))
      fail(ErrorKind::kSolver, std::string(kind_name(kind)) + " template: quad " + std::to_string(q) +
                                   " has scaled Jacobian " + std::to_string(sj) + " (at most " +
                                   std::to_string(options.min_scaled_jacobian) + ")");
    if ((c - a).cross(d - b).dot(mapped.domain->lift(layout.quad_uv[q]).normal) <= 0)
      fail(ErrorKind::kSolver, std::string(kind_name(kind)) + " template: quad " + std::to_string(q) +
                                   " faces against the surface");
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

  Mapped mapped = spec.kind == QuadTemplate::kOpenCylinder ? layout_cylinder(task, spec, options)
                                                             : layout_rectangle_or_disc(task, spec, options);
  return lift_and_check(mapped, spec.kind, options);
}

}  // namespace dcquad
