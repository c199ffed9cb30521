#include "core/quad/refine_to_quads.h"

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "core/error.h"

namespace dcquad {

SubmeshQuads refine_to_quads(const TriMesh& mesh, const std::vector<std::int64_t>& vertex_global_id,
                             const std::vector<std::vector<std::uint32_t>>& polygons,
                             const BoundaryMidpointLookup& boundary_midpoint, const TriangleBVH& surface) {
  SubmeshQuads out;
  out.points.reserve(mesh.n_vertices() * 4);
  for (auto v : mesh.vertices()) {
    out.points.push_back(to_eigen(mesh.point(v)));
    out.global_id.push_back(vertex_global_id[v.idx()]);
  }
  auto add_point = [&](const Vec3& p, std::int64_t gid) {
    out.points.push_back(p);
    out.global_id.push_back(gid);
    return static_cast<std::uint32_t>(out.points.size() - 1);
  };
  auto project = [&](const Vec3& p) { return surface.closest_point(p).point; };

  std::unordered_map<std::uint64_t, std::uint32_t> midpoint_of_edge;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    auto it = midpoint_of_edge.find(key);
    if (it != midpoint_of_edge.end()) return it->second;
    const auto h = mesh.find_halfedge(OpenMesh::VertexHandle(static_cast<int>(a)), OpenMesh::VertexHandle(static_cast<int>(b)));
    std::uint32_t m;
    if (h.is_valid() && mesh.is_boundary(mesh.edge_handle(h))) {
      const auto ga = vertex_global_id[a], gb = vertex_global_id[b];
      std::optional<SharedPoint> shared;
      if (ga >= 0 && gb >= 0) shared = boundary_midpoint(static_cast<std::uint32_t>(ga), static_cast<std::uint32_t>(gb));
      if (!shared) throw Error(ErrorKind::kInternal, "refine: boundary edge without a shared midpoint");
      m = add_point(shared->position, shared->global_id);
    } else {
      const Vec3 plain = 0.5 * (out.points[a] + out.points[b]);
      Vec3 q = project(plain);
      // A projection onto an endpoint would make the refined quads degenerate.
      const double eps = 1e-6 * (out.points[a] - out.points[b]).norm();
      if ((q - out.points[a]).norm() <= eps || (q - out.points[b]).norm() <= eps) q = plain;
      m = add_point(q, -1);
    }
    midpoint_of_edge.emplace(key, m);
    return m;
  };

  for (const auto& poly : polygons) {
    const std::size_t n = poly.size();
    if (n != 3 && n != 4) throw Error(ErrorKind::kInternal, "refine: polygon of degree " + std::to_string(n));
    Vec3 centre = Vec3::Zero();
    for (auto v : poly) centre += out.points[v];
    std::uint32_t mids[4];
    for (std::size_t k = 0; k < n; ++k) mids[k] = midpoint(poly[k], poly[(k + 1) % n]);
    centre /= static_cast<double>(n);
    Vec3 projected = project(centre);
    double shortest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k)
      shortest = std::min(shortest, (out.points[poly[k]] - out.points[poly[(k + 1) % n]]).norm());
    for (std::size_t k = 0; k < n; ++k)  // keep the centre off the corners and the midpoints
      if ((projected - out.points[poly[k]]).norm() <= 1e-6 * shortest ||
          (projected - out.points[mids[k]]).norm() <= 1e-6 * shortest)
        projected = centre;
    const std::uint32_t c = add_point(projected, -1);
    for (std::size_t k = 0; k < n; ++k)
      out.quads.push_back({poly[k], mids[k], c, mids[(k + n - 1) % n]});
  }
  return out;
}

}  // namespace dcquad
