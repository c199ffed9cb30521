#include "core/quad/wave_untangle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

namespace dcquad {
namespace {

using Vec2d = Eigen::Vector2d;
using Mat2d = Eigen::Matrix2d;

double cross2(const Vec2d& a, const Vec2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// One corner of the star as a function of the moving vertex y (2D, in units of the star's mean
// edge): e1 = c1 + s1 y, e2 = c2 + s2 y, s in {-1, 0, 1}.
struct Corner {
  Vec2d c1, c2;
  double s1 = 0, s2 = 0;
};

// The regularised condition number of one corner, with its gradient and Hessian in y (when asked).
double corner_energy(const Corner& c, const Vec2d& y, double delta2, Vec2d* grad, Mat2d* hess) {
  const Vec2d e1 = c.c1 + c.s1 * y, e2 = c.c2 + c.s2 * y;
  const double sigma = cross2(e1, e2), norm2 = e1.squaredNorm() + e2.squaredNorm();
  const double r = std::sqrt(sigma * sigma + 4 * delta2), h = 0.5 * (sigma + r);
  const double f = norm2 / (2 * h);
  if (grad) {
    const Vec2d gn = 2 * c.s1 * e1 + 2 * c.s2 * e2;
    const Vec2d gs = c.s1 * Vec2d(e2.y(), -e2.x()) + c.s2 * Vec2d(-e1.y(), e1.x());
    const double h1 = h / r, h2 = 2 * delta2 / (r * r * r);
    *grad += gn / (2 * h) - norm2 * h1 / (2 * h * h) * gs;
    if (hess) {
      const double hn = 2 * (c.s1 * c.s1 + c.s2 * c.s2);
      *hess += hn / (2 * h) * Mat2d::Identity() - h1 / (2 * h * h) * (gn * gs.transpose() + gs * gn.transpose()) +
               norm2 * (h1 * h1 / (h * h * h) - h2 / (2 * h * h)) * (gs * gs.transpose());
    }
  }
  return f;
}

class Untangler {
 public:
  Untangler(SubmeshQuads& q, const IndexedMesh& surface, const TriangleBVH& bvh, const WaveUntangleOptions& options)
      : q_(q), surface_(surface), bvh_(bvh), options_(options) {
    const std::size_t np = q.points.size();
    incident_.assign(np, {});
    for (std::uint32_t f = 0; f < q.quads.size(); ++f)
      for (int k = 0; k < 4; ++k) incident_[q.quads[f][static_cast<std::size_t>(k)]].push_back({f, k});
    vertex_normal_.assign(surface.num_vertices(), Vec3::Zero());
    for (std::size_t f = 0; f < surface.num_faces(); ++f) {
      const auto* v = surface.face_begin(f);
      const std::size_t deg = surface.face_degree(f);
      for (std::size_t k = 1; k + 1 < deg; ++k) {
        const Vec3 a = (surface.points[v[k]] - surface.points[v[0]]).cross(surface.points[v[k + 1]] - surface.points[v[0]]);
        vertex_normal_[v[0]] += a, vertex_normal_[v[k]] += a, vertex_normal_[v[k + 1]] += a;
      }
    }
    face_off_.assign(surface.num_vertices() + 1, 0);
    for (std::size_t f = 0; f < surface.num_faces(); ++f)
      for (std::size_t k = 0; k < surface.face_degree(f); ++k) ++face_off_[surface.face_begin(f)[k] + 1];
    for (std::size_t v = 0; v < surface.num_vertices(); ++v) face_off_[v + 1] += face_off_[v];
    faces_.resize(face_off_.back());
    std::vector<std::uint32_t> fill(face_off_.begin(), face_off_.end() - 1);
    for (std::uint32_t f = 0; f < surface.num_faces(); ++f)
      for (std::size_t k = 0; k < surface.face_degree(f); ++k) faces_[fill[surface.face_begin(f)[k]]++] = f;
    on_.assign(np, std::nullopt);
  }

  WaveUntangleResult run() {
    WaveUntangleResult r;
    measure(&r.energy_before, &r.folded_before);
    // Active vertices: in the first sweep all, then those with a star vertex that moved farther
    // than the tolerance in the previous sweep (or earlier in this one).
    const std::size_t np = q_.points.size();
    std::vector<char> active(np, 1), next(np, 0);
    for (int sweep = 0; sweep < options_.max_sweeps; ++sweep) {
      bool any = false;
      std::fill(next.begin(), next.end(), 0);
      for (std::uint32_t v = 0; v < np; ++v) {
        if (!active[v] || q_.global_id[v] >= 0 || incident_[v].empty()) continue;
        const double moved = optimise(v);
        if (moved > 0) ++r.moves;
        if (moved <= options_.tolerance) continue;
        any = true;
        for (const Incidence& in : incident_[v])
          for (const std::uint32_t w : q_.quads[in.quad]) {
            next[w] = 1;
            if (w > v) active[w] = 1;
          }
      }
      ++r.sweeps;
      if (!any) break;
      active.swap(next);
    }
    measure(&r.energy_after, &r.folded_after);
    return r;
  }

 private:
  struct Incidence {
    std::uint32_t quad;
    int corner;
  };

  // Where a point lies on the surface: face and barycentric coordinates.
  struct OnSurface {
    Vec3 point;
    std::uint32_t face = 0;
    Vec3 barycentric;
  };

  // The closest point on the surface to p. Near a previous location (`near`), first among the
  // faces around that face's vertices (the lowest face index on ties): taken when it lies inside
  // one of them, or on an edge or at a vertex of one of the previous face's vertices (all faces
  // there are in the patch: a local minimum of the distance), else the BVH's exact closest point.
  OnSurface project(const Vec3& p, const std::optional<OnSurface>& near) const {
    if (near) {
      const auto* t = surface_.face_begin(near->face);
      double best = std::numeric_limits<double>::max();
      OnSurface found;
      for (int k = 0; k < 3; ++k)
        for (std::uint32_t i = face_off_[t[k]]; i < face_off_[t[k] + 1]; ++i) {
          const std::uint32_t f = faces_[i];
          const auto* g = surface_.face_begin(f);
          const ClosestPoint cp = closest_point_on_triangle(p, surface_.points[g[0]], surface_.points[g[1]], surface_.points[g[2]]);
          if (cp.squared_distance < best || (cp.squared_distance == best && f < found.face))
            best = cp.squared_distance, found = {cp.point, f, cp.barycentric};
        }
      // Taken when the point lies inside its face, or on an edge or vertex whose faces are all in
      // the patch (an edge or vertex touching one of the previous face's vertices).
      const auto* g = surface_.face_begin(found.face);
      bool inside = true, touches = false;
      for (int k = 0; k < 3; ++k) {
        if (found.barycentric[k] <= 1e-9) {
          inside = false;
          continue;
        }
        touches = touches || g[k] == t[0] || g[k] == t[1] || g[k] == t[2];
      }
      if (inside || touches) return found;
    }
    const ClosestPoint cp = bvh_.closest_point(p);
    return {cp.point, bvh_.triangle_to_face(cp.triangle), cp.barycentric};
  }

  // The surface's normal at a location: the vertex normals interpolated; the face's normal where
  // they cancel.
  Vec3 normal_at(const OnSurface& at) const {
    const auto* t = surface_.face_begin(at.face);
    Vec3 n = at.barycentric.x() * vertex_normal_[t[0]] + at.barycentric.y() * vertex_normal_[t[1]] +
             at.barycentric.z() * vertex_normal_[t[2]];
    if (!(n.norm() > 0)) n = (surface_.points[t[1]] - surface_.points[t[0]]).cross(surface_.points[t[2]] - surface_.points[t[0]]);
    return n.norm() > 0 ? Vec3(n.normalized()) : Vec3(0, 0, 1);
  }

  // The mean corner energy (each corner normalised by its own edges, delta = 1e-3) and the
  // corners folded against the surface's normal at their apex.
  void measure(double* energy, std::size_t* folded) const {
    std::vector<Vec3> normal(q_.points.size());
    for (std::size_t p = 0; p < q_.points.size(); ++p) normal[p] = normal_at(on_[p] ? *on_[p] : project(q_.points[p], std::nullopt));
    double sum = 0;
    std::size_t count = 0;
    *folded = 0;
    for (std::uint32_t f = 0; f < q_.quads.size(); ++f)
      for (int k = 0; k < 4; ++k) {
        const auto& c = q_.quads[f];
        const Vec3& p = q_.points[c[static_cast<std::size_t>(k)]];
        const Vec3 e1 = q_.points[c[static_cast<std::size_t>((k + 1) % 4)]] - p, e2 = q_.points[c[static_cast<std::size_t>((k + 3) % 4)]] - p;
        const double half = 0.5 * (e1.squaredNorm() + e2.squaredNorm());
        const double s = half > 0 ? e1.cross(e2).dot(normal[c[static_cast<std::size_t>(k)]]) / half : 0.0;
        if (s <= 0) ++*folded;
        sum += 2 / (s + std::sqrt(s * s + 4e-6));
        ++count;
      }
    *energy = count > 0 ? sum / static_cast<double>(count) : 0.0;
  }

  // Damped Newton on vertex v's star in the tangent plane at v, the result projected onto the
  // surface. Returns how far v moved, in units of its star's mean edge (0: it stayed).
  double optimise(std::uint32_t v) {
    const Vec3 x0 = q_.points[v];
    if (!on_[v]) on_[v] = project(x0, std::nullopt);
    const Vec3 n = normal_at(*on_[v]);
    const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    double edge = 0;
    std::size_t edges = 0;
    for (const Incidence& in : incident_[v]) {
      const auto& c = q_.quads[in.quad];
      for (int k = 0; k < 4; ++k) edge += (q_.points[c[static_cast<std::size_t>((k + 1) % 4)]] - q_.points[c[static_cast<std::size_t>(k)]]).norm(), ++edges;
    }
    edge /= static_cast<double>(edges);
    if (!(edge > 0)) return 0;
    auto plane = [&](const Vec3& p) { return Vec2d((p - x0).dot(t1) / edge, (p - x0).dot(t2) / edge); };
    std::vector<Corner> corners;
    corners.reserve(3 * incident_[v].size());
    for (const Incidence& in : incident_[v]) {
      const auto& c = q_.quads[in.quad];
      std::array<Vec2d, 4> p;
      for (int k = 0; k < 4; ++k) p[static_cast<std::size_t>(k)] = plane(q_.points[c[static_cast<std::size_t>(k)]]);
      auto at = [&](int k) { return p[static_cast<std::size_t>((in.corner + k + 4) % 4)]; };
      corners.push_back({at(1), at(-1), -1, -1});       // apex v: e1 = p1 - y, e2 = p-1 - y
      corners.push_back({-at(-1), at(-2) - at(-1), 1, 0});  // apex p-1: e1 = y - p-1
      corners.push_back({at(2) - at(1), -at(1), 0, 1});     // apex p+1: e2 = y - p+1
    }
    double sigma_min = std::numeric_limits<double>::max();
    for (const Corner& c : corners) sigma_min = std::min(sigma_min, cross2(c.c1, c.c2));
    const double eps = options_.epsilon;
    const double delta2 = sigma_min < eps ? eps * (eps - sigma_min) : 1e-4 * eps * eps;
    auto energy = [&](const Vec2d& y, Vec2d* g, Mat2d* h) {
      double e = 0;
      for (const Corner& c : corners) e += corner_energy(c, y, delta2, g, h);
      return e;
    };
    const double start = energy(Vec2d::Zero(), nullptr, nullptr);
    Vec2d y = Vec2d::Zero();
    double current = start;
    for (int step = 0; step < options_.newton_steps; ++step) {
      Vec2d g = Vec2d::Zero();
      Mat2d h = Mat2d::Zero();
      energy(y, &g, &h);
      if (!(g.norm() > 1e-12)) break;
      Vec2d d;
      const double det = h.determinant();
      if (det > 1e-12 && h.trace() > 0) d = -h.inverse() * g;
      else d = -g / std::max(h.norm(), g.norm());
      if (!(d.dot(g) < 0)) d = -g / std::max(h.norm(), g.norm());
      const double len = d.norm();
      if (len > 0.5) d *= 0.5 / len;
      double t = 1;
      bool taken = false;
      for (int halving = 0; halving < 12; ++halving, t *= 0.5) {
        const double e = energy(y + t * d, nullptr, nullptr);
        if (e < current + 1e-4 * t * d.dot(g)) {
          y += t * d, current = e, taken = true;
          break;
        }
      }
      if (!taken) break;
    }
    if (!(current < start) || !(y.norm() > 0)) return 0;
    // Projected onto the surface; the step halved while the projected star is no better.
    for (int halving = 0; halving < 4; ++halving, y *= 0.5) {
      const OnSurface at = project(x0 + edge * (y.x() * t1 + y.y() * t2), on_[v]);
      if (energy(plane(at.point), nullptr, nullptr) < start) {
        q_.points[v] = at.point;
        on_[v] = at;
        return (at.point - x0).norm() / edge;
      }
    }
    return 0;
  }

  SubmeshQuads& q_;
  const IndexedMesh& surface_;
  const TriangleBVH& bvh_;
  const WaveUntangleOptions& options_;
  std::vector<std::vector<Incidence>> incident_;
  std::vector<Vec3> vertex_normal_;
  std::vector<std::uint32_t> face_off_, faces_;  // the surface's faces around each of its vertices (CSR)
  std::vector<std::optional<OnSurface>> on_;      // per quad point: where it lies on the surface, once known
};

}  // namespace

WaveUntangleResult untangle_wave_quads(SubmeshQuads& quads, const IndexedMesh& surface, const TriangleBVH& bvh,
                                       const WaveUntangleOptions& options) {
  if (options.max_sweeps < 0 || options.newton_steps < 1 || !(options.epsilon > 0) || !(options.tolerance >= 0))
    throw Error(ErrorKind::kInvalidInput, "wave untangle: options out of range");
  if (quads.global_id.size() != quads.points.size())
    throw Error(ErrorKind::kInvalidInput, "wave untangle: " + std::to_string(quads.global_id.size()) + " global ids for " +
                                              std::to_string(quads.points.size()) + " points");
  for (const auto& f : quads.quads)
    for (const std::uint32_t v : f)
      if (v >= quads.points.size()) throw Error(ErrorKind::kInvalidInput, "wave untangle: a quad names point " + std::to_string(v));
  if (bvh.empty()) throw Error(ErrorKind::kInvalidInput, "wave untangle: the surface has no triangle");
  return Untangler(quads, surface, bvh, options).run();
}

}  // namespace dcquad
