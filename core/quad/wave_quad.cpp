#include "core/quad/wave_quad.h"

#include <Eigen/SVD>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/fields/cross_field.h"
#include "core/geometry/quad_shape.h"
#include "core/geometry/triangle_bvh.h"
#include "core/param/harmonic_map.h"
#include "core/quad/wave_boundary.h"
#include "core/mesh/edge_key.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void refuse(const std::string& why) { throw Error(ErrorKind::kSolver, "wave: " + why); }
[[noreturn]] void invalid(const std::string& why) { throw Error(ErrorKind::kInvalidInput, "wave: " + why); }
[[noreturn]] void broken(const std::string& why) { throw Error(ErrorKind::kInternal, "wave result: " + why); }

std::uint64_t directed_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

double wrap_pi(double a) {  // to (-pi, pi]
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

// ---- the working mesh: the input, split 1:4 until fine enough --------------------------------

struct Work {
  IndexedMesh mesh;
  std::vector<double> arc;  // per vertex: arc length along the boundary loop from its vertex 0; NaN inside
  std::vector<std::uint32_t> parent;  // per face: the input face it lies in
  double loop_length = 0;
};

double mean_edge(const IndexedMesh& m) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto* v = m.face_begin(f);
    for (int k = 0; k < 3; ++k, ++n) sum += (m.points[v[(k + 1) % 3]] - m.points[v[k]]).norm();
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

Work split_1_to_4(const Work& in) {
  Work out;
  out.loop_length = in.loop_length;
  out.mesh.points = in.mesh.points;
  out.arc = in.arc;
  std::unordered_map<std::uint64_t, int> uses;
  for (std::size_t f = 0; f < in.mesh.num_faces(); ++f) {
    const auto* v = in.mesh.face_begin(f);
    for (int k = 0; k < 3; ++k) ++uses[edge_key(v[k], v[(k + 1) % 3])];
  }
  std::unordered_map<std::uint64_t, std::uint32_t> mid;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto [it, added] = mid.emplace(edge_key(a, b), static_cast<std::uint32_t>(out.mesh.points.size()));
    if (added) {
      out.mesh.points.push_back(0.5 * (in.mesh.points[a] + in.mesh.points[b]));
      double s = kNaN;
      if (uses[edge_key(a, b)] == 1) {  // a boundary edge, a -> b along the loop (face on the left)
        double d = in.arc[b] - in.arc[a];
        if (d < 0) d += in.loop_length;
        s = std::fmod(in.arc[a] + 0.5 * d, in.loop_length);
      }
      out.arc.push_back(s);
    }
    return it->second;
  };
  for (std::size_t f = 0; f < in.mesh.num_faces(); ++f) {
    const auto* v = in.mesh.face_begin(f);
    const std::uint32_t a = v[0], b = v[1], c = v[2];
    const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.mesh.add_face({a, ab, ca});
    out.mesh.add_face({ab, b, bc});
    out.mesh.add_face({ca, bc, c});
    out.mesh.add_face({ab, bc, ca});
    out.parent.insert(out.parent.end(), 4, in.parent[f]);
  }
  return out;
}

// ---- the output boundary: where its vertices lie along the input loop -----------------------

using OutputBoundary = WaveOutputBoundary;


// ---- the combed cross field ------------------------------------------------------------------

Vec3 quarter_turn(const Vec3& x, const Vec3& n, int k) {
  k = ((k % 4) + 4) % 4;
  const Vec3 y = n.cross(x);
  return k == 0 ? x : k == 1 ? y : k == 2 ? Vec3(-x) : Vec3(-y);
}

struct Frames {
  std::vector<Vec3> x, normal;  // per face: the combed cross axis X and the unit normal
};

// Angle of x about the edge direction e in the plane of normal n.
double angle_to_edge(const Vec3& x, const Vec3& e, const Vec3& n) { return std::atan2(n.cross(e).dot(x), e.dot(x)); }

Frames comb(const IndexedMesh& mesh, const CrossField& field) {
  const std::size_t nf = mesh.num_faces();
  Frames fr;
  fr.x = field.direction;
  fr.normal.resize(nf);
  std::unordered_map<std::uint64_t, std::uint32_t> face_of;
  for (std::size_t f = 0; f < nf; ++f) {
    const auto* v = mesh.face_begin(f);
    fr.normal[f] = (mesh.points[v[1]] - mesh.points[v[0]]).cross(mesh.points[v[2]] - mesh.points[v[0]]).normalized();
    for (int k = 0; k < 3; ++k) face_of[directed_key(v[k], v[(k + 1) % 3])] = static_cast<std::uint32_t>(f);
  }
  // Quarter turns that bring g's axis onto f's across their shared edge (a, b).
  auto matching = [&](std::uint32_t f, std::uint32_t g, const Vec3& e, double* residual) {
    const double d = angle_to_edge(fr.x[f], e, fr.normal[f]) - angle_to_edge(fr.x[g], e, fr.normal[g]);
    const int k = static_cast<int>(std::lround(d / (0.5 * kPi)));
    if (residual) *residual = std::abs(d - k * 0.5 * kPi);
    return ((k % 4) + 4) % 4;
  };
  std::vector<bool> seen(nf, false);
  std::deque<std::uint32_t> queue{0};
  seen[0] = true;
  std::size_t reached = 1;
  while (!queue.empty()) {
    const std::uint32_t f = queue.front();
    queue.pop_front();
    const auto* v = mesh.face_begin(f);
    for (int k = 0; k < 3; ++k) {
      const auto twin = face_of.find(directed_key(v[(k + 1) % 3], v[k]));
      if (twin == face_of.end() || seen[twin->second]) continue;
      const std::uint32_t g = twin->second;
      const Vec3 e = (mesh.points[v[(k + 1) % 3]] - mesh.points[v[k]]).normalized();
      fr.x[g] = quarter_turn(fr.x[g], fr.normal[g], matching(f, g, e, nullptr));
      seen[g] = true;
      ++reached;
      queue.push_back(g);
    }
  }
  if (reached != nf) refuse("the submesh's triangles are not edge-connected");
  std::size_t mismatched = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    const auto* v = mesh.face_begin(f);
    for (int k = 0; k < 3; ++k) {
      const auto twin = face_of.find(directed_key(v[(k + 1) % 3], v[k]));
      if (twin == face_of.end() || twin->second < f) continue;
      const Vec3 e = (mesh.points[v[(k + 1) % 3]] - mesh.points[v[k]]).normalized();
      if (matching(static_cast<std::uint32_t>(f), twin->second, e, nullptr) != 0) ++mismatched;
    }
  }
  // The field's own index count includes the angle defect; what a single chart needs is a field
  // that combs without a mismatch (the uv map is then checked for folds).
  if (mismatched > 0)
    refuse("the cross field does not comb over the disc (" + std::to_string(mismatched) + " mismatched edges, " +
           std::to_string(field.singularities.size()) + " singular vertices): this slice extracts singularity-free charts only");
  return fr;
}

// ---- the wave --------------------------------------------------------------------------------

using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;

Vec4 flatten(const Eigen::Matrix2d& m) { return Vec4(m(0, 0), m(0, 1), m(1, 0), m(1, 1)); }
Eigen::Matrix2d unflatten(const Vec4& f) {
  Eigen::Matrix2d m;
  m << f[0], f[1], f[2], f[3];
  return m;
}
Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}
// f = (cos t cos p, cos t sin p, sin t cos p, sin t sin p): F = a b^T, a = (cos t, sin t), b = (cos p, sin p).
Vec4 wave(double theta, double phi) {
  return Vec4(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), std::sin(theta) * std::cos(phi),
              std::sin(theta) * std::sin(phi));
}
// T: the phases advance by (dt, dp): F -> R(dt) F R(dp)^T (eq. 16 is the case dp = 0).
Mat4 advance(double dt, double dp) {
  Mat4 t;
  for (int c = 0; c < 4; ++c) t.col(c) = flatten(rotation(dt) * unflatten(Vec4::Unit(c)) * rotation(dp).transpose());
  return t;
}
// P_k: a wave in a frame turned by k quarters (X' = R^k X) expressed in the unturned frame. One
// quarter: t = -p', p = t', i.e. F = S F'^T with S = diag(1, -1).
Mat4 matching_matrix(int k) {
  Mat4 p = Mat4::Identity();
  Mat4 one;
  const Eigen::Matrix2d s = Eigen::Vector2d(1, -1).asDiagonal();
  for (int c = 0; c < 4; ++c) one.col(c) = flatten(s * unflatten(Vec4::Unit(c)).transpose());
  for (int i = 0; i < ((k % 4) + 4) % 4; ++i) p = one * p;
  return p;
}

struct Edge {
  std::uint32_t i, j;
  int k;              // j's frame = i's frame turned by k quarters
  Eigen::Vector2d d;  // predicted (u, v) advance from i to j in i's frame (phase / pi)
};

}  // namespace

void check_submesh_quads(const SubmeshTask& task, const SubmeshQuads& quads, double min_scaled_jacobian) {
  const std::size_t np = quads.points.size();
  if (quads.global_id.size() != np) broken("global_id has " + std::to_string(quads.global_id.size()) + " entries for " + std::to_string(np) + " points");
  if (!quads.triangles.empty()) broken(std::to_string(quads.triangles.size()) + " faces are not quads");
  if (quads.quads.empty()) broken("no quad");
  for (std::size_t p = 0; p < np; ++p)
    if (!quads.points[p].allFinite()) broken("point " + std::to_string(p) + " is not finite");
  std::unordered_map<std::uint64_t, int> directed;
  std::vector<int> used(np, 0);
  for (std::size_t q = 0; q < quads.quads.size(); ++q) {
    const auto& f = quads.quads[q];
    for (int k = 0; k < 4; ++k) {
      if (f[k] >= np) broken("quad " + std::to_string(q) + " names point " + std::to_string(f[k]) + " of " + std::to_string(np));
      for (int l = 0; l < k; ++l)
        if (f[l] == f[k]) broken("quad " + std::to_string(q) + " repeats a vertex (not a quad)");
    }
    for (int k = 0; k < 4; ++k) {
      ++used[f[k]];
      if (++directed[directed_key(f[k], f[(k + 1) % 4])] > 1)
        broken("edge " + std::to_string(f[k]) + "-" + std::to_string(f[(k + 1) % 4]) + " is used twice in the same direction (a fold or a non-manifold edge)");
    }
  }
  for (std::size_t p = 0; p < np; ++p)
    if (used[p] == 0) broken("point " + std::to_string(p) + " is used by no quad");
  std::size_t boundary_edges = 0, edges = 0;
  for (const auto& [key, n] : directed) {
    const auto a = static_cast<std::uint32_t>(key >> 32), b = static_cast<std::uint32_t>(key & 0xffffffffu);
    const bool twin = directed.count(directed_key(b, a)) > 0;
    if (!twin) ++boundary_edges, ++edges;
    else if (a < b) ++edges;
  }
  // The boundary: exactly the task's samples and midpoints, in loop order.
  std::unordered_map<std::uint32_t, Vec3> task_position;
  for (std::size_t l = 0; l < task.loops.size(); ++l)
    for (std::size_t k = 0; k < task.loops[l].size(); ++k) {
      task_position[task.loops[l][k].point.global_id] = task.loops[l][k].point.position;
      if (l < task.midpoints.size() && k < task.midpoints[l].size()) task_position[task.midpoints[l][k].global_id] = task.midpoints[l][k].position;
    }
  std::unordered_map<std::uint32_t, std::uint32_t> vertex_of;
  for (std::uint32_t p = 0; p < np; ++p) {
    const std::int64_t g = quads.global_id[p];
    if (g < 0) continue;
    const auto it = task_position.find(static_cast<std::uint32_t>(g));
    if (g > 0xffffffffLL || it == task_position.end()) broken("point " + std::to_string(p) + " carries global id " + std::to_string(g) + ", not one of the task's");
    if (!vertex_of.emplace(static_cast<std::uint32_t>(g), p).second) broken("global id " + std::to_string(g) + " is on two points");
    if (quads.points[p] != it->second) broken("point " + std::to_string(p) + " (global id " + std::to_string(g) + ") moved off the task's position");
  }
  std::size_t expected = 0;
  for (std::size_t l = 0; l < task.loops.size(); ++l) {
    if (l >= task.midpoints.size() || task.midpoints[l].size() != task.loops[l].size()) broken("loop " + std::to_string(l) + " has not one midpoint per sample gap");
    std::vector<std::uint32_t> ids;
    for (std::size_t k = 0; k < task.loops[l].size(); ++k) {
      ids.push_back(task.loops[l][k].point.global_id);
      ids.push_back(task.midpoints[l][k].global_id);
    }
    expected += ids.size();
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const auto a = vertex_of.find(ids[k]), b = vertex_of.find(ids[(k + 1) % ids.size()]);
      if (a == vertex_of.end()) broken("boundary point " + std::to_string(ids[k]) + " of loop " + std::to_string(l) + " is missing");
      if (b == vertex_of.end()) broken("boundary point " + std::to_string(ids[(k + 1) % ids.size()]) + " of loop " + std::to_string(l) + " is missing");
      if (!directed.count(directed_key(a->second, b->second)) || directed.count(directed_key(b->second, a->second)))
        broken("loop " + std::to_string(l) + ": output boundary edge " + std::to_string(k) + " (" + std::to_string(ids[k]) + "-" +
               std::to_string(ids[(k + 1) % ids.size()]) + ") is not a boundary edge of the quads");
    }
  }
  if (boundary_edges != expected)
    broken(std::to_string(boundary_edges) + " boundary edges for " + std::to_string(expected) + " task boundary edges (an open edge inside, or wrong counts)");
  const long euler = static_cast<long>(np) - static_cast<long>(edges) + static_cast<long>(quads.quads.size());
  if (euler != 2 - static_cast<long>(task.loops.size()))
    broken("Euler characteristic " + std::to_string(euler) + " for " + std::to_string(task.loops.size()) + " boundary loop(s)");
  // Shape and position against the surface.
  const TriangleBVH surface(task.surface);
  if (surface.empty()) broken("the task has no surface triangle");
  for (std::size_t q = 0; q < quads.quads.size(); ++q) {
    const auto& f = quads.quads[q];
    const Vec3 &a = quads.points[f[0]], &b = quads.points[f[1]], &c = quads.points[f[2]], &d = quads.points[f[3]];
    const double sj = quad_scaled_jacobian(a, b, c, d);
    if (!(sj > min_scaled_jacobian))
      broken("quad " + std::to_string(q) + " is degenerate or flipped (scaled Jacobian " + std::to_string(sj) + ", at most " + std::to_string(min_scaled_jacobian) + ")");
    const Vec3 centroid = 0.25 * (a + b + c + d);
    const ClosestPoint cp = surface.closest_point(centroid);
    const auto* t = task.surface.face_begin(surface.triangle_to_face(cp.triangle));
    const Vec3 n = (task.surface.points[t[1]] - task.surface.points[t[0]]).cross(task.surface.points[t[2]] - task.surface.points[t[0]]);
    if ((c - a).cross(d - b).dot(n) <= 0) broken("quad " + std::to_string(q) + " faces against the surface");
    if (task.max_deviation > 0) {
      const std::array<Vec3, 5> probes{centroid, 0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + d), 0.5 * (d + a)};
      for (const Vec3& p : probes) {
        const double dist = std::sqrt(surface.closest_point(p).squared_distance);
        if (dist > task.max_deviation)
          broken("quad " + std::to_string(q) + " deviates " + std::to_string(dist) + " from the surface (allowed " + std::to_string(task.max_deviation) + ")");
      }
    }
  }
}

namespace {

// ---- the steps of quadrangulate_wave ---------------------------------------------------------

const std::array<Eigen::Vector2i, 4> kStep{Eigen::Vector2i(1, 0), Eigen::Vector2i(0, 1), Eigen::Vector2i(-1, 0),
                                           Eigen::Vector2i(0, -1)};

// The output boundary as a unit-step lattice polygon in the combed field (eq. 15-16 with f(p0)
// fixed): output edge k runs from lattice[k] along kStep[dir[k]].
struct Layout {
  std::vector<int> dir;                    // #out: quarter turns of the combed X
  std::vector<Eigen::Vector2i> lattice;    // #out + 1, lattice[#out] == lattice[0]
  std::map<std::pair<int, int>, std::uint32_t> boundary_at;  // lattice point -> output index
  double mu = 0, eta = 0;                  // mean output edge along X and along Y
  // (u, v) of an arc position of the loop.
  Eigen::Vector2d uv_at(const OutputBoundary& out, double arc) const {
    const double s = out.index_of(arc);
    const std::size_t k = std::min(static_cast<std::size_t>(s), dir.size() - 1);
    return lattice[k].cast<double>() + (s - static_cast<double>(k)) * kStep[static_cast<std::size_t>(dir[k])].cast<double>();
  }
};

// Every output edge gets the axis of the combed cross nearest to its chord, in the boundary face
// under the middle of the edge. \throw (refuse) unless the polygon turns 4 quarter turns, closes
// and is simple.
Layout boundary_layout(const IndexedMesh& mesh, const std::vector<double>& arc, double length, const Frames& frames,
                       const OutputBoundary& out) {
  std::unordered_map<std::uint64_t, std::uint32_t> face_of;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto* v = mesh.face_begin(f);
    for (int k = 0; k < 3; ++k) face_of[directed_key(v[k], v[(k + 1) % 3])] = static_cast<std::uint32_t>(f);
  }
  std::vector<std::pair<double, std::uint32_t>> by_arc;  // boundary vertices in loop order
  for (std::uint32_t v = 0; v < mesh.num_vertices(); ++v)
    if (!std::isnan(arc[v])) by_arc.emplace_back(arc[v], v);
  std::sort(by_arc.begin(), by_arc.end());
  const std::size_t n = out.points.size();
  Layout layout;
  layout.dir.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double next = k + 1 < n ? out.arc[k + 1] : out.arc[0] + length;
    const double middle = std::fmod(0.5 * (out.arc[k] + next), length);
    auto it = std::upper_bound(by_arc.begin(), by_arc.end(), std::make_pair(middle, std::numeric_limits<std::uint32_t>::max()));
    const std::uint32_t b = it == by_arc.end() ? by_arc.front().second : it->second;
    const std::uint32_t a = it == by_arc.begin() ? by_arc.back().second : std::prev(it)->second;
    const auto face = face_of.find(directed_key(a, b));
    if (face == face_of.end() || face_of.count(directed_key(b, a))) refuse("the boundary loop is broken");
    const std::uint32_t f = face->second;
    const Vec3 chord = out.points[(k + 1) % n].position - out.points[k].position;
    const Vec3 x = frames.x[f], y = frames.normal[f].cross(x);
    const double angle = std::atan2(chord.dot(y), chord.dot(x));
    layout.dir[k] = ((static_cast<int>(std::lround(angle / (0.5 * kPi))) % 4) + 4) % 4;
  }
  int turning = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const int t = (layout.dir[(k + 1) % n] - layout.dir[k] + 4) % 4;
    if (t == 2) refuse("the output boundary turns back at point " + std::to_string(out.points[(k + 1) % n].global_id));
    turning += t == 1 ? 1 : t == 3 ? -1 : 0;
  }
  if (turning != 4) refuse("the boundary turns " + std::to_string(turning) + " quarter turns in the field (4 for a chart)");
  layout.lattice.assign(n + 1, Eigen::Vector2i::Zero());
  for (std::size_t k = 0; k < n; ++k) layout.lattice[k + 1] = layout.lattice[k] + kStep[static_cast<std::size_t>(layout.dir[k])];
  if (layout.lattice[n] != Eigen::Vector2i::Zero())
    refuse("the boundary counts do not close into a chart (gap " + std::to_string(layout.lattice[n].x()) + ", " +
           std::to_string(layout.lattice[n].y()) + " edges): the counts need interior singularities");
  for (std::size_t k = 0; k < n; ++k)
    if (!layout.boundary_at.emplace(std::make_pair(layout.lattice[k].x(), layout.lattice[k].y()), static_cast<std::uint32_t>(k)).second)
      refuse("the boundary polygon touches itself at output point " + std::to_string(out.points[k].global_id));
  // The sizes (one half period of the wave each).
  std::array<double, 2> sum{0, 0}, count{0, 0};
  for (std::size_t k = 0; k < n; ++k) {
    sum[static_cast<std::size_t>(layout.dir[k] % 2)] += (out.points[(k + 1) % n].position - out.points[k].position).norm();
    count[static_cast<std::size_t>(layout.dir[k] % 2)] += 1;
  }
  layout.mu = sum[0] / count[0];
  layout.eta = sum[1] / count[1];
  if (!(layout.mu > 0 && layout.eta > 0)) refuse("an output boundary direction has zero length");
  return layout;
}

// Per edge: the frames' matching and the field's predicted phase advance, from vertex frames
// (the combed X averaged over the incident faces, in the vertex's tangent plane).
std::vector<Edge> edge_predictions(const IndexedMesh& mesh, const Frames& frames, double mu, double eta) {
  const std::size_t nv = mesh.num_vertices(), nf = mesh.num_faces();
  std::vector<Vec3> vx(nv, Vec3::Zero()), vn(nv, Vec3::Zero());
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      vx[mesh.face_begin(f)[k]] += frames.x[f];
      vn[mesh.face_begin(f)[k]] += frames.normal[f];
    }
  for (std::uint32_t v = 0; v < nv; ++v) {
    vn[v].normalize();
    vx[v] -= vx[v].dot(vn[v]) * vn[v];
    if (!(vx[v].norm() > 1e-9)) refuse("the field cancels at vertex " + std::to_string(v));
    vx[v].normalize();
  }
  std::vector<Edge> edges;
  std::unordered_map<std::uint64_t, bool> seen;
  for (std::size_t f = 0; f < nf; ++f) {
    const auto* fv = mesh.face_begin(f);
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t i = fv[c], j = fv[(c + 1) % 3];
      if (!seen.emplace(edge_key(i, j), true).second) continue;
      const Vec3 n = (vn[i] + vn[j]).normalized();
      const Vec3 xi = (vx[i] - vx[i].dot(n) * n).normalized(), xj = (vx[j] - vx[j].dot(n) * n).normalized();
      const int k = ((static_cast<int>(std::lround(std::atan2(n.dot(xi.cross(xj)), xi.dot(xj)) / (0.5 * kPi))) % 4) + 4) % 4;
      const Vec3 x = (xi + quarter_turn(xj, n, -k)).normalized(), y = n.cross(x);
      const Vec3 e = mesh.points[j] - mesh.points[i];
      edges.push_back({i, j, k, Eigen::Vector2d(x.dot(e) / mu, y.dot(e) / eta)});
    }
  }
  return edges;
}

// The wave: argmin sum_e |P_k f_j - T f_i|^2 over the inner vertices (index >= 0), the others
// fixed at their value in f.
void solve_wave(const std::vector<Edge>& edges, const std::vector<int>& index, int n_free, std::vector<Vec4>& f) {
  if (n_free == 0) return;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(4 * n_free);
  auto add_block = [&](int r, int c, const Mat4& m) {
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        if (m(a, b) != 0) triplets.emplace_back(4 * r + a, 4 * c + b, m(a, b));
  };
  for (const Edge& e : edges) {
    const Mat4 t = advance(kPi * e.d.x(), kPi * e.d.y()), p = matching_matrix(e.k);
    const int i = index[e.i], j = index[e.j];
    if (i >= 0) add_block(i, i, Mat4::Identity());
    if (j >= 0) add_block(j, j, Mat4::Identity());
    if (i >= 0 && j >= 0) {
      add_block(i, j, -t.transpose() * p);
      add_block(j, i, -p.transpose() * t);
    } else if (i >= 0) {
      rhs.segment<4>(4 * i) += t.transpose() * p * f[e.j];
    } else if (j >= 0) {
      rhs.segment<4>(4 * j) += p.transpose() * t * f[e.i];
    }
  }
  Eigen::SparseMatrix<double> m(4 * n_free, 4 * n_free);
  m.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
  if (solver.info() != Eigen::Success) refuse("the wave system could not be factorised");
  const Eigen::VectorXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite()) refuse("the wave solve failed");
  for (std::size_t v = 0; v < index.size(); ++v)
    if (index[v] >= 0) f[v] = x.segment<4>(4 * index[v]);
}

// The parameterisation: least-squares integration of the wave's phase differences, at the
// representative of the wave's period lattice nearest to the field's prediction, on edges whose
// two ends are clean (F nearly rank 1); of the prediction elsewhere. uv of the boundary vertices
// (index < 0) is fixed. One chart: every matching must be the identity here.
void integrate_uv(const std::vector<Edge>& edges, const std::vector<Vec4>& f, double clean_residual,
                  const std::vector<int>& index, int n_free, std::vector<Eigen::Vector2d>& uv) {
  const std::size_t nv = f.size();
  std::vector<double> theta(nv), phi(nv);
  std::vector<bool> clean(nv);
  for (std::size_t v = 0; v < nv; ++v) {  // F = sigma1 a b^T + ..., a = (cos t, sin t), b = (cos p, sin p)
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(unflatten(f[v]), Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector2d s = svd.singularValues();
    clean[v] = s[0] > 1e-6 && s[1] < clean_residual * s[0];
    theta[v] = std::atan2(svd.matrixU()(1, 0), svd.matrixU()(0, 0));
    phi[v] = std::atan2(svd.matrixV()(1, 0), svd.matrixV()(0, 0));
  }
  if (n_free == 0) return;
  std::vector<Eigen::Triplet<double>> lap;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n_free, 2);
  for (const Edge& e : edges) {
    if (e.k != 0) refuse("the vertex frames turn across edge " + std::to_string(e.i) + "-" + std::to_string(e.j));
    Eigen::Vector2d d = e.d;
    if (clean[e.i] && clean[e.j]) {
      const Eigen::Vector2d predicted = kPi * e.d;
      double best = std::numeric_limits<double>::max();
      for (int c = 0; c < 2; ++c) {  // the period lattice: (2 pi, 0), (0, 2 pi), (pi, pi)
        const Eigen::Vector2d raw(theta[e.j] - theta[e.i] + c * kPi, phi[e.j] - phi[e.i] + c * kPi);
        const Eigen::Vector2d rep(predicted.x() + wrap_pi(raw.x() - predicted.x()), predicted.y() + wrap_pi(raw.y() - predicted.y()));
        if ((rep - predicted).norm() < best) best = (rep - predicted).norm(), d = rep / kPi;
      }
    }
    const int i = index[e.i], j = index[e.j];
    if (i >= 0) {
      lap.emplace_back(i, i, 1.0);
      rhs.row(i) -= d.transpose();
    }
    if (j >= 0) {
      lap.emplace_back(j, j, 1.0);
      rhs.row(j) += d.transpose();
    }
    if (i >= 0 && j >= 0) {
      lap.emplace_back(i, j, -1.0);
      lap.emplace_back(j, i, -1.0);
    } else if (i >= 0) {
      rhs.row(i) += uv[e.j].transpose();
    } else if (j >= 0) {
      rhs.row(j) += uv[e.i].transpose();
    }
  }
  Eigen::SparseMatrix<double> l(n_free, n_free);
  l.setFromTriplets(lap.begin(), lap.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(l);
  if (solver.info() != Eigen::Success) refuse("the parameterisation could not be factorised");
  const Eigen::MatrixXd x = solver.solve(rhs);
  if (!x.allFinite()) refuse("the parameterisation solve failed");
  for (std::size_t v = 0; v < nv; ++v)
    if (index[v] >= 0) uv[v] = x.row(index[v]).transpose();
}

// The quads: the unit lattice cells inside the boundary polygon; inner lattice points lifted
// through the (fold-free) uv map, boundary ones the task's points.
SubmeshQuads extract(const IndexedMesh& mesh, const std::vector<Eigen::Vector2d>& uv, const Layout& layout,
                     const OutputBoundary& out) {
  const std::size_t n = out.points.size();
  std::map<int, std::vector<int>> crossings;  // per row y: x of the vertical boundary edges over [y, y + 1]
  for (std::size_t k = 0; k < n; ++k)
    if (layout.dir[k] % 2 == 1) crossings[std::min(layout.lattice[k].y(), layout.lattice[k + 1].y())].push_back(layout.lattice[k].x());
  SubmeshQuads result;
  for (std::size_t k = 0; k < n; ++k) {
    result.points.push_back(out.points[k].position);
    result.global_id.push_back(out.points[k].global_id);
  }
  const UvLocator locator(mesh, uv);
  std::map<std::pair<int, int>, std::uint32_t> inner_at;
  auto vertex_at = [&](int x, int y) {
    const auto b = layout.boundary_at.find({x, y});
    if (b != layout.boundary_at.end()) return b->second;
    const auto [it, added] = inner_at.emplace(std::make_pair(x, y), static_cast<std::uint32_t>(result.points.size()));
    if (added) {
      const auto where = locator.locate(Eigen::Vector2d(static_cast<double>(x), static_cast<double>(y)));
      if (!where) refuse("lattice point (" + std::to_string(x) + ", " + std::to_string(y) + ") lies outside the parameterisation");
      result.points.push_back(locator.point(*where));
      result.global_id.push_back(-1);
    }
    return it->second;
  };
  for (auto& [y, xs] : crossings) {
    std::sort(xs.begin(), xs.end());
    if (xs.size() % 2 != 0) refuse("the boundary polygon is not closed in row " + std::to_string(y));
    for (std::size_t m = 0; m + 1 < xs.size(); m += 2)
      for (int x = xs[m]; x < xs[m + 1]; ++x)
        result.quads.push_back({vertex_at(x, y), vertex_at(x + 1, y), vertex_at(x + 1, y + 1), vertex_at(x, y + 1)});
  }
  result.method = "wave";
  result.placement = "wave";
  return result;
}

}  // namespace

namespace {

// The single chart (steps 1-7 of the header).
SubmeshQuads quadrangulate_wave_chart(const SubmeshTask& task, const WaveOptions& options) {
  if (!(options.max_input_edge > 0) || options.max_faces < 1 ||
      !(options.clean_residual > 0 && options.clean_residual <= 1) ||
      !(options.min_scaled_jacobian >= -1 && options.min_scaled_jacobian < 1))
    invalid("options out of range");
  if (task.loops.size() != 1 || task.midpoints.size() != 1)
    refuse("a disc with one boundary loop is needed, the task has " + std::to_string(task.loops.size()));
  if (task.loops[0].size() < 2 || task.midpoints[0].size() != task.loops[0].size())
    invalid("loop 0 needs at least 2 samples and one midpoint per sample gap");
  const std::size_t nv0 = task.surface.num_vertices();
  for (const auto& s : task.loops[0])
    if (s.from >= nv0 || s.to >= nv0 || !(s.t >= 0 && s.t < 1)) invalid("a sample names a vertex out of range");
  for (const auto& p : task.surface.points)
    if (!p.allFinite()) invalid("a surface point is not finite");

  // The boundary loop and the output boundary along it.
  const std::vector<std::uint32_t> loop = disc_boundary_loop(task.surface);
  Work work;
  work.mesh = task.surface;
  work.arc.assign(nv0, kNaN);
  work.parent.resize(task.surface.num_faces());
  for (std::size_t f = 0; f < work.parent.size(); ++f) work.parent[f] = static_cast<std::uint32_t>(f);
  double length = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    work.arc[loop[i]] = length;
    length += (task.surface.points[loop[(i + 1) % loop.size()]] - task.surface.points[loop[i]]).norm();
  }
  if (!(length > 0)) invalid("the boundary loop has zero length");
  work.loop_length = length;
  const OutputBoundary out = wave_output_boundary(task, loop, work.arc, length);
  if (!(out.mean_chord > 0)) invalid("the output boundary edges have zero length");

  // The combed cross field and the boundary layout, on the input triangles (the field's
  // curvature term reads their dihedral angles; split faces would see one crease each). The
  // cheap refusals happen here, before any split.
  CrossField field;  // the task's (the global field restricted), or the submesh's own
  if (task.face_direction.size() == task.surface.num_faces()) field.direction = task.face_direction;
  else field = compute_cross_field(task.surface);
  const Frames input_frames = comb(task.surface, field);
  const Layout layout = boundary_layout(task.surface, work.arc, length, input_frames, out);

  int splits = 0;
  while (mean_edge(work.mesh) > options.max_input_edge * out.mean_chord) {
    if (4 * work.mesh.num_faces() > options.max_faces)
      refuse("the input is too coarse for the output edge (mean edge " + std::to_string(mean_edge(work.mesh) / out.mean_chord) +
             " x the output edge after " + std::to_string(splits) + " splits, " + std::to_string(work.mesh.num_faces()) +
             " triangles; the budget is " + std::to_string(options.max_faces) + ")");
    work = split_1_to_4(work);
    ++splits;
  }
  const IndexedMesh& mesh = work.mesh;
  const std::size_t nv = mesh.num_vertices(), nf = mesh.num_faces();
  Frames frames;  // split faces are coplanar with their input face: they inherit its frame
  frames.x.resize(nf);
  frames.normal.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    frames.x[f] = input_frames.x[work.parent[f]];
    frames.normal[f] = input_frames.normal[work.parent[f]];
  }

  // Boundary values: (u, v) on the lattice polygon, f the wave there; inner vertices unknown.
  std::vector<Eigen::Vector2d> uv(nv, Eigen::Vector2d::Zero());
  std::vector<Vec4> f(nv, Vec4::Zero());
  std::vector<int> index(nv, -1);
  int n_free = 0;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (std::isnan(work.arc[v])) {
      index[v] = n_free++;
      continue;
    }
    uv[v] = layout.uv_at(out, work.arc[v]);
    f[v] = wave(kPi * uv[v].x(), kPi * uv[v].y());
  }
  const std::vector<Edge> edges = edge_predictions(mesh, frames, layout.mu, layout.eta);
  solve_wave(edges, index, n_free, f);
  integrate_uv(edges, f, options.clean_residual, index, n_free, uv);
  std::size_t folded = 0;
  for (std::size_t t = 0; t < nf; ++t) {
    const auto* v = mesh.face_begin(t);
    const Eigen::Vector2d a = uv[v[1]] - uv[v[0]], b = uv[v[2]] - uv[v[0]];
    if (!(a.x() * b.y() - a.y() * b.x() > 1e-14)) ++folded;
  }
  if (folded > 0) refuse(std::to_string(folded) + " of " + std::to_string(nf) + " triangles fold in the wave parameterisation");

  SubmeshQuads result = extract(mesh, uv, layout, out);
  check_submesh_quads(task, result, options.min_scaled_jacobian);
  return result;
}

}  // namespace

SubmeshQuads quadrangulate_wave(const SubmeshTask& task, const WaveOptions& options) {
  try {
    return quadrangulate_wave_chart(task, options);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::kInvalidInput || options.singular == WaveSingular::kRefuse) throw;
    std::string chart = e.what();
    if (chart.rfind("wave: ", 0) == 0) chart.erase(0, 6);
    try {
      WavePatternOptions pattern = options.pattern;
      pattern.min_scaled_jacobian = options.min_scaled_jacobian;
      return quadrangulate_wave_pattern(task, pattern);
    } catch (const Error& p) {
      if (p.kind() == ErrorKind::kInvalidInput) throw;
      std::string why = p.what();
      if (why.rfind("wave: ", 0) == 0) why.erase(0, 6);
      refuse("one chart: " + chart + "; patterns: " + why);
    }
  }
}

}  // namespace dcquad
