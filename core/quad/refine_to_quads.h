#pragma once
// Full-quad refinement (the last step of Blossom-Quad's "full quad" mode): every quad is split
// into 4 and every triangle into 3 quads through its edge midpoints and its centre, so a mixed
// quad/triangle mesh becomes all-quad with exactly 2 edges on each former edge. Midpoints of
// boundary edges are taken from the caller (they are shared with the neighbouring submesh);
// interior midpoints and centres are projected onto the input surface.
// The shared midpoints lie on the curves, not on the coarse chords, so the coarse polygons do not
// see the curve's true shape; two repairs use it (issue 9: folded quads along CAD curves):
//  - a quad that is a boundary sample's only polygon (both of its edges there are boundary edges)
//    is refined as its two triangles, split through that sample, when the shared midpoints make
//    the sample's corner wider than max_boundary_corner_deg (its one output quad there would be
//    nearly flat) and the two corners of the split are both better than that one;
//  - a triangle that is a boundary sample's only polygon (an ear), under the same corner test,
//    is split with the polygon across its third edge through that edge's (projected) midpoint,
//    which becomes a coarse point: the sample gets two polygons;
//  - where a curve bends between two samples, its midpoint lies inside the coarse polygon and
//    folds the refined quads if the centre stays at the centroid: the centre follows the shared
//    midpoints' offsets from their chords (a quad's by half, the centre of the Coons patch
//    through its corners and midpoints; a triangle's by a third, the centroid of its midpoints).
// Thread-safety: re-entrant; no global state; deterministic.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/geometry/triangle_bvh.h"
#include "core/mesh/mesh_types.h"
#include "core/quad/submesh_task.h"

namespace dcquad {

// Returns the shared midpoint of the boundary edge between the points with global ids a and b
// (in either order), or nothing if (a, b) is not a boundary edge.
using BoundaryMidpointLookup = std::function<std::optional<SharedPoint>(std::uint32_t a, std::uint32_t b)>;

struct RefineToQuadsOptions {
  // A quad alone at a boundary sample is refined as two triangles when the sample's output
  // corner (between its two shared midpoints) is wider than this, in degrees (90..180; 180: never).
  double max_boundary_corner_deg = 150;
};

// `polygons` are quads and triangles over the vertices of `mesh`; `vertex_global_id` has one
// entry per vertex (-1 for interior vertices). Results keep the polygons' orientation.
// \throw Error(kInternal) if a boundary edge has no shared midpoint, or a polygon is not a
//        triangle or a quad.
SubmeshQuads refine_to_quads(const TriMesh& mesh, const std::vector<std::int64_t>& vertex_global_id,
                             const std::vector<std::vector<std::uint32_t>>& polygons,
                             const BoundaryMidpointLookup& boundary_midpoint, const TriangleBVH& surface,
                             const RefineToQuadsOptions& options = {});

}  // namespace dcquad
