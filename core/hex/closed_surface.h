#pragma once
// ClosedSurface: point-in-volume queries against a closed, consistently oriented triangle surface
// (the boundary of the hex-dominant mesher's domain, core/hex/hex_mesh.h), by the parity of the
// crossings of a ray from the query point in +z. The triangles are binned on a uniform xy grid;
// a query tests the triangles of one cell. Rays through vertices and edges are resolved by a
// fixed symbolic perturbation of the query point in the xy plane (each edge is evaluated in one
// canonical vertex order), so that the two triangles of an edge never both count and never both
// miss: the answer is consistent for any query. A point on the surface may get either answer.
// Cost: O(n) build; a query is O(triangles in its grid column).
// Thread-safety: immutable after construction; concurrent queries are safe.

#include <cstdint>
#include <vector>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

class ClosedSurface {
 public:
  // \pre `surface` is all triangles, closed and oriented (repair_mesh output checked by the
  //      caller); \throw Error(kInvalidInput) if a face is not a triangle or the mesh is empty.
  explicit ClosedSurface(const IndexedMesh& surface);

  // True if `q` is inside the closed surface (odd number of crossings above it).
  bool inside(const Vec3& q) const;
  // Enclosed volume by the divergence theorem (positive for an outward-oriented surface).
  double enclosed_volume() const { return volume_; }
  const Vec3& lo() const { return lo_; }  // bounding box
  const Vec3& hi() const { return hi_; }

 private:
  int edge_sign(std::uint32_t i, std::uint32_t j, double qx, double qy) const;

  std::vector<Vec3> points_;
  std::vector<std::uint32_t> tris_;          // 3 per triangle
  std::vector<std::uint32_t> cell_offsets_;  // grid cell -> range in cell_tris_
  std::vector<std::uint32_t> cell_tris_;
  Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();
  int nx_ = 1, ny_ = 1;
  double cx_ = 1, cy_ = 1;  // cell size
  double volume_ = 0;
};

}  // namespace dcquad
