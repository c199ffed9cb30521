#pragma once
// Pattern layout of a disc submesh whose quad mesh needs interior singularities: the wave path's
// extraction when the boundary-aligned cross field does not comb into one chart (a disc whose
// corners are not 4 right angles, or counts with unequal opposite sides). After the patch
// patterns of Takayama, Panozzo and Sorkine-Hornung, "Pattern-based quadrangulation for N-sided
// patches" (SGP 2014), with the parameterisation-based placement of Zhang et al. sec. 5:
//  1. Corners: the output boundary vertices (the task's samples and midpoints) where the boundary
//     turns, on the surface, by more than corner_angle_deg (local maxima of the turn): once with
//     the polygon's own turn, once with the turn between chords over corner_window output edges
//     each side (the smoothed loop's turn: a zig-zag at the scale of one output edge makes no
//     corner there); each corner set gives its own candidates.
//  2. Candidate patterns, each with exactly the task's boundary (2 output edges per sample gap):
//     - star-c (3 <= c <= max_star_corners): c quad patches around one centre vertex of valence c
//       (the only singularity; c = 4 is a plain grid, no singularity). Patch i spans corner i and
//       is an s_i x s_{i-1} grid, so side i carries s_{i-1} + s_{i+1} output edges; the integers
//       s_i >= 1 (sum = #sample gaps) are chosen to put the pattern's corners nearest the detected
//       ones (a small exact local search).
//     - padded star-c (options.padding): the same star inside a padding layer, one row of quads
//       along the output boundary (one quad over the two boundary edges at each corner, one
//       quad per boundary edge elsewhere), every spoke one edge shorter; the layer absorbs a
//       jagged output boundary (zig-zag triangle-edge curves of organic meshes).
//     - spike-padded star-c: the padding row also takes the output boundary's own spikes (polygon
//       interior angle below spike_angle_deg: one quad of the row, the vertex keeps valence 1, as
//       at the pattern's corners) and reflex vertices (above reflex_angle_deg: three quads, a
//       concave corner of valence 3); two quads of the row at such a vertex would each get about
//       half of a near-0 or near-360 degree angle (a scaled Jacobian near 0). The star inside
//       gets its counts anew on the changed inner loop (a few valence 3 / 5 vertices next to the
//       row where the inner loop turns without a pattern corner).
//     - ring: a rectangle of a x b quads inside a ring of depth t (the 5-patch disc; 4 valence-3
//       singularities), for discs with fewer than 3 corners; always tried; also inside a padding
//       row of the spikes' and reflex vertices' kinds (padded-ring) when there are any.
//  3. The submesh is mapped onto a convex planar domain (the polygon of the pattern's corners
//     inscribed in the unit circle at the output vertices' arc fractions, or the circle) by a
//     harmonic map with mean-value weights (parameterize_disc: bijective), the pattern's grids are
//     laid out in the domain by Coons interpolation of their sides and lifted to the surface.
//  4. smoothing_iterations sweeps of Laplacian smoothing of the interior vertices, projected back
//     onto the input surface, then the global untangling of core/quad/wave_untangle.h (up to
//     untangle_sweeps Gauss-Seidel sweeps of Newton steps on the regularised condition number of
//     every quad corner, every interior vertex free, boundary fixed, each move projected onto the
//     surface; the harmonic map's lift crowds points next to reflex corners, which this unfolds),
//     then up to repair_rounds rounds of local repair: every interior
//     vertex of a quad near the validity bounds (scaled Jacobian, facing, deviation), and from the
//     second round on those of the quads around it, moves, on the surface, to where the worst of
//     its quads is best (a derivative-free pattern search). A layout whose smoothed lift has no
//     fold is also repaired without the untangling (which squares the quads, and can cost angle
//     RSD where a pattern's patches are meant to be skewed); the valid one of lower angle RSD is
//     kept, else the lifted layout is checked as it is.
//  5. Every candidate is checked by check_submesh_quads (core/quad/wave_quad.h); the valid one with
//     the lowest angle RSD (std / mean of the quad corner angles) wins, ties to fewer singularities.
//     When none is valid, every candidate is tried once more from its lifted layout with
//     retry_smoothing, then 3 x retry_smoothing sweeps of smoothing before the repair (smoothing
//     can move a tangle out of the repair's local optimum; it can also crowd reflex corners,
//     hence not by default). A refusal names, per candidate, the repaired result's first problem
//     and the output vertex (with its interior angle) of its worst quad.
// A pure, serial function of the task and options: deterministic, re-entrant, no global state.

#include <string>

#include "core/quad/submesh_task.h"

namespace dcquad {

// Whether the star patterns are also tried inside a padding layer (one row of quads along the
// output boundary, corner quads at the pattern's corners; Takayama et al. 2014, sec. 4): the layer
// takes the jagged output boundary, so the pattern's own quads meet a smoother loop.
enum class PatternPadding {
  kOff,  // plain patterns only
  kTry,  // plain and padded patterns (the padded star needs every spoke >= 2 edges), also with spike / reflex padding
};

struct WavePatternOptions {
  double corner_angle_deg = 40;       // boundary turn at an output vertex that makes a corner candidate (degrees, 0..180)
  int corner_window = 2;              // corners also from the turn between chords over this many output edges each side (>= 1; 1: the polygon's own turn only)
  int max_star_corners = 8;           // largest star pattern tried (>= 3)
  double ring_inner_fraction = 0.55;  // ring: the inner rectangle's circumradius / the domain circle's (0..1)
  int smoothing_iterations = 0;       // projected Laplacian sweeps of the interior vertices before the repair (>= 0)
  int retry_smoothing = 3;            // when no candidate is valid: all again with this many, then 3x this many smoothing sweeps first (>= 0; 0: no retry)
  int untangle_sweeps = 60;           // sweeps of the global untangling of core/quad/wave_untangle.h before the local repair (>= 0; 0: off)
  int repair_rounds = 30;             // rounds of the local repair of quads near the validity bounds (>= 0)
  double min_scaled_jacobian = 0.05;  // the validity check's bound on every quad's scaled Jacobian (-1..1)
  PatternPadding padding = PatternPadding::kTry;  // padded star candidates too
  double spike_angle_deg = 45;        // padding: an output vertex whose polygon interior angle is below this gets 1 quad of the row (degrees, 0..180; 0: none)
  double reflex_angle_deg = 300;      // padding: one whose interior angle is above this gets 3 quads (degrees, 180..360; 360: none)
  std::string only;                   // when not empty: only the candidates whose placement starts with this (e.g. "pattern:spike-padded-star"), for tests and benches
};

// \pre task.surface is an all-triangle disc with one boundary loop; task.loops[0] (>= 2 samples)
//      and task.midpoints[0] as in core/quad/submesh_task.h.
// \return all quads, method "wave", placement "pattern:star-<c>", "pattern:padded-star-<c>",
//         "pattern:spike-padded-star-<c>", "pattern:ring" or "pattern:padded-ring"; boundary vertices exactly the task's samples and midpoints (global ids), interior vertices on the
//         input surface; it passed check_submesh_quads(task, result, min_scaled_jacobian).
// \throw Error(kInvalidInput) on a malformed task or options; Error(kSolver) when no candidate
//        pattern gives a valid mesh (the message names each candidate's reason).
SubmeshQuads quadrangulate_wave_pattern(const SubmeshTask& task, const WavePatternOptions& options = {});

}  // namespace dcquad
