#include "core/hex/tetrahedralize.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "core/error.h"

namespace dcquad {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, Kernel>;
using CellBase = CGAL::Triangulation_cell_base_with_info_3<int, Kernel, CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using DataStructure = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, DataStructure>;
using VertexBase2 = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
using Delaunay2 = CGAL::Delaunay_triangulation_2<Kernel, CGAL::Triangulation_data_structure_2<VertexBase2>>;
using FaceBase2 =
    CGAL::Constrained_triangulation_face_base_2<Kernel, CGAL::Triangulation_face_base_with_info_2<int, Kernel>>;
using ConstrainedDelaunay2 =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel, CGAL::Triangulation_data_structure_2<VertexBase2, FaceBase2>,
                                               CGAL::No_constraint_intersection_requiring_constructions_tag>;
using Tet = std::array<std::uint32_t, 4>;
using Tri = std::array<std::uint32_t, 3>;

constexpr std::uint32_t kNone = 0xFFFFFFFFu;

Kernel::Point_3 to_cgal(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

void check_finite(const std::vector<Vec3>& points) {
  if (points.size() < 4) throw Error(ErrorKind::kInvalidInput, "tetrahedralize: fewer than 4 points");
  for (const Vec3& p : points)
    if (!p.allFinite()) throw Error(ErrorKind::kInvalidInput, "tetrahedralize: non-finite coordinate");
}

Delaunay build(const std::vector<Vec3>& points) {
  std::vector<std::pair<Kernel::Point_3, std::uint32_t>> input;
  input.reserve(points.size());
  for (std::uint32_t i = 0; i < points.size(); ++i) input.emplace_back(to_cgal(points[i]), i);
  return Delaunay(input.begin(), input.end());
}

// Canonical form of a positive cell: smallest index first, orientation kept.
Tet canonical(const Delaunay::Cell_handle& c, const std::vector<Vec3>& points) {
  Tet t{};
  for (int k = 0; k < 4; ++k) t[static_cast<std::size_t>(k)] = c->vertex(k)->info();
  const Vec3 &a = points[t[0]], &b = points[t[1]], &cc = points[t[2]], &d = points[t[3]];
  // CGAL cells are positive in exact arithmetic; the double test only matters for slivers.
  if ((b - a).cross(cc - a).dot(d - a) < 0) std::swap(t[2], t[3]);
  const auto mn = std::min_element(t.begin(), t.end()) - t.begin();
  static constexpr int kRot[4][4] = {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 0, 2, 1}};
  return {t[static_cast<std::size_t>(kRot[mn][0])], t[static_cast<std::size_t>(kRot[mn][1])],
          t[static_cast<std::size_t>(kRot[mn][2])], t[static_cast<std::size_t>(kRot[mn][3])]};
}

Vec3 centroid(const Delaunay::Cell_handle& c, const std::vector<Vec3>& points) {
  Vec3 s = Vec3::Zero();
  for (int k = 0; k < 4; ++k) s += points[c->vertex(k)->info()];
  return s / 4;
}

struct TriHash {
  std::size_t operator()(const Tri& k) const {
    std::uint64_t h = k[0];
    h = h * 0x9E3779B97F4A7C15ull ^ k[1];
    h = h * 0x9E3779B97F4A7C15ull ^ k[2];
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

Tri sorted(Tri t) {
  std::sort(t.begin(), t.end());
  return t;
}

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

// The refined boundary and its edge -> triangles map; splits edges at their midpoints.
class Boundary {
 public:
  Boundary(std::vector<Tri> tris, std::size_t num_points) : tris_(std::move(tris)) {
    for (std::uint32_t t = 0; t < tris_.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = tris_[t][static_cast<std::size_t>(k)], b = tris_[t][static_cast<std::size_t>((k + 1) % 3)];
        if (a >= num_points || b >= num_points || a == b)
          throw Error(ErrorKind::kInvalidInput, "tetrahedralize: bad boundary triangle " + std::to_string(t));
        add(edge_key(a, b), t);
      }
    for (const auto& [e, ts] : edges_)
      if (ts[1] == kNone) throw Error(ErrorKind::kInvalidInput, "tetrahedralize: the boundary is not closed");
  }
  const std::vector<Tri>& triangles() const { return tris_; }
  // The triangle across edge (a, b) from triangle t.
  std::uint32_t other(std::uint32_t a, std::uint32_t b, std::uint32_t t) const {
    const auto& ts = edges_.at(edge_key(a, b));
    return ts[0] == t ? ts[1] : ts[0];
  }
  // Flips edge k of triangle t = (a, b, c) with its neighbour (b, a, d): (a, d, c), (d, b, c).
  void flip(std::uint32_t t, int k) {
    const Tri tri = tris_[t];
    const std::uint32_t a = tri[static_cast<std::size_t>(k)], b = tri[static_cast<std::size_t>((k + 1) % 3)],
                        c = tri[static_cast<std::size_t>((k + 2) % 3)];
    const std::uint32_t t2 = other(a, b, t), d = opposite(t2, a, b);
    edges_.erase(edge_key(a, b));
    tris_[t] = {a, d, c};
    tris_[t2] = {d, b, c};
    replace(edge_key(a, d), t2, t);
    replace(edge_key(b, c), t, t2);
    add(edge_key(c, d), t);
    add(edge_key(c, d), t2);
  }
  // The vertex of triangle t that is neither a nor b.
  std::uint32_t opposite(std::uint32_t t, std::uint32_t a, std::uint32_t b) const {
    for (const std::uint32_t v : tris_[t])
      if (v != a && v != b) return v;
    return kNone;
  }
  bool has_edge(std::uint64_t e) const { return edges_.count(e) != 0; }
  // Splits edge (u, v) with the new vertex m.
  void split(std::uint32_t u, std::uint32_t v, std::uint32_t m) {
    const auto it = edges_.find(edge_key(u, v));
    const std::array<std::uint32_t, 2> ts = it->second;
    edges_.erase(it);
    for (const std::uint32_t t : ts) {
      const Tri tri = tris_[t];
      int i = 0;
      while (!((tri[static_cast<std::size_t>(i)] == u && tri[static_cast<std::size_t>((i + 1) % 3)] == v) ||
               (tri[static_cast<std::size_t>(i)] == v && tri[static_cast<std::size_t>((i + 1) % 3)] == u)))
        ++i;
      const std::uint32_t a = tri[static_cast<std::size_t>(i)], b = tri[static_cast<std::size_t>((i + 1) % 3)],
                          c = tri[static_cast<std::size_t>((i + 2) % 3)];
      const auto nt = static_cast<std::uint32_t>(tris_.size());
      tris_[t] = {a, m, c};
      tris_.push_back({m, b, c});
      replace(edge_key(b, c), t, nt);
      add(edge_key(a, m), t);
      add(edge_key(m, b), nt);
      add(edge_key(m, c), t);
      add(edge_key(m, c), nt);
    }
  }

 private:
  void add(std::uint64_t e, std::uint32_t t) {
    auto [it, fresh] = edges_.try_emplace(e, std::array<std::uint32_t, 2>{kNone, kNone});
    auto& ts = it->second;
    if (ts[0] == kNone) {
      ts[0] = t;
    } else if (ts[1] == kNone) {
      ts[1] = t;
    } else {
      throw Error(ErrorKind::kInvalidInput, "tetrahedralize: the boundary is not manifold");
    }
  }
  void replace(std::uint64_t e, std::uint32_t from, std::uint32_t to) {
    auto& ts = edges_.at(e);
    for (auto& t : ts)
      if (t == from) t = to;
  }
  std::vector<Tri> tris_;
  std::unordered_map<std::uint64_t, std::array<std::uint32_t, 2>> edges_;
};

// Step 0: each triangle holding boundary points becomes the 2D Delaunay triangulation of its
// corners and points (their convex hull is the triangle), oriented as the triangle.
void insert_boundary_points(const std::vector<Vec3>& points, std::vector<Tri>& tris,
                            const std::vector<BoundaryPoint>& extra) {
  if (extra.empty()) return;
  std::vector<BoundaryPoint> by_triangle = extra;
  for (const BoundaryPoint& b : by_triangle)
    if (b.point >= points.size() || b.triangle >= tris.size())
      throw Error(ErrorKind::kInvalidInput, "tetrahedralize: boundary point out of range");
  std::stable_sort(by_triangle.begin(), by_triangle.end(),
                   [](const BoundaryPoint& x, const BoundaryPoint& y) { return x.triangle < y.triangle; });
  const std::size_t original = tris.size();
  for (std::size_t i = 0; i < by_triangle.size();) {
    std::size_t j = i;
    while (j < by_triangle.size() && by_triangle[j].triangle == by_triangle[i].triangle) ++j;
    const Tri corners = tris[by_triangle[i].triangle];
    const Vec3& o = points[corners[0]];
    const Vec3 u = (points[corners[1]] - o).normalized();
    const Vec3 n = (points[corners[1]] - o).cross(points[corners[2]] - o);
    const Vec3 v = n.normalized().cross(u);
    std::vector<std::pair<Kernel::Point_2, std::uint32_t>> in;
    const auto add = [&](std::uint32_t id) {
      const Vec3 d = points[id] - o;
      in.emplace_back(Kernel::Point_2(d.dot(u), d.dot(v)), id);
    };
    for (const std::uint32_t c : corners) add(c);
    for (std::size_t k = i; k < j; ++k) add(by_triangle[k].point);
    const Delaunay2 dt(in.begin(), in.end());
    if (dt.number_of_vertices() != in.size())
      throw Error(ErrorKind::kInternal, "tetrahedralize: two boundary points coincide");
    bool first = true;
    for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
      const Tri t{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};  // counter-clockwise in (u, v)
      if (first) {
        tris[by_triangle[i].triangle] = t;
        first = false;
      } else {
        tris.push_back(t);
      }
    }
    i = j;
  }
  // The new triangles in a canonical order (the 2D triangulation's face order is its own).
  std::sort(tris.begin() + static_cast<std::ptrdiff_t>(original), tris.end());
}

// Step 0 with edge sampling: every boundary edge of length l gets round(l / spacing) - 1 equally
// spaced points (appended to `points`, shared by the edge's two triangles); each triangle
// with edge samples or boundary points becomes the constrained Delaunay triangulation of its
// sampled sides (constraints) and its points, in its plane, oriented as the triangle. Returns the
// number of edge samples.
std::size_t sample_and_insert(std::vector<Vec3>& points, std::vector<Tri>& tris,
                              const std::vector<BoundaryPoint>& extra, double spacing) {
  for (const BoundaryPoint& b : extra)
    if (b.point >= points.size() || b.triangle >= tris.size())
      throw Error(ErrorKind::kInvalidInput, "tetrahedralize: boundary point out of range");
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> samples;  // from the smaller vertex
  std::size_t added = 0;
  for (const Tri& t : tris)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = std::min(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]);
      const std::uint32_t b = std::max(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]);
      const auto [it, fresh] = samples.try_emplace(edge_key(a, b));
      if (!fresh) continue;
      const double l = (points[b] - points[a]).norm();
      const auto n = static_cast<std::size_t>(std::max(1.0, std::round(l / spacing)));
      for (std::size_t i = 1; i < n; ++i) {
        it->second.push_back(static_cast<std::uint32_t>(points.size()));
        points.push_back(points[a] + (points[b] - points[a]) * (static_cast<double>(i) / static_cast<double>(n)));
        ++added;
      }
    }
  std::vector<BoundaryPoint> by_triangle = extra;
  std::stable_sort(by_triangle.begin(), by_triangle.end(),
                   [](const BoundaryPoint& x, const BoundaryPoint& y) { return x.triangle < y.triangle; });
  const std::size_t original = tris.size();
  std::size_t next = 0;
  for (std::uint32_t ti = 0; ti < original; ++ti) {
    const std::size_t first_point = next;
    while (next < by_triangle.size() && by_triangle[next].triangle == ti) ++next;
    const Tri corners = tris[ti];
    std::vector<std::uint32_t> polygon;  // the sampled sides, in the triangle's order
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = corners[static_cast<std::size_t>(k)], b = corners[static_cast<std::size_t>((k + 1) % 3)];
      polygon.push_back(a);
      const std::vector<std::uint32_t>& on = samples.at(edge_key(a, b));
      if (a < b) {
        polygon.insert(polygon.end(), on.begin(), on.end());
      } else {
        polygon.insert(polygon.end(), on.rbegin(), on.rend());
      }
    }
    if (polygon.size() == 3 && first_point == next) continue;
    const Vec3& o = points[corners[0]];
    const Vec3 u = (points[corners[1]] - o).normalized();
    const Vec3 n = (points[corners[1]] - o).cross(points[corners[2]] - o);
    const Vec3 v = n.normalized().cross(u);
    ConstrainedDelaunay2 cdt;
    const auto add = [&](std::uint32_t id) {
      const Vec3 d = points[id] - o;
      const auto vh = cdt.insert(Kernel::Point_2(d.dot(u), d.dot(v)));
      vh->info() = id;
      return vh;
    };
    std::vector<ConstrainedDelaunay2::Vertex_handle> ring;
    for (const std::uint32_t id : polygon) ring.push_back(add(id));
    for (std::size_t k = first_point; k < next; ++k) add(by_triangle[k].point);
    for (std::size_t k = 0; k < ring.size(); ++k) cdt.insert_constraint(ring[k], ring[(k + 1) % ring.size()]);
    if (cdt.number_of_vertices() != polygon.size() + (next - first_point))
      throw Error(ErrorKind::kInternal, "tetrahedralize: two boundary points coincide");
    // Inside the polygon: faces reached from the infinite face across an odd number of constraints.
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
    std::deque<ConstrainedDelaunay2::Face_handle> queue{cdt.infinite_face()};
    cdt.infinite_face()->info() = 0;
    while (!queue.empty()) {
      const auto f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const auto g = f->neighbor(i);
        if (g->info() >= 0) continue;
        g->info() = f->info() + (cdt.is_constrained(std::make_pair(f, i)) ? 1 : 0);
        queue.push_back(g);
      }
    }
    bool first = true;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info() % 2 != 1) continue;
      const Tri t{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};  // counter-clockwise in (u, v)
      if (first) {
        tris[ti] = t;
        first = false;
      } else {
        tris.push_back(t);
      }
    }
    if (first) throw Error(ErrorKind::kInternal, "tetrahedralize: a boundary triangle vanished in its retriangulation");
  }
  std::sort(tris.begin() + static_cast<std::ptrdiff_t>(original), tris.end());
  return added;
}

}  // namespace

std::size_t split_long_edges(std::vector<Vec3>& points, std::vector<Tri>& triangles, double max_length) {
  if (!(max_length > 0)) throw Error(ErrorKind::kInvalidInput, "split_long_edges: max_length must be positive");
  Boundary boundary(std::move(triangles), points.size());
  std::size_t added = 0;
  std::vector<std::tuple<double, std::uint32_t, std::uint32_t>> longer;
  for (;;) {
    longer.clear();
    for (const Tri& t : boundary.triangles())
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
        const double l = (points[a] - points[b]).norm();
        if (a < b && l > max_length) longer.emplace_back(-l, a, b);
      }
    if (longer.empty()) break;
    std::sort(longer.begin(), longer.end());
    for (const auto& [l, a, b] : longer) {
      if (!boundary.has_edge(edge_key(a, b))) continue;
      const auto m = static_cast<std::uint32_t>(points.size());
      points.push_back((points[a] + points[b]) / 2);
      boundary.split(a, b, m);
      ++added;
    }
  }
  triangles = boundary.triangles();
  return added;
}

std::vector<std::array<std::uint32_t, 4>> delaunay_tetrahedra(const std::vector<Vec3>& points,
                                                              const std::function<bool(const Vec3&)>& keep) {
  check_finite(points);
  const Delaunay dt = build(points);
  std::vector<Tet> tets;
  tets.reserve(dt.number_of_finite_cells());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    if (keep(centroid(c, points))) tets.push_back(canonical(c, points));
  std::sort(tets.begin(), tets.end());
  return tets;
}

BoundedTetrahedralization tetrahedralize_bounded(std::vector<Vec3> points, std::vector<Tri> boundary_in,
                                                 const std::vector<BoundaryPoint>& boundary_points,
                                                 const std::function<bool(const Vec3&)>& inside,
                                                 const BoundedTetrahedralizationOptions& options) {
  check_finite(points);
  std::size_t split_edges = 0;
  if (options.boundary_edge_spacing) {
    if (!(*options.boundary_edge_spacing > 0))
      throw Error(ErrorKind::kInvalidInput, "tetrahedralize: boundary_edge_spacing must be positive");
    split_edges = sample_and_insert(points, boundary_in, boundary_points, *options.boundary_edge_spacing);
  } else {
    insert_boundary_points(points, boundary_in, boundary_points);
  }
  if (options.max_boundary_edge) split_edges += split_long_edges(points, boundary_in, *options.max_boundary_edge);
  Boundary boundary(std::move(boundary_in), points.size());
  Delaunay dt = build(points);
  if (dt.number_of_vertices() != points.size())
    throw Error(ErrorKind::kInternal, "tetrahedralize: two points coincide");
  std::vector<Delaunay::Vertex_handle> handle(points.size());
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) handle[v->info()] = v;

  BoundedTetrahedralization out;
  out.split_edges = split_edges;
  // is_facet walks the cells around its first vertex: start from the corner with the fewest
  // boundary triangles (fan centres of CAD tessellations have thousands of cells around them).
  std::vector<std::uint32_t> valence;
  const auto count_valence = [&] {
    valence.assign(points.size(), 0);
    for (const Tri& t : boundary.triangles())
      for (const std::uint32_t v : t) ++valence[v];
  };
  const auto is_face = [&](const Tri& t) {
    Delaunay::Cell_handle c;
    int i = 0, j = 0, k = 0;
    std::size_t first = 0;
    if (valence.size() == points.size())
      for (std::size_t m = 1; m < 3; ++m)
        if (valence[t[m]] < valence[t[first]]) first = m;
    return dt.is_facet(handle[t[first]], handle[t[(first + 1) % 3]], handle[t[(first + 2) % 3]], c, i, j, k);
  };
  // Edge k of triangle ti can be flipped when its neighbour is coplanar (the 4th point within
  // 1e-6 of the longest edge from the plane: the two diagonals bound the same surface up to that)
  // and the two triangles form a convex quad; returns the opposite vertex d, or kNone.
  const auto flippable = [&](std::uint32_t ti, int k) {
    const Tri t = boundary.triangles()[ti];
    const std::uint32_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)],
                        c = t[static_cast<std::size_t>((k + 2) % 3)];
    const std::uint32_t d = boundary.opposite(boundary.other(a, b, ti), a, b);
    if (d == kNone || boundary.has_edge(edge_key(c, d))) return kNone;
    const Vec3 &pa = points[a], &pb = points[b], &pc = points[c], &pd = points[d];
    const double l = std::max({(pa - pb).norm(), (pa - pc).norm(), (pa - pd).norm(), (pc - pd).norm()});
    const Vec3 n = (pb - pa).cross(pc - pa);
    if (!(std::abs(n.normalized().dot(pd - pa)) <= 1e-6 * l)) return kNone;
    if (!((pd - pa).cross(pc - pa).dot(n) > 0) || !((pb - pd).cross(pc - pd).dot(n) > 0)) return kNone;
    return d;
  };
  // Lawson flips on the coplanar parts of the boundary: a planar region's triangles can only be
  // faces of the Delaunay triangulation if they are Delaunay in their plane.
  // Only triangles changed since their last check (`dirty`: flipped, split, or next to a flip) are
  // examined again.
  std::vector<char> dirty(boundary.triangles().size(), 1);
  const auto mark_flipped = [&](std::uint32_t t1, std::uint32_t t2) {
    dirty.resize(boundary.triangles().size(), 1);
    for (const std::uint32_t t : {t1, t2}) {
      dirty[t] = 1;
      const Tri& tri = boundary.triangles()[t];
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t n =
            boundary.other(tri[static_cast<std::size_t>(e)], tri[static_cast<std::size_t>((e + 1) % 3)], t);
        if (n != kNone) dirty[n] = 1;
      }
    }
  };
  std::vector<std::uint32_t> work;
  const auto make_planar_delaunay = [&] {
    for (int pass = 0; pass < 1000; ++pass) {
      dirty.resize(boundary.triangles().size(), 1);
      work.clear();
      for (std::uint32_t ti = 0; ti < dirty.size(); ++ti)
        if (dirty[ti]) {
          work.push_back(ti);
          dirty[ti] = 0;
        }
      if (work.empty()) break;
      for (const std::uint32_t ti : work)
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t d = flippable(ti, k);
          if (d == kNone) continue;
          const Tri& t = boundary.triangles()[ti];
          const Vec3 &pa = points[t[0]], &pb = points[t[1]], &pc = points[t[2]];
          const Vec3 u = pb - pa, v = pc - pa, n = u.cross(v);
          const Vec3 center = pa + (v.squaredNorm() * n.cross(u) + u.squaredNorm() * v.cross(n)) / (2 * n.squaredNorm());
          const double r2 = (pa - center).squaredNorm();
          if (!((points[d] - center).squaredNorm() < r2 * (1 - 1e-9))) continue;
          const std::uint32_t t2 =
              boundary.other(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)], ti);
          boundary.flip(ti, k);
          mark_flipped(ti, t2);
          ++out.flips;
          break;
        }
    }
  };
  // A missing triangle is flipped with a coplanar neighbour when the other diagonal's two
  // triangles are faces (co-circular points, as on a regular grid's faces: either diagonal).
  const auto try_flip = [&](std::uint32_t ti) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t d = flippable(ti, k);
      if (d == kNone) continue;
      const Tri t = boundary.triangles()[ti];
      const std::uint32_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)],
                          c = t[static_cast<std::size_t>((k + 2) % 3)];
      if (!is_face({a, d, c}) || !is_face({d, b, c})) continue;
      const std::uint32_t t2 = boundary.other(a, b, ti);
      boundary.flip(ti, k);
      mark_flipped(ti, t2);
      ++out.flips;
      return true;
    }
    return false;
  };
  // Free points (in no boundary triangle), bucketed on a grid of cell max_removal_radius.
  out.removed.assign(points.size(), 0);
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> free_cells;
  const double cell = options.max_removal_radius ? *options.max_removal_radius : 0;
  const auto cell_of = [&](double x) { return static_cast<std::int64_t>(std::floor(x / cell)); };
  const auto cell_key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    const auto m = [](std::int64_t v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
    return m(x) | (m(y) << 21) | (m(z) << 42);
  };
  if (cell > 0) {
    std::vector<char> on_boundary(points.size(), 0);
    for (const Tri& t : boundary.triangles())
      for (const std::uint32_t v : t) on_boundary[v] = 1;
    for (std::uint32_t i = 0; i < points.size(); ++i)
      if (!on_boundary[i])
        free_cells[cell_key(cell_of(points[i].x()), cell_of(points[i].y()), cell_of(points[i].z()))].push_back(i);
  }
  // Appends to `found` the free points strictly inside the diametral sphere of t (centre in its
  // plane) when its radius is at most max_removal_radius; returns false if the sphere is larger.
  const auto encroaching = [&](const Tri& t, std::vector<std::uint32_t>& found) {
    const Vec3 &pa = points[t[0]], &pb = points[t[1]], &pc = points[t[2]];
    const Vec3 u = pb - pa, v = pc - pa, n = u.cross(v);
    if (!(n.squaredNorm() > 0)) return false;
    const Vec3 center = pa + (v.squaredNorm() * n.cross(u) + u.squaredNorm() * v.cross(n)) / (2 * n.squaredNorm());
    const double r2 = (pa - center).squaredNorm();
    if (!(r2 <= cell * cell)) return false;
    const std::int64_t cx = cell_of(center.x()), cy = cell_of(center.y()), cz = cell_of(center.z());
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = free_cells.find(cell_key(cx + dx, cy + dy, cz + dz));
          if (it == free_cells.end()) continue;
          for (const std::uint32_t q : it->second)
            if (!out.removed[q] && (points[q] - center).squaredNorm() < r2 * (1 + 1e-9)) found.push_back(q);
        }
    return true;
  };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> to_split;
  std::vector<std::uint32_t> to_remove, found;
  for (;;) {
    make_planar_delaunay();
    count_valence();
    to_split.clear();
    to_remove.clear();
    std::size_t missing = 0;
    for (std::uint32_t ti = 0; ti < boundary.triangles().size(); ++ti) {
      const Tri t = boundary.triangles()[ti];
      if (is_face(t) || try_flip(ti)) continue;
      found.clear();
      if (cell > 0 && encroaching(t, found) && !found.empty()) {
        ++missing;
        to_remove.insert(to_remove.end(), found.begin(), found.end());
        continue;
      }
      // Its longest edge (ties: the first).
      int best = 0;
      double longest = -1;
      for (int k = 0; k < 3; ++k) {
        const double l = (points[t[static_cast<std::size_t>(k)]] - points[t[static_cast<std::size_t>((k + 1) % 3)]]).squaredNorm();
        if (l > longest) {
          longest = l;
          best = k;
        }
      }
      const std::uint32_t a = t[static_cast<std::size_t>(best)], b = t[static_cast<std::size_t>((best + 1) % 3)];
      ++missing;
      if (std::sqrt(longest) >= options.min_edge_length) to_split.emplace_back(std::min(a, b), std::max(a, b));
    }
    out.missing_triangles = missing;
    if ((to_split.empty() && to_remove.empty()) || out.rounds >= options.max_rounds ||
        out.steiner_points + to_split.size() > options.max_steiner_points)
      break;
    ++out.rounds;
    std::sort(to_remove.begin(), to_remove.end());
    to_remove.erase(std::unique(to_remove.begin(), to_remove.end()), to_remove.end());
    for (const std::uint32_t q : to_remove) {
      dt.remove(handle[q]);
      out.removed[q] = 1;
      ++out.removed_points;
    }
    std::sort(to_split.begin(), to_split.end());
    to_split.erase(std::unique(to_split.begin(), to_split.end()), to_split.end());
    const std::size_t first_midpoint = points.size();
    for (const auto& [u, v] : to_split) {
      if (!boundary.has_edge(edge_key(u, v))) continue;
      const auto m = static_cast<std::uint32_t>(points.size());
      points.push_back((points[u] + points[v]) / 2);
      const std::size_t before = dt.number_of_vertices();
      const Delaunay::Vertex_handle vh = dt.insert(to_cgal(points.back()), handle[u]->cell());
      if (dt.number_of_vertices() != before + 1)
        throw Error(ErrorKind::kInternal, "tetrahedralize: a boundary midpoint coincides with a point");
      vh->info() = m;
      handle.push_back(vh);
      out.removed.push_back(0);
      boundary.split(u, v, m);
      ++out.steiner_points;
    }
    dirty.resize(boundary.triangles().size(), 1);
    for (std::uint32_t ti = 0; ti < dirty.size(); ++ti)
      for (const std::uint32_t w : boundary.triangles()[ti]) dirty[ti] = dirty[ti] || w >= first_midpoint;
  }

  // Flood fill from the infinite cells; a boundary triangle separates inside from outside.
  std::unordered_set<Tri, TriHash> faces;
  faces.reserve(boundary.triangles().size() * 2);
  for (const Tri& t : boundary.triangles()) faces.insert(sorted(t));
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) c->info() = -1;
  std::deque<Delaunay::Cell_handle> queue;
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c)
    if (dt.is_infinite(c)) {
      c->info() = 0;
      queue.push_back(c);
    }
  while (!queue.empty()) {
    const Delaunay::Cell_handle c = queue.front();
    queue.pop_front();
    for (int i = 0; i < 4; ++i) {
      const Delaunay::Cell_handle n = c->neighbor(i);
      bool on_boundary = false;
      if (!dt.is_infinite(c, i)) {  // the facet opposite vertex i has three finite vertices
        Tri key{};
        for (int k = 1; k < 4; ++k) key[static_cast<std::size_t>(k - 1)] = c->vertex((i + k) & 3)->info();
        on_boundary = faces.count(sorted(key)) != 0;
      }
      const int state = c->info() ^ (on_boundary ? 1 : 0);
      if (n->info() < 0) {
        n->info() = state;
        queue.push_back(n);
      } else if (n->info() != state) {
        ++out.inconsistent_faces;
      }
    }
  }
  out.inconsistent_faces /= 2;  // each conflicting facet is seen from both sides
  const bool conforming = out.missing_triangles == 0 && out.inconsistent_faces == 0;
  out.tets.reserve(dt.number_of_finite_cells() / 2);
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    if (conforming ? c->info() == 1 : inside(centroid(c, points))) out.tets.push_back(canonical(c, points));
  std::sort(out.tets.begin(), out.tets.end());
  out.points = std::move(points);
  out.boundary = boundary.triangles();
  return out;
}

}  // namespace dcquad
