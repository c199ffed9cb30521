#pragma once
// Frontal L-infinity point placement (Remacle et al., "A frontal Delaunay quad mesh generator using
// the L-infinity norm", IJNME 2013; the "packing of parallelograms" of
// ../shared/papers/remacle-indirect-quad-hex-meshing-slides.txt): the coarse triangulation of a
// disc submesh whose right-angled triangle pairs Blossom-Quad turns into near-square quads.
//  1. The submesh is mapped to the plane (parameterize_disc, mean-value weights) with its
//     boundary developed into the plane (edge lengths and boundary angles of the surface, the
//     interior Gaussian curvature spread along it: exact on a planar submesh), so that the uv
//     triangulation of step 3 is valid on the surface for non-convex faces too; if that map folds
//     or a later check fails on it, the unit circle is used instead (map_fallback says why). It
//     carries a cross field (compute_cross_field; its boundary edges are constrained), d1 and
//     d2 = n x d1 per face, pulled back to uv through the face's Jacobian.
//  2. The task's boundary samples (loops[0]) seed a FIFO queue. A sample proposes one point at
//     distance h along the inward normal of each of its two chords (the first row parallel to the
//     samples); every other popped point proposes four neighbours at +-h d1, +-h d2 of the frame
//     of the triangle it lies in: the target x + s d is
//     projected onto the surface (Newton steps through the map's Jacobian) and s corrected so that
//     the distance from x is h (Remacle's circle-surface intersection). A proposal is accepted when it
//     lies inside the sample polygon, at least boundary_clearance x h from its chords, and no
//     accepted point lies in its L-infinity box: |s|, |t| < linf_k x h, (s, t) the offset in the
//     proposal's (d1, d2) frame (candidates from an R-tree in uv).
//  3. The points are triangulated in uv by a constrained Delaunay triangulation (CGAL, exact
//     predicates) with the sample polygon as constraints (counter-clockwise, each sample gap an
//     edge of the loop's direction); the inside faces are lifted to 3D and flipped towards the
//     Delaunay property of the surface angles (the map distorts uv).
//  4. Repairs, each in bounded rounds: interior corners of triangles folded on the surface are
//     removed; holes the fronts left (triangles with an edge over hole_edge x h) seed the front
//     again from their centroids; input vertices farther than max_deviation from the result
//     are inserted.
// Fields of the task (core/quad/submesh_task.h): task.face_direction, when given, is the frame
// instead of the submesh's own cross field; h is scaled per face by the size field: along d1 and
// d2 by task.face_size's (mu, eta) / task.edge_length (anisotropic: the steps and the L-infinity
// box are mu and eta wide), or by the mean task.vertex_size at its corners / task.edge_length.
// The result has the same form as remesh_with_fixed_boundary(): its boundary is exactly the
// samples, in order, with their global ids. Deterministic (FIFO order, no randomness).
// Thread-safety: re-entrant; no global state.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/fields/cross_field.h"
#include "core/mesh/mesh_types.h"
#include "core/quad/submesh_task.h"

namespace dcquad {

struct FrontalPlacementOptions {
  double spacing = 0;  // h: distance between neighbouring points on the surface (input units), > 0
  // Half-width of the L-infinity exclusion box, x h. 0.7: an exact grid of spacing h keeps all
  // its neighbours (their L-inf distance is h) with 30% slack for the variation of the field and
  // of the surface metric, while a proposal that another front already covered (distance < 0.7 h)
  // is refused; below ~0.5 colliding fronts leave short edges, near 1 the grid loses points.
  double linf_k = 0.7;
  double boundary_clearance = 0.5;  // proposals closer than this x h to the boundary are refused
  int length_iterations = 4;        // secant corrections of a step's surface length
  double max_points_factor = 4.0;   // refuse (throw) beyond this x (area / h^2) + boundary points
  double max_deviation = 0;         // input vertices farther from the result are inserted (units); 0: 0.1 h
  int refinement_rounds = 6;        // rounds of that insertion
  int repair_rounds = 10;           // rounds of removing the interior corners of folded triangles
  // The map's boundary: the submesh boundary developed into the plane (developed_boundary() in
  // the .cpp: exact for a planar submesh), so that the uv triangulation of the points is valid on
  // the surface; when that map folds or a validity check fails on it, the unit circle (convex, so
  // always bijective; FrontalPlacementResult::map_fallback says why). false: the circle only. On
  // the circle, a non-convex boundary (an L-shaped CAD face) becomes convex and the uv Delaunay
  // triangles between samples across its reflex corners fold on the surface.
  bool developed_map = true;
  // The first row: each boundary sample proposes one point along the inward normal of each of its
  // two chords, so the row runs parallel to the samples at the spacing (the field, though aligned
  // with the submesh boundary, follows the input's boundary edges, which zigzag across the chords
  // on organic meshes). false: samples propose along the field like every other point.
  bool chord_seeds = true;
  double hole_edge = 2.0;           // triangles with a longer edge (x h) seed the front again
  int hole_rounds = 3;              // rounds of that
  // The frame field: smooth, aligned with the submesh boundary (always constrained). Curvature
  // alignment is off by default: on flat faces that are not axis-aligned, round-off dihedral
  // angles (acos of 1 - eps ~ 1e-8) look like reliable anisotropic curvature and twist the field,
  // and a submesh's sharp features are its boundary already.
  CrossFieldOptions field = [] {
    CrossFieldOptions o;
    o.curvature_weight = 0;
    return o;
  }();
};

struct FrontalPlacementResult {
  TriMesh mesh;                                // the coarse triangulation, boundary = the samples
  std::vector<std::int64_t> vertex_global_id;  // per vertex: sample's global id, or -1 (interior)
  std::size_t boundary_points = 0;             // seeds (the task's samples)
  std::size_t interior_points = 0;             // accepted proposals
  std::size_t rejected_by_box = 0;             // proposals refused by the L-infinity box test
  std::size_t inserted_for_deviation = 0;      // input vertices added to stay within max_deviation
  std::size_t removed_for_orientation = 0;     // interior points removed from folded triangles
  double max_vertex_deviation = 0;             // max distance of an input vertex to the result
  std::optional<std::string> map_fallback;     // why the developed map was refused (unit circle used)
};

// \pre task.surface is a manifold disc (one boundary loop), task.loops has one loop whose samples
//      lie on its boundary as described in submesh_task.h.
// \throw Error(kInvalidInput) if spacing <= 0; Error(kInternal) with the reason when a validity
//        check fails (a folded parameterisation, a sample lost or merged by the triangulation, a
//        triangle flipped on the surface, too many points); Error(kTopology | kSolver) from the
//        parameterisation. The caller falls back to isotropic remeshing.
FrontalPlacementResult place_frontal(const SubmeshTask& task, const FrontalPlacementOptions& options);

}  // namespace dcquad
