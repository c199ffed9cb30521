#include "core/quad/isotropic_remesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "core/error.h"

namespace dcquad {
namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using Point = TriMesh::Point;

class Remesher {
 public:
  Remesher(const SubmeshTask& task, const TriangleBVH& surface, const FixedBoundaryRemeshOptions& options)
      : task_(task), surface_(surface), options_(options) {}

  FixedBoundaryRemeshResult run() {
    if (!(options_.target_edge_length > 0))
      throw Error(ErrorKind::kInvalidInput, "remesh: target edge length must be positive");
    mesh_ = to_trimesh(task_.surface);
    // Probes of the input surface that the result must come close to: interior vertices (the
    // boundary is the curves' business) and face centroids (large CAD triangles).
    for (auto v : mesh_.vertices())
      if (!mesh_.is_boundary(v)) probes_.push_back(to_eigen(mesh_.point(v)));
    for (auto f : mesh_.faces()) probes_.push_back(to_eigen(mesh_.calc_face_centroid(f)));
    mesh_.add_property(gid_);
    mesh_.request_face_normals();
    mesh_.request_vertex_normals();
    for (auto v : mesh_.vertices()) mesh_.property(gid_, v) = -1;
    insert_samples();
    const double l = options_.target_edge_length;
    high_ = 4.0 / 3.0 * l;
    low_ = 4.0 / 5.0 * l;
    if (sized()) {  // the size field's range, relative to the uniform target
      const auto [lo, hi] = std::minmax_element(task_.vertex_size.begin(), task_.vertex_size.end());
      min_scale_ = *lo / task_.edge_length;
      max_scale_ = *hi / task_.edge_length;
    }
    tol_ = options_.max_deviation > 0 ? options_.max_deviation : 0.1 * l;
    for (int it = 0; it < options_.iterations; ++it) {
      split_long_edges();
      collapse_short_edges();
      eliminate_boundary_vertices(/*min_normal_dot=*/0.0);
      flip_edges();
      improve_angles();
      smooth(/*lambda=*/0.5);
    }
    if (pending_boundary_vertices() > 0) {
      eliminate_boundary_vertices(-0.9);
      flip_edges();
      smooth(0.5);
    }
    // Last resort for vertices still in the way: shrink their fan, then collapse regardless of
    // shape (topology is still checked); the smoothing after merge repairs what it can.
    if (pending_boundary_vertices() > 0) {
      for (auto v : mesh_.vertices())
        if (!mesh_.status(v).deleted() && mesh_.is_boundary(v) && !locked(v)) force_eliminate(v);
      smooth(0.5);
    }
    FixedBoundaryRemeshResult result;
    result.inserted_for_deviation = insert_far_input_vertices(&result.max_vertex_deviation);
    improve_angles();
    remove_slivers();
    result.forced_collapses = forced_;
    mesh_.garbage_collection();
    check_boundary();
    result.vertex_global_id.reserve(mesh_.n_vertices());
    for (auto v : mesh_.vertices()) result.vertex_global_id.push_back(mesh_.property(gid_, v));
    mesh_.remove_property(gid_);
    result.mesh = std::move(mesh_);
    return result;
  }

 private:
  bool locked(VertexHandle v) const { return mesh_.property(gid_, v) >= 0; }
  bool sized() const { return task_.vertex_size.size() == task_.surface.num_vertices() && task_.edge_length > 0; }

  void insert_samples() {
    // Group the samples by boundary edge, in increasing t.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<const BoundarySample*>> by_edge;
    for (const auto& loop : task_.loops)
      for (const auto& s : loop) by_edge[{s.from, s.to}].push_back(&s);
    for (auto& [edge, samples] : by_edge) {
      std::sort(samples.begin(), samples.end(), [](auto* a, auto* b) { return a->t < b->t; });
      VertexHandle from(static_cast<int>(edge.first));
      const VertexHandle to(static_cast<int>(edge.second));
      for (const BoundarySample* s : samples) {
        const Point p = to_om(s->point.position);
        if (s->t <= 1e-9) {
          if (locked(from)) throw Error(ErrorKind::kInternal, "remesh: two samples on one vertex");
          mesh_.set_point(from, p);
          mesh_.property(gid_, from) = s->point.global_id;
          continue;
        }
        const HalfedgeHandle h = mesh_.find_halfedge(from, to);
        if (!h.is_valid() || !mesh_.is_boundary(mesh_.edge_handle(h)))
          throw Error(ErrorKind::kInternal, "remesh: sample not on a boundary edge of submesh " +
                                                std::to_string(task_.id));
        const VertexHandle v = mesh_.split(mesh_.edge_handle(h), p);
        mesh_.property(gid_, v) = s->point.global_id;
        from = v;
      }
    }
  }

  Point project(const Point& p) const { return to_om(surface_.closest_point(to_eigen(p)).point); }

  // The wanted edge length at p: the target scaled by the task's size field at p's closest
  // surface point (barycentric in task.vertex_size) relative to task.edge_length.
  double target_at(const Point& p) const {
    const double l = options_.target_edge_length;
    if (task_.vertex_size.size() != task_.surface.num_vertices() || !(task_.edge_length > 0)) return l;
    const ClosestPoint c = surface_.closest_point(to_eigen(p));
    const std::uint32_t* v = task_.surface.face_begin(surface_.triangle_to_face(c.triangle));
    const double size = c.barycentric.x() * task_.vertex_size[v[0]] + c.barycentric.y() * task_.vertex_size[v[1]] +
                        c.barycentric.z() * task_.vertex_size[v[2]];
    return l * size / task_.edge_length;
  }
  double edge_target(EdgeHandle e) const {
    const auto h = mesh_.halfedge_handle(e, 0);
    return target_at((mesh_.point(mesh_.from_vertex_handle(h)) + mesh_.point(mesh_.to_vertex_handle(h))) * 0.5);
  }

  void split_long_edges() {
    const std::size_t n = mesh_.n_edges();
    for (std::size_t i = 0; i < n; ++i) {
      const EdgeHandle e(static_cast<int>(i));
      if (mesh_.status(e).deleted() || mesh_.is_boundary(e)) continue;
      const double length = mesh_.calc_edge_length(e);
      if (length <= high_ * min_scale_ || (sized() && length <= 4.0 / 3.0 * edge_target(e))) continue;
      const auto h = mesh_.halfedge_handle(e, 0);
      const Point mid = (mesh_.point(mesh_.from_vertex_handle(h)) + mesh_.point(mesh_.to_vertex_handle(h))) * 0.5;
      const VertexHandle v = mesh_.split(e, project(mid));
      mesh_.property(gid_, v) = -1;
    }
  }

  // Would moving from(h) onto to(h) keep every surviving face around from(h) unflipped?
  bool collapse_keeps_orientation(HalfedgeHandle h, double min_normal_dot) const {
    const VertexHandle v0 = mesh_.from_vertex_handle(h), v1 = mesh_.to_vertex_handle(h);
    const Point p0 = mesh_.point(v0), p1 = mesh_.point(v1);
    for (auto f : mesh_.vf_range(v0)) {
      bool has_v1 = false;
      Point q[3];
      int k = 0;
      for (auto v : mesh_.fv_range(f)) {
        has_v1 = has_v1 || v == v1;
        q[k++] = mesh_.point(v);
      }
      if (has_v1) continue;
      Point r[3] = {q[0], q[1], q[2]};
      for (auto& x : r)
        if (x == p0) x = p1;
      const Point n_old = OpenMesh::cross(q[1] - q[0], q[2] - q[0]);
      const Point n_new = OpenMesh::cross(r[1] - r[0], r[2] - r[0]);
      const double lo = n_old.norm(), ln = n_new.norm();
      if (ln <= 1e-14 * high_ * high_) return false;
      if (lo > 0 && OpenMesh::dot(n_old, n_new) / (lo * ln) < min_normal_dot) return false;
    }
    return true;
  }

  double surface_distance(const Point& p) const {
    return std::sqrt(surface_.closest_point(to_eigen(p)).squared_distance);
  }

  // Do the triangles around from(h), once it moves onto to(h), stay within tol_ of the input
  // surface, and does the removed vertex stay within tol_ of them?
  bool collapse_keeps_geometry(HalfedgeHandle h) const {
    const VertexHandle v0 = mesh_.from_vertex_handle(h), v1 = mesh_.to_vertex_handle(h);
    const Point p0 = mesh_.point(v0), p1 = mesh_.point(v1);
    double nearest = std::numeric_limits<double>::infinity();
    for (auto f : mesh_.vf_range(v0)) {
      Point q[3];
      int k = 0;
      bool has_v1 = false;
      for (auto v : mesh_.fv_range(f)) {
        has_v1 = has_v1 || v == v1;
        q[k++] = v == v0 ? p1 : mesh_.point(v);
      }
      if (has_v1) continue;
      if (surface_distance((q[0] + q[1] + q[2]) / 3.0) > tol_) return false;
      const auto c = closest_point_on_triangle(to_eigen(p0), to_eigen(q[0]), to_eigen(q[1]), to_eigen(q[2]));
      nearest = std::min(nearest, std::sqrt(c.squared_distance));
    }
    return nearest <= tol_;
  }

  bool collapse_keeps_short(HalfedgeHandle h) const {
    const VertexHandle v0 = mesh_.from_vertex_handle(h), v1 = mesh_.to_vertex_handle(h);
    const Point p1 = mesh_.point(v1);
    const double high = sized() ? 4.0 / 3.0 * target_at(p1) : high_;
    for (auto w : mesh_.vv_range(v0))
      if ((mesh_.point(w) - p1).norm() > high) return false;
    return true;
  }

  void collapse_short_edges() {
    const std::size_t n = mesh_.n_edges();
    for (std::size_t i = 0; i < n; ++i) {
      const EdgeHandle e(static_cast<int>(i));
      if (mesh_.status(e).deleted() || mesh_.is_boundary(e)) continue;
      const double length = mesh_.calc_edge_length(e);
      if (length >= low_ * max_scale_ || (sized() && length >= 4.0 / 5.0 * edge_target(e))) continue;
      HalfedgeHandle h = mesh_.halfedge_handle(e, 0);
      // Remove an interior vertex; prefer keeping the boundary (or locked) endpoint.
      auto removable = [&](VertexHandle v) { return !locked(v) && !mesh_.is_boundary(v); };
      HalfedgeHandle candidates[2] = {h, mesh_.opposite_halfedge_handle(h)};
      if (!removable(mesh_.from_vertex_handle(candidates[0]))) std::swap(candidates[0], candidates[1]);
      for (auto c : candidates) {
        if (!removable(mesh_.from_vertex_handle(c))) continue;
        // Never pile triangles onto a boundary vertex that must itself go.
        const VertexHandle keep = mesh_.to_vertex_handle(c);
        if (mesh_.is_boundary(keep) && !locked(keep)) continue;
        if (!mesh_.is_collapse_ok(c) || !collapse_keeps_short(c) || !collapse_keeps_orientation(c, 0.5) ||
            !collapse_keeps_geometry(c))
          continue;
        mesh_.collapse(c);
        break;
      }
    }
  }

  std::size_t pending_boundary_vertices() const {
    std::size_t n = 0;
    for (auto v : mesh_.vertices())
      if (mesh_.is_boundary(v) && !locked(v)) ++n;
    return n;
  }

  void eliminate_boundary_vertices(double min_normal_dot) {
    const std::size_t n = mesh_.n_vertices();
    for (std::size_t i = 0; i < n; ++i) {
      const VertexHandle v(static_cast<int>(i));
      if (mesh_.status(v).deleted() || !mesh_.is_boundary(v) || locked(v)) continue;
      HalfedgeHandle out = mesh_.halfedge_handle(v);  // boundary halfedge leaving v
      if (!mesh_.is_boundary(out))
        for (auto h : mesh_.voh_range(v))
          if (mesh_.is_boundary(h)) out = h;
      const HalfedgeHandle back = mesh_.opposite_halfedge_handle(mesh_.prev_halfedge_handle(out));
      HalfedgeHandle candidates[2] = {out, back};
      if (mesh_.calc_edge_length(mesh_.edge_handle(back)) < mesh_.calc_edge_length(mesh_.edge_handle(out)))
        std::swap(candidates[0], candidates[1]);
      for (auto c : candidates) {
        if (!mesh_.is_collapse_ok(c) || !collapse_keeps_orientation(c, min_normal_dot)) continue;
        mesh_.collapse(c);
        break;
      }
    }
  }

  // Flips `e` if the two new triangles keep the orientation of the old pair.
  bool flip_keeps_orientation(EdgeHandle e) const {
    const auto h0 = mesh_.halfedge_handle(e, 0), h1 = mesh_.halfedge_handle(e, 1);
    const Point pa = mesh_.point(mesh_.to_vertex_handle(h0)), pb = mesh_.point(mesh_.to_vertex_handle(h1));
    const Point pc = mesh_.point(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h0)));
    const Point pd = mesh_.point(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h1)));
    const Point n_old = OpenMesh::cross(pa - pb, pc - pb) + OpenMesh::cross(pb - pa, pd - pa);
    const Point n1 = OpenMesh::cross(pd - pc, pa - pc), n2 = OpenMesh::cross(pc - pd, pb - pd);
    const double min_area = 1e-3 * low_ * low_;
    return OpenMesh::dot(n1, n_old) > 0 && OpenMesh::dot(n2, n_old) > 0 && n1.norm() >= min_area &&
           n2.norm() >= min_area;
  }

  // A boundary vertex that no checked collapse removes: shrink its fan by flips (shape kept),
  // then by pulling interior neighbours in, and collapse it along the boundary.
  void force_eliminate(VertexHandle v) {
    for (bool progress = true; progress && mesh_.valence(v) > 3;) {
      progress = false;
      for (auto h : mesh_.voh_range(v)) {
        const EdgeHandle e = mesh_.edge_handle(h);
        if (mesh_.is_boundary(e) || !mesh_.is_flip_ok(e) || !flip_keeps_orientation(e)) continue;
        mesh_.flip(e);
        progress = true;
        break;
      }
    }
    HalfedgeHandle out = mesh_.halfedge_handle(v);
    if (!mesh_.is_boundary(out))
      for (auto h : mesh_.voh_range(v))
        if (mesh_.is_boundary(h)) out = h;
    const HalfedgeHandle back = mesh_.opposite_halfedge_handle(mesh_.prev_halfedge_handle(out));
    // A chord between v's two boundary neighbours blocks both collapses (they would double it):
    // flip it away, or split it.
    const HalfedgeHandle chord = mesh_.find_halfedge(mesh_.to_vertex_handle(out), mesh_.to_vertex_handle(back));
    if (chord.is_valid() && !mesh_.is_boundary(mesh_.edge_handle(chord))) {
      const EdgeHandle e = mesh_.edge_handle(chord);
      if (mesh_.is_flip_ok(e) && flip_keeps_orientation(e)) {
        mesh_.flip(e);
      } else {
        const Point mid = (mesh_.point(mesh_.from_vertex_handle(chord)) + mesh_.point(mesh_.to_vertex_handle(chord))) * 0.5;
        const VertexHandle x = mesh_.split(e, project(mid));
        mesh_.property(gid_, x) = -1;
      }
    }
    for (auto c : {out, back})
      if (mesh_.is_collapse_ok(c) && collapse_keeps_orientation(c, -0.5)) {
        mesh_.collapse(c);
        return;
      }
    for (bool progress = true; progress && mesh_.valence(v) > 3;) {
      progress = false;
      for (auto h : mesh_.vih_range(v)) {  // h: x -> v
        const VertexHandle x = mesh_.from_vertex_handle(h);
        if (locked(x) || mesh_.is_boundary(x) || !mesh_.is_collapse_ok(h)) continue;
        if (!collapse_keeps_orientation(h, -0.5)) continue;
        mesh_.collapse(h);
        progress = true;
        break;
      }
    }
    for (auto c : {out, back}) {
      if (!mesh_.is_collapse_ok(c)) continue;
      mesh_.collapse(c);
      ++forced_;
      return;
    }
  }

  int target_valence(VertexHandle v) const { return mesh_.is_boundary(v) ? 4 : 6; }

  void flip_edges() {
    for (auto e : mesh_.edges()) {
      if (mesh_.status(e).deleted() || mesh_.is_boundary(e) || !mesh_.is_flip_ok(e)) continue;
      const auto h0 = mesh_.halfedge_handle(e, 0), h1 = mesh_.halfedge_handle(e, 1);
      const VertexHandle a = mesh_.to_vertex_handle(h0), b = mesh_.to_vertex_handle(h1);
      const VertexHandle c = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h0));
      const VertexHandle d = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h1));
      auto dev = [&](VertexHandle v, int delta) {
        return std::abs(static_cast<int>(mesh_.valence(v)) + delta - target_valence(v));
      };
      const int before = dev(a, 0) + dev(b, 0) + dev(c, 0) + dev(d, 0);
      const int after = dev(a, -1) + dev(b, -1) + dev(c, 1) + dev(d, 1);
      if (after >= before) continue;
      if (!flip_keeps_orientation(e)) continue;
      if (surface_distance((mesh_.point(c) + mesh_.point(d)) * 0.5) > tol_) continue;
      mesh_.flip(e);
    }
  }

  static double min_angle(const Point& a, const Point& b, const Point& c) {
    auto angle = [](const Point& p, const Point& q, const Point& r) {
      const Point u = q - p, v = r - p;
      const double l = u.norm() * v.norm();
      return l > 0 ? std::acos(std::clamp(OpenMesh::dot(u, v) / l, -1.0, 1.0)) : 0.0;
    };
    return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
  }

  // Flips edges whose two triangles include a needle or a sliver (min angle under 20 degrees)
  // when the flipped pair has a larger minimum angle and stays on the surface: this removes the
  // flat "ears" that boundary elimination leaves between three samples of a straight curve.
  void improve_angles() {
    const double kBad = 20.0 * 3.14159265358979323846 / 180.0;
    for (int pass = 0; pass < 3; ++pass) {
      std::size_t flips = 0;
      for (auto e : mesh_.edges()) {
        if (mesh_.status(e).deleted() || mesh_.is_boundary(e) || !mesh_.is_flip_ok(e)) continue;
        const auto h0 = mesh_.halfedge_handle(e, 0), h1 = mesh_.halfedge_handle(e, 1);
        const Point pa = mesh_.point(mesh_.to_vertex_handle(h0)), pb = mesh_.point(mesh_.to_vertex_handle(h1));
        const Point pc = mesh_.point(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h0)));
        const Point pd = mesh_.point(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h1)));
        const double before = std::min(min_angle(pb, pa, pc), min_angle(pa, pb, pd));
        if (before >= kBad) continue;
        const double after = std::min(min_angle(pc, pd, pa), min_angle(pd, pc, pb));
        if (after <= before * 1.05 + 1e-9) continue;
        if (!flip_keeps_orientation(e) || surface_distance((pc + pd) * 0.5) > tol_) continue;
        mesh_.flip(e);
        ++flips;
      }
      if (flips == 0) break;
    }
  }

  // Needles and caps that survive (min angle under 2 degrees, e.g. an interior vertex projected
  // onto the boundary): collapse the shortest edge away from an interior vertex, or flip the
  // longest edge. Degenerate triangles would become degenerate quads.
  void remove_slivers() {
    const double kSliver = 2.0 * 3.14159265358979323846 / 180.0;
    for (int pass = 0; pass < 4; ++pass) {
      std::size_t fixed = 0;
      for (auto f : mesh_.faces()) {
        if (mesh_.status(f).deleted()) continue;
        HalfedgeHandle hs[3];
        Point p[3];
        int k = 0;
        for (auto h : mesh_.fh_range(f)) {
          hs[k] = h;
          p[k++] = mesh_.point(mesh_.from_vertex_handle(h));
        }
        if (min_angle(p[0], p[1], p[2]) >= kSliver) continue;
        std::sort(hs, hs + 3, [&](HalfedgeHandle a, HalfedgeHandle b) {
          return mesh_.calc_edge_length(a) < mesh_.calc_edge_length(b);
        });
        bool done = false;
        for (auto h : {hs[0], mesh_.opposite_halfedge_handle(hs[0])}) {
          const VertexHandle from = mesh_.from_vertex_handle(h);
          if (locked(from) || mesh_.is_boundary(from) || !mesh_.is_collapse_ok(h)) continue;
          if (!collapse_keeps_orientation(h, 0.0)) continue;
          mesh_.collapse(h);
          done = true;
          break;
        }
        if (!done) {
          const EdgeHandle longest = mesh_.edge_handle(hs[2]);
          if (!mesh_.is_boundary(longest) && mesh_.is_flip_ok(longest) && flip_keeps_orientation(longest)) {
            mesh_.flip(longest);
            done = true;
          }
        }
        fixed += done;
      }
      if (fixed == 0) break;
    }
  }

  // Tangential relaxation towards the 1-ring centroid; with a size field the neighbours weigh
  // 1 / (mean size of the edge), which balances |e| / size over the ring (a graded mesh keeps its
  // grading instead of being evened out).
  void smooth(double lambda) {
    mesh_.update_face_normals();
    mesh_.update_vertex_normals();
    std::vector<Point> target(mesh_.n_vertices());
    std::vector<double> size;
    if (sized()) {
      size.assign(mesh_.n_vertices(), 1.0);
      for (auto v : mesh_.vertices())
        if (!mesh_.status(v).deleted()) size[v.idx()] = target_at(mesh_.point(v));
    }
    for (auto v : mesh_.vertices()) {
      if (mesh_.status(v).deleted() || mesh_.is_boundary(v) || locked(v)) continue;
      Point c(0, 0, 0);
      double w_sum = 0;
      for (auto w : mesh_.vv_range(v)) {
        const double weight = size.empty() ? 1.0 : 2.0 / (size[v.idx()] + size[w.idx()]);
        c += mesh_.point(w) * weight;
        w_sum += weight;
      }
      if (w_sum == 0) continue;
      c /= w_sum;
      const Point p = mesh_.point(v);
      const Point n = mesh_.normal(v);
      if (!std::isfinite(n[0]) || !std::isfinite(n[1]) || !std::isfinite(n[2])) continue;
      Point d = c - p;
      d -= n * OpenMesh::dot(n, d);
      target[v.idx()] = p + d * lambda;
    }
    for (auto v : mesh_.vertices()) {
      if (mesh_.status(v).deleted() || mesh_.is_boundary(v) || locked(v)) continue;
      const Point old = mesh_.point(v);
      mesh_.set_point(v, project(target[v.idx()]));
      // Undo a move that folds an incident triangle.
      bool folded = false;
      for (auto f : mesh_.vf_range(v)) {
        if (OpenMesh::dot(mesh_.calc_face_normal(f), mesh_.normal(f)) <= 0.0) {
          folded = true;
          break;
        }
      }
      if (folded) mesh_.set_point(v, old);
    }
  }

  // Error-driven refinement: input vertices farther than tol_ from the result are inserted (the
  // farthest per result face each round) by splitting the face, or the edge, nearest to them.
  std::size_t insert_far_input_vertices(double* max_deviation) {
    std::size_t inserted = 0;
    *max_deviation = 0;
    for (int round = 0; round <= options_.refinement_rounds; ++round) {
      mesh_.garbage_collection();
      const IndexedMesh current = to_indexed(mesh_);
      const TriangleBVH result_bvh(current);
      std::vector<std::pair<double, std::uint32_t>> far_of_face(mesh_.n_faces(), {0.0, 0});
      std::vector<Vec3> bary_of_face(mesh_.n_faces());
      double worst = 0;
      for (std::uint32_t i = 0; i < probes_.size(); ++i) {
        const auto c = result_bvh.closest_point(probes_[i]);
        const double d = std::sqrt(c.squared_distance);
        worst = std::max(worst, d);
        const std::uint32_t f = result_bvh.triangle_to_face(c.triangle);
        if (d > tol_ && d > far_of_face[f].first) {
          far_of_face[f] = {d, i};
          bary_of_face[f] = c.barycentric;
        }
      }
      // The other direction: result faces whose centre is off the surface get a surface point.
      std::vector<Point> face_target(mesh_.n_faces());
      std::size_t off_faces = 0;
      std::vector<char> has_target(mesh_.n_faces(), 0);
      for (auto f : mesh_.faces()) {
        if (far_of_face[f.idx()].first != 0) continue;
        const Point c = mesh_.calc_face_centroid(f);
        const auto cp = surface_.closest_point(to_eigen(c));
        if (std::sqrt(cp.squared_distance) <= tol_) continue;
        // Only faces large enough to split, at a point well away from their corners.
        double shortest = std::numeric_limits<double>::infinity(), nearest_corner = shortest;
        for (auto h : mesh_.fh_range(f)) shortest = std::min(shortest, mesh_.calc_edge_length(h));
        for (auto v : mesh_.fv_range(f)) nearest_corner = std::min(nearest_corner, (mesh_.point(v) - to_om(cp.point)).norm());
        if (shortest < 0.25 * low_ || nearest_corner < 0.3 * shortest) continue;
        face_target[f.idx()] = to_om(cp.point);
        has_target[f.idx()] = 1;
        ++off_faces;
      }
      *max_deviation = worst;
      if ((worst <= tol_ && off_faces == 0) || round == options_.refinement_rounds) break;
      std::size_t this_round = 0;
      std::vector<char> touched(far_of_face.size(), 0);  // faces changed by an edge split
      for (std::size_t f = 0; f < far_of_face.size(); ++f) {
        const FaceHandle fh(static_cast<int>(f));
        if (touched[f]) continue;
        if (far_of_face[f].first == 0) {
          if (has_target[f]) {
            const VertexHandle v = mesh_.split(fh, face_target[f]);
            mesh_.property(gid_, v) = -1;
            ++this_round;
          }
          continue;
        }
        const Point p = to_om(probes_[far_of_face[f].second]);
        // Near an edge of the face: split that edge (unless it is a boundary edge) instead.
        int corner;
        const double smallest = bary_of_face[f].minCoeff(&corner);
        VertexHandle fv[3];
        int k = 0;
        for (auto v : mesh_.fv_range(fh)) fv[k++] = v;
        const HalfedgeHandle opposite = mesh_.find_halfedge(fv[(corner + 1) % 3], fv[(corner + 2) % 3]);
        VertexHandle v;
        if (smallest < 0.05 && opposite.is_valid() && !mesh_.is_boundary(mesh_.edge_handle(opposite))) {
          const int other = mesh_.opposite_face_handle(opposite).idx();
          if (static_cast<std::size_t>(other) < touched.size()) touched[other] = 1;
          v = mesh_.split(mesh_.edge_handle(opposite), p);
        } else
          v = mesh_.split(fh, p);
        mesh_.property(gid_, v) = -1;
        ++this_round;
      }
      inserted += this_round;
      // Repair the shape of the split fans: flips, then a tangential relaxation projected onto
      // the surface (a split leaves obtuse triangles, whose pairs are reflex quads that
      // Blossom-Quad cannot use); the next round's check catches any probe the moves uncovered.
      flip_edges();
      if (this_round == 0) break;
      improve_angles();
      smooth(0.5);
    }
    return inserted;
  }

  void check_boundary() {
    std::size_t samples = 0;
    for (const auto& loop : task_.loops) samples += loop.size();
    std::size_t boundary = 0;
    for (auto v : mesh_.vertices()) {
      if (!mesh_.is_boundary(v)) continue;
      ++boundary;
      if (!locked(v)) {
        HalfedgeHandle out = mesh_.halfedge_handle(v);
        const HalfedgeHandle back = mesh_.opposite_halfedge_handle(mesh_.prev_halfedge_handle(out));
        const VertexHandle a = mesh_.to_vertex_handle(out), b = mesh_.to_vertex_handle(back);
        throw Error(ErrorKind::kInternal,
                    "remesh: submesh " + std::to_string(task_.id) + ": an input boundary vertex could not be removed" +
                        " (valence " + std::to_string(mesh_.valence(v)) + ", neighbours locked " +
                        std::to_string(locked(a)) + std::to_string(locked(b)) + ", collapse ok " +
                        std::to_string(mesh_.is_collapse_ok(out)) + std::to_string(mesh_.is_collapse_ok(back)) +
                        ", chord " + std::to_string(mesh_.find_halfedge(a, b).is_valid()) + ", faces " +
                        std::to_string(mesh_.n_faces()) + ")");
      }
    }
    if (boundary != samples)
      throw Error(ErrorKind::kInternal, "remesh: submesh " + std::to_string(task_.id) + " has " +
                                            std::to_string(boundary) + " boundary vertices, expected " +
                                            std::to_string(samples));
  }

  const SubmeshTask& task_;
  const TriangleBVH& surface_;
  FixedBoundaryRemeshOptions options_;
  TriMesh mesh_;
  OpenMesh::VPropHandleT<std::int64_t> gid_;
  double high_ = 0, low_ = 0, tol_ = 0;
  double min_scale_ = 1, max_scale_ = 1;  // range of the size field relative to the uniform target
  std::size_t forced_ = 0;  // boundary vertices removed by force_eliminate
  std::vector<Vec3> probes_;  // input surface points the result must stay close to
};

}  // namespace

FixedBoundaryRemeshResult remesh_with_fixed_boundary(const SubmeshTask& task, const TriangleBVH& surface,
                                                     const FixedBoundaryRemeshOptions& options) {
  return Remesher(task, surface, options).run();
}

}  // namespace dcquad
