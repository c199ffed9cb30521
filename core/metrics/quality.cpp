#include "core/metrics/quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/geometry/triangle_bvh.h"

namespace dcquad {
namespace {

constexpr double kRadToDeg = 57.295779513082320876798154814105;
// A face is "zero area" when its area is below this fraction of the sum of its squared edge
// lengths (an equilateral triangle scores 0.14; collinear points score ~1e-16 from rounding).
constexpr double kZeroAreaRatio = 1e-12;
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// Union-find with path halving; the smaller index becomes the root (deterministic).
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  // True if x and y were in different sets.
  bool unite(std::uint32_t x, std::uint32_t y) {
    x = find(x);
    y = find(y);
    if (x == y) return false;
    if (x < y) std::swap(x, y);
    parent_[x] = y;
    return true;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

// Running min/mean/max plus the variance (Welford), in a fixed order.
class Accumulator {
 public:
  void add(double x) {
    ++n_;
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
    const double delta = x - mean_;
    mean_ += delta / static_cast<double>(n_);
    m2_ += delta * (x - mean_);
  }
  std::size_t count() const { return n_; }
  ScalarStats stats() const {
    if (n_ == 0) return {};
    return ScalarStats{min_, mean_, max_};
  }
  double stddev() const { return n_ == 0 ? 0.0 : std::sqrt(m2_ / static_cast<double>(n_)); }

 private:
  std::size_t n_ = 0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
  double mean_ = 0, m2_ = 0;
};

void validate(const IndexedMesh& mesh, const char* what) {
  const auto& off = mesh.face_offsets;
  if (off.empty() || off.front() != 0 || off.back() != mesh.face_vertices.size())
    throw Error(ErrorKind::kInvalidInput,
                std::string(what) + ": face offsets do not span the face vertex list");
  for (std::size_t f = 0; f + 1 < off.size(); ++f)
    if (off[f + 1] < off[f])
      throw Error(ErrorKind::kInvalidInput,
                  std::string(what) + ": face offsets decrease at face " + std::to_string(f));
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    for (std::uint32_t k = 0; k < mesh.face_degree(f); ++k) {
      const std::uint32_t v = mesh.face_begin(f)[k];
      if (v >= mesh.num_vertices())
        throw Error(ErrorKind::kInvalidInput,
                    std::string(what) + ": face " + std::to_string(f) + " references vertex " +
                        std::to_string(v) + " but the mesh has " +
                        std::to_string(mesh.num_vertices()) + " vertices");
      if (!mesh.points[v].allFinite())
        throw Error(ErrorKind::kInvalidInput, std::string(what) + ": vertex " +
                                                  std::to_string(v) +
                                                  " has a non-finite coordinate");
    }
}

// Unsigned area of the fan triangulation of a face from its corner `first`.
double fan_area(const IndexedMesh& mesh, std::size_t f, std::uint32_t first) {
  const std::uint32_t d = mesh.face_degree(f);
  const std::uint32_t* fv = mesh.face_begin(f);
  const Vec3& o = mesh.points[fv[first]];
  double area = 0;
  for (std::uint32_t k = 1; k + 1 < d; ++k) {
    const Vec3& p = mesh.points[fv[(first + k) % d]];
    const Vec3& q = mesh.points[fv[(first + k + 1) % d]];
    area += 0.5 * (p - o).cross(q - o).norm();
  }
  return area;
}

bool is_zero_area(const IndexedMesh& mesh, std::size_t f) {
  const std::uint32_t d = mesh.face_degree(f);
  const std::uint32_t* fv = mesh.face_begin(f);
  double scale = 0;
  for (std::uint32_t k = 0; k < d; ++k)
    scale += (mesh.points[fv[(k + 1) % d]] - mesh.points[fv[k]]).squaredNorm();
  // A quad is zero-area only if both of its triangulations are.
  double area = fan_area(mesh, f, 0);
  if (d == 4) area = std::max(area, fan_area(mesh, f, 1));
  return !(area > kZeroAreaRatio * scale);
}

// Pairs (i < j) of corners of face f at the same vertex.
template <class Fn>
void for_each_repeated_corner(const IndexedMesh& mesh, std::size_t f,
                              std::vector<std::pair<std::uint32_t, std::uint32_t>>& scratch,
                              Fn&& fn) {
  const std::uint32_t d = mesh.face_degree(f);
  const std::uint32_t* fv = mesh.face_begin(f);
  if (d <= 16) {
    for (std::uint32_t i = 0; i < d; ++i)
      for (std::uint32_t j = i + 1; j < d; ++j)
        if (fv[i] == fv[j]) fn(i, j);
    return;
  }
  scratch.clear();
  for (std::uint32_t i = 0; i < d; ++i) scratch.emplace_back(fv[i], i);
  std::sort(scratch.begin(), scratch.end());
  for (std::size_t i = 1; i < scratch.size(); ++i)
    if (scratch[i].first == scratch[i - 1].first) fn(scratch[i - 1].second, scratch[i].second);
}

// Counts, topology, valences and edge lengths. Faces of degree < 3 count in faces,
// other_polygons and degenerate_faces only.
void compute_topology(const IndexedMesh& mesh, QualityReport& report) {
  const std::size_t nv = mesh.num_vertices();
  const std::size_t nf = mesh.num_faces();
  const std::size_t nc = mesh.face_vertices.size();
  const auto& fv = mesh.face_vertices;

  report.vertices = nv;
  report.faces = nf;

  std::vector<std::uint32_t> corner_face(nc, kNone);  // kNone: corner of a face of degree < 3
  std::vector<char> referenced(nv, 0);
  std::size_t topo_faces = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> scratch;
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t d = mesh.face_degree(f);
    if (d == 4)
      ++report.quads;
    else if (d == 3)
      ++report.triangles;
    else
      ++report.other_polygons;
    if (d < 3) {
      ++report.degenerate_faces;
      continue;
    }
    ++topo_faces;
    bool repeated = false;
    for_each_repeated_corner(mesh, f, scratch, [&](std::uint32_t, std::uint32_t) { repeated = true; });
    if (repeated || is_zero_area(mesh, f)) ++report.degenerate_faces;
    for (std::uint32_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k) {
      corner_face[k] = static_cast<std::uint32_t>(f);
      referenced[fv[k]] = 1;
    }
  }
  report.quad_fraction = nf == 0 ? 0.0 : static_cast<double>(report.quads) / static_cast<double>(nf);
  const std::size_t referenced_count =
      static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), 1));
  report.unreferenced_vertices = nv - referenced_count;

  auto next_corner = [&](std::uint32_t c) {
    const std::uint32_t f = corner_face[c];
    return c + 1 < mesh.face_offsets[f + 1] ? c + 1 : mesh.face_offsets[f];
  };

  // Half-edges (one per corner: corner -> next corner), skipping collapsed ones (u == u),
  // bucketed by their smaller vertex (counting sort), then sorted by the larger one.
  std::vector<std::uint32_t> bucket_start(nv + 1, 0);
  for (std::uint32_t c = 0; c < nc; ++c) {
    if (corner_face[c] == kNone) continue;
    const std::uint32_t u = fv[c], w = fv[next_corner(c)];
    if (u != w) ++bucket_start[std::min(u, w) + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) bucket_start[v + 1] += bucket_start[v];
  std::vector<std::uint32_t> halfedges(bucket_start[nv]);
  {
    std::vector<std::uint32_t> fill(bucket_start.begin(), bucket_start.end() - 1);
    for (std::uint32_t c = 0; c < nc; ++c) {
      if (corner_face[c] == kNone) continue;
      const std::uint32_t u = fv[c], w = fv[next_corner(c)];
      if (u != w) halfedges[fill[std::min(u, w)]++] = c;
    }
  }

  // Fans around each vertex: nodes are corners, linked by manifold edges and by repeated
  // corners of one face. fans[v] = #corners at v minus the successful unions at v.
  UnionFind corner_sets(nc);
  std::vector<std::uint32_t> fans(nv, 0);
  for (std::uint32_t c = 0; c < nc; ++c)
    if (corner_face[c] != kNone) ++fans[fv[c]];
  for (std::size_t f = 0; f < nf; ++f) {
    if (mesh.face_degree(f) < 3) continue;
    const std::uint32_t base = mesh.face_offsets[f];
    for_each_repeated_corner(mesh, f, scratch, [&](std::uint32_t i, std::uint32_t j) {
      if (corner_sets.unite(base + i, base + j)) --fans[fv[base + i]];
    });
  }

  UnionFind boundary_sets(nv);
  std::vector<char> on_boundary(nv, 0), on_non_manifold_edge(nv, 0);
  std::vector<std::uint32_t> valence(nv, 0);
  Accumulator edge_length;
  std::size_t edges = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> group;  // (larger vertex, corner)
  for (std::size_t u = 0; u < nv; ++u) {
    group.clear();
    for (std::uint32_t i = bucket_start[u]; i < bucket_start[u + 1]; ++i) {
      const std::uint32_t c = halfedges[i];
      group.emplace_back(std::max(fv[c], fv[next_corner(c)]), c);
    }
    std::sort(group.begin(), group.end());
    for (std::size_t begin = 0; begin < group.size();) {
      std::size_t end = begin + 1;
      while (end < group.size() && group[end].first == group[begin].first) ++end;
      const std::uint32_t w = group[begin].first;
      const std::size_t uses = end - begin;
      ++edges;
      edge_length.add((mesh.points[w] - mesh.points[u]).norm());
      ++valence[u];
      ++valence[w];
      std::size_t forward = 0;
      for (std::size_t i = begin; i < end; ++i)
        if (fv[group[i].second] == u) ++forward;
      if (forward >= 2 || uses - forward >= 2) report.orientation_consistent = false;
      if (uses == 1) {
        ++report.boundary_edges;
        on_boundary[u] = on_boundary[w] = 1;
        boundary_sets.unite(static_cast<std::uint32_t>(u), w);
      } else if (uses >= 3) {
        ++report.non_manifold_edges;
        on_non_manifold_edge[u] = on_non_manifold_edge[w] = 1;
      } else {
        const std::uint32_t h1 = group[begin].second, h2 = group[begin + 1].second;
        for (const std::uint32_t x : {static_cast<std::uint32_t>(u), w}) {
          const std::uint32_t c1 = fv[h1] == x ? h1 : next_corner(h1);
          const std::uint32_t c2 = fv[h2] == x ? h2 : next_corner(h2);
          if (corner_sets.unite(c1, c2)) --fans[x];
        }
      }
      begin = end;
    }
  }
  report.edge_length = edge_length.stats();

  UnionFind vertex_sets(nv);
  for (std::size_t f = 0; f < nf; ++f) {
    if (mesh.face_degree(f) < 3) continue;
    const std::uint32_t* v = mesh.face_begin(f);
    for (std::uint32_t k = 1; k < mesh.face_degree(f); ++k) vertex_sets.unite(v[0], v[k]);
  }
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (!referenced[v]) continue;
    if (vertex_sets.find(v) == v) ++report.components;
    if (on_boundary[v] && boundary_sets.find(v) == v) ++report.boundary_loops;
    if (fans[v] >= 2) {
      ++report.non_manifold_vertices;
    } else if (!on_boundary[v] && !on_non_manifold_edge[v]) {
      ++report.valence_histogram[std::min<std::size_t>(valence[v], report.valence_histogram.size() - 1)];
      if (valence[v] != 4) ++report.singularities;
    }
  }
  report.euler_characteristic = static_cast<long long>(referenced_count) -
                                static_cast<long long>(edges) + static_cast<long long>(topo_faces);
}

// Corner angles and scaled Jacobians of the quads (peers.md definitions).
void compute_quad_shape(const IndexedMesh& mesh, QualityReport& report) {
  Accumulator angles, jacobians;
  std::size_t below_0_3 = 0, below_0 = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    if (mesh.face_degree(f) != 4) continue;
    const std::uint32_t* fv = mesh.face_begin(f);
    const Vec3 p[4] = {mesh.points[fv[0]], mesh.points[fv[1]], mesh.points[fv[2]],
                       mesh.points[fv[3]]};
    Vec3 n = (p[2] - p[0]).cross(p[3] - p[1]);
    const double n_norm = n.norm();
    n = n_norm > 0 ? Vec3(n / n_norm) : Vec3::Zero();
    for (int i = 0; i < 4; ++i) {
      const Vec3 e_next = p[(i + 1) % 4] - p[i];
      const Vec3 e_prev = p[(i + 3) % 4] - p[i];
      const Vec3 cross = e_next.cross(e_prev);
      double angle = std::atan2(cross.norm(), e_next.dot(e_prev)) * kRadToDeg;
      if (cross.dot(n) < 0) angle = 360.0 - angle;  // reflex corner
      angles.add(angle);
    }
    const double sj = quad_scaled_jacobian(p[0], p[1], p[2], p[3]);
    jacobians.add(sj);
    if (sj < 0.3) ++below_0_3;
    if (sj < 0) ++below_0;
    const int bin = static_cast<int>(std::floor((sj + 1.0) / 0.2));
    ++report.sj_histogram[std::clamp(bin, 0, static_cast<int>(report.sj_histogram.size()) - 1)];
  }
  report.corner_angle_deg = angles.stats();
  report.angle_rsd = angles.count() > 0 && report.corner_angle_deg.mean > 0
                         ? angles.stddev() / report.corner_angle_deg.mean
                         : 0.0;
  report.scaled_jacobian = jacobians.stats();
  if (jacobians.count() > 0) {
    const double q = static_cast<double>(jacobians.count());
    report.sj_below_0_3 = static_cast<double>(below_0_3) / q;
    report.sj_below_0 = static_cast<double>(below_0) / q;
  }
}

// Area-weighted point sampling of a soup's fan triangulation.
class SurfaceSampler {
 public:
  explicit SurfaceSampler(const IndexedMesh& mesh) : mesh_(mesh) {
    double total = 0;
    for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
      const std::uint32_t* fv = mesh.face_begin(f);
      for (std::uint32_t k = 1; k + 1 < mesh.face_degree(f); ++k) {
        const Vec3& a = mesh.points[fv[0]];
        total += 0.5 * (mesh.points[fv[k]] - a).cross(mesh.points[fv[k + 1]] - a).norm();
        cumulative_.push_back(total);
        triangles_.push_back({fv[0], fv[k], fv[k + 1]});
      }
    }
  }
  double area() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  // The fan triangles, in the order TriangleBVH(mesh) numbers them (its build list).
  const std::vector<std::array<std::uint32_t, 3>>& triangles() const { return triangles_; }
  const IndexedMesh& mesh() const { return mesh_; }

  // \pre area() > 0.
  Vec3 sample(std::mt19937_64& rng) const {
    const double r = uniform(rng) * area();
    std::size_t t = static_cast<std::size_t>(
        std::upper_bound(cumulative_.begin(), cumulative_.end(), r) - cumulative_.begin());
    t = std::min(t, cumulative_.size() - 1);
    const double s = std::sqrt(uniform(rng));
    const double r2 = uniform(rng);
    const auto& tri = triangles_[t];
    return (1 - s) * mesh_.points[tri[0]] + s * (1 - r2) * mesh_.points[tri[1]] +
           s * r2 * mesh_.points[tri[2]];
  }

 private:
  // In [0, 1), from the top 53 bits: the same on every standard library.
  static double uniform(std::mt19937_64& rng) {
    return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  }

  const IndexedMesh& mesh_;
  std::vector<double> cumulative_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
};

// Spreads the low 21 bits of x to every third bit.
std::uint64_t spread_bits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// The indices of the points in Morton order of their positions (ties by index).
std::vector<std::uint32_t> morton_order(const std::vector<Vec3>& points) {
  if (points.empty()) return {};
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  const double scale = extent > 0 ? 2097151.0 / extent : 0.0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 q = (points[i] - lo) * scale;
    const std::uint64_t key = spread_bits(static_cast<std::uint64_t>(q.x())) |
                              spread_bits(static_cast<std::uint64_t>(q.y())) << 1 |
                              spread_bits(static_cast<std::uint64_t>(q.z())) << 2;
    order[i] = {key, static_cast<std::uint32_t>(i)};
  }
  std::sort(order.begin(), order.end());
  std::vector<std::uint32_t> indices(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) indices[i] = order[i].second;
  return indices;
}

// Distance from every point to the tree, returned in input order. The queries run in Morton
// order, each seeded with its predecessor's triangle: the answers do not depend on the order.
std::vector<double> distances_to(const TriangleBVH& tree, const std::vector<Vec3>& points) {
  std::vector<double> distances(points.size(), 0.0);
  std::optional<std::uint32_t> hint;
  for (const std::uint32_t i : morton_order(points)) {
    const ClosestPoint cp = tree.closest_point(points[i], hint);
    hint = cp.triangle;
    distances[i] = std::sqrt(cp.squared_distance);
  }
  return distances;
}

// max(floor, the largest distance from a point to the tree), `tree` being TriangleBVH(to.mesh()).
// The points go in Morton order. A point whose distance to the previous answer's triangle is at
// most the running maximum cannot raise it (the tree's answer is the minimum over its triangles
// of that same closest_point_on_triangle distance), so its tree query is skipped: the result is
// bit for bit that of querying every point. Only points within the surface's bounding-box
// diagonal are skipped, so that no skipped query would be a "far" one (triangle_bvh.h).
double max_distance_to(const TriangleBVH& tree, const SurfaceSampler& to, const std::vector<Vec3>& points,
                       double floor) {
  const auto& tris = to.triangles();
  const auto& p = to.mesh().points;
  double result = floor;
  if (tris.empty()) return result;
  Vec3 lo = p[tris[0][0]], hi = lo;
  for (const auto& t : tris)
    for (const std::uint32_t v : t) {
      lo = lo.cwiseMin(p[v]);
      hi = hi.cwiseMax(p[v]);
    }
  const double near_squared = (hi - lo).squaredNorm();
  std::optional<std::uint32_t> hint;
  for (const std::uint32_t i : morton_order(points)) {
    if (hint) {
      const auto& t = tris[*hint];
      const double bound_squared = closest_point_on_triangle(points[i], p[t[0]], p[t[1]], p[t[2]]).squared_distance;
      if (bound_squared <= near_squared && std::sqrt(bound_squared) <= result) continue;
    }
    const ClosestPoint cp = tree.closest_point(points[i], hint);
    hint = cp.triangle;
    result = std::max(result, std::sqrt(cp.squared_distance));
  }
  return result;
}

struct OneSided {
  double max = 0;   // over samples and vertices
  double mean = 0;  // over the area-weighted samples
};

// From area-weighted samples of `from` and from its referenced vertices to `to`, whose tree is
// `tree` (TriangleBVH(to.mesh())).
OneSided one_sided_distance(const IndexedMesh& from, const SurfaceSampler& sampler, const TriangleBVH& tree,
                            const SurfaceSampler& to, std::size_t samples, std::mt19937_64& rng) {
  std::vector<Vec3> points(samples);
  for (Vec3& p : points) p = sampler.sample(rng);
  OneSided result;
  double sum = 0;
  for (const double d : distances_to(tree, points)) {
    sum += d;
    result.max = std::max(result.max, d);
  }
  result.mean = samples > 0 ? sum / static_cast<double>(samples) : 0.0;

  std::vector<char> referenced(from.num_vertices(), 0);
  for (const std::uint32_t v : from.face_vertices) referenced[v] = 1;
  points.clear();
  for (std::size_t v = 0; v < from.num_vertices(); ++v)
    if (referenced[v]) points.push_back(from.points[v]);
  result.max = max_distance_to(tree, to, points, result.max);  // vertices enter only the maximum
  return result;
}

void compute_distances(const IndexedMesh& mesh, const IndexedMesh& reference,
                       const QualityOptions& options, QualityReport& report) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const std::uint32_t v : reference.face_vertices) {
    lo = lo.cwiseMin(reference.points[v]);
    hi = hi.cwiseMax(reference.points[v]);
  }
  const double diagonal = reference.face_vertices.empty() ? 0.0 : (hi - lo).norm();
  const SurfaceSampler mesh_sampler(mesh), reference_sampler(reference);
  if (!(diagonal > 0) || !(mesh_sampler.area() > 0) || !(reference_sampler.area() > 0)) return;

  const TriangleBVH mesh_tree(mesh), reference_tree(reference);
  std::mt19937_64 rng(options.seed);
  const OneSided forward =
      one_sided_distance(mesh, mesh_sampler, reference_tree, reference_sampler, options.hausdorff_samples, rng);
  const OneSided backward =
      one_sided_distance(reference, reference_sampler, mesh_tree, mesh_sampler, options.hausdorff_samples, rng);
  report.hausdorff = std::max(forward.max, backward.max) / diagonal;
  report.mean_distance = 0.5 * (forward.mean + backward.mean) / diagonal;
}

}  // namespace

QualityReport compute_quality(const IndexedMesh& mesh, const IndexedMesh* reference,
                              const QualityOptions& options) {
  validate(mesh, "mesh");
  if (reference) {
    validate(*reference, "reference mesh");
    if (options.hausdorff_samples < 1000)
      throw Error(ErrorKind::kInvalidInput,
                  "hausdorff_samples must be at least 1000 (got " +
                      std::to_string(options.hausdorff_samples) + ")");
  }
  QualityReport report;
  compute_topology(mesh, report);
  compute_quad_shape(mesh, report);
  if (reference) compute_distances(mesh, *reference, options, report);
  return report;
}

}  // namespace dcquad
