#pragma once
// The fields stage of remesh() (Zhang et al., sec. 3.2, step 2; issue 4): the size field and the
// cross field on the whole input, after segmentation, and their restriction to each submesh task.
//  - Size: SizeField (core/fields/size_field.h: uniform, curvature-adaptive or a user density),
//    rescaled to the output edge length the pipeline works in; with `anisotropic`, the (mu, eta)
//    of the curl minimisation (core/fields/anisotropic_size.h) on the cross field.
//  - Cross field: compute_cross_field on the whole mesh with every partition curve as a hard
//    constraint (its faces fixed to the curve, as the open boundary is), so the field inside a
//    submesh depends only on that submesh's triangles: the global field restricted to a submesh
//    equals the field of the submesh alone (up to round-off; a test checks it). It is computed when
//    a stage uses it (anisotropic sizes, the frontal L-infinity placement, the wave method), and its
//    singularities are reported.
// The stitching's continuous counts read the sizes along each curve: the isotropic size, or with
// anisotropic sizes the metric length along the curve, |t| / sqrt((t.X / mu)^2 + (t.Y / eta)^2).
// Thread-safety: re-entrant; deterministic (serial solves).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/fields/anisotropic_size.h"
#include "core/fields/cross_field.h"
#include "core/fields/size_field.h"
#include "core/mesh/indexed_mesh.h"
#include "core/mesh/partition.h"
#include "core/quad/submesh_task.h"

namespace dcquad {

struct FieldStageOptions {
  bool cross_field = false;  // compute the cross field (implied by anisotropic)
  bool anisotropic = false;  // (mu, eta) by curl minimisation
  CrossFieldOptions cross;
  AnisotropicSizeOptions curl;
};

// The fields in the pipeline's output units: `scale` maps the size field's h to the task's
// edge_length (remesh() works in half the coarse triangle edge).
struct FieldStage {
  bool adaptive = false;                       // vertex sizes vary (non-uniform size field mode)
  std::vector<double> vertex_size;             // #V output edge length per input vertex
  std::optional<CrossField> cross;             // per input face
  std::optional<AnisotropicSizeField> curl;    // per input face, in the size field's units
  std::vector<std::array<double, 2>> face_size;  // #F (mu, eta) in output units (anisotropic only)
  // The faces on either side (-1: none) of every curve edge, by edge key (anisotropic only).
  std::unordered_map<std::uint64_t, std::array<std::int64_t, 2>> curve_edge_faces;
};

// \pre `size` from compute_size_field on `mesh` (per-vertex h), `partition` built on the same
//      mesh (same vertex and face ids), scale > 0.
// \throw as compute_cross_field and minimise_curl.
FieldStage compute_field_stage(const IndexedMesh& mesh, const Partition& partition, const SizeField& size,
                               double scale, const FieldStageOptions& options);

// The sizes along a curve's polyline (one per curve vertex) for stitching_target().
std::vector<double> curve_sizes(const IndexedMesh& mesh, const FieldStage& fields, const Curve& curve);

// Fills task.vertex_size, face_size and face_direction from the fields. `faces` are the task's
// input faces in task order, `local_vertex` maps the task's local vertex ids to input ids. Only
// what varies is filled: a uniform isotropic field leaves the task's fields empty.
void restrict_fields(const FieldStage& fields, const std::vector<std::uint32_t>& faces,
                     const std::vector<std::uint32_t>& local_vertex, SubmeshTask& task);

// A digest of what restrict_fields() put into a task besides its geometry (the sizes, quantised
// to 1e-6 of `reference`, and, when the task has directions, the cross-field options): part of
// the submesh's identity for the result cache. The directions themselves are not hashed: they
// are a function of the submesh's geometry and those options (see above).
std::string hash_task_fields(const SubmeshTask& task, double reference, const CrossFieldOptions& cross);

}  // namespace dcquad
