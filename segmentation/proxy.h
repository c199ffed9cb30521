#pragma once
// Segmentation of huge inputs through a simplified proxy (Zhang et al., sec. 6: "for large complex
// models, we use a simplified proxy to perform the segmentation task, then map the result back to
// the original mesh and smooth the cutting boundaries"). Steps:
//   1. decimate a copy to about target_faces faces, by one of three ProxyDecimator choices:
//      kClusterThenQuadricRounds (default): when the input has at least 16 x target_faces faces,
//        vertex clustering first, done by legal edge collapses on plain arrays (no half-edge
//        structure): on a uniform grid sized for about 8 x target_faces faces, every edge whose
//        endpoints share a cell is collapsed (faces in index order) into the endpoint of lower
//        summed quadric error, if the link condition holds, a boundary vertex only goes along a
//        boundary edge, and no face turns by more than 60° or becomes a sliver; so the topology
//        is kept, unlike Rossignac-Borrel clustering of a soup. Then kQuadricRounds on that ~10x
//        smaller mesh, with the accumulated quadrics. Smaller inputs go straight to
//        kQuadricRounds. Vertices of the proxy are input vertices (none is moved);
//      kQuadricRounds: Garland-Heckbert quadric error metrics, in rounds: each round
//        rates every edge once (the cheaper of its two halfedge collapses, into an endpoint),
//        sorts them, and collapses greedily in that order (a vertex that received a collapse
//        is not removed in the same round: its cost is stale), refusing
//        OpenMesh's illegal collapses (is_collapse_ok) and those that turn a face by more than
//        60° or make a sliver. No heap: ~1 µs per collapse, against ~50 µs with OpenMesh's Decimater here;
//      kOpenMeshDecimater: OpenMesh's DecimaterT with ModQuadricT + ModNormalFlippingT (exact
//        greedy order; measured > 80 s CPU on the 2.88M-face benchmark input, so not the default);
//   2. segment the proxy with the caller's segmenter (features or SDF), given the face cap scaled
//      by proxy/full face counts;
//   3. map back: each full face takes the label of the proxy face nearest its centroid
//      (core/geometry/triangle_bvh.h);
//   4. connect (reassign_islands, segmentation/label_ops.h): stray label islands join neighbours;
//   5. smooth the cut boundaries (segmentation/label_ops.h) and connect again;
//   6. make every submesh a disc (or, with keep_cylinders, an annulus) within the caps on the
//      full mesh (split_into_bounded_discs).
// Deterministic: every step visits faces in index order and the decimater's heap breaks ties by
// handle. Thread-safety: re-entrant; single-threaded; the input mesh is not modified.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "core/mesh/mesh_types.h"
#include "core/run_context.h"
#include "segmentation/feature_segmentation.h"

namespace dcquad {

enum class ProxyDecimator { kClusterThenQuadricRounds, kQuadricRounds, kOpenMeshDecimater };

struct ProxyOptions {
  std::size_t target_faces = 50000;        // faces of the decimated proxy (>= 100)
  ProxyDecimator decimator = ProxyDecimator::kClusterThenQuadricRounds;  // see step 1
  int boundary_smoothing_passes = 4;       // smooth_label_boundaries passes on the full mesh (0: none)
  bool make_discs = true;                  // step 6 (false: the caller does it)
  std::size_t max_submesh_faces = 20000;   // full-mesh cap on faces per submesh (>= 1)
  std::optional<double> max_submesh_area;  // full-mesh cap on area per submesh (input units^2, > 0)
  bool keep_cylinders = false;             // step 6 keeps annuli within the caps whole
};

// Wall time of each step, in milliseconds.
struct ProxyTimings {
  double decimate = 0, segment = 0, map_back = 0, connect = 0, smooth = 0, discs = 0;
};

struct ProxySegmentationResult {
  SegmentationResult segmentation;  // on the full mesh; proxy_faces is set
  ProxyTimings timings_ms;
  std::size_t islands = 0;          // stray label pieces reassigned (both connect steps)
  std::size_t smoothed_faces = 0;   // faces moved by boundary smoothing
};

// Segments the proxy; receives the proxy and the face cap scaled to it (>= 1).
using ProxySegmenter = std::function<SegmentationResult(const TriMesh& proxy, std::size_t max_proxy_faces)>;

// \pre mesh is a valid manifold triangle mesh with at least one face; segment returns one label
// per proxy face. \throw Error(kInvalidInput) for options out of range or a segmenter result of
// the wrong size; Error(kCancelled) when the context asks to stop (polled between steps).
ProxySegmentationResult segment_with_proxy(const TriMesh& mesh, const ProxySegmenter& segment,
                                           const ProxyOptions& options = {}, const RunContext& context = {});

// Step 1 alone: a decimated, garbage-collected copy with at most max(target_faces, what the
// decimater can reach) faces. \throw Error(kInvalidInput) if target_faces < 100.
TriMesh decimate_copy(const TriMesh& mesh, std::size_t target_faces,
                      ProxyDecimator decimator = ProxyDecimator::kClusterThenQuadricRounds);

// Step 3 alone: for each face of `to`, the label of the face of `from` nearest its centroid.
// \pre from_labels.size() == from.n_faces() (\throw Error(kInvalidInput) otherwise), from has faces.
std::vector<int> transfer_labels(const TriMesh& from, const std::vector<int>& from_labels, const TriMesh& to);

}  // namespace dcquad
