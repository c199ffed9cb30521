#pragma once
// Wave-based quadrangulation of one disc submesh (Zhang et al., divide-and-conquer quad remeshing,
// sec. 5, Fig. 6, eq. 15-16; after Zhang et al., "Wave-based anisotropic quadrangulation", 2010),
// with a parameterisation-based extraction in the spirit of Fang et al. 2018 (Morse-
// parameterisation hybridisation). What quadrangulate_wave() computes, in order:
//  1. A boundary-aligned 4-RoSy cross field on the input triangles (task.face_direction, the
//     global field restricted, or else compute_cross_field on the submesh), combed
//     face by face. A field with an interior singularity does not comb over the disc (a
//     mismatch remains): this single chart refuses, and (options.singular == kPattern) the
//     pattern layout of core/quad/wave_pattern.h meshes the disc instead (star-c or ring
//     patterns: 1 or 4 interior singularities), after any refusal of steps 1-7.
//  2. The boundary layout: every output boundary edge (2 per sample gap) gets the axis of the
//     combed cross nearest to its chord, so the output boundary becomes a closed unit-step lattice
//     polygon in (u, v) (phase / pi). This is eq. 15-16 with f(p0) fixed: along a curve the phase
//     advances by pi per output edge, i.e. exactly kappa[C] half periods on C. Refused when the
//     polygon does not turn 4 quarter turns, does not close or is not simple (e.g. unequal
//     opposite counts on a 4-corner patch, which need interior singularities).
//  3. The input triangles are split 1:4 until their edges are short against the output edge
//     (the wave is sampled at the vertices: a half period must span several edges); the split
//     faces inherit their input face's frame.
//  4. The wave: per vertex the 4-vector f = (cos t cos p, cos t sin p, sin t cos p, sin t sin p)
//     in the vertex's combed frame, the minimiser of sum_edges |P_ij f_j - T_ij f_i|^2 with the
//     boundary values fixed (T_ij: phase advance pi X.e / mu, pi Y.e / eta, mu and eta the mean
//     output boundary edge along X and along Y; P_ij: the signed permutation of the frames'
//     quarter-turn matching, the identity on a combed chart), one sparse Cholesky solve
//     (Eigen). A vertex's wave is clean when F = [f0 f1; f2 f3] is nearly rank 1.
//  5. The parameterisation: uv = least-squares integration (Dirichlet boundary = the lattice
//     polygon) of the wave's phase differences, taken modulo the wave's period lattice at the
//     representative nearest the field's prediction, on edges with both ends clean, and of the
//     field's prediction on the others. Refused if a triangle folds.
//  6. Extraction: the unit lattice cells inside the polygon are the quads; interior lattice points
//     are lifted to the surface through the uv map; boundary lattice points are the task's samples
//     and midpoints, with their global ids.
//  7. check_submesh_quads() on the result.
// Not done yet: a seamless parameterisation with singularities placed by the wave (cuts with
// integer transitions, or the Morse extraction of the uncovered regions; the pattern layout
// stands in for it), the symmetry energy of sec. 5.2 (eq. 17), a per-vertex size field.
// A pure, serial function of the task and options: deterministic, re-entrant, no global state.

#include <cstddef>

#include "core/quad/submesh_task.h"
#include "core/quad/wave_pattern.h"

namespace dcquad {

// What the wave path does with a submesh that one chart cannot mesh (a field with interior
// singularities, boundary counts that do not close into one chart, a folded chart).
enum class WaveSingular {
  kPattern,  // the pattern layout of core/quad/wave_pattern.h (star-c or ring, a few singularities)
  kRefuse,   // refuse (Error kSolver): the first slice's behaviour
};

struct WaveOptions {
  double max_input_edge = 0.35;   // split input triangles until the mean edge is at most this x the output edge (> 0)
  std::size_t max_faces = 400000;  // no split beyond this many triangles (>= 1); still coarser: refused
  double clean_residual = 0.25;   // a vertex's wave is clean when sigma2 / sigma1 of F is below this (0..1)
  double min_scaled_jacobian = 0.05;  // the validity check's bound on every quad's scaled Jacobian (-1..1)
  WaveSingular singular = WaveSingular::kPattern;  // when one chart refuses the submesh
  WavePatternOptions pattern;  // the pattern layout's options (its min_scaled_jacobian is the one above)
};

// The validity check of a submesh result: every face a quad of 4 distinct in-range vertices; every
// inner edge shared by exactly 2 quads in opposite directions; the boundary edges are exactly the
// task's output boundary (per loop, samples and midpoints alternating, 2 edges per sample gap, in
// loop order, at the task's positions, with their global ids); the quads form a disc per loop
// count (Euler characteristic 2 - loops); no quad's scaled Jacobian at or below
// min_scaled_jacobian, no quad facing against the surface; quad centroids and edge midpoints
// within task.max_deviation of the surface (when max_deviation > 0).
// \throw Error(kInternal) naming the first problem found.
void check_submesh_quads(const SubmeshTask& task, const SubmeshQuads& quads, double min_scaled_jacobian = 0.0);

// \pre task.surface is an all-triangle disc with one boundary loop; task.loops[0] are its coarse
//      samples and task.midpoints[0] the points between them (core/quad/submesh_task.h).
// \return all quads, method "wave", placement "wave" (one chart) or "pattern:<name>"; the
//         boundary vertices are exactly the task's samples and midpoints (2 output edges per
//         sample gap), the interior vertices lie on the input surface.
// \throw Error(kInvalidInput) on a malformed task or options. With singular == kPattern:
//        Error(kSolver) when the single chart refuses (singular field, counts that do not close,
//        a fold, an input too coarse, a result failing check_submesh_quads) and no pattern gives
//        a valid mesh; the message names both reasons. With kRefuse: the chart's own
//        Error(kSolver), or Error(kInternal) when its result fails check_submesh_quads.
//        quadrangulate_submesh falls back to Blossom-Quad on any of them.
SubmeshQuads quadrangulate_wave(const SubmeshTask& task, const WaveOptions& options = {});

}  // namespace dcquad
