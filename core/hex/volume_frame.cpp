#include "core/hex/volume_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <Eigen/SVD>

#include "core/error.h"

namespace dcquad {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// |a - b|_F = 2 sqrt(2) sin(theta / 2) for rotations a, b at angle theta (accurate near 0, where
// acos of the trace is not).
double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return 2 * std::asin(std::min(1.0, (a - b).norm() / (2 * std::sqrt(2.0))));
}

}  // namespace

Eigen::Matrix3d match_frame(const Eigen::Matrix3d& reference, const Eigen::Matrix3d& q) {
  const Eigen::Matrix3d b = reference.transpose() * q;  // b(i, j) = r_i . q_j
  bool row_used[3] = {false, false, false}, col_used[3] = {false, false, false};
  Eigen::Matrix3d out;
  int pairs = 0;
  for (; pairs < 2; ++pairs) {
    int bi = -1, bj = -1;
    double best = -1;
    for (int i = 0; i < 3; ++i) {
      if (row_used[i]) continue;
      for (int j = 0; j < 3; ++j) {
        if (col_used[j]) continue;
        if (std::abs(b(i, j)) > best) {
          best = std::abs(b(i, j));
          bi = i;
          bj = j;
        }
      }
    }
    row_used[bi] = col_used[bj] = true;
    out.col(bi) = b(bi, bj) < 0 ? Eigen::Vector3d(-q.col(bj)) : Eigen::Vector3d(q.col(bj));
  }
  int li = 0, lj = 0;
  while (row_used[li]) ++li;
  while (col_used[lj]) ++lj;
  out.col(li) = q.col(lj);
  if (out.determinant() < 0) out.col(li) = -out.col(li);
  return out;
}

double frame_distance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return rotation_angle(a, match_frame(a, b)); }

std::optional<Eigen::Matrix3d> nearest_rotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  if (!(s[0] > 0) || !(s[2] > 1e-9 * s[0])) return std::nullopt;
  Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d v = svd.matrixV();
  if ((u * v.transpose()).determinant() < 0) u.col(2) = -u.col(2);
  return u * v.transpose();
}

VolumeFrameField::VolumeFrameField(const IndexedMesh& surface, const ClosedSurface& domain, const TriangleBVH& bvh,
                                   double spacing, const VolumeFrameFieldOptions& options) {
  spacing_ = spacing;
  if (!(spacing_ > 0) || !std::isfinite(spacing_))
    throw Error(ErrorKind::kInvalidInput, "volume frame field: the spacing must be positive and finite");
  if (surface.points.empty() || surface.num_faces() == 0 || bvh.empty())
    throw Error(ErrorKind::kInvalidInput, "volume frame field: empty surface");
  if (!(options.boundary_layer >= 0))
    throw Error(ErrorKind::kInvalidInput, "volume frame field: boundary_layer must be >= 0");

  // 1. Boundary frames from the surface cross field and the face normals.
  auto t0 = Clock::now();
  const CrossField cross = compute_cross_field(surface, {}, options.cross);
  face_frames_.resize(surface.num_faces());
  const double snap_cos = std::cos(options.snap_angle_deg * 3.14159265358979323846 / 180);
  for (std::size_t f = 0; f < surface.num_faces(); ++f) {
    const std::uint32_t* v = surface.face_begin(f);
    const Vec3& a = surface.points[v[0]];
    const Vec3 n = (surface.points[v[1]] - a).cross(surface.points[v[2]] - a).normalized();
    Vec3 d = cross.direction[f] - cross.direction[f].dot(n) * n;
    if (!(d.norm() > 1e-12) || !n.allFinite()) {
      // A degenerate face (zero area) or direction: any frame with a finite normal; such faces
      // are never the closest face of a node in practice (zero area).
      face_frames_[f] = Eigen::Matrix3d::Identity();
      continue;
    }
    d.normalize();
    face_frames_[f].col(0) = d;
    face_frames_[f].col(1) = n.cross(d);
    face_frames_[f].col(2) = n;
    if (options.snap_frame && (options.snap_frame->transpose() * n).cwiseAbs().maxCoeff() >= snap_cos) {
      face_frames_[f] = *options.snap_frame;
      ++stats_.snapped_faces;
    }
  }
  stats_.cross_field_ms = ms_since(t0);

  // 2. The grid, its active and fixed nodes, nearest-boundary frames.
  t0 = Clock::now();
  Vec3 lo = surface.points.front(), hi = lo;
  for (const Vec3& p : surface.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  origin_ = lo - Vec3::Constant(spacing_);
  double count = 1;
  for (int a = 0; a < 3; ++a) {
    const double cells = std::ceil((hi[a] - origin_[a]) / spacing_) + 2;
    count *= cells;
    if (!(count <= static_cast<double>(options.max_nodes)))
      throw Error(ErrorKind::kResourceExhausted, "volume frame field: more than " + std::to_string(options.max_nodes) +
                                                     " grid nodes; use a larger spacing");
    n_[a] = static_cast<long>(cells);
  }
  const std::size_t nodes = static_cast<std::size_t>(n_[0] * n_[1] * n_[2]);
  frames_.assign(nodes, Eigen::Matrix3d::Identity());
  state_.assign(nodes, kInactive);
  inside_.assign(nodes, 0);
  distance_.assign(nodes, 0.0);
  const double reach2 = 3 * spacing_ * spacing_ * (1 + 1e-9);
  const double fixed2 = options.boundary_layer * spacing_ * options.boundary_layer * spacing_;
  std::optional<std::uint32_t> hint;
  for (long k = 0; k < n_[2]; ++k)
    for (long j = 0; j < n_[1]; ++j)
      for (long i = 0; i < n_[0]; ++i) {
        const std::size_t id = index(i, j, k);
        const Vec3 p = node_position(id);
        const bool in = domain.inside(p);
        const ClosestPoint cp = bvh.closest_point(p, hint);
        hint = cp.triangle;
        if (!in && !(cp.squared_distance <= reach2)) continue;
        inside_[id] = in ? 1 : 0;
        distance_[id] = std::sqrt(cp.squared_distance);
        state_[id] = cp.squared_distance < fixed2 ? kFixed : kFree;
        frames_[id] = face_frames_[bvh.triangle_to_face(cp.triangle)];
        ++stats_.active;
        stats_.fixed += state_[id] == kFixed ? 1 : 0;
        stats_.inside += in ? 1 : 0;
      }
  stats_.nodes_ms = ms_since(t0);

  // 3. Jacobi smoothing of the free nodes, neighbours matched under the cube group.
  t0 = Clock::now();
  stats_.initial_roughness = roughness();
  std::vector<Eigen::Matrix3d> next = frames_;
  const long step[3] = {1, n_[0], n_[0] * n_[1]};
  for (int it = 0; it < options.smoothing_iterations; ++it) {
    double change = 0;
    for (long k = 0; k < n_[2]; ++k)
      for (long j = 0; j < n_[1]; ++j)
        for (long i = 0; i < n_[0]; ++i) {
          const std::size_t id = index(i, j, k);
          if (state_[id] != kFree) continue;
          const Eigen::Matrix3d& self = frames_[id];
          Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
          int used = 0;
          const long c[3] = {i, j, k};
          for (int a = 0; a < 3; ++a)
            for (const long d : {-1L, 1L}) {
              const long x = c[a] + d;
              if (x < 0 || x >= n_[a]) continue;
              const std::size_t nb = static_cast<std::size_t>(static_cast<long>(id) + d * step[a]);
              if (state_[nb] == kInactive) continue;
              sum += match_frame(self, frames_[nb]);
              ++used;
            }
          if (used == 0) continue;
          // Damped (omega = 2/3): the undamped Jacobi sweep keeps the grid's checkerboard mode.
          sum += 0.5 * used * self;
          const std::optional<Eigen::Matrix3d> r = nearest_rotation(sum);
          if (!r) {
            ++stats_.degenerate;
            continue;
          }
          next[id] = *r;
          change = std::max(change, rotation_angle(self, *r));
        }
    frames_.swap(next);
    // Keep `next` equal to the new frames for the nodes that the next sweep does not write.
    for (std::size_t id = 0; id < nodes; ++id)
      if (state_[id] == kFree) next[id] = frames_[id];
    stats_.iterations = it + 1;
    stats_.last_change = change;
  }
  stats_.roughness = roughness();
  stats_.smoothing_ms = ms_since(t0);
}

Vec3 VolumeFrameField::node_position(std::size_t node) const {
  const auto nx = static_cast<std::size_t>(n_[0]), ny = static_cast<std::size_t>(n_[1]);
  const std::size_t i = node % nx, j = (node / nx) % ny, k = node / (nx * ny);
  return origin_ + spacing_ * Vec3(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k));
}

double VolumeFrameField::roughness() const {
  double sum = 0;
  std::size_t edges = 0;
  const long step[3] = {1, n_[0], n_[0] * n_[1]};
  for (long k = 0; k < n_[2]; ++k)
    for (long j = 0; j < n_[1]; ++j)
      for (long i = 0; i < n_[0]; ++i) {
        const std::size_t id = index(i, j, k);
        if (state_[id] == kInactive) continue;
        const long c[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          if (c[a] + 1 >= n_[a]) continue;
          const std::size_t nb = id + static_cast<std::size_t>(step[a]);
          if (state_[nb] == kInactive) continue;
          const double d = frame_distance(frames_[id], frames_[nb]);
          sum += d * d;
          ++edges;
        }
      }
  return edges ? std::sqrt(sum / static_cast<double>(edges)) : 0.0;
}

std::optional<Eigen::Matrix3d> VolumeFrameField::frame_at(const Vec3& p) const {
  const Vec3 u = (p - origin_) / spacing_;
  long c[3];
  double t[3];
  for (int a = 0; a < 3; ++a) {
    const double f = std::floor(u[a]);
    if (!(f >= 0) || !(f + 1 < static_cast<double>(n_[a]))) return std::nullopt;
    c[a] = static_cast<long>(f);
    t[a] = u[a] - f;
  }
  std::size_t corner[8];
  double weight[8];
  int best = -1;
  for (int q = 0; q < 8; ++q) {
    const int dx = q & 1, dy = (q >> 1) & 1, dz = (q >> 2) & 1;
    corner[q] = index(c[0] + dx, c[1] + dy, c[2] + dz);
    weight[q] = (dx ? t[0] : 1 - t[0]) * (dy ? t[1] : 1 - t[1]) * (dz ? t[2] : 1 - t[2]);
    if (state_[corner[q]] == kInactive) weight[q] = 0;
    if (weight[q] > 0 && (best < 0 || weight[q] > weight[best])) best = q;
  }
  if (best < 0) {
    // p on the cell's boundary, its positive-weight corners inactive: an active corner.
    for (int q = 0; q < 8; ++q)
      if (state_[corner[q]] != kInactive) return frames_[corner[q]];
    return std::nullopt;
  }
  const Eigen::Matrix3d& ref = frames_[corner[best]];
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (int q = 0; q < 8; ++q)
    if (weight[q] > 0) sum += weight[q] * (q == best ? ref : match_frame(ref, frames_[corner[q]]));
  const std::optional<Eigen::Matrix3d> r = nearest_rotation(sum);
  return r ? *r : ref;
}

}  // namespace dcquad
