#pragma once
// Removal of folded irregular stars from one submesh's quads (after smoothing and untangling).
// An interior vertex of valence 2 or 3 whose quads cannot all be convex (a valence-3 vertex
// pushed against a straight or reflex stretch of boundary, a valence-2 vertex between two quads
// sharing two edges) is a topological defect that no vertex move repairs. Such a vertex is
// removed: its 2 quads become the one quad of their outline; its 3 quads, whose outline is a
// hexagon, become the 2 quads of the hexagon's best diagonal split (the one with the highest
// worst scaled Jacobian, ties to the first diagonal in outline order). A removal is made only
// when the star's worst quad is at or below `max_scaled_jacobian` and the new quads' worst is
// strictly better; a diagonal that is already an edge of the mesh is never used. The
// outline's edges stay, so the submesh's boundary, its shared points and every curve's edge
// count are unchanged. Vertices are visited in index order, repeatedly, until a pass removes
// nothing; the removed vertices leave the point list (the others keep their relative order).
// Pure and deterministic; re-entrant.

#include <cstddef>

#include "core/quad/submesh_task.h"

namespace dcquad {

struct StarCleanupOptions {
  double max_scaled_jacobian = 0.0;  // a star is a candidate when its worst quad is at or below this
  int max_passes = 4;                // passes over the vertices at most (>= 1)
};

struct StarCleanupResult {
  std::size_t removed_valence2 = 0;
  std::size_t removed_valence3 = 0;
  double worst_before = 1;  // worst scaled Jacobian over the candidates' stars before (1: none)
  double worst_after = 1;   // and over the quads that replaced them
};

// `part` all-quad; its own points (global_id < 0) are interior vertices and the only ones removed.
// \throw Error(kInvalidInput) if part has triangles, a quad names a point out of range, or the
//        options are out of range.
StarCleanupResult remove_folded_stars(SubmeshQuads& part, const StarCleanupOptions& options = {});

}  // namespace dcquad
