#pragma once
// Merge (Zhang et al., step 5): the per-submesh quad meshes become one conforming mesh by
// identifying their shared curve points (global ids). Since both sides of every curve use the
// same points, the result has no T-junction and no duplicate vertex. Checked here: no directed
// edge is used twice (pieces overlapping or oriented against each other). A T-junction would
// leave boundary edges inside the surface: the driver counts every curve's output edges against
// kappa and the report's quality counts boundary edges, so it cannot pass unseen.
// Thread-safety: re-entrant; no global state.

#include <vector>

#include "core/mesh/indexed_mesh.h"
#include "core/quad/submesh_task.h"

namespace dcquad {

struct MergedMesh {
  IndexedMesh mesh;               // shared points first (by global id), then each part's own points
  std::vector<int> vertex_owner;  // #V: submesh index owning the vertex, or -1 for shared points
};

// `shared_points[g]` is the position of global id g; parts in submesh order. Faces come in part
// order, each part's quads then its triangles (quad-dominant parts), so a mixed mesh results.
// \throw Error(kInternal) if a part names an unknown global id or the result does not conform.
MergedMesh merge_submeshes(const std::vector<Vec3>& shared_points, const std::vector<SubmeshQuads>& parts);

}  // namespace dcquad
