#pragma once
// Quadrangulation of one submesh by the foundation's full-quad path: a coarse triangulation at
// twice the target size with the boundary fixed to the task's samples, Blossom-Quad
// recombination, and full-quad refinement. Where recombination leaves triangles beside the
// boundary (a boundary vertex of two triangles makes their pairs flat or reflex quads), interior
// edges next to them are split at their projected midpoints (the new vertices relaxed) and the
// mesh is recombined again, kept only with fewer triangles (two rounds at most); then the regions
// around the triangles still left are re-tiled (recombine_regions() in blossom_quad.h: two
// triangles and the quads between them, by their own vertices or a star around a new vertex
// projected onto the surface), and a small submesh that still leaves triangles is triangulated
// again at other coarse sizes (SubmeshQuadOptions::retry_coarse_sizes). The result has
// exactly two output edges per gap between boundary samples. The coarse triangulation comes from one of two placements:
//  - kIsotropic: isotropic remeshing of the submesh (remesh_with_fixed_boundary);
//  - kLinfFrontal: Remacle's frontal L-infinity point placement along the cross field in a
//    parameterisation of the disc (place_frontal, core/quad/frontal_placement.h), whose right
//    triangle pairs recombine into near-square quads. If it fails a validity check, the
//    isotropic placement runs instead and SubmeshQuads.placement_fallback says why.
// The method itself (options.unmatched): kBlossom is the path above; kWave tries the wave-based
// quadrangulation (core/quad/wave_quad.h) first and, if it refuses the submesh or its result fails
// the validity check, runs the Blossom path and sets SubmeshQuads.method_fallback to
// "wave refused: <reason>"; SubmeshQuads.method says which method produced the result.
// A pure function of the task and options: deterministic, re-entrant, no global state.

#include "core/quad/blossom_quad.h"
#include "core/quad/submesh_task.h"
#include "core/quad/wave_quad.h"

namespace dcquad {

class TriangleBVH;  // core/geometry/triangle_bvh.h

enum class Placement {
  kLinfFrontal,  // frontal L-infinity packing along the cross field (Remacle et al. 2013)
  kIsotropic,    // isotropic remeshing with the boundary fixed (Botsch & Kobbelt 2004)
};

// The method for unmatched submeshes.
enum class UnmatchedMethod {
  kBlossom,  // coarse triangulation + Blossom-Quad + full-quad split (above)
  kWave,     // wave-based (Zhang et al. sec. 5), falling back to kBlossom
};

struct SubmeshQuadOptions {
  int remesh_iterations = 10;  // isotropic remeshing rounds before recombination
  BlossomQuadOptions blossom;  // pairing weights
  Placement placement = Placement::kIsotropic;  // how the coarse points are placed
  // L-infinity exclusion half-width of the frontal placement, x the coarse size (0.5..1); see
  // FrontalPlacementOptions::linf_k for why 0.7.
  double linf_k = 0.7;
  // Skip the full-quad split: the result is the recombined coarse mesh (quads and unpaired
  // triangles, one edge per sample gap). remesh() then runs every submesh this way (templates,
  // repeats and the cache off) and merges kappa / 2 edges per curve (RemeshOptions::quad).
  bool quad_dominant = false;
  // The method; kBlossom until the wave path wins on the organic meshes. The wave path is not
  // tried in quad-dominant mode (it makes 2 edges per sample gap): method_fallback says so.
  UnmatchedMethod unmatched = UnmatchedMethod::kBlossom;
  WaveOptions wave;  // the wave path's options (unmatched == kWave)
  // A small submesh (at most 200 coarse triangles) whose recombination leaves triangles is
  // triangulated again at ten other coarse sizes (kRetrySizes in the .cpp; its boundary samples
  // kept), and the triangulation that leaves the fewest triangles is kept, the first of equals
  // (issue 7): tray 8.96 -> 5.20 %, cheese 8.58 -> 4.05 %, counter 4.65 -> 3.69 % of the coarse
  // triangles left (scripts/placement_table.sh, isotropic). A pure function of the task. It was
  // off while Incremental.TheTrayEditKeepsTheSegmentationAndReMeshesOnlyNearTheEdit failed with
  // it on; the retry was not the cause: it changes the submeshes' quad counts, so the test's
  // median submesh, and so the edit, moved to where a re-meshed cylinder's template rows and the
  // reused curve counts were infeasible (the same failure with the retry off at that edit). The
  // stitching then released 41 reused neighbours and the template re-solve ran into Cbc's time
  // limit; remesh() now demotes such templates first (core/pipeline/remesh.cpp).
  bool retry_coarse_sizes = true;
};

// \throw Error(kInternal) if the boundary cannot be conformed (by the Blossom path, after any
//        wave refusal); the caller records the failure.
SubmeshQuads quadrangulate_submesh(const SubmeshTask& task, const SubmeshQuadOptions& options = {});

// The same, with a separate projection surface: the Blossom path's coarse triangulation and
// full-quad split project onto `projection` (and measure max_deviation against it) instead of
// task.surface, which then only gives the starting triangulation and the boundary. Incremental
// patches (core/pipeline/patch_remesh.h) pass the new input here, their task.surface being the
// triangulated hole in the previous quads. A wave attempt (options.unmatched) runs on task.surface.
// Not on the wire (a local surface); same throws.
SubmeshQuads quadrangulate_submesh(const SubmeshTask& task, const SubmeshQuadOptions& options,
                                   const TriangleBVH& projection);

}  // namespace dcquad
