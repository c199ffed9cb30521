#pragma once
// hex_dominant_mesh: indirect hex-dominant volume meshing of a closed surface (issue 11; Remacle
// et al., "A frontal approach to hex-dominant mesh generation", 2014). Stages, each timed:
//   1. validate: repair_mesh (core/mesh/repair.h); refused unless the repaired surface is closed
//      (no boundary edge), manifold and oriented outward, with positive enclosed volume;
//   2. frame: one global frame (core/hex/point_insertion.h, compute_volume_frame); with frame =
//      kField the volume frame field too (core/hex/volume_frame.h; built in the points stage);
//   3. points: L-infinity insertion at the uniform size h (insert_points_frontal, `seeding`), and
//      with project_to_surface (default) the lattice nodes near the surface moved onto it;
//   4. tetrahedralize: boundary-conforming Delaunay (core/hex/tetrahedralize.h,
//      tetrahedralize_bounded): the input edges sampled at edge_sampling_factor * h and each
//      triangle retriangulated with its samples and moved points (constrained 2D Delaunay),
//      boundary edges longer than boundary_edge_factor * h split, missing boundary triangles
//      recovered by coplanar flips, by removing the interior points that encroach them
//      (removal_radius_factor) and by edge midpoints, and the inside tetrahedra found by a flood
//      fill across the boundary; so the tetrahedra fill exactly the enclosed volume
//      (missing_boundary_triangles = 0);
//   5. recombine: hexahedra, then prisms, then pyramids (core/hex/recombine.h);
//   6. check: inverted elements (core/hex/volume_mesh.h) and the meshed volume against the
//      enclosed volume.
// The surface may hold quads (e.g. the output of `dcquad remesh`): each is split along its
// shorter diagonal (a boundary quad is then two faces of one element), larger polygons as fans.
// Separate solids (connected components enclosing a positive volume, each with the cavities inside
// it: an assembly of parts that may touch) are meshed one by one at the same h, each with its own
// frame and lattice, and the results appended (`bodies`); a gap between them is never meshed.
// The boundary (`boundary`): kRefine meshes the input triangles as they are, refined by the stages
// above (edge samples, planar regions, lattice nodes moved onto them); kRemesh first meshes the
// validated input with `boundary_mesher` (the surface pipeline's frontal L-infinity quads,
// core/pipeline/hex_boundary.h), stage `boundary`, validates that surface as in 1 and meshes the
// volume inside it: each quad split along its shorter diagonal into the two triangles that a
// hexahedron's face needs, the lattice's boundary pass and the edge sampling off
// (refine_remeshed_boundary = false: they would cut the quads), so the remeshed vertices are the
// surface points and the interior lattice keeps surface_factor * h from them. volume_error is then
// measured against the remeshed surface's enclosed volume; the input's is reported beside it.
// Limits: the frame is global per solid. If the recovery gives up (max rounds or Steiner
// points), the tetrahedra are kept by their centroid and volume_error says what was lost.
// \throw Error(kInvalidInput) (bad size, empty, kRemesh without a boundary_mesher), Error(kTopology)
// (open, non-manifold, non-orientable, or not enclosing a positive volume; for kRemesh also when
// the remeshed surface is, or intersects itself (tetrahedralize.h, find_self_intersections): "the
// remeshed boundary ..."), Error(kResourceExhausted) (too many points), Error(kCancelled) via
// `context`; what boundary_mesher throws.
// Thread-safety: re-entrant; enumeration in recombine uses a TBB arena of options.threads.

#include <array>
#include <cstddef>
#include <functional>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/hex/point_insertion.h"
#include "core/hex/recombine.h"
#include "core/hex/volume_mesh.h"
#include "core/mesh/indexed_mesh.h"
#include "core/run_context.h"

namespace dcquad {

// How the boundary is meshed (see above).
enum class HexBoundary {
  kRefine,  // the input triangles, refined
  kRemesh,  // the surface pipeline's quads first (HexMeshOptions::boundary_mesher)
};

// A boundary meshed for kRemesh: a closed quad (or quad-dominant) surface, and what the mesher says
// about it (hex_mesh_report_json copies `summary` to boundary.pipeline).
struct RemeshedBoundary {
  IndexedMesh mesh;
  nlohmann::json summary = nlohmann::json::object();
};
// Meshes the validated input surface (triangles, closed, oriented outward) at target edge length h.
using BoundaryMesher =
    std::function<RemeshedBoundary(const IndexedMesh& surface, double h, const RunContext& context)>;

struct HexMeshOptions {
  // Target edge length h, surface units; unset = diagonal of the bounding box / 20.
  std::optional<double> size;
  VolumeFrameKind frame = VolumeFrameKind::kPrincipalNormals;  // global frame, or kField (point_insertion.h)
  PointSeeding seeding = PointSeeding::kLattice;  // one lattice front, or every surface vertex
  double box_factor = 0.7;      // L-inf exclusion half-width of point insertion, units of h
  bool project_to_surface = true;  // the lattice's boundary pass (point_insertion.h); see README
  bool fit_planes = true;  // the lattice's steps and origin fitted to the planar faces (point_insertion.h, LatticeFit)
  double surface_factor = 0.5;  // interior points keep this distance to the surface, units of h
  // Boundary edges longer than this x h (after the boundary pass) are split at their midpoints
  // before the tetrahedralisation (tetrahedralize.h; the surface is unchanged); unset: none.
  std::optional<double> boundary_edge_factor = 3.0;
  // The input boundary edges are sampled at this x h first (tetrahedralize.h,
  // boundary_edge_spacing: boundary triangles at the lattice's scale); unset: not sampled.
  std::optional<double> edge_sampling_factor = 1.0;
  // Boundary recovery by removal (tetrahedralize.h, max_removal_radius): a missing boundary
  // triangle of circumradius <= this x h loses the interior points that encroach it instead of
  // being split; unset: splits only (more Steiner points).
  std::optional<double> removal_radius_factor = 1.0;
  std::size_t max_points = 5'000'000;  // limit on points (Error(kResourceExhausted) above)
  HexBoundary boundary = HexBoundary::kRefine;
  BoundaryMesher boundary_mesher;  // kRemesh: required (e.g. surface_pipeline_boundary_mesher)
  // kRemesh: false = project_to_surface and edge_sampling_factor are ignored (off: the remeshed
  // quads stay whole); true = they apply to the remeshed surface as to an input.
  bool refine_remeshed_boundary = false;
  RecombineOptions recombine;  // qualities, prisms/pyramids on, threads (0 = all cores)
};

struct ElementTypeStats {
  std::size_t count = 0;
  double volume = 0;
  double min_scaled_jacobian = 0;  // over elements of the type (0 when there are none)
};

struct HexMeshResult {
  VolumeMesh mesh;
  double size = 0;                      // h used
  std::size_t bodies = 1;               // separate solids, meshed one by one (hex_mesh.cpp)
  Vec3 lattice_step = Vec3::Zero();     // the lattice's step per frame axis (h, or fitted)
  double axis_plane_area = 0, fitted_plane_area = 0;  // faces facing a frame axis / on lattice planes
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  std::size_t surface_vertices = 0, interior_points = 0;
  std::size_t boundary_points = 0;      // lattice nodes moved onto the surface (point_insertion.h)
  std::size_t tetrahedra = 0;           // before recombination
  std::size_t flat_boundary_tets = 0;   // slivers with |det| <= 1e-9 l^3 (l: longest edge), dropped
  // Boundary points added before the Delaunay: edge samples (edge_sampling_factor) and long-edge
  // midpoints (boundary_edge_factor).
  std::size_t split_input_edges = 0;
  std::size_t steiner_points = 0;       // boundary midpoints inserted by the recovery (tetrahedralize.h)
  std::size_t removed_points = 0;       // interior points removed by the recovery (removal_radius_factor)
  std::size_t recovery_rounds = 0;
  std::size_t missing_boundary_triangles = 0;  // not recovered (0: the tets fill the enclosed volume)
  std::array<ElementTypeStats, kElementTypeCount> by_type{};  // indexed by ElementType
  double enclosed_volume = 0, meshed_volume = 0;
  double volume_error = 0;              // |meshed - enclosed| / enclosed
  InvertedElements inverted;
  std::size_t nonconforming_quad_faces = 0;  // see RecombineResult
  std::size_t hex_candidates = 0, prism_candidates = 0, pyramid_candidates = 0;
  // recombine.hex_selection = kExact: whether Cbc proved every solid's hexahedra volume optimal,
  // and its bound on that volume (summed over the solids; = the hexahedra's volume when proven).
  // frame = kField: the volume frame field's figures (the first solid's; core/hex/volume_frame.h).
  std::optional<VolumeFrameField::Stats> frame_field;
  HexSelection hex_selection = HexSelection::kGreedy;
  bool hex_selection_optimal = false;
  double hex_volume_bound = 0;
  // The boundary stage. For kRemesh: the remeshed surface's faces, how many of its quads are a
  // face of a hexahedron / a quad face of a prism of the result (the same four corners), and the
  // input's enclosed volume (enclosed_volume above is the remeshed surface's: what was meshed).
  struct Boundary {
    HexBoundary method = HexBoundary::kRefine;
    std::size_t quads = 0, triangles = 0, other_faces = 0;
    std::size_t quads_as_hex_faces = 0, quads_as_prism_faces = 0;
    double input_enclosed_volume = 0;
    nlohmann::json pipeline = nlohmann::json::object();  // RemeshedBoundary::summary
  } boundary;
  struct Timings {
    double boundary = 0;  // kRemesh: boundary_mesher and the validation of its surface
    double validate = 0, frame = 0, points = 0, tetrahedralize = 0, recombine = 0, check = 0, total = 0;
    double hexahedra = 0, prisms = 0, pyramids = 0;  // parts of recombine
  } timings_ms;
};

HexMeshResult hex_dominant_mesh(const IndexedMesh& surface, const HexMeshOptions& options = {},
                                const RunContext& context = {});

// The report: {vertices, size, elements: {type: {count, percent_count, volume, percent_volume,
// min_scaled_jacobian}}, enclosed_volume, meshed_volume, volume_error, inverted_elements,
// nonconforming_quad_faces, candidates: {...}, points: {...}, boundary: {method, quads, ...,
// input_enclosed_volume, enclosed_volume, volume_change (remeshed vs input), input_volume_error
// (meshed vs input), pipeline}, timings_ms: {boundary, ...}}.
nlohmann::json hex_mesh_report_json(const HexMeshResult& result);

}  // namespace dcquad
