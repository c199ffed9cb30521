#pragma once
// A SubmeshTask built directly from a triangle surface whose boundary curves are given by their
// start vertices and coarse counts: what the pipeline's make_task() produces from a partition
// and a stitching solution, without either. Used by the template tests and benchmarks, and by
// tools that remesh one patch. Each curve runs from its start vertex along the boundary loop
// (the surface on the left) to the next start vertex on the same loop; it gets 2 * gaps + 1
// equal-arc points (sample_equal_arc, core/stitching/curve_sampling.h): the even ones are the
// coarse samples, the odd ones the shared midpoints, as in the pipeline.
// Thread-safety: re-entrant; the id callback is called in loop and curve order.

#include <cstdint>
#include <functional>
#include <vector>

#include "core/quad/submesh_task.h"

namespace dcquad {

struct CurveStart {
  std::uint32_t vertex = 0;  // local boundary vertex where the curve starts
  int gaps = 1;              // coarse sample gaps on the curve (>= 1): 2 * gaps output edges
};

struct BoundarySamplingInput {
  IndexedMesh surface;  // all-triangle, manifold, oriented; every boundary loop holds a curve start
  // The curves. Loops are numbered in the order their first curve appears here, and a loop's
  // sample 0 is the start of its first listed curve.
  std::vector<CurveStart> curves;
  // Global id of a new shared point (called once per sample and midpoint, in loop order). Points
  // that neighbouring tasks share must get the same id: e.g. key the id on the position.
  std::function<std::uint32_t(const Vec3&)> global_id;
  std::uint32_t id = 0;        // task id
  double edge_length = 0;      // output quad edge (input units)
  double max_deviation = 0;    // allowed distance to the surface (input units)
};

struct BoundarySamplingResult {
  SubmeshTask task;
  // Per loop, per curve (in loop order from sample 0): index of the curve's first sample.
  std::vector<std::vector<std::uint32_t>> curve_first_sample;
};

// \throw Error(kInvalidInput) if a face is not a triangle, a start vertex is not on the
//        boundary, gaps < 1, a loop has no curve, or global_id is empty;
//        Error(kTopology) if a boundary vertex has two outgoing boundary edges.
BoundarySamplingResult sample_task_boundary(const BoundarySamplingInput& input);

}  // namespace dcquad
