#pragma once
// Global untangling and shape optimisation of a submesh's quads on its input surface, the wave
// pattern path's step between the lift and the local repair (core/quad/wave_pattern.h). After
// Escobar, Rodriguez, Montenegro, Montero and Gonzalez-Yuste, "Simultaneous untangling and
// smoothing of tetrahedral meshes" (CMAME 2003) and Knupp's algebraic quality metrics (2001): the
// energy is the sum over the quad corners (4 per quad: the corner's two edges as the columns of a
// 2 x 2 Jacobian J in a tangent frame of the surface) of
//     |J|_F^2 / (2 h(sigma)),   h(sigma) = (sigma + sqrt(sigma^2 + 4 delta^2)) / 2,  sigma = det J,
// the condition number of the corner (1 for a right-angled corner with equal edges, infinite as it
// degenerates) with the regularised determinant h, which stays positive and smooth for folded
// corners (sigma <= 0), so a tangled layout has a finite energy whose minimiser unfolds it.
// delta is chosen per vertex star from its worst corner (delta^2 = eps (eps - sigma_min) when
// sigma_min < eps, in units of the star's mean edge squared; Escobar et al. sec. 3), so a valid
// star is optimised by the plain condition number and a folded one is pulled out of the fold.
// Every interior vertex (global_id < 0: the boundary's samples and midpoints stay) is moved, in
// ascending order (Gauss-Seidel), by damped Newton steps on its star's energy in the tangent plane
// of the surface at the vertex (the neighbours projected into that plane), each result projected
// onto the input surface (the closest point among the faces around the vertex's previous face
// when it lies inside one of them, else the TriangleBVH's). A step whose projected star is worse
// (its energy after projection above the energy before) is halved, then dropped. After the first
// sweep only the vertices of stars in which a vertex moved by more than `tolerance` x its star's
// mean edge are tried again; sweeps stop when none did, or after `max_sweeps`.
// A pure, serial function of its inputs: deterministic, re-entrant, no global state.

#include "core/geometry/triangle_bvh.h"
#include "core/mesh/indexed_mesh.h"
#include "core/quad/submesh_task.h"

namespace dcquad {

struct WaveUntangleOptions {
  int max_sweeps = 60;       // Gauss-Seidel sweeps at most (>= 0; 0: nothing moves)
  int newton_steps = 3;      // Newton steps per vertex per sweep (>= 1)
  double epsilon = 0.05;     // the regularisation's scale: a corner whose normalised sigma is below it is treated as (nearly) folded (> 0)
  double tolerance = 2e-3;   // stop when no vertex moves farther than this x its star's mean edge (>= 0)
};

struct WaveUntangleResult {
  int sweeps = 0;            // sweeps run
  std::size_t moves = 0;     // accepted vertex moves
  double energy_before = 0;  // the mean corner energy (1 = all corners right-angled with equal edges); folded corners at delta of the first sweep
  double energy_after = 0;
  std::size_t folded_before = 0;  // corners with sigma <= 0 in the surface's tangent plane at the corner
  std::size_t folded_after = 0;
};

// \pre quads.points are on `surface` (bvh built over it); every quad counter-clockwise about the
//      surface's normal (check_submesh_quads' orientation); `surface` has consistently oriented
//      triangles.
// \throw Error(kInvalidInput) when a quad names a point out of range, the sizes of points and
//        global_id differ, or an option is out of range.
WaveUntangleResult untangle_wave_quads(SubmeshQuads& quads, const IndexedMesh& surface, const TriangleBVH& bvh,
                                       const WaveUntangleOptions& options = {});

}  // namespace dcquad
