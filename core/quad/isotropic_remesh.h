#pragma once
// Isotropic remeshing of a submesh with its boundary replaced by prescribed samples
// (Botsch & Kobbelt, "A remeshing approach to multiresolution modeling", SGP 2004: split long
// edges, collapse short ones, flip towards valence 6, tangential relaxation, projection onto the
// input surface). The boundary of the result is exactly the samples of the task, in order: the
// input boundary vertices that are not samples are collapsed into their boundary neighbours.
// Thread-safety: re-entrant; no global state.

#include <cstdint>
#include <vector>

#include "core/geometry/triangle_bvh.h"
#include "core/mesh/mesh_types.h"
#include "core/quad/submesh_task.h"

namespace dcquad {

struct FixedBoundaryRemeshOptions {
  double target_edge_length = 0;  // wanted triangle edge length (input units), > 0
  int iterations = 10;            // split/collapse/flip/smooth rounds
};

struct FixedBoundaryRemeshResult {
  TriMesh mesh;                                // garbage-collected
  std::vector<std::int64_t> vertex_global_id;  // per vertex: sample's global id, or -1 (interior)
};

// \pre task.surface is a manifold disc and every sample lies on its boundary as described.
// \throw Error(kInternal) if the boundary cannot be made to match the samples.
FixedBoundaryRemeshResult remesh_with_fixed_boundary(const SubmeshTask& task, const TriangleBVH& surface,
                                                     const FixedBoundaryRemeshOptions& options);

}  // namespace dcquad
