#pragma once
// Sharp-feature segmentation (Zhang et al., sec. 3.1, the CAD case): faces are grown into regions
// that no sharp edge crosses (dihedral angle > feature_angle_deg), seeded in face-index order, so
// the result is deterministic. Regions smaller than min_region_area are merged into the neighbour
// they share the longest boundary with. Then every region that is not a topological disc, or is
// larger than the size caps, is bisected (two far-apart seeds, competing Dijkstra growth over the
// face adjacency graph) until every submesh is a disc of bounded size.
//
// Feature curves: sharp edges form chains. A chain end inside the surface (a vertex with one sharp
// edge, off the open boundary) whose shortest path over non-sharp edges to another chain, another
// chain end or the open boundary is at most max_gap_edges mean edge lengths has that path marked
// sharp: short gaps in the feature lines are closed (ends in ascending vertex order; a chain may
// also close onto its own other end). The chain ends left over are *dangling spurs*: they are kept
// region-internal (a spur separates no faces, so region growing goes round its tip; it never
// becomes a submesh boundary) and counted in the result.
// keep_cylinders: an annulus (connected, Euler characteristic 0, two simple boundary loops) within
// the caps is kept whole instead of bisected, so that it can be classified as an open cylinder.
// merge_groups: groups of the submesh ids that the same options give without merge_groups; each
// group becomes one region, which is then bisected again only if it is not a disc (or kept
// annulus) within the caps.
// Thread-safety: re-entrant; no global state.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/mesh_types.h"
#include "core/run_context.h"

namespace dcquad {

struct FeatureSegmentationOptions {
  double feature_angle_deg = 45;           // dihedral angle of a sharp edge (degrees, 0-180)
  double min_region_area = 0;              // regions below this area are merged (input units^2)
  std::size_t max_submesh_faces = 20000;   // bisect submeshes with more input faces than this
  std::optional<double> max_submesh_area;  // bisect submeshes larger than this (input units^2)
  double max_gap_edges = 2;                // close feature gaps up to this many mean edge lengths (0: off)
  bool keep_cylinders = false;             // keep annuli within the caps unsplit (open cylinders)
  std::vector<std::vector<int>> merge_groups;  // user merge list: groups of submesh ids to merge
};

// Which segmentation produced a result (segmentation/segment.h); kAuto is only a request.
enum class SegmentationMethod { kAuto, kFeatures, kSdf };

struct SegmentationResult {
  std::vector<int> face_label;      // #F submesh id per face, ids 0..submesh_count-1
  int submesh_count = 0;
  std::size_t feature_regions = 0;  // regions bounded by sharp edges, before merging/splitting
  std::size_t merged_regions = 0;   // small regions merged into a neighbour
  std::size_t bisections = 0;       // splits made to reach discs of bounded size
  std::size_t gaps_closed = 0;      // feature gaps closed (each a path of edges marked sharp)
  std::size_t dangling_spurs = 0;   // feature chain ends left inside a region (kept region-internal)
  std::vector<char> sharp_edge;     // #E 1 for a feature edge after gap closing (segment_by_features only)
  // Filled by segment_mesh (segmentation/segment.h); the defaults describe segment_by_features.
  SegmentationMethod method = SegmentationMethod::kFeatures;  // the method that ran (never kAuto)
  std::string method_reason;        // why that method (the kAuto rule's figures, or "requested")
  std::size_t proxy_faces = 0;      // faces of the decimated proxy that was segmented (0: no proxy)
  std::size_t balanced_splits = 0;  // parts added by the balance pass (segmentation/balance.h)
};

// \pre mesh is a valid manifold triangle mesh (what repair_mesh gives) with at least one face.
// \throw Error(kCancelled) when the context asks to stop (polled between regions);
//        Error(kInvalidInput) when a merge group names a submesh id that does not exist.
SegmentationResult segment_by_features(const TriMesh& mesh, const FeatureSegmentationOptions& options = {},
                                       const RunContext& context = {});

// The bisection step of segment_by_features on its own: every label region (split first into its
// edge-connected components) that is not a disc or exceeds options.max_submesh_faces /
// max_submesh_area is cut by competing Dijkstra growth until every submesh is a disc of bounded
// size. The other options are ignored. Result ids are renumbered in order of lowest face;
// feature_regions counts the connected input regions, bisections the cuts made.
// \pre face_label.size() == mesh.n_faces(), every label >= 0 (\throw Error(kInvalidInput) otherwise).
// \throw Error(kCancelled) when the context asks to stop.
SegmentationResult split_into_bounded_discs(const TriMesh& mesh, std::vector<int> face_label,
                                            const FeatureSegmentationOptions& options = {},
                                            const RunContext& context = {});

// The user merge list on a finished labelling (of any method): the submeshes of each group
// (ids of face_label) become one region, then split_into_bounded_discs runs with `caps` (its
// max_submesh_faces, max_submesh_area and keep_cylinders), so a merged region that is a disc (or
// a kept annulus) within the caps stays whole. Ids are renumbered in order of lowest face.
// \throw Error(kInvalidInput) for an id that is not a label, or labels not one per face.
SegmentationResult apply_merge_list(const TriMesh& mesh, std::vector<int> face_label,
                                    const std::vector<std::vector<int>>& groups,
                                    const FeatureSegmentationOptions& caps = {}, const RunContext& context = {});

// True if the faces (input face ids) form a topological disc: edge-connected, Euler
// characteristic 1, and one simple boundary loop.
bool is_topological_disc(const TriMesh& mesh, const std::vector<std::uint32_t>& faces);

// Topology of a set of faces (input face ids): edge-connected components, V - E + F, the number
// of boundary loops, and whether every boundary vertex has one outgoing boundary halfedge.
struct RegionTopology {
  int components = 0;
  int euler_characteristic = 0;
  int boundary_loops = 0;
  bool simple_boundary = true;
};
RegionTopology region_topology(const TriMesh& mesh, const std::vector<std::uint32_t>& faces);

// True for an annulus: one component, Euler characteristic 0, two simple boundary loops.
bool is_topological_annulus(const TriMesh& mesh, const std::vector<std::uint32_t>& faces);

}  // namespace dcquad
