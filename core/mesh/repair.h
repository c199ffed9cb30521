#pragma once
// Input validation and safe repair: the policy between reading a file and remeshing it.
//
// repair_mesh runs, in this order:
//   1. Checks, refused with Error(kInvalidInput): malformed face_offsets; an empty mesh ("empty
//      mesh: 0 faces"); a face with < 3 vertices; a vertex index out of range; NaN/Inf coordinates
//      on a vertex some face uses (unused vertices may hold anything); with require_triangles, a
//      face with > 3 vertices. More than 2^32-2 vertices: Error(kResourceExhausted).
//   2. Unreferenced vertices are removed.
//   3. Vertices with bit-identical coordinates are welded (-0.0 == 0.0; no tolerance). The lowest
//      input index of a group represents it; output vertices keep the input order.
//   4. Degenerate faces are dropped: a repeated vertex (after welding), or zero area (the vector
//      area is exactly zero or below 1e-14 times the squared longest edge). Then duplicate faces
//      (same vertex set, whatever the order or orientation): the first one is kept. If no face is
//      left: Error(kInvalidInput) "empty mesh after repair".
//   5. An undirected edge used by 3+ faces: refused with Error(kTopology).
//   6. Non-manifold vertices are split: one vertex per fan (the faces around a vertex connected
//      through edges at it). The fan holding the vertex's first corner keeps its index; the other
//      fans get copies of the position, appended after all other vertices in the order of
//      their first faces (within one face, in vertex order: orientation does not change it).
//   7. Orientation, per component (faces connected through edges): from the lowest face, which is
//      kept as it is, neighbours are flipped so that every interior edge is traversed once in each
//      direction; if impossible (Moebius-like): Error(kTopology). A closed component (no boundary
//      edge) with negative signed volume is then flipped as a whole (outward). A face is flipped
//      as (v0, v1, ..., vn-1) -> (v0, vn-1, ..., v1).
// Faces keep their input order (minus the dropped ones). Vertices that dropped faces leave
// unused are removed too.
//
// Repairs are counted by what changed between input and output, so that repairing a repaired
// mesh reports nothing and returns the same mesh (welding in step 3 merges the copies that step 6
// made, and step 6 splits them again):
//   "unreferenced_vertices":      input vertices no output face uses (steps 2 and 4);
//   "welded_vertices":            sum over output vertices of (number of input vertices merged
//                                 into it - 1);
//   "degenerate_faces", "duplicate_faces": faces dropped in step 4;
//   "split_nonmanifold_vertices": input vertices whose faces now use 2 or more output vertices
//                                 (a pinch point made of unwelded copies counts as welded, not
//                                 as split);
//   "flipped_faces":              faces whose vertex order was reversed.
//
// Error messages name the problem, the count and the first offending element by its input index,
// e.g. "non-manifold edges: 242 edges are shared by 3 or more faces; first: edge (v1017, v1018)
// at (0.1, 0.2, 0.3), shared by 4 faces" (a welded vertex is named by its lowest input index;
// an edge's position is its midpoint; "first" is the edge with the lowest vertex indices).
// Cost: O(n log n) time, O(n) memory; about 1 s for 3M triangles.
// Thread-safety: re-entrant; no global state.

#include <cstddef>
#include <string>
#include <vector>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct RepairOptions {
  bool require_triangles = true;  // refuse polygons of degree > 3 (the pipeline takes triangles)
  bool weld_duplicates = true;    // weld vertices with bit-identical coordinates
};

struct Repair {
  std::string kind;   // "unreferenced_vertices", "welded_vertices", "degenerate_faces",
                      // "duplicate_faces", "split_nonmanifold_vertices", "flipped_faces"
  std::size_t count;  // how many elements it touched (see above)
};

struct RepairResult {
  IndexedMesh mesh;             // valid: manifold, consistently oriented, no degenerate faces
  std::vector<Repair> repairs;  // only repairs with count > 0, in the order above
};

// \pre  nothing: any soup is accepted and either repaired or refused.
// \throw Error(kInvalidInput | kTopology | kResourceExhausted) as described above.
RepairResult repair_mesh(const IndexedMesh& input, const RepairOptions& options = {});

}  // namespace dcquad
