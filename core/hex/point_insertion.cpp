#include "core/hex/point_insertion.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "core/error.h"
#include "core/hex/tetrahedralize.h"

namespace dcquad {
namespace {

// Points bucketed on a uniform grid in frame coordinates, cell = the exclusion half-width.
class LinfGrid {
 public:
  explicit LinfGrid(double cell) : cell_(cell) {}
  bool any_within(const Vec3& u, double r) const {
    const std::int64_t cx = coord(u.x()), cy = coord(u.y()), cz = coord(u.z());
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells_.end()) continue;
          for (const Vec3& q : it->second)
            if ((q - u).cwiseAbs().maxCoeff() < r) return true;
        }
    return false;
  }
  void add(const Vec3& u) { cells_[key(coord(u.x()), coord(u.y()), coord(u.z()))].push_back(u); }

 private:
  std::int64_t coord(double x) const { return static_cast<std::int64_t>(std::floor(x / cell_)); }
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
    const auto m = [](std::int64_t v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
    return m(x) | (m(y) << 21) | (m(z) << 42);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Vec3>> cells_;
};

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
    if (out.points.size() >= options.max_points)
      throw Error(ErrorKind::kResourceExhausted,
                  "hex mesh: more than " + std::to_string(options.max_points) + " points; use a larger size");
    grid.add(u);
    out.points.push_back(c);
    return true;
  };
  long lattice_n[3] = {0, 0, 0};
  Vec3 lattice_lo = Vec3::Zero();
  Vec3 step = Vec3::Constant(h);
  const auto node = [&](long i, long j, long k) -> Vec3 {
    return frame * (lattice_lo + Vec3(step.x() * static_cast<double>(i), step.y() * static_cast<double>(j),
                                      step.z() * static_cast<double>(k)));
  };
  if (options.seeding == PointSeeding::kLattice && !out.points.empty()) {
    Vec3 lo = to_frame * out.points[0], hi = lo;
    for (const Vec3& p : out.points) {
      lo = lo.cwiseMin(to_frame * p);
      hi = hi.cwiseMax(to_frame * p);
    }
    if (((hi - lo) / h).maxCoeff() > 1e6)
      throw Error(ErrorKind::kResourceExhausted, "hex mesh: size too small for the domain");
    lattice_lo = lo;
    if (options.fit_planes) {
      const LatticeFit fit = fit_lattice_to_planes(surface, frame, h, options.max_step_ratio);
      for (int a = 0; a < 3; ++a) {
        step[a] = fit.step[a];
        // The first node at or below lo on the lattice through the fitted plane.
        lattice_lo[a] = fit.origin[a] - std::ceil((fit.origin[a] - lo[a]) / step[a]) * step[a];
      }
      out.fitted_plane_area = fit.fitted_area;
      out.axis_plane_area = fit.axis_area;
    }
    for (int a = 0; a < 3; ++a) lattice_n[a] = static_cast<long>(std::floor((hi[a] - lattice_lo[a]) / step[a] + 1e-9)) + 1;
    out.lattice_step = step;
    for (long k = 0; k < lattice_n[2]; ++k)
      for (long j = 0; j < lattice_n[1]; ++j)
        for (long i = 0; i < lattice_n[0]; ++i) propose(node(i, j, k));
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
    const double margin = options.edge_margin * h;
    // Edges inside a planar region (tetrahedralize.h, planar_regions) vanish when the region is
    // retriangulated, so a point may lie on them; the others keep edge_margin.
    std::vector<std::array<std::uint32_t, 3>> tris(surface.num_faces());
    for (std::size_t f = 0; f < surface.num_faces(); ++f) std::copy(surface.face_begin(f), surface.face_begin(f) + 3, tris[f].begin());
    const std::vector<std::uint32_t> region = planar_regions(surface.points, tris);
    std::unordered_map<std::uint64_t, std::uint32_t> first_face;
    std::unordered_map<std::uint64_t, char> flat_edge;
    const auto edge_key = [](std::uint32_t a, std::uint32_t b) {
      return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
    };
    for (std::uint32_t f = 0; f < surface.num_faces(); ++f) {
      const std::uint32_t* v = surface.face_begin(f);
      for (int e = 0; e < 3; ++e) {
        const std::uint64_t key = edge_key(v[e], v[(e + 1) % 3]);
        const auto [it, fresh] = first_face.try_emplace(key, f);
        if (!fresh) flat_edge[key] = region[it->second] == region[f] ? 1 : 0;
      }
    }
    for (long k = 0; k < lattice_n[2]; ++k)
      for (long j = 0; j < lattice_n[1]; ++j)
        for (long i = 0; i < lattice_n[0]; ++i) {
          const Vec3 c = node(i, j, k);
          const ClosestPoint cp = bvh.closest_point(c, hint);
          hint = cp.triangle;
          if (!(cp.squared_distance < near2)) continue;
          const std::uint32_t face = bvh.triangle_to_face(cp.triangle);
          const std::uint32_t* v = surface.face_begin(face);
          bool near_edge = false;
          for (int e = 0; e < 3 && !near_edge; ++e) {
            const Vec3 &a = surface.points[v[e]], &b = surface.points[v[(e + 1) % 3]];
            const double t = std::clamp((cp.point - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
            const auto flat = flat_edge.find(edge_key(v[e], v[(e + 1) % 3]));
            if (flat != flat_edge.end() && flat->second) continue;
            near_edge = (cp.point - (a + t * (b - a))).norm() < margin;
          }
          if (near_edge) {
            ++out.rejected_near_edge;
            continue;
          }
          const Vec3 u = to_frame * cp.point;
          if (on_surface.any_within(u, box)) continue;
          if (out.points.size() >= options.max_points)
            throw Error(ErrorKind::kResourceExhausted,
                        "hex mesh: more than " + std::to_string(options.max_points) + " points; use a larger size");
          on_surface.add(u);
          out.points.push_back(cp.point);
          out.projected_face.push_back(face);
        }
  }
  return out;
}

}  // namespace dcquad
