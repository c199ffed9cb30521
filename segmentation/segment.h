#pragma once
// segment_mesh: the one entry point of step 1 of the divide-and-conquer method (Zhang et al.,
// sec. 3.1 and sec. 6). It picks the method, runs it on the mesh or on a decimated proxy, and
// balances the submeshes for the worker pool:
//   1. method: kFeatures (sharp-feature regions, segmentation/feature_segmentation.h) or kSdf
//      (Shape Diameter Function parts, segmentation/sdf_segmentation.h); kAuto applies the rule of
//      choose_segmentation_method below;
//   2. the method's own disc split runs without a size cap; the balance pass
//      (segmentation/balance.h) runs last and applies the caps (METIS by default), ending with
//      every submesh a disc within max_submesh_faces / max_submesh_area; with keep_cylinders
//      (or features.keep_cylinders), annuli within the caps stay whole through every step, for
//      every method (open cylinders for classify_submeshes);
//   3. huge inputs (more faces than proxy_above_faces for the method) run 1-2 on a proxy
//      (segmentation/proxy.h), with the face cap scaled by proxy/full faces and both caps by
//      proxy_cap_margin; the labels are mapped back, connected, smoothed, and the proxy's final
//      step (split_into_bounded_discs with the full caps) makes every submesh a disc within the
//      caps on the full mesh (its cuts count in balanced_splits).
// The result records the method that ran and why, the proxy size (0: none) and the parts the
// balance pass added. Deterministic; no dependence on thread count (single-threaded).
// Thread-safety: re-entrant; no global state.

#include <cstddef>
#include <optional>
#include <string>

#include "core/mesh/mesh_types.h"
#include "core/run_context.h"
#include "segmentation/balance.h"
#include "segmentation/feature_segmentation.h"
#include "segmentation/proxy.h"
#include "segmentation/sdf_segmentation.h"

namespace dcquad {

// The kAuto rule. Feature regions are grown between sharp edges (dihedral > features'
// feature_angle_deg). The input is CAD-like if
//   (a) sharp_bounded_fraction >= cad_min_bounded_fraction: the share of the area in feature
//       regions other than the largest one, counting only regions of at least
//       min_region_fraction of the area (noise on scans makes tiny regions, not big ones); or
//   (b) right_angle_fraction >= cad_min_right_angle_fraction and sharp_length_ratio >=
//       cad_min_sharp_length: most of the sharp edge length has a dihedral angle within
//       right_angle_tolerance_deg of 90°, and there is a real amount of it (sharp length divided by
//       the square root of the area).
// Otherwise it is organic.
struct AutoRuleOptions {
  double min_region_fraction = 0.005;        // regions below this share of the area are noise, in [0, 1)
  double cad_min_bounded_fraction = 0.2;     // threshold of (a), in (0, 1]
  double right_angle_tolerance_deg = 20;     // half-width of the "near 90°" band, degrees in (0, 90)
  double cad_min_right_angle_fraction = 0.5; // threshold of (b), in (0, 1]
  double cad_min_sharp_length = 2;           // threshold of (b) on sharp length / sqrt(area), >= 0
};

struct MethodChoice {
  SegmentationMethod method = SegmentationMethod::kFeatures;  // kFeatures or kSdf
  std::string reason;                 // the rule and its figures, or "requested"
  double sharp_bounded_fraction = 0;  // figure (a)
  double right_angle_fraction = 0;    // figure (b): share of sharp length near 90°
  double sharp_length_ratio = 0;      // sharp edge length / sqrt(area)
};

struct SegmentOptions {
  SegmentationMethod method = SegmentationMethod::kAuto;
  FeatureSegmentationOptions features;   // kFeatures; its feature_angle_deg also drives the kAuto rule
  SdfSegmentationOptions sdf;            // kSdf (its caps are ignored: the balance pass applies them)
  bool keep_cylinders = false;           // every method, proxy and balance keep annuli within the caps
                                         // whole; features.keep_cylinders or sdf.keep_cylinders does too
  AutoRuleOptions auto_rule;
  std::size_t max_submesh_faces = 20000;    // cap on faces per submesh (>= 1)
  std::optional<double> max_submesh_area;   // cap on area per submesh (input units^2, > 0)
  // Segment on a proxy above this many faces (std::nullopt: never), per method: SDF costs about
  // 14 µs of CPU per face and ray, so it goes through a proxy much earlier.
  std::optional<std::size_t> proxy_above_faces_features = 200000;
  std::optional<std::size_t> proxy_above_faces_sdf = 60000;
  std::size_t proxy_faces_features = 50000;   // proxy size for kFeatures (>= 100)
  std::size_t proxy_faces_sdf = 20000;        // proxy size for kSdf (>= 100)
  double proxy_cap_margin = 0.9;              // proxy caps = full caps x this, in (0, 1]
  int proxy_smoothing_passes = 4;             // boundary smoothing on the full mesh after map-back
  BalanceSplitter balance_splitter = BalanceSplitter::kMetis;
  double balance_imbalance = 0.05;            // BalanceOptions::imbalance
  int seed = 1;                               // METIS seed
};

// The kAuto rule on a mesh (or the requested method with reason "requested").
// \pre mesh has at least one face (\throw Error(kInvalidInput) otherwise, or for bad options).
MethodChoice choose_segmentation_method(const TriMesh& mesh, const SegmentOptions& options = {});

// \pre mesh is a valid manifold triangle mesh (what repair_mesh gives) with at least one face.
// \throw Error(kInvalidInput) for options out of range; Error(kSolver) if METIS fails;
// Error(kCancelled) when the context asks to stop (polled between steps).
SegmentationResult segment_mesh(const TriMesh& mesh, const SegmentOptions& options = {},
                                const RunContext& context = {});

// "auto", "features" or "sdf".
const char* segmentation_method_name(SegmentationMethod method);

}  // namespace dcquad
