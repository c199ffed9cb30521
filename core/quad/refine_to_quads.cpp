#include "core/quad/refine_to_quads.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "core/error.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

double corner_angle_deg(const Vec3& at, const Vec3& a, const Vec3& b) {
  const Vec3 u = a - at, w = b - at;
  const double l = u.norm() * w.norm();
  return l > 0 ? std::acos(std::clamp(u.dot(w) / l, -1.0, 1.0)) * 180.0 / kPi : 0.0;
}

// The scaled-Jacobian term of a quad corner at `at` between `next` and `prev` (about `normal`).
double corner_sine(const Vec3& at, const Vec3& next, const Vec3& prev, const Vec3& normal) {
  const Vec3 u = next - at, w = prev - at;
  const double l = u.norm() * w.norm() * normal.norm();
  return l > 0 ? u.cross(w).dot(normal) / l : -1.0;
}

}  // namespace

SubmeshQuads refine_to_quads(const TriMesh& mesh, const std::vector<std::int64_t>& vertex_global_id,
                             const std::vector<std::vector<std::uint32_t>>& polygons,
                             const BoundaryMidpointLookup& boundary_midpoint, const TriangleBVH& surface,
                             const RefineToQuadsOptions& options) {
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
  const auto coarse_vertices = static_cast<std::uint32_t>(mesh.n_vertices());
  auto is_boundary_edge = [&](std::uint32_t a, std::uint32_t b) {
    if (a >= coarse_vertices || b >= coarse_vertices) return false;  // an ear split's new point
    const auto h = mesh.find_halfedge(OpenMesh::VertexHandle(static_cast<int>(a)), OpenMesh::VertexHandle(static_cast<int>(b)));
    return h.is_valid() && mesh.is_boundary(mesh.edge_handle(h));
  };
  auto shared_midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto ga = vertex_global_id[a], gb = vertex_global_id[b];
    std::optional<SharedPoint> shared;
    if (ga >= 0 && gb >= 0) shared = boundary_midpoint(static_cast<std::uint32_t>(ga), static_cast<std::uint32_t>(gb));
    if (!shared) throw Error(ErrorKind::kInternal, "refine: boundary edge without a shared midpoint");
    return *shared;
  };

  // A quad alone at a sample whose output corner would be nearly flat: refine its two triangles.
  std::vector<std::vector<std::uint32_t>> pieces;
  pieces.reserve(polygons.size() + 8);
  for (const auto& poly : polygons) {
    const std::size_t n = poly.size();
    if (n != 3 && n != 4) throw Error(ErrorKind::kInternal, "refine: polygon of degree " + std::to_string(n));
    int split_at = -1;
    for (std::size_t k = 0; n == 4 && k < n && split_at < 0; ++k) {
      const std::uint32_t v = poly[k], next = poly[(k + 1) % n], prev = poly[(k + 3) % n];
      if (vertex_global_id[v] < 0 || !is_boundary_edge(v, next) || !is_boundary_edge(prev, v)) continue;
      const Vec3& p = out.points[v];
      const Vec3 m_next = shared_midpoint(v, next).position, m_prev = shared_midpoint(prev, v).position;
      if (corner_angle_deg(p, m_next, m_prev) <= options.max_boundary_corner_deg) continue;
      // Split only if the sample's two corners (at the diagonal's midpoint) beat its one: where
      // the coarse corner is narrow, one of them can be narrower still.
      const Vec3 normal = (out.points[poly[(k + 2) % n]] - p).cross(out.points[poly[(k + 3) % n]] - out.points[next]);
      const Vec3 m_diagonal = 0.5 * (p + out.points[poly[(k + 2) % n]]);
      const double one = corner_sine(p, m_next, m_prev, normal);
      const double two = std::min(corner_sine(p, m_next, m_diagonal, normal), corner_sine(p, m_diagonal, m_prev, normal));
      if (two > one) split_at = static_cast<int>(k);
    }
    if (split_at < 0) {
      pieces.push_back(poly);
      continue;
    }
    const auto k = static_cast<std::size_t>(split_at);
    pieces.push_back({poly[k], poly[(k + 1) % 4], poly[(k + 2) % 4]});
    pieces.push_back({poly[k], poly[(k + 2) % 4], poly[(k + 3) % 4]});
  }

  // A triangle that is a boundary sample's only polygon (an ear: both of its edges there are
  // boundary edges) gives the sample one output quad, nearly flat where the shared midpoints
  // make the corner wide: the ear and the polygon across its third edge are split through that
  // edge's midpoint, so the sample gets two polygons (and the far polygon no flat corner).
  {
    std::unordered_map<std::uint64_t, std::size_t> piece_of_edge;  // directed coarse edge -> piece
    auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
    for (std::size_t i = 0; i < pieces.size(); ++i)
      for (std::size_t k = 0; k < pieces[i].size(); ++k)
        piece_of_edge.emplace(key(pieces[i][k], pieces[i][(k + 1) % pieces[i].size()]), i);
    std::vector<char> touched(pieces.size(), 0);
    std::vector<std::vector<std::uint32_t>> added;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (pieces[i].size() != 3 || touched[i]) continue;
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t v = pieces[i][k], next = pieces[i][(k + 1) % 3], prev = pieces[i][(k + 2) % 3];
        if (vertex_global_id[v] < 0 || !is_boundary_edge(v, next) || !is_boundary_edge(prev, v) ||
            is_boundary_edge(next, prev))
          continue;
        const auto across = piece_of_edge.find(key(prev, next));
        if (across == piece_of_edge.end() || touched[across->second]) continue;
        const Vec3& p = out.points[v];
        const Vec3 m_next = shared_midpoint(v, next).position, m_prev = shared_midpoint(prev, v).position;
        if (corner_angle_deg(p, m_next, m_prev) <= options.max_boundary_corner_deg) continue;
        const Vec3 normal = (out.points[next] - p).cross(out.points[prev] - p);
        const Vec3 split = project(0.5 * (out.points[next] + out.points[prev]));
        const Vec3 towards = 0.5 * (p + split);
        const double one = corner_sine(p, m_next, m_prev, normal);
        const double two = std::min(corner_sine(p, m_next, towards, normal), corner_sine(p, towards, m_prev, normal));
        if (!(two > one)) continue;
        const std::uint32_t m = add_point(split, -1);
        const std::size_t j = across->second;
        const auto& far = pieces[j];
        const std::size_t n_far = far.size();
        std::size_t at = 0;  // far[at] = prev, far[at + 1] = next
        while (far[at] != prev) ++at;
        auto far_vertex = [&](std::size_t offset) { return far[(at + offset) % n_far]; };
        added.push_back({v, next, m});
        added.push_back({v, m, prev});
        if (n_far == 3) {
          added.push_back({prev, m, far_vertex(2)});
          added.push_back({m, next, far_vertex(2)});
        } else {  // the pentagon (prev, m, next, x, y): one triangle and one quad, shorter new edge
          const std::uint32_t x = far_vertex(2), y = far_vertex(3);
          if ((out.points[x] - split).squaredNorm() <= (out.points[y] - split).squaredNorm()) {
            added.push_back({m, next, x});
            added.push_back({m, x, y, prev});
          } else {
            added.push_back({m, next, x, y});
            added.push_back({m, y, prev});
          }
        }
        touched[i] = touched[j] = 1;
        break;
      }
    }
    if (!added.empty()) {
      std::vector<std::vector<std::uint32_t>> kept;
      kept.reserve(pieces.size() + added.size());
      for (std::size_t i = 0; i < pieces.size(); ++i)
        if (!touched[i]) kept.push_back(std::move(pieces[i]));
      for (auto& a : added) kept.push_back(std::move(a));
      pieces = std::move(kept);
    }
  }

  std::unordered_map<std::uint64_t, std::uint32_t> midpoint_of_edge;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    auto it = midpoint_of_edge.find(key);
    if (it != midpoint_of_edge.end()) return it->second;
    std::uint32_t m;
    if (is_boundary_edge(a, b)) {
      const SharedPoint shared = shared_midpoint(a, b);
      m = add_point(shared.position, shared.global_id);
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

  for (const auto& poly : pieces) {
    const std::size_t n = poly.size();
    std::uint32_t mids[4];
    for (std::size_t k = 0; k < n; ++k) mids[k] = midpoint(poly[k], poly[(k + 1) % n]);
    // The centre follows the shared midpoints off their chords (where a curve bends between
    // two samples), and is the centroid otherwise: a quad's moves by half their offset (the
    // centre of the bilinear Coons patch through its corners and midpoints), which keeps its
    // quads unfolded while the offset stays under the polygon's height; a triangle's by a third
    // (the centroid of its midpoints), which keeps the corner quad opposite an offset midpoint
    // unfolded while the offset stays under half the triangle's height.
    Vec3 corners = Vec3::Zero(), bend = Vec3::Zero();
    for (std::size_t k = 0; k < n; ++k) {
      corners += out.points[poly[k]];
      if (out.global_id[mids[k]] >= 0)  // a shared midpoint: how far the curve is off the chord
        bend += out.points[mids[k]] - 0.5 * (out.points[poly[k]] + out.points[poly[(k + 1) % n]]);
    }
    const Vec3 centroid = corners / static_cast<double>(n);
    const Vec3 centre = centroid + (n == 4 ? 0.5 : 1.0 / 3.0) * bend;
    Vec3 projected = project(centre);
    double shortest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k)
      shortest = std::min(shortest, (out.points[poly[k]] - out.points[poly[(k + 1) % n]]).norm());
    for (std::size_t k = 0; k < n; ++k)  // keep the centre off the corners and the midpoints
      if ((projected - out.points[poly[k]]).norm() <= 1e-6 * shortest ||
          (projected - out.points[mids[k]]).norm() <= 1e-6 * shortest)
        projected = centroid;
    const std::uint32_t c = add_point(projected, -1);
    for (std::size_t k = 0; k < n; ++k) out.quads.push_back({poly[k], mids[k], c, mids[(k + n - 1) % n]});
  }
  return out;
}

}  // namespace dcquad
