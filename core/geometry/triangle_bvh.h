#pragma once
// TriangleBVH: a static bounding-volume hierarchy over triangles for exact closest-point queries
// (projection onto the input surface, Hausdorff distances). Build is O(n log n); a query is
// O(log n) on typical meshes (queries near the surface; a query deep inside a closed concave
// region, e.g. near the centre of a sphere, may visit most of the tree). The tree is immutable
// after construction: concurrent queries from many threads are safe. Results are exact and
// deterministic (ties broken by the lower triangle index) and do not depend on query order or
// hints. Exception: a query farther than 1e6 x the tree's bounding-box diagonal from the box
// (e.g. a stray vertex at 1e21) gets a triangle whose squared distance is within a relative
// 1e-9 of the minimum, found without visiting the whole tree; still deterministic.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct ClosestPoint {
  Vec3 point;                 // the closest point on the surface
  double squared_distance;    // |query - point|^2
  std::uint32_t triangle;     // index of the triangle it lies on (into the build list)
  Vec3 barycentric;           // of `point` in that triangle
};

class TriangleBVH {
 public:
  TriangleBVH() = default;
  // Builds over triangles (a,b,c) given as index triples into `points`. Copies what it needs.
  // \pre every index < points.size(); triangles.size() % 3 == 0
  //      (\throw Error(kInvalidInput) otherwise: the check stays on in Release).
  TriangleBVH(const std::vector<Vec3>& points, const std::vector<std::uint32_t>& triangles);
  // Builds over the faces of a soup; polygons are fan-triangulated from their first vertex.
  // triangle_to_face() then maps a triangle index back to its face. Faces of degree < 3 add no
  // triangle. \throw Error(kInvalidInput) if a face index is out of range.
  explicit TriangleBVH(const IndexedMesh& mesh);

  bool empty() const { return triangle_count_ == 0; }
  std::size_t triangle_count() const { return triangle_count_; }
  // \pre !empty() (\throw Error(kInvalidInput) otherwise).
  ClosestPoint closest_point(const Vec3& query) const;
  // The same query, seeded with the distance to `hint_triangle` (a build-list index, e.g. the
  // previous query's result) as the initial bound: faster for spatially coherent queries, and the
  // result is identical to closest_point(query). An out-of-range hint is ignored, and so is any
  // hint for a far query (see above).
  ClosestPoint closest_point(const Vec3& query, std::optional<std::uint32_t> hint_triangle) const;
  // Face of the soup a triangle came from (identity when built from a triangle list).
  std::uint32_t triangle_to_face(std::uint32_t triangle) const;

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    std::uint32_t first;  // first triangle (leaf) or left child index (inner)
    std::uint32_t count;  // number of triangles in a leaf; 0 for an inner node
    std::uint32_t right;  // right child (inner nodes)
  };
  // Builds the tree over triangles (index triples into `points`, already validated) and stores
  // their corners in tree order.
  void build(const std::vector<Vec3>& points, const std::vector<std::uint32_t>& triangles);

  std::vector<Vec3> a_, b_, c_;              // triangle corners, in tree order
  std::vector<std::uint32_t> original_index_; // tree order -> build-list triangle index
  std::vector<std::uint32_t> slot_of_original_; // build-list triangle index -> tree order
  std::vector<std::uint32_t> tri_to_face_;    // build-list triangle -> soup face (may be empty)
  std::vector<Node> nodes_;
  std::size_t triangle_count_ = 0;
};

// Closest point on triangle (a,b,c) to p, with barycentric coordinates (Ericson, RTCD 5.1.5);
// `triangle` is set to 0. A (numerically) collinear or collapsed triangle is treated as its
// three edges.
ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace dcquad
