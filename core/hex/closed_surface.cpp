#include "core/hex/closed_surface.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace dcquad {

ClosedSurface::ClosedSurface(const IndexedMesh& surface) : points_(surface.points) {
  if (surface.num_faces() == 0) throw Error(ErrorKind::kInvalidInput, "closed surface: empty mesh");
  tris_.reserve(surface.num_faces() * 3);
  for (std::size_t f = 0; f < surface.num_faces(); ++f) {
    if (surface.face_degree(f) != 3)
      throw Error(ErrorKind::kInvalidInput, "closed surface: face " + std::to_string(f) + " is not a triangle");
    const std::uint32_t* v = surface.face_begin(f);
    for (int k = 0; k < 3; ++k) {
      if (v[k] >= points_.size())
        throw Error(ErrorKind::kInvalidInput, "closed surface: vertex index out of range in face " + std::to_string(f));
      tris_.push_back(v[k]);
    }
  }
  lo_ = hi_ = points_[tris_[0]];
  for (std::uint32_t i : tris_) {
    lo_ = lo_.cwiseMin(points_[i]);
    hi_ = hi_.cwiseMax(points_[i]);
  }
  const std::size_t nt = tris_.size() / 3;
  for (std::size_t t = 0; t < nt; ++t) {
    const Vec3& a = points_[tris_[3 * t]];
    const Vec3& b = points_[tris_[3 * t + 1]];
    const Vec3& c = points_[tris_[3 * t + 2]];
    volume_ += a.dot(b.cross(c)) / 6.0;
  }
  const int n = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(nt)) / 2), 1, 2048);
  nx_ = ny_ = n;
  cx_ = std::max((hi_.x() - lo_.x()) / n, 1e-300);
  cy_ = std::max((hi_.y() - lo_.y()) / n, 1e-300);
  auto cell_range = [&](std::size_t t, int& x0, int& x1, int& y0, int& y1) {
    double mnx = points_[tris_[3 * t]].x(), mxx = mnx, mny = points_[tris_[3 * t]].y(), mxy = mny;
    for (int k = 1; k < 3; ++k) {
      const Vec3& p = points_[tris_[3 * t + k]];
      mnx = std::min(mnx, p.x());
      mxx = std::max(mxx, p.x());
      mny = std::min(mny, p.y());
      mxy = std::max(mxy, p.y());
    }
    x0 = std::clamp(static_cast<int>(std::floor((mnx - lo_.x()) / cx_)), 0, nx_ - 1);
    x1 = std::clamp(static_cast<int>(std::floor((mxx - lo_.x()) / cx_)), 0, nx_ - 1);
    y0 = std::clamp(static_cast<int>(std::floor((mny - lo_.y()) / cy_)), 0, ny_ - 1);
    y1 = std::clamp(static_cast<int>(std::floor((mxy - lo_.y()) / cy_)), 0, ny_ - 1);
  };
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    int x0, x1, y0, y1;
    cell_range(t, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++counts[static_cast<std::size_t>(y) * nx_ + x + 1];
  }
  for (std::size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
  cell_offsets_ = counts;
  cell_tris_.resize(counts.back());
  for (std::size_t t = 0; t < nt; ++t) {
    int x0, x1, y0, y1;
    cell_range(t, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cell_tris_[counts[static_cast<std::size_t>(y) * nx_ + x]++] = static_cast<std::uint32_t>(t);
  }
}

// Sign of the query against the edge taken from its lower to its higher vertex index, with the
// query perturbed by (e, e^2) when it lies exactly on the edge's line (simulation of simplicity).
int ClosedSurface::edge_sign(std::uint32_t i, std::uint32_t j, double qx, double qy) const {
  if (i > j) return -edge_sign(j, i, qx, qy);
  const Vec3& a = points_[i];
  const Vec3& b = points_[j];
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const double s = dx * (qy - a.y()) - dy * (qx - a.x());
  if (s > 0) return 1;
  if (s < 0) return -1;
  if (dy != 0) return dy < 0 ? 1 : -1;
  if (dx != 0) return dx > 0 ? 1 : -1;
  return 0;
}

bool ClosedSurface::inside(const Vec3& q) const {
  if (q.x() < lo_.x() || q.x() > hi_.x() || q.y() < lo_.y() || q.y() > hi_.y() || q.z() > hi_.z()) return false;
  const int x = std::clamp(static_cast<int>(std::floor((q.x() - lo_.x()) / cx_)), 0, nx_ - 1);
  const int y = std::clamp(static_cast<int>(std::floor((q.y() - lo_.y()) / cy_)), 0, ny_ - 1);
  const std::size_t cell = static_cast<std::size_t>(y) * nx_ + x;
  bool odd = false;
  for (std::uint32_t k = cell_offsets_[cell]; k < cell_offsets_[cell + 1]; ++k) {
    const std::uint32_t t = cell_tris_[k];
    const std::uint32_t a = tris_[3 * t], b = tris_[3 * t + 1], c = tris_[3 * t + 2];
    const int s0 = edge_sign(a, b, q.x(), q.y());
    if (s0 == 0) continue;
    if (edge_sign(b, c, q.x(), q.y()) != s0 || edge_sign(c, a, q.x(), q.y()) != s0) continue;
    // Height of the triangle's plane above (x, y).
    const Vec3& pa = points_[a];
    const Vec3 n = (points_[b] - pa).cross(points_[c] - pa);
    if (n.z() == 0) continue;
    const double z = pa.z() - (n.x() * (q.x() - pa.x()) + n.y() * (q.y() - pa.y())) / n.z();
    if (z > q.z()) odd = !odd;
  }
  return odd;
}

}  // namespace dcquad
