#pragma once
// Template remeshing of a matched submesh (Zhang et al., sec. 3.4 and 5, Fig. 3 and 7): the
// submesh is remeshed as a subdivided quad template instead of by the general full-quad path.
//
// The templates (coarse quad meshes; a quad strip is a chain of quads through opposite edges,
// and subdividing every quad of a strip by the same number sigma keeps opposite edges equal, so
// the subdivision adds no singularity; the degrees of freedom are the strips' sigma, Fig. 3):
//   - kRectangle: one quad. Strips: 0 crosses sides 0 and 2 (sigma0 output edges each), 1 crosses
//     sides 1 and 3. Side k runs from corner k to corner k+1. No interior singularity: the
//     result is a sigma0 x sigma1 grid.
//   - kDisc: a centre quad with four quads around it (the 5-quad disc). Strips: 0 crosses
//     boundary sides 0 and 2 and the centre, 1 crosses sides 1 and 3 and the centre, 2 is the
//     ring of the four outer quads (no boundary edge: free, its sigma is the ring depth). The 4
//     inner corners are the only singularities: valence 3 each. The boundary is split into 4
//     sides of ceil(G/2), floor(G/2), ceil(G/2), floor(G/2) output edges (G the loop's sample
//     gaps) from sample 0; corners may fall on midpoints.
//   - kOpenCylinder: a ring of quads between loop 0 and loop 1. Strips: 0 goes around (both
//     loops use it once: equal counts), 1 crosses the height (free). No singularity.
//
// Mapping: the template's domain is a rectangle of the submesh's proportions; the boundary is
// mapped to it by arc length (corners to corners; a corner inside an input edge splits it), the
// interior by a harmonic map with (symmetrised) mean-value weights, bijective since the domain is
// convex (TemplateMapWeights; core/param/harmonic_map.h). The cylinder is first cut along a
// shortest interior edge path between its loops and mapped to a periodic rectangle. The subdivided template is laid out in the domain by transfinite (Coons)
// interpolation of its boundary points, and each vertex is lifted to the surface through its
// triangle (found by walking the parameterised triangles from the previous vertex's; UvLocator
// as the fallback) and barycentric coordinates (so it lies on the input). Boundary vertices are
// exactly the task's samples and midpoints (global ids), in loop order: 2 output edges per
// sample gap. Cost: O(#input triangles) assembly and one sparse Cholesky solve over the
// submesh's interior input vertices (solve_spd()), then O(output) work plus the walks.
// A pure function of its inputs: deterministic, re-entrant, no global state.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/quad/submesh_task.h"
#include "core/stitching/stitching.h"

namespace dcquad {

enum class QuadTemplate {
  kRectangle,     // one loop, 4 corners
  kDisc,          // one loop, no corners given (chosen by count)
  kOpenCylinder,  // two loops, no corners
};

struct TemplateSpec {
  QuadTemplate kind = QuadTemplate::kRectangle;
  // Per boundary loop of the task: indices into task.loops[l] of the samples at the template's
  // corners, increasing. kRectangle: 4 on loop 0; kDisc and kOpenCylinder: none.
  std::vector<std::vector<std::uint32_t>> corners;
};

struct TemplateStrips {
  std::size_t n_strips = 0;
  // Per loop, per side (rectangle: the 4 sides between corners; disc and cylinder: the whole
  // loop as one side): the strips its boundary edges cross, with multiplicities, so that
  // output edges of the side = sum multiplicity * sigma[strip] (StripUse of stitching.h).
  std::vector<std::vector<std::vector<StripUse>>> sides;
  // Per strip: output edges across it implied by the side counts; unset for a free strip (one
  // no boundary edge crosses: the disc's ring, the cylinder's height), chosen from the size field.
  std::vector<std::optional<int>> sigma;
};

// The template's strips for the given per-loop, per-side sample gaps (rectangle: 4 sides on one
// loop; disc: one loop with one entry; cylinder: two loops with one entry each).
// \throw Error(kInvalidInput) if the shape of side_gaps does not fit the kind, a count is < 1,
//        opposite rectangle sides differ, the disc has fewer than 2 gaps, or the cylinder's loops
//        differ.
TemplateStrips template_strips(const TemplateSpec& spec, const std::vector<std::vector<int>>& side_gaps);

enum class TemplateMapWeights {
  kSymmetricMeanValue,  // m_ij + m_ji (positive and symmetric: bijective, one sparse Cholesky)
  kMeanValue,           // Floater's mean-value weights through parameterize_disc() (sparse LU)
};

struct TemplateOptions {
  // Weights of the harmonic map of the submesh to the template's domain.
  TemplateMapWeights map_weights = TemplateMapWeights::kSymmetricMeanValue;
  // Validity: every output quad must have a scaled Jacobian above this, in [-1, 1).
  double min_scaled_jacobian = 0.05;
  // Quality: the template is refused when the relative standard deviation of its quads' corner
  // angles (std / mean, the quality report's angle_rsd) exceeds this, > 0: a patch too skewed for
  // its template (corners far from right angles, sides of very different lengths) is meshed better
  // by the general path. Unset: no such check.
  std::optional<double> max_angle_rsd = 0.25;
  // Disc: half-width of the ring as a fraction of the domain's side, in (0, 0.5).
  double disc_ring_fraction = 0.25;
  // Free strips (output edges across them, >= 1). Unset: the lifted length across the strip
  // divided by the task's edge_length, rounded, at least 1.
  std::optional<int> disc_ring_depth;
  std::optional<int> cylinder_height;
};

// The submesh remeshed as its template. The result's method is "template-rectangle",
// "template-disc" or "template-cylinder".
// \throw Error(kInvalidInput) if the spec does not fit the task (loop count, corner count or
//        order, counts that template_strips() refuses, two corners inside one input edge);
//        Error(kTopology) if the surface is not a disc (rectangle, disc) or an annulus (cylinder);
//        Error(kSolver) if the validity check fails: a quad at or below min_scaled_jacobian, a
//        quad facing against the surface, a quad whose centre or an edge midpoint lies farther
//        than task.max_deviation from the surface (when > 0), a point that cannot be lifted, or
//        the corner angles' RSD above max_angle_rsd. The caller falls back to the general path
//        and reports it.
SubmeshQuads quadrangulate_template(const SubmeshTask& task, const TemplateSpec& spec,
                                    const TemplateOptions& options = {});

}  // namespace dcquad
