#pragma once
// VolumeFrameField: a 3D frame field with cubic (octahedral) symmetry over a closed volume, the
// direction field of the hex-dominant mesher's frontal point insertion (issue 11; Remacle et al.,
// "A frontal approach to hex-dominant mesh generation", 2014: "the surface cross field and its
// normal, propagated inward and smoothed").
//
// Method. A frame is a rotation F (columns: three orthonormal directions) taken up to the 24
// rotations of the cube group (signed permutations of its columns with det +1).
//   1. Boundary frames, per surface face f: [d_f, n_f x d_f, n_f], n_f the face normal and d_f the
//      surface cross field (core/fields/cross_field.h: aligned with feature edges, whose dihedral
//      angle is above options.cross.feature_angle_deg, and with the principal curvature directions
//      where they are reliable, smooth elsewhere): on a cylinder wall it follows the axis and the
//      circumference. A face facing a column of options.snap_frame (within snap_angle_deg) gets
//      that frame instead (a flat CAD face aligned with the mesher's lattice).
//   2. A background grid of step `spacing` over the bounding box. A node is active when it is
//      inside the surface or within sqrt(3) spacing of it (so the 8 corners of any cell that holds
//      an inside point are active); an active node within boundary_layer x spacing of the surface
//      is fixed to the frame of the face of its closest surface point; every other active node
//      starts from that frame too (nearest-boundary initialisation).
//   3. Smoothing: `smoothing_iterations` damped Jacobi sweeps (omega = 2/3); a free node's new
//      frame is the sum of its active 6-neighbours' frames, each first matched to the node's frame
//      under the cube group (match_frame), plus its own frame x half their count, projected back
//      onto the rotations (polar decomposition, SVD). Jacobi with a double buffer: the result does
//      not depend on the order of the nodes. This lowers the field's Dirichlet energy (the RMS
//      angle between neighbour frames, Stats::roughness).
// Query (frame_at): trilinear over the 8 corners of the grid cell, each corner matched to the
// corner of largest weight, projected onto the rotations. Deterministic (serial, fixed order).
// Cost: one closest-point and one inside query per node, then iterations x 6 x nodes matches.
// \throw Error(kInvalidInput) if spacing <= 0 or not finite, or the surface is empty;
// Error(kResourceExhausted) if the grid would exceed max_nodes; what compute_cross_field throws.
// Thread-safety: immutable after construction; concurrent queries are safe.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/fields/cross_field.h"
#include "core/geometry/triangle_bvh.h"
#include "core/hex/closed_surface.h"
#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct VolumeFrameFieldOptions {
  int smoothing_iterations = 30;  // Jacobi sweeps of step 3 (0: nearest-boundary frames only)
  double boundary_layer = 1.0;    // nodes nearer than this x spacing to the surface are fixed, >= 0
  CrossFieldOptions cross;        // the surface cross field of step 1
  // Step 1 on flat faces that face a given frame: a face whose normal is within snap_angle_deg of
  // a column of snap_frame gets snap_frame itself (the hex mesher passes its global frame, so a
  // CAD face aligned with the lattice keeps the lattice's directions; the surface cross field
  // turns on flat faces, towards the curved feature edges of holes); unset: the cross field.
  std::optional<Eigen::Matrix3d> snap_frame;
  double snap_angle_deg = 1.0;
  std::size_t max_nodes = 30'000'000;  // limit on grid nodes (Error(kResourceExhausted) above)
};

// `q` with its columns permuted and signed (a rotation of the cube group applied on the right) so
// that it is closest to `reference`: the largest |reference_i . q_j| is paired first, then the
// largest of the remaining 2 x 2, the last column completing a right-handed frame.
// \pre both are rotations.
Eigen::Matrix3d match_frame(const Eigen::Matrix3d& reference, const Eigen::Matrix3d& q);
// The rotation angle (radians, in [0, pi]) between `a` and match_frame(a, b): 0 when b is a up to
// the cube group.
double frame_distance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);
// The rotation nearest to `m` in the Frobenius norm (polar decomposition by SVD); nullopt when m
// is (nearly) singular: its smallest singular value below 1e-9 x the largest.
std::optional<Eigen::Matrix3d> nearest_rotation(const Eigen::Matrix3d& m);

class VolumeFrameField {
 public:
  // \pre `surface` is the validated, closed, outward-oriented triangle surface of `domain` and the
  //      build list of `bvh` (as in insert_points_frontal).
  //      `spacing` is the grid step, surface units (> 0; the mesher uses h).
  VolumeFrameField(const IndexedMesh& surface, const ClosedSurface& domain, const TriangleBVH& bvh, double spacing,
                   const VolumeFrameFieldOptions& options = {});

  // The frame at p (trilinear, see above); nullopt when no corner of p's cell is active (p is
  // then outside the surface, farther than sqrt(3) spacing from it). Where the matched corners
  // cancel (a singular sum, at a singularity of the field) the largest-weight corner's frame.
  std::optional<Eigen::Matrix3d> frame_at(const Vec3& p) const;
  // The boundary frame of step 1 of a surface face.
  const Eigen::Matrix3d& face_frame(std::uint32_t face) const { return face_frames_[face]; }

  // Grid nodes, for inspection: index = (k * ny + j) * nx + i.
  std::size_t num_nodes() const { return frames_.size(); }
  Vec3 node_position(std::size_t node) const;
  bool node_active(std::size_t node) const { return state_[node] != kInactive; }
  bool node_fixed(std::size_t node) const { return state_[node] == kFixed; }
  bool node_inside(std::size_t node) const { return inside_[node] != 0; }
  const Eigen::Matrix3d& node_frame(std::size_t node) const { return frames_[node]; }
  // Distance of an active node to the surface (0 for inactive nodes).
  double node_distance(std::size_t node) const { return distance_[node]; }

  struct Stats {
    std::size_t active = 0, fixed = 0, inside = 0;  // node counts
    int iterations = 0;                // Jacobi sweeps done
    double last_change = 0;            // largest frame_distance of a node in the last sweep (rad)
    double initial_roughness = 0;      // RMS frame_distance over active grid edges, before smoothing
    double roughness = 0;              // the same after smoothing
    std::size_t degenerate = 0;        // node updates skipped: singular sum of matched frames
    std::size_t snapped_faces = 0;     // faces given options.snap_frame
    double cross_field_ms = 0, nodes_ms = 0, smoothing_ms = 0;
  };
  const Stats& stats() const { return stats_; }

 private:
  enum State : std::uint8_t { kInactive, kFree, kFixed };
  std::size_t index(long i, long j, long k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n_[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n_[0]) +
           static_cast<std::size_t>(i);
  }
  double roughness() const;

  std::vector<Eigen::Matrix3d> face_frames_;
  Vec3 origin_ = Vec3::Zero();
  double spacing_ = 1;
  long n_[3] = {0, 0, 0};
  std::vector<Eigen::Matrix3d> frames_;
  std::vector<State> state_;
  std::vector<std::uint8_t> inside_;
  std::vector<double> distance_;
  Stats stats_;
};

}  // namespace dcquad
