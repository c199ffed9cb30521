#pragma once
// Frontal L-infinity point insertion in a closed volume (Remacle et al., "A frontal approach to
// hex-dominant mesh generation", 2014, sec. 3; slides "A frontal approach to quad- and
// hex-meshing"), with one global frame and a uniform size h.
//
// The frame (compute_volume_frame): kAxisAligned is the identity; kPrincipalNormals takes the
// eigenvectors of the area-weighted normal tensor sum(A_f n_f n_f^T) of the surface (a box-like CAD
// part gives its face directions), falling back to world axes for eigenvalues closer than 10% of
// the largest (a cube, a sphere: no preferred direction). A global frame is the simplest
// defensible field: it is exact for parts whose faces are aligned with three directions and it
// cannot have singularities; curved parts get a frame that does not follow their boundary.
//
// insert_points_frontal: the surface vertices are kept as points. With kSurfaceVertices they seed
// a FIFO queue (in index order); with kLattice the lattice points (k, j, i order) are proposed
// instead and the queue stays empty. Each popped point p proposes p +- h*axis_i (i = 0, 1, 2, in that order); a proposal is
// kept when (1) no kept point q has |frame^T (p' - q)|_inf < box_factor * h (uniform grid hash),
// (2) it is inside the surface (ClosedSurface), (3) its distance to the surface is at least
// surface_factor * h (TriangleBVH). Kept points are pushed on the queue. Boundary pass (kLattice,
// project_to_surface): every lattice node nearer to the surface than surface_factor * h (inside
// or outside) is moved to its closest surface point, which is kept unless it is within
// edge_margin * h of an edge of its surface triangle (edges inside a planar region excepted:
// tetrahedralize.h, planar_regions) or rule (1) holds against the surface
// vertices and the boundary points kept before it: the lattice then ends on the surface (a thin
// wall gets layers of hexahedra, a face aligned with the frame gets the lattice's quads). The
// result is deterministic: sequential passes in a fixed order.
// \throw Error(kInvalidInput) if size <= 0 or not finite; Error(kResourceExhausted) if more than
// max_points points would be kept.
// Thread-safety: re-entrant (reads its inputs only).

#include <cstddef>

#include <Eigen/Core>

#include "core/geometry/triangle_bvh.h"
#include "core/hex/closed_surface.h"
#include "core/mesh/indexed_mesh.h"

namespace dcquad {

enum class VolumeFrameKind {
  kAxisAligned,       // the world axes
  kPrincipalNormals,  // eigenvectors of the surface's normal tensor (see above)
};

// Orthonormal, right-handed frame: the columns are the three directions.
Eigen::Matrix3d compute_volume_frame(const IndexedMesh& surface, VolumeFrameKind kind);

enum class PointSeeding {
  kLattice,          // one front for the whole volume: the frame's lattice (what a frontal pass
                     // from one seed per connected piece produces with a global frame), anchored
                     // at the bounding box corner or fitted to the planar faces (fit_planes),
                     // filtered by rules (1)-(3)
  kSurfaceVertices,  // the paper's front: every surface vertex seeds the queue
};

// The lattice fitted to the part's planar faces: along each frame axis, the faces whose normal is
// within 1 degree of the axis form planes (offset along the axis, area); the lattice's origin on
// that axis is the largest plane and its step the one in [h / max_step_ratio, h * max_step_ratio]
// (h itself, or a plane distance divided by a layer count) that puts the largest area of planes
// on lattice planes (within 1e-3 h); ties: the step nearest to h. A thin wall of thickness t
// then gets round(t / step) whole layers, and the boundary pass finds its lattice nodes exactly on
// its faces. Deterministic; O(faces + planes x candidates) per axis.
struct LatticeFit {
  Vec3 step = Vec3::Ones();     // per frame axis
  Vec3 origin = Vec3::Zero();   // a lattice plane offset per frame axis (frame coordinates)
  double axis_area = 0;         // area of the faces facing a frame axis (summed over the axes)
  double fitted_area = 0;       // of which on lattice planes
};
// \throw Error(kInvalidInput) if h <= 0 or not finite, or max_step_ratio < 1.
LatticeFit fit_lattice_to_planes(const IndexedMesh& surface, const Eigen::Matrix3d& frame, double h,
                                 double max_step_ratio = 1.6);

struct PointInsertionOptions {
  PointSeeding seeding = PointSeeding::kLattice;  // see above
  double size = 1;                 // h: target edge length, in the surface's units (> 0)
  double box_factor = 0.7;         // k: L-inf exclusion half-width, in units of h, (0, 1)
  double surface_factor = 0.5;     // minimum distance of an interior point to the surface, units of h
  std::size_t max_points = 5'000'000;  // limit on kept points (surface vertices included)
  bool project_to_surface = true;  // kLattice: the boundary pass (see above) on
  double edge_margin = 0.25;       // boundary pass: minimum distance to a surface edge, units of h
  bool fit_planes = true;          // kLattice: steps and origin from fit_lattice_to_planes; else h from the bbox corner
  double max_step_ratio = 1.6;     // fit_planes: each axis's step within [h / ratio, h * ratio]
};

struct PointInsertionResult {
  // Surface vertices first (same indices), then interior points up to interior_end, then the
  // points of the boundary pass, each on surface face projected_face[i - interior_end].
  std::vector<Vec3> points;
  std::size_t interior_end = 0;
  std::vector<std::uint32_t> projected_face;
  std::size_t rejected_near_edge = 0;  // boundary pass: closest point within edge_margin of an edge
  std::size_t surface_points = 0;  // how many of `points` are surface vertices
  std::size_t proposed = 0;        // proposals made
  std::size_t rejected_box = 0;    // by rule (1)
  std::size_t rejected_outside = 0;  // by rule (2)
  std::size_t rejected_near_surface = 0;  // by rule (3)
  Vec3 lattice_step = Vec3::Zero();       // kLattice: the step per frame axis
  double axis_plane_area = 0, fitted_plane_area = 0;  // fit_planes: see LatticeFit
};

PointInsertionResult insert_points_frontal(const IndexedMesh& surface, const ClosedSurface& domain,
                                           const TriangleBVH& bvh, const Eigen::Matrix3d& frame,
                                           const PointInsertionOptions& options);

}  // namespace dcquad
