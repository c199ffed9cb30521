#pragma once
// Untangling of a quad mesh on its input surface (issue 9: folded quads along CAD curves). The
// vertices of every quad whose scaled Jacobian (core/geometry/quad_shape.h) is below
// `target_scaled_jacobian` move, one at a time in vertex order (Gauss-Seidel), to the position
// that maximises the worst scaled Jacobian of their incident quads, ties broken by the smallest
// sum of squared shortfalls below the target. A move never lowers the worst quad of the vertex's
// star, so the mesh's minimum scaled Jacobian never decreases. A vertex that did not move is
// tried again only once a vertex of one of its quads has moved; rounds stop when nothing moves
// (or after max_rounds). Where that maximin search stalls below the target, up to two escapes
// follow around the worst quads: rounds that only lower the stars' squared shortfalls (a good
// quad may give up some quality to a folded neighbour), then maximin rounds again; an escape is
// kept only if the mesh minimum ends higher than before it, otherwise undone.
// Where a move is searched:
//  - a vertex owned by a submesh: a pattern search in the tangent plane of its quads, each
//    candidate projected onto that submesh's input surface;
//  - an interior point of a sliding curve: along the curve's input polyline, between its two
//    neighbours on the curve, keeping the curve's chords within max(their sag, max_curve_sag);
//  - any other vertex (curve ends, curve points of curves not named, owner -1): never.
// Every move keeps the vertex's anchor (its position before smoothing) within
// max(max_deviation, its distance before) of its incident quads (so tips and thin features
// are not cut). Topology, the vertex order and every curve's edge count are unchanged.
// Deterministic (no dependence on thread count); re-entrant; no global state.

#include <cstddef>
#include <vector>

#include "core/geometry/triangle_bvh.h"
#include "core/merge/smooth.h"
#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct UntangleOptions {
  double target_scaled_jacobian = 0.3;  // quads below this have their vertices moved, in [-1, 1]
  int max_rounds = 30;                  // Gauss-Seidel rounds per search at most (0 disables the pass)
  double max_deviation = 0;             // anchor-to-quads bound, input units; 0: no bound
  double max_curve_sag = 0;             // chord-to-curve bound for curve points, input units; 0: none
};

struct UntangleResult {
  IndexedMesh mesh;                 // same faces and vertex order, moved points
  std::size_t moves = 0;            // accepted vertex moves
  std::size_t curve_moves = 0;      // of which curve points slid along their curve
  int rounds = 0;                   // rounds run, over all searches
  double min_scaled_jacobian_before = 0;  // over all quads (1 for an empty mesh)
  double min_scaled_jacobian_after = 0;
};

// `vertex_owner[v]` indexes `surfaces` or is -1 (a curve point: it slides if an entry of
// `curves` lists it between that curve's ends, otherwise it stays). `anchors` has one position
// per vertex (the positions the deviation bound refers to; pass mesh.points for none).
// \pre mesh is all-quad; every owned vertex's surface is non-null.
// \throw Error(kInvalidInput) if a size does not match, a face is not a quad, an owner is out of
//        range or its surface is null or empty, or a curve names a vertex out of range.
UntangleResult untangle_quad_mesh(const IndexedMesh& mesh, const std::vector<Vec3>& anchors,
                                  const std::vector<int>& vertex_owner,
                                  const std::vector<const TriangleBVH*>& surfaces,
                                  const std::vector<SlidingCurve>& curves, const UntangleOptions& options = {});

}  // namespace dcquad
