#pragma once
// Isotropic remeshing of a submesh with its boundary replaced by prescribed samples
// (Botsch & Kobbelt, "A remeshing approach to multiresolution modeling", SGP 2004: split long
// edges, collapse short ones, flip towards valence 6, tangential relaxation, projection onto the
// input surface). The boundary of the result is exactly the samples of the task, in order: the
// input boundary vertices that are not samples are collapsed into their boundary neighbours.
// Geometry is guarded by max_deviation: a collapse or flip whose new triangles leave the input
// surface by more than it (or would leave the removed vertex farther than it from the result) is
// refused, and a final error-driven pass inserts the input vertices that are still farther than
// it from the result, so thin features (ears, pins, tips) survive coarse targets.
// With task.vertex_size (the size field), the split/collapse thresholds 4/3 l and 4/5 l are taken
// per edge, l = target_edge_length x the size at the edge's midpoint / task.edge_length.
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
  double max_deviation = 0;       // allowed distance between result and input (units); 0: 0.1 x target
  int refinement_rounds = 6;      // rounds of error-driven vertex insertion at the end
};

struct FixedBoundaryRemeshResult {
  TriMesh mesh;                                // garbage-collected
  std::vector<std::int64_t> vertex_global_id;  // per vertex: sample's global id, or -1 (interior)
  std::size_t inserted_for_deviation = 0;      // vertices added by the error-driven pass
  double max_vertex_deviation = 0;             // max distance of an input vertex to the result
  std::size_t forced_collapses = 0;            // boundary vertices removed without a shape check
};

// \pre task.surface is a manifold disc and every sample lies on its boundary as described.
// \throw Error(kInternal) if the boundary cannot be made to match the samples.
FixedBoundaryRemeshResult remesh_with_fixed_boundary(const SubmeshTask& task, const TriangleBVH& surface,
                                                     const FixedBoundaryRemeshOptions& options);

}  // namespace dcquad
