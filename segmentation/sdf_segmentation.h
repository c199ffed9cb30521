#pragma once
// Organic segmentation by the Shape Diameter Function (Shapira, Shamir, Cohen-Or, "Consistent mesh
// partitioning and skeletonisation using the shape diameter function", 2008), the tool Zhang et
// al. used (sec. 6, "Segmentation and analysis"). The SDF of a face is the mean length of rays
// cast inwards in a cone around its inner normal; a k-cluster Gaussian mixture of the
// log-normalised SDF values and an alpha-expansion graph cut (smoothing_lambda) give the parts.
// The implementation is CGAL 5.5's `sdf_values` + `segmentation_from_sdf_values` on a copy of the
// mesh (CGAL::Surface_mesh). Both are deterministic: the ray cone is sampled on a fixed pattern
// and the clustering uses CGAL's fixed default seed (tests check two runs give the same labels).
// Then: parts under min_part_fraction of the area are merged into the neighbour with the longest
// shared boundary, cut boundaries are smoothed (segmentation/label_ops.h), and every part that is
// not a disc (or, with keep_cylinders, an annulus) or exceeds the caps is bisected
// (split_into_bounded_discs).
// Cost: O(F · rays · log F); measured about 14 µs of CPU per face and ray on this machine kind
// (a 20K-face proxy with 25 rays: ~7 s CPU, segmentation and disc split included).
// Thread-safety: re-entrant; no global state; single-threaded.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/mesh/mesh_types.h"
#include "core/run_context.h"
#include "segmentation/feature_segmentation.h"

namespace dcquad {

struct SdfSegmentationOptions {
  std::size_t clusters = 5;             // Gaussian clusters of SDF values (>= 1; CGAL's default 5)
  double smoothing_lambda = 0.26;       // weight of the graph cut's boundary term, in [0, 1] (CGAL's 0.26)
  double cone_angle_deg = 120;          // opening angle of each face's ray cone, in (0, 180) (CGAL's 2π/3)
  std::size_t rays = 25;                // rays per face (>= 1; CGAL's default 25)
  double min_part_fraction = 0.005;     // parts under this fraction of the total area are merged, in [0, 1)
  int boundary_smoothing_passes = 4;    // passes of smooth_label_boundaries (0: none)
  std::size_t max_submesh_faces = 20000;   // bisect submeshes with more faces than this (>= 1)
  std::optional<double> max_submesh_area;  // bisect submeshes larger than this (input units^2, > 0)
  bool keep_cylinders = false;             // keep annuli within the caps unsplit (open cylinders)
};

// Raw CGAL SDF values, one per face, post-processed (hole-filled, bilateral-smoothed) and
// normalised to [0, 1]. \pre as segment_by_sdf. \throw Error(kInvalidInput) for bad options.
std::vector<double> compute_sdf_values(const TriMesh& mesh, const SdfSegmentationOptions& options = {});

// The result's method is kSdf; feature_regions is the number of connected SDF segments CGAL
// returned, merged_regions the small parts merged, bisections the cuts to bounded discs.
// \pre mesh is a valid manifold triangle mesh (what repair_mesh gives) with at least one face.
// \throw Error(kInvalidInput) for options out of range or an empty mesh; Error(kCancelled) when
// the context asks to stop (polled between steps).
SegmentationResult segment_by_sdf(const TriMesh& mesh, const SdfSegmentationOptions& options = {},
                                  const RunContext& context = {});

}  // namespace dcquad
