#pragma once
// Deterministic Lucy-sized inputs from the real meshes of ../shared/data/meshes (issue 9): every
// triangle of a real model is split into splits x splits triangles on its barycentric grid (each
// edge into `splits` equal parts), so the geometry stays that of the model while the face count
// grows splits^2 times (the vertex count about as much). Used by dcquad-make-large-input and by
// dcquad-remesh-bench --scaling.
//   - splits a power of two, 2^L: L rounds of 1:4 midpoint subdivision (the vertex numbering of
//     `dcquad-make-large-input --levels L`, so the figures of docs/quality.md stay reproducible);
//   - any other splits: one pass over the grid; vertices numbered: the input's, then each edge's
//     inner points (edges in order of first use, points from the edge's lower vertex id), then each
//     face's inner points; faces in input order, each face's grid row by row.
// Thread-safety: re-entrant; no global state.

#include <cstddef>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct RefineOptions {
  int splits = 4;  // parts per input edge, >= 1 (1 returns the input); faces x splits^2
};

// \pre every face of `mesh` is a triangle and every index is in range.
// \throw Error(kInvalidInput) if a face is not a triangle, an index is out of range, splits < 1,
//        or the result would have 2^32 or more vertices.
IndexedMesh refine_uniformly(const IndexedMesh& mesh, const RefineOptions& options = {});

// The vertex count refine_uniformly(mesh, {splits}) will have (V + (k-1) E + (k-1)(k-2)/2 F).
// \throw as refine_uniformly.
std::size_t refined_vertex_count(const IndexedMesh& mesh, int splits);

}  // namespace dcquad
