#pragma once
// Sharp-feature segmentation (Zhang et al., sec. 3.1, the CAD case): faces are grown into regions
// that no sharp edge crosses (dihedral angle > feature_angle_deg), seeded in face-index order, so
// the result is deterministic. Regions smaller than min_region_area are merged into the neighbour
// they share the longest boundary with. Then every region that is not a topological disc, or is
// larger than the size caps, is bisected (two far-apart seeds, competing Dijkstra growth over the
// face adjacency graph) until every submesh is a disc of bounded size.
// Thread-safety: re-entrant; no global state.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/mesh/mesh_types.h"
#include "core/run_context.h"

namespace dcquad {

struct FeatureSegmentationOptions {
  double feature_angle_deg = 45;           // dihedral angle of a sharp edge (degrees, 0-180)
  double min_region_area = 0;              // regions below this area are merged (input units^2)
  std::size_t max_submesh_faces = 20000;   // bisect submeshes with more input faces than this
  std::optional<double> max_submesh_area;  // bisect submeshes larger than this (input units^2)
};

struct SegmentationResult {
  std::vector<int> face_label;      // #F submesh id per face, ids 0..submesh_count-1
  int submesh_count = 0;
  std::size_t feature_regions = 0;  // regions bounded by sharp edges, before merging/splitting
  std::size_t merged_regions = 0;   // small regions merged into a neighbour
  std::size_t bisections = 0;       // splits made to reach discs of bounded size
};

// \pre mesh is a valid manifold triangle mesh (what repair_mesh gives) with at least one face.
// \throw Error(kCancelled) when the context asks to stop (polled between regions).
SegmentationResult segment_by_features(const TriMesh& mesh, const FeatureSegmentationOptions& options = {},
                                       const RunContext& context = {});

// True if the faces (input face ids) form a topological disc: edge-connected, Euler
// characteristic 1, and one simple boundary loop.
bool is_topological_disc(const TriMesh& mesh, const std::vector<std::uint32_t>& faces);

}  // namespace dcquad
