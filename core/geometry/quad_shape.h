#pragma once
// Shape of one quad, with the definitions of ../shared/notes/peers.md (the ones the metrics,
// the smoothing guards and the peers' comparison all use).
// Thread-safety: pure functions.

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

// Scaled Jacobian of the quad (a, b, c, d): the minimum over its corners of
// ((e_next x e_prev) . n) / (|e_next| |e_prev|), n the unit normal of the cross product of the
// diagonals; in [-1, 1], <= 0 for a folded corner. A corner with a zero-length edge, or a quad
// whose diagonals are parallel, counts 0.
double quad_scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace dcquad
