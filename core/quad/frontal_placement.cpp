#include "core/quad/frontal_placement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "core/error.h"
#include "core/fields/cross_field.h"
#include "core/geometry/triangle_bvh.h"
#include "core/param/harmonic_map.h"

namespace dcquad {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BoxPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using Box = bg::model::box<BoxPoint>;
using RTree = bgi::rtree<std::pair<BoxPoint, std::uint32_t>, bgi::quadratic<16>>;

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::int64_t, Kernel>;
using ConstrainedFace = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel, ConstrainedFace>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;

using Mat32 = Eigen::Matrix<double, 3, 2>;  // edge vectors of a triangle
constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void fail(const SubmeshTask& task, const std::string& why) {
  throw Error(ErrorKind::kInternal, "frontal placement, submesh " + std::to_string(task.id) + ": " + why);
}

// Per input face: the Jacobian of the map uv -> surface and the cross-field frame pulled back to
// uv (a1, a2 with J a1 = d1, J a2 = d2, unit vectors on the surface).
struct FaceFrame {
  Eigen::Matrix<double, 2, 3> pinv;  // pseudo-inverse of the Jacobian: surface offset -> uv offset
  Vec3 d1, d2;                        // the cross-field frame (unit, tangent)
  Vec2 a1, a2;                        // the frame in uv: pinv d1, pinv d2
  Vec3 normal;                        // unit normal; zero for a degenerate triangle
  double s1 = 0, s2 = 0;              // point spacing along d1 and d2 (the size field)
};

struct Placed {
  Vec2 uv;
  Vec3 position;
  std::uint32_t face;  // input face whose frame the point uses
};

// Does the closed polygon have no two non-adjacent edges that touch or cross? (A developed
// boundary that overlaps itself, a helical strip's, would give a map that covers part of the
// plane twice: triangles all positive, yet overlapping.) Sorted by x, sweep over the edges.
bool simple_polygon(const std::vector<Vec2>& p) {
  const std::size_t n = p.size();
  auto orient2 = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  auto lo = [&](std::size_t i) { return std::min(p[i].x(), p[(i + 1) % n].x()); };
  auto hi = [&](std::size_t i) { return std::max(p[i].x(), p[(i + 1) % n].x()); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lo(a) < lo(b) || (lo(a) == lo(b) && a < b); });
  for (std::size_t ia = 0; ia < n; ++ia) {
    const std::size_t a = order[ia];
    for (std::size_t ib = ia + 1; ib < n && lo(order[ib]) <= hi(a); ++ib) {
      const std::size_t b = order[ib];
      if ((a + 1) % n == b || (b + 1) % n == a) continue;  // adjacent edges share a vertex
      const Vec2 &a0 = p[a], &a1 = p[(a + 1) % n], &b0 = p[b], &b1 = p[(b + 1) % n];
      if (std::max(a0.y(), a1.y()) < std::min(b0.y(), b1.y()) || std::max(b0.y(), b1.y()) < std::min(a0.y(), a1.y())) continue;
      const double d1 = orient2(a0, a1, b0), d2 = orient2(a0, a1, b1);
      const double d3 = orient2(b0, b1, a0), d4 = orient2(b0, b1, a1);
      if (((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) && ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0)) return false;
    }
  }
  return true;
}

// The boundary of a disc developed into the plane, for the map's boundary (an isometry of a
// planar disc; near one for a developable one): edge lengths from the surface, the turn at each
// boundary vertex pi minus its angle sum, the total turn made 2 pi by spreading the interior
// Gaussian curvature (Gauss-Bonnet) along the boundary by length, and the polygon closed by
// removing its gap in proportion to edge length. Positions in the order of disc_boundary_loop().
// Nothing when the boundary has a zero-length edge or the polygon is not simple.
std::optional<std::vector<Vec2>> developed_boundary(const IndexedMesh& m) {
  const std::vector<std::uint32_t> loop = disc_boundary_loop(m);
  const std::size_t n = loop.size();
  std::vector<double> angle_sum(m.num_vertices(), 0.0);
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const std::uint32_t* v = m.face_begin(f);
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = m.points[v[(k + 1) % 3]] - m.points[v[k]];
      const Vec3 b = m.points[v[(k + 2) % 3]] - m.points[v[k]];
      angle_sum[v[k]] += std::atan2(a.cross(b).norm(), a.dot(b));
    }
  }
  std::vector<double> length(n);
  double total = 0, turn = 0;
  for (std::size_t i = 0; i < n; ++i) {
    length[i] = (m.points[loop[(i + 1) % n]] - m.points[loop[i]]).norm();
    if (!(length[i] > 0)) return std::nullopt;
    total += length[i];
    turn += kPi - angle_sum[loop[i]];
  }
  const double deficit = 2 * kPi - turn;  // the interior Gaussian curvature
  std::vector<Vec2> edge(n);
  double direction = 0;
  Vec2 gap = Vec2::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0)
      direction += kPi - angle_sum[loop[i]] + deficit * 0.5 * (length[i - 1] + length[i]) / total;
    edge[i] = length[i] * Vec2(std::cos(direction), std::sin(direction));
    gap += edge[i];
  }
  std::vector<Vec2> uv(n);
  Vec2 p = Vec2::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    uv[i] = p;
    p += edge[i] - gap * (length[i] / total);
  }
  if (!simple_polygon(uv)) return std::nullopt;
  return uv;
}

class FrontalPlacer {
 public:
  FrontalPlacer(const SubmeshTask& task, const FrontalPlacementOptions& options, const DiscParamOptions& map)
      : task_(task), options_(options), h_(options.spacing), map_(map) {}

  FrontalPlacementResult run() {
    if (!(h_ > 0) || !std::isfinite(h_)) throw Error(ErrorKind::kInvalidInput, "frontal placement: spacing must be positive");
    if (task_.loops.size() != 1) fail(task_, "needs exactly one boundary loop");
    if (task_.loops[0].size() < 3) fail(task_, "needs at least 3 boundary samples");
    param_ = parameterize_disc(task_.surface, map_);
    if (param_.flipped_triangles > 0) fail(task_, std::to_string(param_.flipped_triangles) + " folded uv triangles");
    locator_.emplace(task_.surface, param_.uv);
    build_frames();
    seed_boundary();
    std::deque<std::uint32_t> fifo;
    for (std::uint32_t i = 0; i < points_.size(); ++i) fifo.push_back(i);
    advance_front(std::move(fifo));
    return triangulate_and_repair();
  }

 private:
  void build_frames() {
    const IndexedMesh& m = task_.surface;
    // The task's field (the global one restricted), or the submesh's own.
    std::vector<Vec3> direction = task_.face_direction;
    if (direction.size() != m.num_faces()) direction = compute_cross_field(m, {}, options_.field).direction;
    frames_.resize(m.num_faces());
    double budget = 0;  // sum of area / (s1 s2): the points a packing of the field needs
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      const std::uint32_t* v = m.face_begin(f);
      Mat32 e;
      e.col(0) = m.points[v[1]] - m.points[v[0]];
      e.col(1) = m.points[v[2]] - m.points[v[0]];
      Eigen::Matrix2d u;
      u.col(0) = param_.uv[v[1]] - param_.uv[v[0]];
      u.col(1) = param_.uv[v[2]] - param_.uv[v[0]];
      FaceFrame& fr = frames_[f];
      const Vec3 n = e.col(0).cross(e.col(1));
      spacing(f, fr);
      budget += 0.5 * n.norm() / (fr.s1 * fr.s2);
      if (!(n.norm() > 0) || !(std::abs(u.determinant()) > 0)) {
        // A degenerate input or uv triangle: no frame; points never use it.
        fr.pinv.setZero();
        fr.d1 = fr.d2 = fr.normal = Vec3::Zero();
        fr.a1 = fr.a2 = Vec2::Zero();
        continue;
      }
      fr.normal = n.normalized();
      // J = E U^-1, so J^+ = U (E^T E)^-1 E^T.
      fr.pinv = u * (e.transpose() * e).inverse() * e.transpose();
      Vec3 d1 = direction[f] - direction[f].dot(fr.normal) * fr.normal;
      if (!(d1.norm() > 0)) d1 = e.col(0);
      fr.d1 = d1.normalized();
      fr.d2 = fr.normal.cross(fr.d1);
      fr.a1 = fr.pinv * fr.d1;
      fr.a2 = fr.pinv * fr.d2;
    }
    max_points_ = static_cast<std::size_t>(options_.max_points_factor * budget) + task_.loops[0].size() + 16;
  }

  // The spacing along d1 and d2 in face f: h scaled by the task's size field (face_size's
  // (mu, eta), or the mean of vertex_size at the corners) relative to its edge_length.
  void spacing(std::size_t f, FaceFrame& fr) const {
    fr.s1 = fr.s2 = h_;
    if (!(task_.edge_length > 0)) return;
    if (task_.face_size.size() == task_.surface.num_faces()) {
      fr.s1 = h_ * task_.face_size[f][0] / task_.edge_length;
      fr.s2 = h_ * task_.face_size[f][1] / task_.edge_length;
    } else if (task_.vertex_size.size() == task_.surface.num_vertices()) {
      const std::uint32_t* v = task_.surface.face_begin(f);
      const double mean = (task_.vertex_size[v[0]] + task_.vertex_size[v[1]] + task_.vertex_size[v[2]]) / 3;
      fr.s1 = fr.s2 = h_ * mean / task_.edge_length;
    }
  }

  // The isotropic spacing of a face (clearances, hole detection).
  double local_h(std::uint32_t face) const { return std::sqrt(frames_[face].s1 * frames_[face].s2); }

  void seed_boundary() {
    const IndexedMesh& m = task_.surface;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> face_of_edge;
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      const std::uint32_t* v = m.face_begin(f);
      for (int k = 0; k < 3; ++k) face_of_edge[{v[k], v[(k + 1) % 3]}] = static_cast<std::uint32_t>(f);
    }
    for (const BoundarySample& s : task_.loops[0]) {
      if (s.from >= m.num_vertices() || s.to >= m.num_vertices()) fail(task_, "sample on an unknown vertex");
      auto it = face_of_edge.find({s.from, s.to});
      if (it == face_of_edge.end()) fail(task_, "sample not on a boundary edge");
      Placed p;
      p.uv = (1 - s.t) * param_.uv[s.from] + s.t * param_.uv[s.to];
      p.position = s.point.position;
      p.face = it->second;
      add_point(p);
      polygon_.push_back(p.uv);
    }
    boundary_count_ = points_.size();
    double area = 0;  // the sample polygon, counter-clockwise in uv as the loop is on the surface
    for (std::size_t k = 0; k < polygon_.size(); ++k) {
      const Vec2& a = polygon_[k];
      const Vec2& b = polygon_[(k + 1) % polygon_.size()];
      area += a.x() * b.y() - a.y() * b.x();
    }
    if (!(area > 0)) fail(task_, "the samples run clockwise in the map");
  }

  void add_point(const Placed& p) {
    tree_.insert({BoxPoint(p.uv.x(), p.uv.y()), static_cast<std::uint32_t>(points_.size())});
    points_.push_back(p);
  }

  // The surface point at distance `length` from `from`, in the direction `dir` of its tangent
  // frame: the target from + s dir is projected onto the surface by Newton steps through the map's
  // Jacobian, and s is corrected until the distance on the surface is `length`. Nothing when the
  // projection leaves the domain.
  std::optional<Placed> step(const Placed& from, const Vec3& dir, double length) const {
    double s = length;
    Vec2 c = from.uv + frames_[from.face].pinv * (s * dir);
    std::optional<UvLocation> loc;
    Vec3 p = from.position;
    for (int outer = 0; outer <= options_.length_iterations; ++outer) {
      const Vec3 target = from.position + s * dir;
      for (int it = 0; it < 10; ++it) {
        loc = locator_->locate(c);
        if (!loc || frames_[loc->face].normal.isZero()) return std::nullopt;
        const Vec3 r = target - locator_->point(*loc);
        const Vec3 tangent = r - r.dot(frames_[loc->face].normal) * frames_[loc->face].normal;
        if (tangent.norm() <= 1e-6 * length) break;
        c += frames_[loc->face].pinv * r;
      }
      loc = locator_->locate(c);
      if (!loc) return std::nullopt;
      p = locator_->point(*loc);
      const double d = (p - from.position).norm();
      if (!(d > 1e-6 * length)) return std::nullopt;
      if (std::abs(d - length) <= 1e-4 * length) break;
      s *= length / d;
    }
    Placed out;
    out.uv = c;
    out.position = p;
    out.face = loc->face;
    return out;
  }

  bool inside_polygon(const Vec2& q) const {
    bool inside = false;
    const std::size_t n = polygon_.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Vec2& a = polygon_[i];
      const Vec2& b = polygon_[j];
      if ((a.y() > q.y()) != (b.y() > q.y())) {
        const double x = a.x() + (q.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
        if (q.x() < x) inside = !inside;
      }
    }
    return inside;
  }

  // Distance in space to the chords between consecutive samples, negative when the candidate is
  // on the outer side of the nearest chord (seen along the surface normal): the uv polygon and
  // the chords in space can disagree where the map is far from affine.
  double boundary_distance(const Placed& c) const {
    double best = std::numeric_limits<double>::infinity();
    double side = 1;
    const std::size_t n = boundary_count_;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& a = points_[i].position;
      const Vec3 ab = points_[(i + 1) % n].position - a;
      const double len2 = ab.squaredNorm();
      const double t = len2 > 0 ? std::clamp((c.position - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const double d = (a + t * ab - c.position).norm();
      if (d < best) {
        best = d;
        side = ab.cross(c.position - a).dot(frames_[c.face].normal);
      }
    }
    return side < 0 ? -best : best;
  }

  // Is an accepted point within the L-infinity box of half-widths k s1, k s2 around the
  // candidate, in the candidate's (d1, d2) frame? The R-tree is queried with the box's uv image
  // (linearised at the candidate's face) enlarged twice, for the map's variation; the test itself
  // is on the surface positions.
  bool box_occupied(const Placed& c) const {
    const FaceFrame& fr = frames_[c.face];
    const double r1 = options_.linf_k * fr.s1, r2 = options_.linf_k * fr.s2;
    const double ex = 2 * (r1 * std::abs(fr.a1.x()) + r2 * std::abs(fr.a2.x()));
    const double ey = 2 * (r1 * std::abs(fr.a1.y()) + r2 * std::abs(fr.a2.y()));
    const Box box(BoxPoint(c.uv.x() - ex, c.uv.y() - ey), BoxPoint(c.uv.x() + ex, c.uv.y() + ey));
    for (auto it = tree_.qbegin(bgi::intersects(box)); it != tree_.qend(); ++it) {
      const Vec3 delta = points_[it->second].position - c.position;
      if (std::abs(delta.dot(fr.d1)) < r1 && std::abs(delta.dot(fr.d2)) < r2) return true;
    }
    return false;
  }

  // Runs the front from the points of `fifo` until no proposal is accepted.
  void advance_front(std::deque<std::uint32_t> fifo) {
    while (!fifo.empty()) {
      const std::uint32_t index = fifo.front();
      const Placed from = points_[index];
      fifo.pop_front();
      const FaceFrame& fr = frames_[from.face];
      if (fr.normal.isZero()) continue;
      std::vector<std::pair<Vec3, double>> moves;
      if (index < boundary_count_ && options_.chord_seeds) {
        // A sample: one step along the inward normal of each of its two chords.
        const std::size_t n = boundary_count_;
        for (const std::size_t other : {(index + n - 1) % n, (index + 1) % n}) {
          const bool next = other == (index + 1) % n;
          Vec3 chord = next ? points_[other].position - from.position : from.position - points_[other].position;
          chord -= chord.dot(fr.normal) * fr.normal;
          const Vec3 inward = fr.normal.cross(chord);
          if (inward.norm() > 0) moves.push_back({inward.normalized(), local_h(from.face)});
        }
      } else {
        moves = {{fr.d1, fr.s1}, {fr.d2, fr.s2}, {-fr.d1, fr.s1}, {-fr.d2, fr.s2}};
      }
      for (const auto& [dir, length] : moves) {
        const auto c = step(from, dir, length);
        if (!c || frames_[c->face].normal.isZero()) continue;
        if (!inside_polygon(c->uv)) continue;
        if (boundary_distance(*c) < options_.boundary_clearance * local_h(c->face)) continue;
        if (box_occupied(*c)) {
          ++rejected_by_box_;
          continue;
        }
        if (points_.size() >= max_points_) fail(task_, "more points than " + std::to_string(max_points_));
        fifo.push_back(static_cast<std::uint32_t>(points_.size()));
        add_point(*c);
      }
    }
  }

  // The constrained Delaunay triangulation of the points in uv, flipped towards the surface
  // Delaunay property; checks that its boundary is exactly the samples.
  TriMesh triangulate() const {
    Cdt cdt;
    std::vector<Cdt::Vertex_handle> handles;
    handles.reserve(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const std::size_t before = cdt.number_of_vertices();
      Cdt::Vertex_handle vh = cdt.insert(Cdt::Point(points_[i].uv.x(), points_[i].uv.y()));
      if (cdt.number_of_vertices() != before + 1) fail(task_, "two points at the same uv position");
      vh->info() = static_cast<std::int64_t>(i);
      handles.push_back(vh);
    }
    try {
      for (std::size_t k = 0; k < boundary_count_; ++k)
        cdt.insert_constraint(handles[k], handles[(k + 1) % boundary_count_]);
    } catch (const std::exception& e) {
      fail(task_, std::string("boundary constraints intersect: ") + e.what());
    }
    if (cdt.number_of_vertices() != points_.size()) fail(task_, "the triangulation added points");
    // Inside faces: reachable from the infinite face across exactly one constrained edge.
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
    std::deque<Cdt::Face_handle> todo{cdt.infinite_face()};
    cdt.infinite_face()->info() = 0;
    std::deque<Cdt::Face_handle> next;
    for (int level = 0; !todo.empty(); ++level) {
      while (!todo.empty()) {
        const Cdt::Face_handle f = todo.front();
        todo.pop_front();
        for (int i = 0; i < 3; ++i) {
          const Cdt::Face_handle g = f->neighbor(i);
          if (g->info() != -1) continue;
          if (cdt.is_constrained({f, i})) {
            next.push_back(g);
          } else {
            g->info() = level;
            todo.push_back(g);
          }
        }
      }
      for (const auto& g : next)
        if (g->info() == -1) {
          g->info() = level + 1;
          todo.push_back(g);
        }
      next.clear();
    }

    IndexedMesh out;
    out.points.reserve(points_.size());
    for (const Placed& p : points_) out.points.push_back(p.position);
    std::vector<std::array<std::uint32_t, 3>> triangles;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info() != 1) continue;
      std::array<std::uint32_t, 3> t{};
      for (int k = 0; k < 3; ++k) t[k] = static_cast<std::uint32_t>(f->vertex(k)->info());
      out.add_face(t.begin(), t.end());
      triangles.push_back(t);
    }
    if (triangles.empty()) fail(task_, "no inside triangle");
    std::vector<bool> used(points_.size(), false);
    for (const auto& t : triangles)
      for (auto v : t) used[v] = true;
    if (std::find(used.begin(), used.end(), false) != used.end()) fail(task_, "a point is outside every triangle");

    TriMesh mesh;
    try {
      mesh = to_trimesh(out);
    } catch (const Error& e) {
      fail(task_, std::string("the triangulation is not a manifold: ") + e.what());
    }
    flip_to_surface_delaunay(mesh);
    // The boundary must be exactly the samples: every boundary vertex is a sample and every
    // sample gap is a boundary edge.
    std::size_t boundary_vertices = 0;
    for (auto v : mesh.vertices())
      if (mesh.is_boundary(v)) {
        ++boundary_vertices;
        if (static_cast<std::size_t>(v.idx()) >= boundary_count_) fail(task_, "an interior point is on the boundary");
      }
    if (boundary_vertices != boundary_count_) fail(task_, "a boundary sample is not on the boundary");
    for (std::size_t k = 0; k < boundary_count_; ++k) {
      const auto h = mesh.find_halfedge(OpenMesh::VertexHandle(static_cast<int>(k)),
                                        OpenMesh::VertexHandle(static_cast<int>((k + 1) % boundary_count_)));
      if (!h.is_valid() || !mesh.is_boundary(mesh.edge_handle(h)))
        fail(task_, "sample gap " + std::to_string(k) + " is not a boundary edge");
      if (mesh.is_boundary(h)) fail(task_, "sample gap " + std::to_string(k) + " runs against the loop");
    }
    return mesh;
  }

  // Triangulates; removes the interior points of triangles that fold on the surface and
  // triangulates again; inserts the input vertices farther than max_deviation from the result
  // (worst first) and triangulates again; a bounded number of rounds of each.
  FrontalPlacementResult triangulate_and_repair() {
    const double tol = options_.max_deviation > 0 ? options_.max_deviation : 0.1 * h_;
    std::size_t removed = 0, inserted = 0;
    int repair_rounds = 0, deviation_rounds = 0, hole_rounds = 0;
    for (;;) {
      TriMesh mesh = triangulate();
      std::vector<std::uint32_t> bad;
      for (auto f : mesh.faces()) {
        std::array<std::uint32_t, 3> t{};
        int k = 0;
        for (auto v : mesh.fv_range(f)) t[k++] = static_cast<std::uint32_t>(v.idx());
        if (const auto why = triangle_defect(t)) {
          if (repair_rounds >= options_.repair_rounds) fail(task_, *why);
          const std::size_t before = bad.size();
          for (auto v : t)
            if (v >= boundary_count_) bad.push_back(v);
          if (bad.size() == before) fail(task_, *why + " between three samples");
        }
      }
      if (!bad.empty()) {
        std::sort(bad.begin(), bad.end());
        bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
        for (auto it = bad.rbegin(); it != bad.rend(); ++it) points_.erase(points_.begin() + *it);
        removed += bad.size();
        ++repair_rounds;
        continue;
      }
      if (hole_rounds < options_.hole_rounds && fill_holes(mesh) > 0) {
        ++hole_rounds;
        continue;
      }
      const IndexedMesh soup = to_indexed(mesh);
      const TriangleBVH result_bvh(soup);
      std::vector<std::pair<double, std::uint32_t>> far;
      double worst = 0;
      for (std::uint32_t v = 0; v < task_.surface.num_vertices(); ++v) {
        const double d = std::sqrt(result_bvh.closest_point(task_.surface.points[v]).squared_distance);
        worst = std::max(worst, d);
        if (d > tol) far.push_back({-d, v});
      }
      std::size_t added = 0;
      if (deviation_rounds < options_.refinement_rounds) {
        std::sort(far.begin(), far.end());
        for (const auto& [neg_d, v] : far) {
          const Vec2& q = param_.uv[v];
          const auto loc = locator_->locate(q);
          if (!loc || frames_[loc->face].normal.isZero() || !inside_polygon(q)) continue;
          Placed p;
          p.uv = q;
          p.position = task_.surface.points[v];
          p.face = loc->face;
          const double hp = local_h(p.face);
          if (boundary_distance(p) < 0.25 * hp) continue;
          const bool crowded = std::any_of(points_.begin(), points_.end(), [&](const Placed& o) {
            return (o.position - p.position).norm() < 0.3 * hp;
          });
          if (crowded) continue;
          points_.push_back(p);
          ++added;
        }
      }
      if (added == 0) {
        FrontalPlacementResult result;
        result.mesh = std::move(mesh);
        result.vertex_global_id.assign(points_.size(), -1);
        for (std::size_t k = 0; k < boundary_count_; ++k)
          result.vertex_global_id[k] = task_.loops[0][k].point.global_id;
        result.boundary_points = boundary_count_;
        result.interior_points = points_.size() - boundary_count_;
        result.rejected_by_box = rejected_by_box_;
        result.inserted_for_deviation = inserted;
        result.removed_for_orientation = removed;
        result.max_vertex_deviation = worst;
        return result;
      }
      inserted += added;
      ++deviation_rounds;
    }
  }

  // Where fronts met badly (near the field's singularities) they leave holes that the
  // triangulation spans with long edges: the centroids of triangles with an edge longer than
  // hole_edge x h seed the front again. Returns the number of points added.
  std::size_t fill_holes(const TriMesh& mesh) {
    std::vector<Placed> seeds;
    for (auto f : mesh.faces()) {
      double longest = 0;
      Vec2 centre = Vec2::Zero();
      for (auto h : mesh.fh_range(f)) {
        longest = std::max(longest, mesh.calc_edge_length(h));
        centre += points_[mesh.to_vertex_handle(h).idx()].uv / 3.0;
      }
      const auto loc = locator_->locate(centre);
      if (!loc || frames_[loc->face].normal.isZero()) continue;
      if (longest <= options_.hole_edge * local_h(loc->face)) continue;
      Placed p;
      p.uv = centre;
      p.position = locator_->point(*loc);
      p.face = loc->face;
      if (inside_polygon(p.uv) && boundary_distance(p) >= options_.boundary_clearance * local_h(p.face))
        seeds.push_back(p);
    }
    // Points may have been removed since the front ran: index them again.
    tree_.clear();
    for (std::uint32_t i = 0; i < points_.size(); ++i) tree_.insert({BoxPoint(points_[i].uv.x(), points_[i].uv.y()), i});
    const std::size_t before = points_.size();
    std::deque<std::uint32_t> fifo;
    for (const Placed& p : seeds) {
      if (box_occupied(p)) continue;
      if (points_.size() >= max_points_) fail(task_, "more points than " + std::to_string(max_points_));
      fifo.push_back(static_cast<std::uint32_t>(points_.size()));
      add_point(p);
    }
    advance_front(std::move(fifo));
    return points_.size() - before;
  }

  // Why a lifted triangle is unacceptable: degenerate, or folded against the surface under it.
  std::optional<std::string> triangle_defect(const std::array<std::uint32_t, 3>& t) const {
    const Vec3& p0 = points_[t[0]].position;
    const Vec3 n = (points_[t[1]].position - p0).cross(points_[t[2]].position - p0);
    if (!(n.norm() > 1e-12 * h_ * h_)) return std::string("a degenerate triangle");
    const Vec2 centre = (points_[t[0]].uv + points_[t[1]].uv + points_[t[2]].uv) / 3.0;
    const UvLocation loc = locator_->locate_nearest(centre);
    if (!(n.dot(frames_[loc.face].normal) > 0)) return std::string("a triangle is flipped on the surface");
    return std::nullopt;
  }

  static double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  }
  static double angle(const Vec3& o, const Vec3& a, const Vec3& b) {
    return std::atan2((a - o).cross(b - o).norm(), (a - o).dot(b - o));
  }

  // The triangulation is Delaunay in uv, which the map distorts (an elongated submesh is
  // squeezed onto a disc): Lawson flips make it Delaunay for the angles on the surface instead,
  // keeping every triangle positively oriented in uv. Bounded rounds; deterministic edge order.
  void flip_to_surface_delaunay(TriMesh& mesh) const {
    const double eps = 1e-9;
    for (int round = 0; round < 50; ++round) {
      std::size_t flips = 0;
      for (auto e : mesh.edges()) {
        if (mesh.is_boundary(e) || !mesh.is_flip_ok(e)) continue;
        const auto h0 = mesh.halfedge_handle(e, 0), h1 = mesh.halfedge_handle(e, 1);
        const int a = mesh.from_vertex_handle(h0).idx(), b = mesh.to_vertex_handle(h0).idx();
        const int c = mesh.to_vertex_handle(mesh.next_halfedge_handle(h0)).idx();
        const int d = mesh.to_vertex_handle(mesh.next_halfedge_handle(h1)).idx();
        const Vec3 &pa = points_[a].position, &pb = points_[b].position, &pc = points_[c].position,
                   &pd = points_[d].position;
        if (angle(pc, pa, pb) + angle(pd, pb, pa) <= kPi + eps) continue;
        // New triangles (a, d, c) and (d, b, c): positive in uv, and not folded on the surface.
        const double area = std::abs(orient(points_[a].uv, points_[b].uv, points_[c].uv)) +
                            std::abs(orient(points_[b].uv, points_[a].uv, points_[d].uv));
        if (orient(points_[a].uv, points_[d].uv, points_[c].uv) <= 1e-6 * area ||
            orient(points_[d].uv, points_[b].uv, points_[c].uv) <= 1e-6 * area)
          continue;
        const Vec3 n_old = (pb - pa).cross(pc - pa) + (pa - pb).cross(pd - pb);
        if ((pd - pa).cross(pc - pa).dot(n_old) <= 0 || (pb - pd).cross(pc - pd).dot(n_old) <= 0) continue;
        mesh.flip(e);
        ++flips;
      }
      if (flips == 0) break;
    }
  }

  const SubmeshTask& task_;
  const FrontalPlacementOptions& options_;
  const double h_;
  const DiscParamOptions map_;
  DiscParameterization param_;
  std::optional<UvLocator> locator_;
  std::vector<FaceFrame> frames_;
  std::vector<Placed> points_;
  std::vector<Vec2> polygon_;
  std::size_t boundary_count_ = 0;
  std::size_t rejected_by_box_ = 0;
  std::size_t max_points_ = 0;
  RTree tree_;
};

}  // namespace

FrontalPlacementResult place_frontal(const SubmeshTask& task, const FrontalPlacementOptions& options) {
  std::string refused;
  if (task.loops.size() != 1) fail(task, "needs exactly one boundary loop");
  if (options.developed_map) {
    std::optional<std::vector<Vec2>> boundary;
    try {
      boundary = developed_boundary(task.surface);
    } catch (const Error& e) {
      if (e.kind() == ErrorKind::kInvalidInput) throw;
      fail(task, e.what());  // not a disc: the unit circle cannot map it either
    }
    if (boundary) {
      DiscParamOptions map;
      map.boundary_uv = std::move(*boundary);
      try {
        return FrontalPlacer(task, options, map).run();
      } catch (const Error& e) {
        if (e.kind() == ErrorKind::kInvalidInput) throw;
        refused = e.what();
      }
    } else {
      refused = "a zero-length boundary edge, or the developed boundary crosses itself";
    }
  }
  FrontalPlacementResult result = FrontalPlacer(task, options, DiscParamOptions{}).run();
  if (options.developed_map) result.map_fallback = "developed map refused, unit-circle map used: " + refused;
  return result;
}

}  // namespace dcquad
