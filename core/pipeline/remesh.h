#pragma once
// remesh(): the divide-and-conquer pipeline driver (Zhang et al., Fig. 2) — validate/repair,
// segment, size field, stitching, per-submesh quadrangulation in a TBB worker pool, merge,
// smoothing, quality. Each stage is timed; the report says what every submesh went through,
// including any fallback. The result does not depend on the thread count.
// Thread-safety: re-entrant; runs its own tbb::task_arena of `threads` workers.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/fields/size_field.h"
#include "core/merge/smooth.h"
#include "core/mesh/indexed_mesh.h"
#include "core/mesh/repair.h"
#include "core/metrics/quality.h"
#include "core/pipeline/remesh_report.h"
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

struct RemeshOptions {
  std::optional<std::size_t> target_quads;       // output quads wanted; unset: from the input size
  std::optional<unsigned> threads;               // worker threads; unset: all hardware threads
  std::uint64_t seed = 1;                        // seeds every random choice (overrides quality.seed)
  double feature_angle_deg = 45;                 // dihedral angle of a sharp feature edge (degrees)
  double corner_angle_deg = 40;                  // turn of a sharp curve that makes a corner (degrees)
  std::size_t max_submesh_faces = 20000;         // bisect submeshes with more input faces
  double max_submesh_quads = 2500;               // bisect submeshes expected to exceed this many quads
  double min_region_quads = 0.5;                 // merge feature regions smaller than this many quads
  double max_deviation = 0.005;                  // allowed surface deviation, x bounding-box diagonal
  RepairOptions repair;                          // input validation policy
  SubmeshQuadOptions quad;                       // per-submesh quadrangulation
  TemplateMode templates = TemplateMode::kOn;    // template path for matched submeshes
  SmoothOptions smooth;                          // global smoothing
  bool compute_quality = true;                   // fill report.quality (with Hausdorff)
  QualityOptions quality;                        // quality sampling
  SubmeshExecutor submesh_executor;              // runs each submesh task; unset: locally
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
