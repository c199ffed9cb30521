#pragma once
// Tetrahedralisations for the hex-dominant mesher (core/hex/hex_mesh.h), with CGAL 5.5's
// Delaunay_triangulation_3 (exact predicates, inexact constructions). Degenerate (co-spherical)
// inputs such as a regular grid are resolved by CGAL's symbolic perturbation, so the
// triangulation does not depend on the insertion order: the results are deterministic.
// Output tetrahedra: #T x 4 point indices, positively oriented (det(v1-v0, v2-v0, v3-v0) > 0 in
// exact arithmetic), smallest index first, sorted.
// Thread-safety: re-entrant. (Compiled in its own object library: only this TU sees CGAL.)

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

// Delaunay tetrahedra of `points` whose centroid satisfies `keep` (the boundary is not enforced).
// \throw Error(kInvalidInput) if fewer than 4 points or a coordinate is not finite.
std::vector<std::array<std::uint32_t, 4>> delaunay_tetrahedra(const std::vector<Vec3>& points,
                                                              const std::function<bool(const Vec3&)>& keep);

// Splits, longest first, every edge of the closed triangle surface (points, triangles) longer than
// max_length at its midpoint (its two triangles become four: the surface is unchanged), until no
// edge is longer. The midpoints are appended to `points`. Returns how many were added.
// \throw Error(kInvalidInput) if the surface is not closed and manifold or max_length <= 0.
std::size_t split_long_edges(std::vector<Vec3>& points, std::vector<std::array<std::uint32_t, 3>>& triangles,
                             double max_length);

// Boundary-conforming tetrahedralisation of a closed surface and interior points (conforming
// Delaunay by edge splitting, e.g. Si & Gaertner, "Meshing piecewise linear complexes by
// constrained Delaunay tetrahedralizations", 2005, sec. 3, without the constrained part).
//   0. the boundary points are inserted into their triangles (each such triangle is replaced by
//      the 2D Delaunay triangulation of its corners and its points, in its plane); then edges
//      longer than max_boundary_edge are split (split_long_edges);
//   1. Delaunay of all points;
//   2. boundary recovery: a missing boundary triangle is flipped with a coplanar neighbour when the
//      other diagonal's triangles are faces (volume unchanged); otherwise its longest
//      edge split at the midpoint (the two triangles of the edge become four; the midpoint lies on
//      the surface, so the enclosed volume is unchanged), the midpoints are inserted, and this
//      repeats until every boundary triangle is a face or max_rounds is reached;
//      with max_removal_radius, free points encroaching a small missing triangle are removed
//      from the triangulation instead (fewer Steiner points; the boundary is unchanged);
//   3. classification: the cells are flood-filled from the infinite cells; crossing a boundary
//      triangle flips outside/inside. When every triangle was recovered, the kept tetrahedra fill
//      exactly the enclosed volume and have the boundary triangles as faces; otherwise (reported
//      as missing_triangles) each tetrahedron is classified by its centroid with `inside`.
// A point to insert into the boundary: it lies on boundary triangle `triangle` (in its plane,
// strictly inside it).
struct BoundaryPoint {
  std::uint32_t point = 0;
  std::uint32_t triangle = 0;
};

// The planar regions of a closed triangle surface: triangles joined across edges whose two
// triangles are coplanar with the region's first triangle (each vertex within 1e-6 x that
// triangle's longest edge of its plane, the normals agreeing); ids in order of first triangle.
// With boundary_edge_spacing each region is retriangulated as a whole: the edges inside a region
// are not sampled. \pre every edge has at most two triangles. \throw Error(kInvalidInput) on an
// index out of range.
std::vector<std::uint32_t> planar_regions(const std::vector<Vec3>& points,
                                          const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                          std::size_t* count = nullptr);

// Pairs of triangles of a closed, manifold triangle surface that meet other than in a shared
// vertex or edge (CGAL's Polygon_mesh_processing::self_intersections, exact predicates): a surface
// that folds through itself, which tetrahedralize_bounded cannot keep (its recovery then fails or
// its flood fill is meaningless). `first`: the centroid of the first pair's first triangle.
// \pre every edge has exactly two triangles. \throw Error(kInvalidInput) on an index out of range or
// a surface CGAL's Surface_mesh refuses (non-manifold).
struct SelfIntersections {
  std::size_t pairs = 0;
  Vec3 first = Vec3::Zero();
};
SelfIntersections find_self_intersections(const std::vector<Vec3>& points,
                                          const std::vector<std::array<std::uint32_t, 3>>& triangles);

struct BoundedTetrahedralizationOptions {
  std::optional<double> max_boundary_edge;  // after step 0, longer boundary edges are split (split_long_edges)
  // Step 0 with the surface sampled: every input edge between two planar regions (planar_regions)
  // is cut into max(1, round(l / spacing)) equal parts first, and each region with edge samples,
  // boundary points or more than one triangle becomes the constrained Delaunay triangulation of its
  // sampled border and its points (boundary triangles at the point spacing, no samples on the
  // diagonals of flat faces, fewer recovery splits). Unset: only the boundary points are inserted.
  std::optional<double> boundary_edge_spacing;
  std::size_t max_rounds = 64;             // recovery rounds before giving up
  double min_edge_length = 0;              // edges shorter than this are not split (near-degenerate cascades)
  std::size_t max_steiner_points = 2'000'000;  // midpoints inserted at most, over all rounds
  // Recovery by removal: a missing triangle whose circumradius is at most this has the free points
  // (those in no boundary triangle) strictly inside its diametral sphere (centre in its plane)
  // removed instead of an edge split; the sphere is then empty, so the triangle becomes a face
  // unless boundary points encroach it (then it is split as above). Unset: splits only.
  std::optional<double> max_removal_radius;
};

struct BoundedTetrahedralization {
  std::vector<Vec3> points;  // the input points (same indices), then the midpoints inserted
  std::vector<std::array<std::uint32_t, 3>> boundary;  // the refined boundary, outward
  std::vector<std::array<std::uint32_t, 4>> tets;      // the inside tetrahedra
  std::size_t split_edges = 0;       // points added by boundary_edge_spacing and max_boundary_edge
  std::size_t flips = 0;             // coplanar boundary edges flipped to match the triangulation
  std::size_t steiner_points = 0;    // midpoints inserted
  std::size_t removed_points = 0;    // free points removed by the recovery (max_removal_radius)
  std::vector<char> removed;         // per point of `points`: 1 if removed (in no tetrahedron)
  std::size_t rounds = 0;            // recovery rounds run
  std::size_t missing_triangles = 0;  // boundary triangles still not faces at the end (0 = conforming)
  std::size_t inconsistent_faces = 0;  // flood-fill conflicts (0 when conforming)
};

// \pre `points[0..)` are finite and distinct; `boundary` indexes them and is a closed, manifold,
//      outward-oriented triangle surface; every point not in it nor in `boundary_points` is
//      strictly inside it.
// \throw Error(kInvalidInput) if fewer than 4 points, a coordinate is not finite or an index is out
// of range; Error(kInternal) if two points coincide.
BoundedTetrahedralization tetrahedralize_bounded(std::vector<Vec3> points,
                                                 std::vector<std::array<std::uint32_t, 3>> boundary,
                                                 const std::vector<BoundaryPoint>& boundary_points,
                                                 const std::function<bool(const Vec3&)>& inside,
                                                 const BoundedTetrahedralizationOptions& options = {});

}  // namespace dcquad
