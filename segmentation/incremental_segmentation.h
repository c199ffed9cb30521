#pragma once
// Incremental segmentation (issue 13): after a local edit, keep the previous run's partition away
// from the edit, so that the unchanged submeshes come out with the same faces, the same boundary
// curves and so the same identities (core/pipeline/submesh_hash.h), and are reused.
//
// A face is recognised across runs by a key of its quantised corner positions (independent of
// vertex and face order, and of where the triangle's vertex list starts; the orientation counts).
// The previous run stores, per face, its key and its submesh id (FacePartitionRecord). In the new
// run, a face whose key is in the record is *matched* and keeps its previous submesh; the other
// faces (new or moved) are *changed*:
//   1. every changed face takes the submesh of a matched neighbour in a submesh that lost faces,
//      grown breadth-first from those matched faces (ascending face id) across non-sharp edges
//      only (dihedral angle at most feature_angle_deg), so an edit inside a submesh stays inside
//      it; untouched submeshes (none of their faces changed) do not grow;
//   2. changed faces that no such growth reaches (a new feature, walled off by sharp edges) are
//      grown into new regions over non-sharp edges; a new region smaller than min_region_area is
//      merged into the neighbour it shares the longest boundary with (a submesh that changed or a
//      new region first, an untouched one only when there is no other);
//   3. split_into_bounded_discs (segmentation/feature_segmentation.h) with the options' caps,
//      which leaves every untouched previous submesh whole (it was a disc within the same caps)
//      and bisects any region the edit made a non-disc or too large.
// The result has the invariants of segment_by_features (every submesh an edge-connected disc
// within the caps, ids renumbered in order of lowest face), so build_partition accepts it. Not
// done on the changed faces: feature gap closing (a feature line with a gap inside the changed
// region may leave a region that step 3 bisects instead).
// Deterministic: depends only on the mesh, the keys, the record and the options.
// Thread-safety: re-entrant; no global state.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh_types.h"
#include "core/run_context.h"
#include "segmentation/feature_segmentation.h"

namespace dcquad {

// #F: one 64-bit key per face from its three corner positions rounded to multiples of
// `tolerance` (remesh() uses 1e-6 x the bounding-box diagonal). Two faces with the same corners in
// the same cyclic order have the same key.
// \throw Error(kInvalidInput) if the tolerance is not positive or a coordinate is out of range for it.
std::vector<std::uint64_t> face_position_keys(const TriMesh& mesh, double tolerance);

// The partition of a run, as the next incremental run needs it. Keys ascending and unique: a key
// that two faces share (a duplicated triangle) is left out, so such faces count as changed.
struct FacePartitionRecord {
  std::string options;               // digest of the options that decided the partition (the caller's)
  std::vector<std::uint64_t> keys;   // ascending, unique
  std::vector<std::int32_t> labels;  // #keys: submesh id of the face with that key (>= 0)
};

// The record of a labelling: `keys` and `labels` are #F (face_position_keys, face labels).
// \throw Error(kInvalidInput) if the sizes differ or a label is negative.
FacePartitionRecord make_partition_record(const std::vector<std::uint64_t>& keys, const std::vector<int>& labels,
                                          std::string options_digest);

// #F: the submesh each face had in `previous` (the label of its key), or -1 for a face whose key
// is not in the record (new or moved). What remesh() uses to tell which previous submesh a new
// one continues and which of its faces changed (core/pipeline/patch_remesh.h).
// \throw Error(kInvalidInput) if the record's sizes differ.
std::vector<std::int32_t> previous_face_labels(const std::vector<std::uint64_t>& keys,
                                               const FacePartitionRecord& previous);

struct IncrementalSegmentationResult {
  SegmentationResult segmentation;    // face_label, submesh_count, bisections (the other counts 0)
  std::size_t matched_faces = 0;      // faces found in the record
  std::size_t changed_faces = 0;      // faces not found (new or moved)
  std::size_t kept_submeshes = 0;     // previous submeshes none of whose faces changed
  std::size_t changed_submeshes = 0;  // previous submeshes present in the new mesh that lost faces
  std::size_t new_regions = 0;        // regions of changed faces no previous submesh reached
};

// The segmentation of `mesh` that keeps `previous` away from the edit (steps above). `options`
// are those of segment_by_features (feature_angle_deg, min_region_area and the caps are used).
// \pre keys == face_position_keys(mesh, tolerance) with the tolerance of the record's run; mesh
//      valid, manifold, with at least one face (what repair_mesh gives).
// \throw Error(kInvalidInput) if keys is not #F or the record's sizes differ; Error(kCancelled)
//        when the context asks to stop.
IncrementalSegmentationResult segment_incrementally(const TriMesh& mesh, const std::vector<std::uint64_t>& keys,
                                                    const FacePartitionRecord& previous,
                                                    const FeatureSegmentationOptions& options,
                                                    const RunContext& context = {});

}  // namespace dcquad
