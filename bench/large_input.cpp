#include "bench/large_input.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "core/mesh/edge_key.h"

namespace dcquad {
namespace {

void check_triangles(const IndexedMesh& mesh) {
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    if (mesh.face_degree(f) != 3)
      throw Error(ErrorKind::kInvalidInput, "refine_uniformly: face " + std::to_string(f) + " is not a triangle");
    for (std::uint32_t k = 0; k < 3; ++k)
      if (mesh.face_begin(f)[k] >= mesh.num_vertices())
        throw Error(ErrorKind::kInvalidInput, "refine_uniformly: face " + std::to_string(f) + " has an index out of range");
  }
}

std::size_t count_edges(const IndexedMesh& mesh) {
  std::vector<std::uint64_t> keys;
  keys.reserve(3 * mesh.num_faces());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::uint32_t* v = mesh.face_begin(f);
    for (int k = 0; k < 3; ++k) keys.push_back(edge_key(v[k], v[(k + 1) % 3]));
  }
  std::sort(keys.begin(), keys.end());
  return static_cast<std::size_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

// One round of 1:4 midpoint subdivision.
IndexedMesh subdivide_midpoint(const IndexedMesh& m) {
  IndexedMesh out;
  out.points = m.points;
  std::unordered_map<std::uint64_t, std::uint32_t> mid;
  mid.reserve(m.num_faces() * 2);
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto [it, inserted] = mid.emplace(edge_key(a, b), static_cast<std::uint32_t>(out.points.size()));
    if (inserted) out.points.push_back(0.5 * (m.points[a] + m.points[b]));
    return it->second;
  };
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const std::uint32_t* v = m.face_begin(f);
    const std::uint32_t ab = midpoint(v[0], v[1]), bc = midpoint(v[1], v[2]), ca = midpoint(v[2], v[0]);
    out.add_face({v[0], ab, ca});
    out.add_face({v[1], bc, ab});
    out.add_face({v[2], ca, bc});
    out.add_face({ab, bc, ca});
  }
  return out;
}

// The k x k barycentric grid of every triangle in one pass.
IndexedMesh subdivide_grid(const IndexedMesh& m, int k) {
  IndexedMesh out;
  out.points = m.points;
  // Each edge's k-1 inner points, from its lower vertex id to its higher one.
  std::unordered_map<std::uint64_t, std::uint32_t> first_inner;
  first_inner.reserve(m.num_faces() * 2);
  auto edge_point = [&](std::uint32_t a, std::uint32_t b, int i) {  // i-th of k-1 from a towards b
    const auto [it, inserted] = first_inner.emplace(edge_key(a, b), static_cast<std::uint32_t>(out.points.size()));
    if (inserted) {
      const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
      for (int j = 1; j < k; ++j)
        out.points.push_back(m.points[lo] + (static_cast<double>(j) / k) * (m.points[hi] - m.points[lo]));
    }
    const int from_lo = a < b ? i : k - i;
    return it->second + static_cast<std::uint32_t>(from_lo - 1);
  };
  std::vector<std::uint32_t> grid;  // (i, j) with i + j <= k: point a + i/k (b - a) + j/k (c - a)
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const std::uint32_t* v = m.face_begin(f);
    const std::uint32_t a = v[0], b = v[1], c = v[2];
    const auto at = [k](int i, int j) { return static_cast<std::size_t>(j * (k + 1) - j * (j - 1) / 2 + i); };
    grid.assign(static_cast<std::size_t>((k + 1) * (k + 2) / 2), 0);
    for (int j = 0; j <= k; ++j)
      for (int i = 0; i + j <= k; ++i) {
        std::uint32_t id;
        if (i == 0 && j == 0) id = a;
        else if (i == k) id = b;
        else if (j == k) id = c;
        else if (j == 0) id = edge_point(a, b, i);
        else if (i == 0) id = edge_point(a, c, j);
        else if (i + j == k) id = edge_point(b, c, j);
        else {
          id = static_cast<std::uint32_t>(out.points.size());
          out.points.push_back(m.points[a] + (static_cast<double>(i) / k) * (m.points[b] - m.points[a]) +
                               (static_cast<double>(j) / k) * (m.points[c] - m.points[a]));
        }
        grid[at(i, j)] = id;
      }
    for (int j = 0; j < k; ++j)
      for (int i = 0; i + j < k; ++i) {
        out.add_face({grid[at(i, j)], grid[at(i + 1, j)], grid[at(i, j + 1)]});
        if (i + j + 1 < k) out.add_face({grid[at(i + 1, j)], grid[at(i + 1, j + 1)], grid[at(i, j + 1)]});
      }
  }
  return out;
}

}  // namespace

std::size_t refined_vertex_count(const IndexedMesh& mesh, int splits) {
  if (splits < 1) throw Error(ErrorKind::kInvalidInput, "refine_uniformly: splits must be at least 1");
  check_triangles(mesh);
  const auto k = static_cast<std::size_t>(splits);
  const std::size_t n = mesh.num_vertices() + (k - 1) * count_edges(mesh) + (k - 1) * (k - 2) / 2 * mesh.num_faces();
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw Error(ErrorKind::kInvalidInput, "refine_uniformly: " + std::to_string(n) + " vertices do not fit 32-bit ids");
  return n;
}

IndexedMesh refine_uniformly(const IndexedMesh& mesh, const RefineOptions& options) {
  refined_vertex_count(mesh, options.splits);  // the checks
  int k = options.splits;
  if ((k & (k - 1)) != 0) return subdivide_grid(mesh, k);
  IndexedMesh out = mesh;
  for (; k > 1; k /= 2) out = subdivide_midpoint(out);
  return out;
}

}  // namespace dcquad
