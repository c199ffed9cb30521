#pragma once
// Delaunay tetrahedralisation of a point set (CGAL 5.5 Delaunay_triangulation_3, exact predicates,
// inexact constructions), keeping the tetrahedra whose centroid satisfies `keep`. Degenerate
// (co-spherical) inputs such as a regular grid are resolved by CGAL's symbolic perturbation, so
// the triangulation does not depend on the insertion order: the result is deterministic.
// The boundary is not enforced: tetrahedra are kept or dropped by their centroid only.
// Output: #T x 4 point indices, positively oriented (det(v1-v0, v2-v0, v3-v0) > 0), sorted.
// \throw Error(kInvalidInput) if fewer than 4 points or a coordinate is not finite.
// Thread-safety: re-entrant. (Compiled in its own object library: only this TU sees CGAL.)

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

std::vector<std::array<std::uint32_t, 4>> delaunay_tetrahedra(const std::vector<Vec3>& points,
                                                              const std::function<bool(const Vec3&)>& keep);

}  // namespace dcquad
