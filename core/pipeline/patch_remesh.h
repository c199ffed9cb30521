#pragma once
// Re-meshing only the edited patch of a changed submesh (issue 13, "re-mesh only what changed").
//
// When a submesh of an incremental run continues a previous one (same boundary curves, most faces
// the same) and a local edit changed some of its faces, its previous quads are kept away from the
// edit and only the disc(s) around the edit are quadrangulated again:
//   1. seeds: the previous quads with a corner closer than `margin` x h to a moved vertex (a vertex
//      of the new input all of whose faces changed: moved or new), or farther than
//      keep_deviation x max_deviation from the new surface, and either farther than the
//      smoothing's bound (smooth.max_deviation; 0: none) or closer than `margin` x h to a changed face
//      (this finds where the surface itself moved, e.g. along a long CAD triangle of a moved
//      vertex; away from the changed faces the surface is the previous one, and a previous corner
//      off it within the smoothing's bound, left there by its untangling, was so already: stays);
//      then `rings` rings of quads; then `notch_rounds` rounds adding
//      kept quads with two or more sides on the hole (fewer reflex corners for the patch);
//   2. the removed set is made a union of discs: enclosed kept islands (no corner on the boundary)
//      are removed too, and around a vertex where the hole's boundary passes more than once (a
//      pinch) every quad goes, and so do the kept quads at a vertex where the hole's angle is
//      below min_corner_angle (an acute corner: a sliver of the hole between kept quads or
//      along a curve), until none is left (at most max_grow_rounds rounds). More than
//      max_removed_fraction of the quads: refused. With keep_off_boundary, touching the submesh's
//      boundary curves (a point with a curve ref) is refused; otherwise the curve points on the
//      hole's boundary are fixed loop points like the others (the curves keep counts and points);
//   3. each edge-connected piece is one hole, of Euler characteristic 1, whose boundary is one
//      loop of kept quad edges (an even count 2m >= 6). Its patch task is the removed quads split
//      into triangles (along their shorter diagonal), interior vertices projected onto the new
//      surface; its m boundary samples are the loop's even points and its midpoints the odd ones,
//      so the general path (core/quad/quadrangulate_submesh.h, isotropic Blossom, projecting onto
//      the NEW input `surface`; retried once with twice the remeshing rounds) puts exactly the
//      loop's edges on it;
//   4. the patches are spliced to the kept quads through the loops' points and checked: all quads,
//      every directed edge once, the same open edges as before (the submesh's boundary samples and
//      curve points untouched);
//   5. only the patches' own points are smoothed (core/merge/smooth.h, on the new surface, the kept
//      points fixed), and the patches' worst quad must reach min(min_scaled_jacobian, the worst
//      quad they replace).
//   6. a patch refused in step 3 or 5 for its quality (the general path failed on a hole, or a
//      patch quad is below the bound) is retried up to `retries` times, each time on the hole
//      grown by `retry_rings` rings of quads sharing a corner with it, none with a corner on the
//      submesh's boundary curves (then step 2 again: still discs); the result says which
//      attempt succeeded. Any other refusal, or the last attempt's, is final.
// Every kept quad and point is the previous one byte for byte (kept corners lie within
// keep_deviation x max_deviation of the new surface near the changed faces, within the
// smoothing's bound elsewhere, as in a full run). When a step fails the patch is refused with
// the reason, and the caller re-meshes the submesh whole.
// Deterministic (single-threaded, fixed traversal orders); re-entrant; no global state.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/merge/smooth.h"
#include "core/mesh/indexed_mesh.h"
#include "core/pipeline/result_cache.h"
#include "core/quad/quadrangulate_submesh.h"

namespace dcquad {

struct PatchRemeshOptions {
  double edge_length = 0;        // output quad edge h (input units), > 0: the unit of `margin`
  double coarse_half_edge = 0;   // the general path's task edge length h_half (input units), > 0
  double max_deviation = 0;      // the patch task's allowed deviation from the surface (input units)
  double margin = 2;             // quads with a corner closer than margin x h to a moved vertex go
  double keep_deviation = 0.05;  // and those with a corner farther than this x max_deviation
                                 // from the new surface, near a changed face or beyond
                                 // smooth.max_deviation (step 1; max_deviation 0: 1e-5 h)
  int rings = 1;                 // then this many rings of quads (sharing a corner) around them
  int notch_rounds = 2;          // then rounds adding kept quads with 2 or more sides on the hole
  // true: a removed set that touches the submesh's boundary curves is refused; false: it may
  // reach them (an edit near a curve on coarse CAD triangles), the curve points staying fixed
  // loop points of the hole, so the curves keep their counts and points.
  bool keep_off_boundary = false;
  // The patch's worst quad (scaled Jacobian, core/geometry/quad_shape.h) must reach min(this, the
  // worst of the previous quads it replaces), or the patch is refused.
  double min_scaled_jacobian = 0.05;
  double max_removed_fraction = 0.5;  // a patch of more of the submesh's quads is refused
  // A vertex of the hole's boundary where the hole's angle (the removed quads' corner angles
  // there) is below this, in degrees, loses its kept quads (step 2; 0 disables).
  double min_corner_angle = 45;
  int max_grow_rounds = 16;      // rounds of growth (holes, pinches) to make the removed set a disc
  int retries = 2;               // step 6: attempts after a quality refusal, each on a grown hole (>= 0)
  int retry_rings = 1;           // rings of quads added to the hole before each retry (>= 1)
  int forced_refusals = 0;       // for tests only: the first N attempts are refused as if for quality
  std::uint32_t id = 0;          // the submesh's id (the patch task's)
  SubmeshQuadOptions quad;       // the patch's general path (isotropic Blossom is used whatever is set)
  SmoothOptions smooth;          // the smoothing of the patch's own points
};

struct PatchRemeshResult {
  // The submesh's new quads. Points: the previous ones still used, in their previous order, with
  // their previous refs (curve points keep theirs), then the patch's own points (ref curve -1).
  // Quads: the kept quads in their previous order, then the patch's, oriented as the previous.
  std::vector<Vec3> points;
  std::vector<CachedPointRef> refs;                 // #points
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::size_t kept_quads = 0;     // quads [0, kept_quads) are previous quads, positions unchanged
  std::size_t removed_quads = 0;  // previous quads replaced by the patch
  std::size_t loop_edges = 0;     // edges of the hole's boundary (even)
  bool touches_boundary = false;  // the hole's boundary runs through curve points
  std::vector<std::uint32_t> input_faces;  // faces of `surface` under the patches (changed, or a corner within h of a patch quad)
  double min_scaled_jacobian = 0;          // over the patch's quads, after smoothing
  int attempt = 1;                         // step 6: 1, or the retry that succeeded (2 = the first retry)
  int grown_rings = 0;                     // rings added to the hole before that attempt
  std::string first_refusal;               // attempt > 1: why the first attempt was refused
};

// \pre `surface` is the submesh's new input (triangles), `changed_faces` index it (non-empty),
//      `previous` is the submesh's previous result (its curves those of the submesh now).
// \throw Error(kInvalidInput) for sizes that do not fit, no changed face or non-positive lengths;
//        Error(kInternal) naming why the patch is refused (nothing near the edit, too large, the
//        edit reaches the boundary with keep_off_boundary, the removed set cannot be made discs,
//        the general path failed, a check failed; after the retries of step 6, the last
//        attempt's reason, naming the first one's): re-mesh the submesh whole.
PatchRemeshResult remesh_patch(const CacheEntry& previous, const IndexedMesh& surface,
                               const std::vector<std::uint32_t>& changed_faces, const PatchRemeshOptions& options);

}  // namespace dcquad
