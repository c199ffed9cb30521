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
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include "core/error.h"
#include "core/mesh/edge_key.h"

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

std::string describe(const Vec3& p) {
  return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")";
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
  // True if edge e was split (by split()): a flip must not bring it back. On a flat part the
  // midpoint lies on it; where the surface folds over itself (a degenerate input) a flip
  // elsewhere could recreate it and its midpoint would be inserted twice.
  bool was_split(std::uint64_t e) const { return split_.count(e) != 0; }
  // Splits edge (u, v) with the new vertex m.
  void split(std::uint32_t u, std::uint32_t v, std::uint32_t m) {
    const auto it = edges_.find(edge_key(u, v));
    split_.insert(edge_key(u, v));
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
  std::unordered_set<std::uint64_t> split_;  // edges split so far (was_split)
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
// The triangles in planar regions: triangles joined across edges whose two triangles are
// coplanar with the region's first triangle (every vertex within 1e-6 x the region's first
// triangle's longest edge of its plane, the normals agreeing). Region ids in order of their
// first triangle.
std::vector<std::uint32_t> regions_of(const std::vector<Vec3>& points, const std::vector<Tri>& tris,
                                      std::size_t& count) {
  std::unordered_map<std::uint64_t, std::array<std::uint32_t, 2>> by_edge;
  for (std::uint32_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = by_edge.try_emplace(
          edge_key(tris[t][static_cast<std::size_t>(k)], tris[t][static_cast<std::size_t>((k + 1) % 3)]),
          std::array<std::uint32_t, 2>{t, kNone});
      if (!fresh) it->second[1] = t;
    }
  std::vector<std::uint32_t> region(tris.size(), kNone);
  count = 0;
  std::vector<std::uint32_t> stack;
  for (std::uint32_t seed = 0; seed < tris.size(); ++seed) {
    if (region[seed] != kNone) continue;
    const auto id = static_cast<std::uint32_t>(count++);
    const Vec3& o = points[tris[seed][0]];
    const Vec3 n = (points[tris[seed][1]] - o).cross(points[tris[seed][2]] - o);
    const double scale = std::max({(points[tris[seed][1]] - o).norm(), (points[tris[seed][2]] - o).norm(),
                                   (points[tris[seed][2]] - points[tris[seed][1]]).norm()});
    region[seed] = id;
    if (!(n.norm() > 0)) continue;  // a degenerate triangle stays alone
    const Vec3 unit = n.normalized();
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const auto& pair =
            by_edge.at(edge_key(tris[t][static_cast<std::size_t>(k)], tris[t][static_cast<std::size_t>((k + 1) % 3)]));
        const std::uint32_t g = pair[0] == t ? pair[1] : pair[0];
        if (g == kNone || region[g] != kNone) continue;
        const Vec3 m = (points[tris[g][1]] - points[tris[g][0]]).cross(points[tris[g][2]] - points[tris[g][0]]);
        bool flat = m.dot(unit) > 0;
        for (int i = 0; i < 3 && flat; ++i) flat = std::abs(unit.dot(points[tris[g][static_cast<std::size_t>(i)]] - o)) <= 1e-6 * scale;
        if (!flat) continue;
        region[g] = id;
        stack.push_back(g);
      }
    }
  }
  return region;
}

std::size_t sample_and_insert(std::vector<Vec3>& points, std::vector<Tri>& tris,
                              const std::vector<BoundaryPoint>& extra, double spacing) {
  for (const BoundaryPoint& b : extra)
    if (b.point >= points.size() || b.triangle >= tris.size())
      throw Error(ErrorKind::kInvalidInput, "tetrahedralize: boundary point out of range");
  std::size_t regions = 0;
  const std::vector<std::uint32_t> region = regions_of(points, tris, regions);
  // Edges between two regions (the feature edges and the region borders) are sampled; edges inside
  // a planar region are not: the region is retriangulated as a whole.
  std::unordered_map<std::uint64_t, std::uint32_t> first_triangle;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> samples;  // from the smaller vertex
  std::unordered_set<std::uint64_t> inner;
  for (std::uint32_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t e = edge_key(tris[t][static_cast<std::size_t>(k)], tris[t][static_cast<std::size_t>((k + 1) % 3)]);
      const auto [it, fresh] = first_triangle.try_emplace(e, t);
      if (!fresh && region[it->second] == region[t]) inner.insert(e);
    }
  std::size_t added = 0;
  for (const Tri& t : tris)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = std::min(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]);
      const std::uint32_t b = std::max(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]);
      const auto [it, fresh] = samples.try_emplace(edge_key(a, b));
      if (!fresh || inner.count(edge_key(a, b))) continue;
      const double l = (points[b] - points[a]).norm();
      const auto n = static_cast<std::size_t>(std::max(1.0, std::round(l / spacing)));
      for (std::size_t i = 1; i < n; ++i) {
        it->second.push_back(static_cast<std::uint32_t>(points.size()));
        points.push_back(points[a] + (points[b] - points[a]) * (static_cast<double>(i) / static_cast<double>(n)));
        ++added;
      }
    }
  std::vector<std::vector<std::uint32_t>> members(regions);
  for (std::uint32_t t = 0; t < tris.size(); ++t) members[region[t]].push_back(t);
  std::vector<std::vector<std::uint32_t>> free_points(regions);
  for (const BoundaryPoint& b : extra) free_points[region[b.triangle]].push_back(b.point);
  std::vector<Tri> out;
  out.reserve(tris.size());
  for (std::size_t r = 0; r < regions; ++r) {
    const std::vector<std::uint32_t>& in = members[r];
    // The region's border: its edges that are not inner, each with its samples, as constraints.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> segments;
    std::vector<std::uint32_t> vertices;
    for (const std::uint32_t t : in)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = tris[t][static_cast<std::size_t>(k)], b = tris[t][static_cast<std::size_t>((k + 1) % 3)];
        vertices.push_back(a);
        if (inner.count(edge_key(a, b))) continue;
        const std::vector<std::uint32_t>& on = samples.at(edge_key(a, b));
        std::uint32_t prev = a;
        for (std::size_t i = 0; i < on.size(); ++i) {
          const std::uint32_t q = a < b ? on[i] : on[on.size() - 1 - i];
          segments.emplace_back(prev, q);
          vertices.push_back(q);
          prev = q;
        }
        segments.emplace_back(prev, b);
      }
    if (in.size() == 1 && vertices.size() == 3 && free_points[r].empty()) {
      out.push_back(tris[in[0]]);
      continue;
    }
    for (const std::uint32_t q : free_points[r]) vertices.push_back(q);
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    const Tri& seed = tris[in[0]];
    const Vec3& o = points[seed[0]];
    const Vec3 u = (points[seed[1]] - o).normalized();
    const Vec3 n = (points[seed[1]] - o).cross(points[seed[2]] - o);
    const Vec3 v = n.normalized().cross(u);
    ConstrainedDelaunay2 cdt;
    std::unordered_map<std::uint32_t, ConstrainedDelaunay2::Vertex_handle> handle;
    for (const std::uint32_t id : vertices) {
      const Vec3 d = points[id] - o;
      const auto vh = cdt.insert(Kernel::Point_2(d.dot(u), d.dot(v)));
      vh->info() = id;
      handle[id] = vh;
    }
    if (cdt.number_of_vertices() != vertices.size())
      throw Error(ErrorKind::kInternal, "tetrahedralize: two boundary points coincide");
    for (const auto& [a, b] : segments) cdt.insert_constraint(handle.at(a), handle.at(b));
    // Inside the region: faces reached from the infinite face across an odd number of constraints.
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
    const std::size_t before = out.size();
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
      if (f->info() % 2 == 1)  // counter-clockwise in (u, v)
        out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    if (out.size() == before)
      throw Error(ErrorKind::kInternal, "tetrahedralize: a boundary region vanished in its retriangulation");
  }
  tris = std::move(out);
  return added;
}

}  // namespace

std::vector<std::uint32_t> planar_regions(const std::vector<Vec3>& points,
                                          const std::vector<std::array<std::uint32_t, 3>>& triangles, std::size_t* count) {
  for (const Tri& t : triangles)
    for (const std::uint32_t v : t)
      if (v >= points.size()) throw Error(ErrorKind::kInvalidInput, "planar_regions: vertex index out of range");
  std::size_t n = 0;
  std::vector<std::uint32_t> region = regions_of(points, triangles, n);
  if (count) *count = n;
  return region;
}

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

SelfIntersections find_self_intersections(const std::vector<Vec3>& points, const std::vector<Tri>& triangles) {
  using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
  SurfaceMesh mesh;
  std::vector<SurfaceMesh::Vertex_index> vertex(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) vertex[i] = mesh.add_vertex(to_cgal(points[i]));
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const Tri& t = triangles[f];
    for (const std::uint32_t v : t)
      if (v >= points.size())
        throw Error(ErrorKind::kInvalidInput, "self-intersections: vertex index out of range in triangle " +
                                                  std::to_string(f));
    if (mesh.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]) == SurfaceMesh::null_face())
      throw Error(ErrorKind::kInvalidInput, "self-intersections: triangle " + std::to_string(f) +
                                                " makes the surface non-manifold");
  }
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(mesh, std::back_inserter(pairs));
  SelfIntersections out;
  out.pairs = pairs.size();
  if (!pairs.empty()) {
    const Tri& t = triangles[static_cast<std::size_t>(pairs.front().first)];  // faces are numbered as added
    out.first = (points[t[0]] + points[t[1]] + points[t[2]]) / 3;
  }
  return out;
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
  const std::size_t input_points = points.size();  // then the recovery's midpoints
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
    if (d == kNone || boundary.has_edge(edge_key(c, d)) || boundary.was_split(edge_key(c, d))) return kNone;
    const Vec3 &pa = points[a], &pb = points[b], &pc = points[c], &pd = points[d];
    const double l = std::max({(pa - pb).norm(), (pa - pc).norm(), (pa - pd).norm(), (pc - pd).norm()});
    const Vec3 n = (pb - pa).cross(pc - pa);
    if (!(std::abs(n.normalized().dot(pd - pa)) <= 1e-6 * l)) return kNone;
    // Strictly convex, by a margin: a point on the segment ab (a midpoint of an earlier split) is
    // collinear up to rounding, and flipping there would bring back the split edge.
    const double margin = 1e-9 * l * l * n.norm();
    if (!((pd - pa).cross(pc - pa).dot(n) > margin) || !((pb - pd).cross(pc - pd).dot(n) > margin)) return kNone;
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
      if (dt.number_of_vertices() != before + 1) {
        const std::uint32_t w = vh->info();
        const std::string what = w >= first_midpoint ? "a midpoint of this round"
                                 : w >= input_points ? "a midpoint of an earlier round"
                                                     : "point";
        throw Error(ErrorKind::kTopology, "tetrahedralize: the midpoint of boundary edge (" + std::to_string(u) + " at " +
                                              describe(points[u]) + ", " + std::to_string(v) + " at " +
                                              describe(points[v]) + ") at " + describe(points.back()) +
                                              " coincides with " + what + " " + std::to_string(w) +
                                              ": the surface intersects itself there");
      }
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
