#pragma once
// Quadrangulation of one submesh by the foundation's full-quad path: isotropic remeshing at twice
// the target size with the boundary fixed to the task's samples, Blossom-Quad recombination, and
// full-quad refinement. The result has exactly two output edges per gap between boundary samples.
// A pure function of the task and options: deterministic, re-entrant, no global state.

#include "core/quad/blossom_quad.h"
#include "core/quad/submesh_task.h"

namespace dcquad {

struct SubmeshQuadOptions {
  int remesh_iterations = 10;  // isotropic remeshing rounds before recombination
  BlossomQuadOptions blossom;  // pairing weights
};

// \throw Error(kInternal) if the boundary cannot be conformed; the caller records the failure.
SubmeshQuads quadrangulate_submesh(const SubmeshTask& task, const SubmeshQuadOptions& options = {});

}  // namespace dcquad
