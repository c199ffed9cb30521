#pragma once
// remesh(): the divide-and-conquer pipeline driver (Zhang et al., Fig. 2) — validate/repair,
// segment, size field, stitching, per-submesh quadrangulation in a TBB worker pool, merge,
// smoothing, quality. Each stage is timed; the report says what every submesh went through,
// including any fallback. The result does not depend on the thread count.
// Thread-safety: re-entrant; runs its own tbb::task_arena of `threads` workers.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/fields/anisotropic_size.h"
#include "core/fields/cross_field.h"
#include "core/fields/size_field.h"
#include "core/geometry/mirror.h"
#include "core/merge/smooth.h"
#include "core/mesh/indexed_mesh.h"
#include "core/mesh/repair.h"
#include "core/metrics/quality.h"
#include "core/pipeline/remesh_report.h"
#include "core/pipeline/result_cache.h"
#include "core/pipeline/reuse.h"
#include "core/run_context.h"
#include "core/quad/quadrangulate_submesh.h"

namespace dcquad {

// Runs one submesh task: a pure function of its arguments (the default is quadrangulate_submesh
// in the pipeline's TBB pool; dcquad-server's coordinator sends tasks to remote workers). It must
// return exactly what quadrangulate_submesh returns, and throw Error as it does; it is called
// concurrently from the pool's threads.
using SubmeshExecutor = std::function<SubmeshQuads(const SubmeshTask&, const SubmeshQuadOptions&)>;

// Matched submeshes (sec. 3.4): remeshed as subdivided quad templates (core/quad/template_quad.h)
// when the classification (segmentation/classify.h) finds a rectangle or a disc, or all by the
// general path.
enum class TemplateMode { kOff, kOn };

// The quality distances of an incremental run (the Hausdorff sampling is most of a run's time).
enum class ReuseQuality {
  kRemeshed,  // sampled on the re-meshed part only, with a full run's density: its output quads
              // against the whole input and its input triangles against the whole output; then
              // combined with the previous run's figures, which stand for the reused part:
              // hausdorff = max of both, mean_distance = input-area weighted (an estimate;
              // report.quality_distances says "remeshed"). When more than half of the input
              // area is re-meshed, the distances are sampled in full (as cheap, and exact)
  kFull,      // sampled over the whole output, as in a full run
};

// Mirror symmetry (issue 6, sec. 5.2 of the paper): the input is cut at the plane, the half on its
// positive side is remeshed, and the result is glued to its reflection along the plane, so the
// output is exactly mirror-symmetric (core/geometry/mirror.h; the report's `symmetry`). The whole
// model is taken as the symmetric region: a part that is not symmetric gets its positive half's
// reflection, and the report says how far the input is from its reflection.
enum class SymmetryMode {
  kNone,
  kAuto,   // the best principal plane (detect_mirror_plane); refused if it is not a symmetry plane
  kPlane,  // the plane given
};

struct SymmetryOptions {
  SymmetryMode mode = SymmetryMode::kNone;
  MirrorPlane plane;  // kPlane
  // kAuto: the detected plane is accepted when the mean distance between the input and its
  // reflection is at most this x the bounding-box diagonal.
  double max_mean_distance = 0.005;
};

struct RemeshOptions {
  std::optional<std::size_t> target_quads;       // output quads wanted; unset: from the input size
  // Fields (issue 4, core/pipeline/fields_stage.h). The size field's mode, Np, ratio and density
  // (its target_quads is ignored: target_quads above); with `anisotropic`, the (mu, eta) of the
  // curl minimisation drive the stitching's counts and the frontal placement. The cross field
  // (with these options; its feature angle is feature_angle_deg below) is computed on the whole
  // mesh when a stage uses it: anisotropic sizes, quad.placement kLinfFrontal, quad.unmatched kWave.
  SizeFieldOptions size;
  bool anisotropic = false;
  AnisotropicSizeOptions curl;
  CrossFieldOptions cross_field;
  std::optional<unsigned> threads;               // worker threads; unset: all hardware threads
  std::uint64_t seed = 1;                        // seeds every random choice (overrides quality.seed)
  double feature_angle_deg = 45;                 // dihedral angle of a sharp feature edge (degrees)
  double corner_angle_deg = 40;                  // turn of a sharp curve that makes a corner (degrees)
  std::size_t max_submesh_faces = 20000;         // bisect submeshes with more input faces
  double max_submesh_quads = 2500;               // bisect submeshes expected to exceed this many quads
  double min_region_quads = 0.5;                 // merge feature regions smaller than this many quads
  double max_deviation = 0.005;                  // allowed surface deviation, x bounding-box diagonal
  RepairOptions repair;                          // input validation policy
  // Per-submesh quadrangulation. With quad.quad_dominant the output is quad-dominant (issue 7):
  // every submesh's recombined coarse mesh without the full-quad split, quads and the unpaired
  // triangles, kappa / 2 edges per curve (a curve that would be one edge between two ends that
  // another submesh also has gets two); templates, repeats, the cache and `reuse` are off, and
  // the output has about a quarter of the full-quad face count at the same target.
  SubmeshQuadOptions quad;
  TemplateMode templates = TemplateMode::kOn;    // template path for matched submeshes
  SmoothOptions smooth;                          // global smoothing
  bool compute_quality = true;                   // fill report.quality (with Hausdorff)
  QualityOptions quality;                        // quality sampling
  SubmeshExecutor submesh_executor;              // runs each submesh task; unset: locally
  // Incremental re-meshing (issue 13). A submesh whose identity (geometry and options,
  // core/pipeline/submesh_hash.h) is in `reuse` and whose cached result is the one that run wrote
  // is not quadrangulated: its smoothed quads come back from `cache` unchanged, the counts of its
  // curves are fixed in the stitching, and smoothing leaves its vertices and curve points alone.
  // If the fixed counts make the stitching infeasible, the reused submeshes next to re-meshed ones
  // are released (re-meshed) until it is feasible; the report says so per submesh. With `reuse`
  // set and `target_quads` unset or equal to the previous target, the previous edge length is kept.
  std::optional<PreviousRun> reuse;              // the previous run; unset: nothing is reused
  std::shared_ptr<ResultCache> cache;            // results are written here (and read back); null: none
  ReuseQuality reuse_quality = ReuseQuality::kRemeshed;  // quality distances when `reuse` is set
  // A changed submesh that continues a previous one (every face the previous submesh's or changed,
  // at least half the previous submesh's, the same boundary curves and options, no per-vertex size
  // or cross field) re-meshes only the patch around its changed faces (core/pipeline/patch_remesh.h),
  // the rest of its previous quads kept byte for byte and its curves' counts and points fixed; if
  // the patch is refused (or its fixed counts make the stitching infeasible) it is re-meshed whole.
  // The report's reuse_reason says which ("patch re-meshed: ..." | "re-meshed whole: ..."), and
  // reuse.patched counts them. false: changed submeshes are always re-meshed whole.
  bool reuse_patches = true;
  SymmetryOptions symmetry;  // mirror symmetry (above); kNone: none
};

struct RemeshResult {
  IndexedMesh mesh;  // all-quad output
  RemeshReport report;
  std::vector<int> face_submesh;                           // #F: submesh id of each output face
  std::vector<std::vector<std::uint32_t>> curve_vertices;  // per curve: output vertex ids along it
};

// \throw Error(kInvalidInput | kTopology) for input refused by repair_mesh, Error(kCancelled) if
// the context asks to stop, Error(kInternal) if a submesh fails even after its fallback.
RemeshResult remesh(const IndexedMesh& input, const RemeshOptions& options = {}, const RunContext& context = {});

// Reads `input_path`, remeshes, writes `output_path` (format by extension); fills the load and
// write timings. \throw as read_mesh, remesh and write_mesh.
RemeshResult remesh_file(const std::string& input_path, const std::string& output_path,
                         const RemeshOptions& options = {}, const RunContext& context = {});

}  // namespace dcquad
