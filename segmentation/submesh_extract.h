#pragma once
// Submeshes as meshes of their own, and the interfaces between adjacent submeshes (Zhang et al.,
// sec. 3: each submesh is remeshed on its own; neighbours meet along their shared curves).
//
// extract_submesh copies a set of input faces into a new TriMesh with local ids and keeps the
// local-to-parent maps: local vertices are numbered in ascending input-vertex order, local faces
// in ascending input-face order. build_interfaces lists, for every pair of submeshes that share
// at least one curve of a Partition, those curves as vertex chains oriented with the lower id on
// the left, with their end vertices (the partition nodes; the same vertex twice for a closed curve).
// Thread-safety: re-entrant; no global state.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/mesh/mesh_types.h"
#include "core/mesh/partition.h"

namespace dcquad {

struct ExtractedSubmesh {
  TriMesh mesh;                                 // the faces as their own mesh, local ids
  std::vector<std::uint32_t> vertex_to_parent;  // #V_local: input vertex id, ascending
  std::vector<std::uint32_t> face_to_parent;    // #F_local: input face id, ascending
};

// \pre every id < mesh.n_faces() (\throw Error(kInvalidInput) otherwise); duplicates are ignored.
// \throw Error(kTopology) if OpenMesh refuses a face (the subset is non-manifold at a vertex).
ExtractedSubmesh extract_submesh(const TriMesh& mesh, const std::vector<std::uint32_t>& faces);

// The local id of an input vertex in an extracted submesh, if the submesh has it (binary search).
std::optional<std::uint32_t> local_vertex(const ExtractedSubmesh& submesh, std::uint32_t parent_vertex);

struct SubmeshInterface {
  std::array<int, 2> submeshes{};                    // [a, b], a < b, both >= 0
  std::vector<std::uint32_t> curves;                 // curve ids of the Partition, ascending
  std::vector<std::vector<std::uint32_t>> chains;    // per curve: input vertex ids, a on the left
  std::vector<std::array<std::uint32_t, 2>> ends;    // per curve: first and last vertex of the chain
};

// All interfaces of a partition, ordered by (a, b). Curves on the open boundary belong to none.
std::vector<SubmeshInterface> build_interfaces(const Partition& partition);

}  // namespace dcquad
