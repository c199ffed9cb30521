#pragma once
// Full-quad refinement (the last step of Blossom-Quad's "full quad" mode): every quad is split
// into 4 and every triangle into 3 quads through its edge midpoints and its centre, so a mixed
// quad/triangle mesh becomes all-quad with exactly 2 edges on each former edge. Midpoints of
// boundary edges are taken from the caller (they are shared with the neighbouring submesh);
// interior midpoints and centres are projected onto the input surface.
// Thread-safety: re-entrant; no global state.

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

// `polygons` are quads and triangles over the vertices of `mesh`; `vertex_global_id` has one
// entry per vertex (-1 for interior vertices). Results keep the polygons' orientation.
// \throw Error(kInternal) if a boundary edge has no shared midpoint.
SubmeshQuads refine_to_quads(const TriMesh& mesh, const std::vector<std::int64_t>& vertex_global_id,
                             const std::vector<std::vector<std::uint32_t>>& polygons,
                             const BoundaryMidpointLookup& boundary_midpoint, const TriangleBVH& surface);

}  // namespace dcquad
