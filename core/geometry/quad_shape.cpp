#include "core/geometry/quad_shape.h"

#include <algorithm>
#include <limits>

namespace dcquad {

double quad_scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 p[4] = {a, b, c, d};
  Vec3 n = (c - a).cross(d - b);
  const double n_norm = n.norm();
  if (n_norm == 0) return 0;
  n /= n_norm;
  double sj = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const Vec3 e_next = p[(k + 1) % 4] - p[k], e_prev = p[(k + 3) % 4] - p[k];
    const double lengths = e_next.norm() * e_prev.norm();
    sj = std::min(sj, lengths > 0 ? e_next.cross(e_prev).dot(n) / lengths : 0.0);
  }
  return std::clamp(sj, -1.0, 1.0);
}

}  // namespace dcquad
