#pragma once
// Smoothing of the merged quad mesh: Laplacian relaxation of the vertices that belong to one
// submesh, and of the curve points along their curve (curve ends stay; features and boundaries
// are kept, and every curve keeps its number of edges),
// each move projected back onto that submesh's input surface, and refused if it would push the
// scaled Jacobian of any incident quad below min(that quad's value before, min_scaled_jacobian)
// (quad by quad: a good quad may not sink to the level of a folded neighbour), or
// if the vertex's position before smoothing would end farther than max_deviation from its quads
// (so tips and thin features are not smoothed away).
// A vertex of a folded or flat quad whose projected move is refused may instead take the plain
// move, off the surface by at most max_deviation, if that raises its worst quad.
// Then the vertices of quads still below min_scaled_jacobian are untangled
// (core/merge/untangle.h, untangle_rounds rounds per search; the same anchors, max_deviation
// and max_curve_sag): surface vertices on their submesh's surface, curve points along their
// curve, the mesh minimum never lowered. Gauss-Seidel in vertex
// order: deterministic. Thread-safety: re-entrant; no global state.

#include <vector>

#include "core/geometry/triangle_bvh.h"
#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct SmoothOptions {
  int iterations = 5;                // relaxation sweeps (0 disables smoothing)
  double lambda = 0.6;               // step towards the neighbours' centroid, in (0, 1]
  double min_scaled_jacobian = 0.3;  // a move may not push an incident quad below this
  double max_deviation = 0;          // input units; 0: none (remesh() uses half its own bound)
  int untangle_rounds = 3;           // untangling rounds per search for quads below min_scaled_jacobian
                                     // (core/merge/untangle.h; 0 disables untangling)
  double max_curve_sag = 0;          // a sliding curve point's edges stay this close to the curve
                                     // (input units; 0: no bound; remesh() uses its own bound)
};

struct SmoothResult {
  IndexedMesh mesh;
  std::size_t moves = 0;      // accepted vertex moves over all sweeps
  std::size_t rejected = 0;   // moves refused by the quality guard
  std::size_t untangled = 0;  // unfolding moves: off the surface (within max_deviation) in the
                              // sweeps, plus the untangling's moves
  std::size_t curve_moves = 0;  // accepted moves of curve points along their curves
};

// A curve whose interior points may slide along it: the output vertices along the curve (its
// ends stay fixed; a closed curve repeats the first) and the input polyline they stay on.
struct SlidingCurve {
  std::vector<std::uint32_t> vertices;
  std::vector<Vec3> polyline;
};

// `vertex_owner[v]` indexes `surfaces` (the submesh's input surface) or is -1 (a curve point: it
// slides along its curve if `curves` names it, otherwise it stays fixed).
// The mesh may mix quads and triangles (quad-dominant output): a triangle's guard is its scaled
// Jacobian (min over corners of sin(angle) against its normal before smoothing, x 2/sqrt(3)), it
// counts in the neighbour centroids like a quad, and the untangling leaves the vertices of
// triangles where the sweeps put them (it moves quad vertices only).
// \pre every face is a quad or a triangle. \throw Error(kInvalidInput) otherwise, or if
// vertex_owner does not have one entry per vertex.
SmoothResult smooth_quad_mesh(const IndexedMesh& mesh, const std::vector<int>& vertex_owner,
                              const std::vector<const TriangleBVH*>& surfaces, const SmoothOptions& options = {},
                              const std::vector<SlidingCurve>& curves = {});

}  // namespace dcquad
