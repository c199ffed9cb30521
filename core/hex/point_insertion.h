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
//
// Along the field (frame_kind = kField): a VolumeFrameField (grid step field_spacing_factor x h;
// with field_snap_to_frame, the faces facing an axis of `frame` take `frame` as their boundary
// frame) replaces the global frame. A popped point p proposes p +- h * F(p)_i with F(p) the field AT p
// (not a frame inherited from p's proposer; with field_midpoint, the direction F_i at p + h/2 F(p)_i,
// matched to F(p): second order along curved field lines), and rule (1) reads |F(c)^T (c - q)|_inf < box_factor
// * h in the frame of the candidate c (a Euclidean hash of cell sqrt(3) x the half-width). With
// kSurfaceVertices the queue holds the surface vertices (the paper's front). With kLattice, the
// hybrid: the lattice nodes of the global frame (as above) are proposed where the field agrees with
// the global frame (frame_distance <= field_agreement_deg) or farther than field_layer_factor * h
// from the surface, and kept by rules (1)-(3); then the surface vertices seed the front along the
// field, which fills the rest (the layer along the walls that the frame does not follow). Boundary pass (project_to_surface): the proposals rejected by rule (3) (or outside,
// nearer than surface_factor * h; the hybrid's disagreeing lattice nodes excepted), in the order
// they were made, are moved to their closest surface point, kept under the same edge and box
// rules as the lattice's (box in the field's frame there).
// Measured (fandisk, rocker-arm, t13_data, flange, a cylinder, a torus, a thin pipe at one h each):
// the global lattice gives the most hexahedra everywhere but on the thin pipe (57 %; the front
// along the field 60 %, the hybrid 59 %); the hybrid is 1.4-6.5 points below it, the front along
// the field 17-60 points below it and below the global frame's front (fandisk 48.6 % against 61.6 %):
// the front's collisions, where the field turns, leave points that are no lattice. So kField is
// not the default.
// \throw Error(kInvalidInput) if size <= 0 or not finite; Error(kResourceExhausted) if more than
// max_points points would be kept; what VolumeFrameField throws.
// Thread-safety: re-entrant (reads its inputs only).

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/triangle_bvh.h"
#include "core/hex/closed_surface.h"
#include "core/hex/volume_frame.h"
#include "core/mesh/indexed_mesh.h"

namespace dcquad {

enum class VolumeFrameKind {
  kAxisAligned,       // the world axes
  kPrincipalNormals,  // eigenvectors of the surface's normal tensor (see above)
  kField,             // the volume frame field (core/hex/volume_frame.h; see "Along the field")
};

// Orthonormal, right-handed frame: the columns are the three directions. kField gives the
// kPrincipalNormals frame (the global frame of the lattice part of the hybrid, see below).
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
  VolumeFrameKind frame_kind = VolumeFrameKind::kPrincipalNormals;  // kField: along the field (above)
  double field_spacing_factor = 1.0;  // kField: the field's grid step, units of h (> 0)
  double field_agreement_deg = 10;    // kField + kLattice: lattice nodes where the field is this close to the frame,
  double field_layer_factor = 1;      // or farther than this x h from the surface (units of h)
  bool field_midpoint = false;        // kField: steps along the field at their midpoint (a chord of a curved line)
  VolumeFrameFieldOptions field;      // kField: smoothing, boundary layer, surface cross field
  bool field_snap_to_frame = true;    // kField: faces facing a column of `frame` get it as boundary frame (field.snap_frame)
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
  // kField: interior points kept as lattice nodes (hybrid) and by the front along the field;
  // lattice nodes left to the front (the field disagrees); proposals with no field (outside
  // the field's active nodes: rejected as outside); the field's figures.
  std::size_t lattice_points = 0, front_points = 0, disagreeing_nodes = 0, no_field = 0;
  std::optional<VolumeFrameField::Stats> field_stats;
};

PointInsertionResult insert_points_frontal(const IndexedMesh& surface, const ClosedSurface& domain,
                                           const TriangleBVH& bvh, const Eigen::Matrix3d& frame,
                                           const PointInsertionOptions& options);

}  // namespace dcquad
