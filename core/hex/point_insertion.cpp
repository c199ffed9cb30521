#include "core/hex/point_insertion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "core/error.h"
#include "core/hex/tetrahedralize.h"

namespace dcquad {
namespace {

// Points bucketed on a uniform grid of cubic cells (hashed integer cell coordinates).
class CellBuckets {
 public:
  explicit CellBuckets(double cell) : cell_(cell) {}
  void add(const Vec3& p) { cells_[key(coord(p.x()), coord(p.y()), coord(p.z()))].push_back(p); }
  // True if near(q) holds for a point q in the 27 cells around p's cell.
  template <class Near>
  bool any_around(const Vec3& p, Near&& near) const {
    const std::int64_t cx = coord(p.x()), cy = coord(p.y()), cz = coord(p.z());
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells_.end()) continue;
          for (const Vec3& q : it->second)
            if (near(q)) return true;
        }
    return false;
  }

 private:
  std::int64_t coord(double x) const { return static_cast<std::int64_t>(std::floor(x / cell_)); }
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
    const auto m = [](std::int64_t v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
    return m(x) | (m(y) << 21) | (m(z) << 42);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Vec3>> cells_;
};

// Points bucketed on a uniform grid in frame coordinates, cell = the exclusion half-width.
class LinfGrid {
 public:
  explicit LinfGrid(double cell) : cells_(cell) {}
  bool any_within(const Vec3& u, double r) const {
    return cells_.any_around(u, [&](const Vec3& q) { return (q - u).cwiseAbs().maxCoeff() < r; });
  }
  void add(const Vec3& u) { cells_.add(u); }

 private:
  CellBuckets cells_;
};

// Points bucketed on a uniform Euclidean grid of cell sqrt(3) x the half-width r, so that an
// L-inf box of half-width r in any frame (inside the ball of radius sqrt(3) r) lies within the
// 27 cells around its centre's cell.
class FrameBoxGrid {
 public:
  explicit FrameBoxGrid(double r) : r_(r), cells_(r * std::sqrt(3.0)) {}
  // True if a point q has |frame^T (q - c)|_inf < r.
  bool any_within(const Vec3& c, const Eigen::Matrix3d& frame) const {
    return cells_.any_around(c, [&](const Vec3& q) { return (frame.transpose() * (q - c)).cwiseAbs().maxCoeff() < r_; });
  }
  void add(const Vec3& p) { cells_.add(p); }

 private:
  double r_;
  CellBuckets cells_;
};

// The boundary pass's edge rule: a closest point within `margin` of an edge of its triangle is
// refused, unless the edge is inside a planar region (tetrahedralize.h, planar_regions: such edges
// vanish when the region is retriangulated).
class EdgeMargin {
 public:
  EdgeMargin(const IndexedMesh& surface, double margin) : surface_(surface), margin_(margin) {
    std::vector<std::array<std::uint32_t, 3>> tris(surface.num_faces());
    for (std::size_t f = 0; f < surface.num_faces(); ++f) std::copy(surface.face_begin(f), surface.face_begin(f) + 3, tris[f].begin());
    const std::vector<std::uint32_t> region = planar_regions(surface.points, tris);
    std::unordered_map<std::uint64_t, std::uint32_t> first_face;
    for (std::uint32_t f = 0; f < surface.num_faces(); ++f) {
      const std::uint32_t* v = surface.face_begin(f);
      for (int e = 0; e < 3; ++e) {
        const std::uint64_t key = edge_key(v[e], v[(e + 1) % 3]);
        const auto [it, fresh] = first_face.try_emplace(key, f);
        if (!fresh) flat_edge_[key] = region[it->second] == region[f] ? 1 : 0;
      }
    }
  }
  bool near_edge(const Vec3& point, std::uint32_t face) const {
    const std::uint32_t* v = surface_.face_begin(face);
    for (int e = 0; e < 3; ++e) {
      const Vec3 &a = surface_.points[v[e]], &b = surface_.points[v[(e + 1) % 3]];
      const auto flat = flat_edge_.find(edge_key(v[e], v[(e + 1) % 3]));
      if (flat != flat_edge_.end() && flat->second) continue;
      const double t = std::clamp((point - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      if ((point - (a + t * (b - a))).norm() < margin_) return true;
    }
    return false;
  }

 private:
  static std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
  }
  const IndexedMesh& surface_;
  double margin_;
  std::unordered_map<std::uint64_t, char> flat_edge_;
};

// The lattice of the frame over the bounding box of `points` (frame coordinates), at step h or
// fitted to the planar faces (fit_planes); fills out.lattice_step and the fit's areas.
struct Lattice {
  long n[3] = {0, 0, 0};
  Vec3 lo = Vec3::Zero();
  Vec3 step = Vec3::Ones();
  Vec3 node(const Eigen::Matrix3d& frame, long i, long j, long k) const {
    return frame * (lo + Vec3(step.x() * static_cast<double>(i), step.y() * static_cast<double>(j),
                              step.z() * static_cast<double>(k)));
  }
};

Lattice make_lattice(const IndexedMesh& surface, const std::vector<Vec3>& points, const Eigen::Matrix3d& frame,
                     const PointInsertionOptions& options, PointInsertionResult& out) {
  const double h = options.size;
  const Eigen::Matrix3d to_frame = frame.transpose();
  Lattice lat;
  lat.step = Vec3::Constant(h);
  Vec3 lo = to_frame * points[0], hi = lo;
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(to_frame * p);
    hi = hi.cwiseMax(to_frame * p);
  }
  if (((hi - lo) / h).maxCoeff() > 1e6) throw Error(ErrorKind::kResourceExhausted, "hex mesh: size too small for the domain");
  lat.lo = lo;
  if (options.fit_planes) {
    const LatticeFit fit = fit_lattice_to_planes(surface, frame, h, options.max_step_ratio);
    for (int a = 0; a < 3; ++a) {
      lat.step[a] = fit.step[a];
      // The first node at or below lo on the lattice through the fitted plane.
      lat.lo[a] = fit.origin[a] - std::ceil((fit.origin[a] - lo[a]) / lat.step[a]) * lat.step[a];
    }
    out.fitted_plane_area = fit.fitted_area;
    out.axis_plane_area = fit.axis_area;
  }
  for (int a = 0; a < 3; ++a) lat.n[a] = static_cast<long>(std::floor((hi[a] - lat.lo[a]) / lat.step[a] + 1e-9)) + 1;
  out.lattice_step = lat.step;
  return lat;
}

[[noreturn]] void too_many_points(std::size_t max_points) {
  throw Error(ErrorKind::kResourceExhausted,
              "hex mesh: more than " + std::to_string(max_points) + " points; use a larger size");
}

// insert_points_frontal with frame_kind = kField (point_insertion.h, "Along the field").
PointInsertionResult insert_along_field(const IndexedMesh& surface, const ClosedSurface& domain, const TriangleBVH& bvh,
                                        const Eigen::Matrix3d& frame, const PointInsertionOptions& options) {
  const double h = options.size;
  if (!(options.field_spacing_factor > 0) || !std::isfinite(options.field_spacing_factor))
    throw Error(ErrorKind::kInvalidInput, "hex mesh: the field spacing factor must be positive and finite");
  VolumeFrameFieldOptions field_options = options.field;
  if (options.field_snap_to_frame) field_options.snap_frame = frame;
  const VolumeFrameField field(surface, domain, bvh, options.field_spacing_factor * h, field_options);
  const double box = options.box_factor * h;
  const double near2 = options.surface_factor * h * options.surface_factor * h;
  const double agree = options.field_agreement_deg * 3.14159265358979323846 / 180;
  PointInsertionResult out;
  out.field_stats = field.stats();
  out.points = surface.points;
  out.surface_points = surface.points.size();
  FrameBoxGrid grid(box);
  for (const Vec3& p : out.points) grid.add(p);
  // Proposals near the surface, for the boundary pass: closest point, its face, and whether a
  // lattice node (box in the global frame) or the front (box in the field's frame) made it.
  struct NearSurface {
    Vec3 point;
    std::uint32_t face;
    bool lattice;
  };
  std::vector<NearSurface> near_surface;
  bool proposing_lattice = false;
  std::optional<std::uint32_t> hint;
  const auto record_near = [&](const Vec3& c, const ClosestPoint* known) {
    if (!options.project_to_surface) return;
    const ClosestPoint cp = known ? *known : bvh.closest_point(c, hint);
    hint = cp.triangle;
    if (cp.squared_distance < near2) near_surface.push_back({cp.point, bvh.triangle_to_face(cp.triangle), proposing_lattice});
  };
  // Rules (1)-(3), the box in frame f; keeps c and returns true if it passes.
  const auto propose = [&](const Vec3& c, const Eigen::Matrix3d& f) {
    ++out.proposed;
    if (grid.any_within(c, f)) {
      ++out.rejected_box;
      if (proposing_lattice) record_near(c, nullptr);  // as the lattice's pass: every node near the surface
      return false;
    }
    if (!domain.inside(c)) {
      ++out.rejected_outside;
      record_near(c, nullptr);
      return false;
    }
    const ClosestPoint cp = bvh.closest_point(c, hint);
    hint = cp.triangle;
    if (cp.squared_distance < near2) {
      ++out.rejected_near_surface;
      record_near(c, &cp);
      return false;
    }
    if (out.points.size() >= options.max_points) too_many_points(options.max_points);
    grid.add(c);
    out.points.push_back(c);
    return true;
  };
  std::deque<std::uint32_t> queue;
  if (options.seeding == PointSeeding::kLattice && !out.points.empty()) {
    // The hybrid's lattice: the nodes where the field agrees with the frame, and those deeper
    // than field_layer_factor * h whatever the field.
    const Lattice lat = make_lattice(surface, out.points, frame, options, out);
    const double layer2 = options.field_layer_factor * h * options.field_layer_factor * h;
    proposing_lattice = true;
    for (long k = 0; k < lat.n[2]; ++k)
      for (long j = 0; j < lat.n[1]; ++j)
        for (long i = 0; i < lat.n[0]; ++i) {
          const Vec3 c = lat.node(frame, i, j, k);
          const std::optional<Eigen::Matrix3d> f = field.frame_at(c);
          if (!f) continue;  // outside, away from the surface
          if (frame_distance(frame, *f) > agree) {
            const ClosestPoint cp = bvh.closest_point(c, hint);
            hint = cp.triangle;
            if (!(cp.squared_distance >= layer2)) {
              ++out.disagreeing_nodes;
              if (cp.squared_distance < near2) record_near(c, &cp);  // the lattice's boundary pass still
              continue;
            }
          }
          if (propose(c, frame)) ++out.lattice_points;
        }
    proposing_lattice = false;
  }
  // The front along the field, from the points queued, to exhaustion.
  const auto run_front = [&]() {
    while (!queue.empty()) {
      const Vec3 p = out.points[queue.front()];
      queue.pop_front();
      const std::optional<Eigen::Matrix3d> fp = field.frame_at(p);
      if (!fp) {
        ++out.no_field;
        continue;
      }
      for (int axis = 0; axis < 3; ++axis)
        for (const double sign : {1.0, -1.0}) {
          // Midpoint rule: the step follows the field's direction at p + h/2 F(p)_i (matched to
          // F(p)), so a step along a curved wall is its chord and does not drift off it.
          Vec3 dir = fp->col(axis);
          if (options.field_midpoint) {
            const std::optional<Eigen::Matrix3d> fm = field.frame_at(p + sign * 0.5 * h * dir);
            if (fm) dir = match_frame(*fp, *fm).col(axis);
          }
          const Vec3 c = p + sign * h * dir;
          const std::optional<Eigen::Matrix3d> fc = field.frame_at(c);
          if (!fc) {
            ++out.proposed;
            ++out.no_field;
            ++out.rejected_outside;
            continue;
          }
          if (propose(c, *fc)) {
            queue.push_back(static_cast<std::uint32_t>(out.points.size() - 1));
            ++out.front_points;
          }
        }
    }
  };
  for (std::uint32_t i = 0; i < out.surface_points; ++i) queue.push_back(i);
  run_front();
  out.interior_end = out.points.size();
  if (options.project_to_surface && !near_surface.empty()) {
    FrameBoxGrid on_surface(box);
    for (std::uint32_t i = 0; i < out.surface_points; ++i) on_surface.add(out.points[i]);
    const EdgeMargin edges(surface, options.edge_margin * h);
    for (const NearSurface& ns : near_surface) {
      const Vec3& point = ns.point;
      const std::uint32_t face = ns.face;
      if (edges.near_edge(point, face)) {
        ++out.rejected_near_edge;
        continue;
      }
      const std::optional<Eigen::Matrix3d> f = ns.lattice ? std::optional<Eigen::Matrix3d>(frame) : field.frame_at(point);
      if (on_surface.any_within(point, f ? *f : field.face_frame(face))) continue;
      if (out.points.size() >= options.max_points) too_many_points(options.max_points);
      on_surface.add(point);
      out.points.push_back(point);
      out.projected_face.push_back(face);
    }
  }
  return out;
}

}  // namespace

LatticeFit fit_lattice_to_planes(const IndexedMesh& surface, const Eigen::Matrix3d& frame, double h,
                                 double max_step_ratio) {
  if (!(h > 0) || !std::isfinite(h)) throw Error(ErrorKind::kInvalidInput, "lattice fit: h must be positive and finite");
  if (!(max_step_ratio >= 1)) throw Error(ErrorKind::kInvalidInput, "lattice fit: max_step_ratio must be >= 1");
  LatticeFit fit;
  fit.step = Vec3::Constant(h);
  const double cos_tol = std::cos(1.0 * 3.14159265358979323846 / 180);
  for (int a = 0; a < 3; ++a) {
    const Vec3 axis = frame.col(a);
    // Planes facing the axis: (offset along the axis, area), merged within 1e-6 h.
    std::vector<std::pair<double, double>> planes;
    for (std::size_t f = 0; f < surface.num_faces(); ++f) {
      const std::uint32_t* v = surface.face_begin(f);
      Vec3 area = Vec3::Zero();
      for (std::uint32_t k = 1; k + 1 < surface.face_degree(f); ++k)
        area += (surface.points[v[k]] - surface.points[v[0]]).cross(surface.points[v[k + 1]] - surface.points[v[0]]) / 2;
      const double A = area.norm();
      if (!(A > 0) || std::abs(area.dot(axis)) < cos_tol * A) continue;
      planes.emplace_back(axis.dot(surface.points[v[0]]), A);
    }
    std::sort(planes.begin(), planes.end());
    std::vector<std::pair<double, double>> merged;
    for (const auto& [t, A] : planes) {
      if (!merged.empty() && t - merged.back().first <= 1e-6 * h)
        merged.back().second += A;
      else
        merged.emplace_back(t, A);
    }
    double total = 0;
    for (const auto& pl : merged) total += pl.second;
    fit.axis_area += total;
    if (merged.empty()) continue;
    // The origin on the largest plane (ties: the lowest offset); candidate steps: h, and d / m for
    // the distance d to every other plane and m the layer counts that keep the step within
    // [h / max_step_ratio, h * max_step_ratio].
    std::size_t big = 0;
    for (std::size_t i = 1; i < merged.size(); ++i)
      if (merged[i].second > merged[big].second) big = i;
    const double origin = merged[big].first;
    std::vector<double> candidates{h};
    for (const auto& [t, A] : merged) {
      const double d = std::abs(t - origin);
      if (!(d > 1e-6 * h)) continue;
      const long m_lo = std::max(1L, static_cast<long>(std::ceil(d / (h * max_step_ratio) - 1e-12)));
      const long m_hi = static_cast<long>(std::floor(d * max_step_ratio / h + 1e-12));
      for (long m = m_lo; m <= m_hi && m - m_lo < 64; ++m) candidates.push_back(d / static_cast<double>(m));
    }
    double best_score = -1, best_step = h;
    for (const double st : candidates) {
      if (st < h / max_step_ratio * (1 - 1e-12) || st > h * max_step_ratio * (1 + 1e-12)) continue;
      double score = 0;
      for (const auto& [t, A] : merged) {
        const double r = (t - origin) / st;
        if (std::abs(r - std::round(r)) * st <= 1e-3 * h) score += A;
      }
      // More fitted area wins; then the step nearer to h (relative), then the smaller step.
      const auto closeness = [&](double x) { return std::abs(std::log(x / h)); };
      if (score > best_score * (1 + 1e-9) ||
          (score >= best_score * (1 - 1e-9) &&
           (closeness(st) < closeness(best_step) - 1e-12 ||
            (std::abs(closeness(st) - closeness(best_step)) <= 1e-12 && st < best_step)))) {
        best_score = score;
        best_step = st;
      }
    }
    fit.step[a] = best_step;
    fit.origin[a] = origin;
    fit.fitted_area += best_score;
  }
  return fit;
}

Eigen::Matrix3d compute_volume_frame(const IndexedMesh& surface, VolumeFrameKind kind) {
  if (kind == VolumeFrameKind::kAxisAligned) return Eigen::Matrix3d::Identity();
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
  for (std::size_t f = 0; f < surface.num_faces(); ++f) {
    const std::uint32_t* v = surface.face_begin(f);
    Vec3 area = Vec3::Zero();  // vector area of the polygon (fan)
    for (std::uint32_t k = 1; k + 1 < surface.face_degree(f); ++k)
      area += (surface.points[v[k]] - surface.points[v[0]]).cross(surface.points[v[k + 1]] - surface.points[v[0]]) / 2;
    const double a = area.norm();
    if (a > 0) tensor += area * area.transpose() / a;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tensor);
  const Vec3 lambda = eig.eigenvalues();
  const double gap = 0.1 * std::max(lambda.cwiseAbs().maxCoeff(), 1e-300);
  const bool distinct[3] = {lambda[1] - lambda[0] > gap && lambda[2] - lambda[0] > gap,
                            lambda[1] - lambda[0] > gap && lambda[2] - lambda[1] > gap,
                            lambda[2] - lambda[1] > gap && lambda[2] - lambda[0] > gap};
  // Keep the well-separated eigenvectors; complete with world axes (Gram-Schmidt, in axis order).
  std::vector<Vec3> axes;
  for (int i = 2; i >= 0; --i) {
    if (!distinct[i]) continue;
    Vec3 e = eig.eigenvectors().col(i);
    int big = 0;
    e.cwiseAbs().maxCoeff(&big);
    if (e[big] < 0) e = -e;
    axes.push_back(e);
  }
  if (axes.size() == 3) axes.pop_back();  // the third follows from the first two
  for (int k = 0; k < 3 && axes.size() < 2; ++k) {
    Vec3 e = Vec3::Unit(k);
    for (const Vec3& a : axes) e -= e.dot(a) * a;
    if (e.norm() > 0.3) axes.push_back(e.normalized());
  }
  Eigen::Matrix3d frame;
  frame.col(0) = axes[0];
  frame.col(1) = axes[1];
  frame.col(2) = axes[0].cross(axes[1]).normalized();
  return frame;
}

PointInsertionResult insert_points_frontal(const IndexedMesh& surface, const ClosedSurface& domain,
                                           const TriangleBVH& bvh, const Eigen::Matrix3d& frame,
                                           const PointInsertionOptions& options) {
  const double h = options.size;
  if (!(h > 0) || !std::isfinite(h))
    throw Error(ErrorKind::kInvalidInput, "hex mesh: the size h must be positive and finite");
  if (options.frame_kind == VolumeFrameKind::kField) return insert_along_field(surface, domain, bvh, frame, options);
  const double box = options.box_factor * h;
  const double near2 = options.surface_factor * h * options.surface_factor * h;
  PointInsertionResult out;
  out.points = surface.points;
  out.surface_points = surface.points.size();
  LinfGrid grid(box);
  const Eigen::Matrix3d to_frame = frame.transpose();
  std::deque<std::uint32_t> queue;
  for (std::uint32_t i = 0; i < out.points.size(); ++i) {
    grid.add(to_frame * out.points[i]);
    if (options.seeding == PointSeeding::kSurfaceVertices) queue.push_back(i);
  }
  std::optional<std::uint32_t> hint;
  // Rules (1)-(3) on a proposal; keeps it and returns true if it passes.
  const auto propose = [&](const Vec3& c) {
    ++out.proposed;
    const Vec3 u = to_frame * c;
    if (grid.any_within(u, box)) {
      ++out.rejected_box;
      return false;
    }
    if (!domain.inside(c)) {
      ++out.rejected_outside;
      return false;
    }
    const ClosestPoint cp = bvh.closest_point(c, hint);
    hint = cp.triangle;
    if (cp.squared_distance < near2) {
      ++out.rejected_near_surface;
      return false;
    }
    if (out.points.size() >= options.max_points) too_many_points(options.max_points);
    grid.add(u);
    out.points.push_back(c);
    return true;
  };
  Lattice lat;
  if (options.seeding == PointSeeding::kLattice && !out.points.empty()) {
    lat = make_lattice(surface, out.points, frame, options, out);
    for (long k = 0; k < lat.n[2]; ++k)
      for (long j = 0; j < lat.n[1]; ++j)
        for (long i = 0; i < lat.n[0]; ++i) propose(lat.node(frame, i, j, k));
  }
  while (!queue.empty()) {
    const Vec3 p = out.points[queue.front()];
    queue.pop_front();
    for (int axis = 0; axis < 3; ++axis) {
      for (const double sign : {1.0, -1.0}) {
        if (propose(p + sign * h * frame.col(axis)))
          queue.push_back(static_cast<std::uint32_t>(out.points.size() - 1));
      }
    }
  }
  // Boundary pass (lattice seeding): the lattice nodes nearer to the surface than
  // surface_factor * h are moved to their closest surface point.
  out.interior_end = out.points.size();
  if (options.seeding == PointSeeding::kLattice && options.project_to_surface && !out.points.empty()) {
    LinfGrid on_surface(box);
    for (std::uint32_t i = 0; i < out.surface_points; ++i) on_surface.add(to_frame * out.points[i]);
    const EdgeMargin edges(surface, options.edge_margin * h);
    for (long k = 0; k < lat.n[2]; ++k)
      for (long j = 0; j < lat.n[1]; ++j)
        for (long i = 0; i < lat.n[0]; ++i) {
          const Vec3 c = lat.node(frame, i, j, k);
          const ClosestPoint cp = bvh.closest_point(c, hint);
          hint = cp.triangle;
          if (!(cp.squared_distance < near2)) continue;
          const std::uint32_t face = bvh.triangle_to_face(cp.triangle);
          if (edges.near_edge(cp.point, face)) {
            ++out.rejected_near_edge;
            continue;
          }
          const Vec3 u = to_frame * cp.point;
          if (on_surface.any_within(u, box)) continue;
          if (out.points.size() >= options.max_points) too_many_points(options.max_points);
          on_surface.add(u);
          out.points.push_back(cp.point);
          out.projected_face.push_back(face);
        }
  }
  return out;
}

}  // namespace dcquad
