#include "core/hex/tetrahedralize.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "core/error.h"

namespace dcquad {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_3<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, DataStructure>;

}  // namespace

std::vector<std::array<std::uint32_t, 4>> delaunay_tetrahedra(const std::vector<Vec3>& points,
                                                              const std::function<bool(const Vec3&)>& keep) {
  if (points.size() < 4) throw Error(ErrorKind::kInvalidInput, "tetrahedralize: fewer than 4 points");
  std::vector<std::pair<Kernel::Point_3, std::uint32_t>> input;
  input.reserve(points.size());
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    if (!p.allFinite()) throw Error(ErrorKind::kInvalidInput, "tetrahedralize: non-finite coordinate");
    input.emplace_back(Kernel::Point_3(p.x(), p.y(), p.z()), i);
  }
  const Delaunay dt(input.begin(), input.end());
  std::vector<std::array<std::uint32_t, 4>> tets;
  tets.reserve(dt.number_of_finite_cells());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    std::array<std::uint32_t, 4> t{};
    Vec3 centroid = Vec3::Zero();
    for (int k = 0; k < 4; ++k) {
      t[static_cast<std::size_t>(k)] = c->vertex(k)->info();
      centroid += points[t[static_cast<std::size_t>(k)]];
    }
    if (!keep(centroid / 4)) continue;
    // Canonical form: smallest index first, orientation kept (CGAL cells are positive).
    const Vec3 &a = points[t[0]], &b = points[t[1]], &cc = points[t[2]], &d = points[t[3]];
    if ((b - a).cross(cc - a).dot(d - a) < 0) std::swap(t[2], t[3]);
    const auto mn = std::min_element(t.begin(), t.end()) - t.begin();
    // Even permutations that bring the minimum to the front.
    static constexpr int kRot[4][4] = {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 0, 2, 1}};
    const std::array<std::uint32_t, 4> r = {t[static_cast<std::size_t>(kRot[mn][0])], t[static_cast<std::size_t>(kRot[mn][1])],
                                            t[static_cast<std::size_t>(kRot[mn][2])], t[static_cast<std::size_t>(kRot[mn][3])]};
    tets.push_back(r);
  }
  std::sort(tets.begin(), tets.end());
  return tets;
}

}  // namespace dcquad
