#pragma once
// Partition of a triangle mesh into submeshes and the curve network between them — the data that
// segmentation hands to stitching and to the per-submesh quadrangulators (Zhang et al., sec. 3).
//
// A *curve* is a maximal chain of edges that separate the same two submeshes (or a submesh and
// the open boundary) and have no *node* inside. Nodes are vertices where the separating edges do
// not continue as one chain of one pair (3+ submeshes meet, a curve meets the open boundary), and
// feature corners: vertices where a chain of sharp edges turns by more than corner_angle_deg.
// A closed chain with no node becomes a closed curve starting and ending at its lowest vertex.
// Each submesh boundary loop is the cyclic list of the curves it uses, with orientation, such that
// the submesh lies on the left (counter-clockwise seen from outside).
// Thread-safety: re-entrant; no global state.

#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace dcquad {

inline constexpr int kOpenBoundary = -1;  // the "submesh" on the far side of an open boundary

struct Curve {
  std::array<int, 2> submeshes{};       // [left, right] along vertices order; right may be -1
  std::vector<std::uint32_t> vertices;  // input vertex ids; closed curves repeat the first at end
  bool closed = false;
  bool feature = false;  // every edge is a sharp feature edge (or open boundary)
  double length = 0;     // polyline length, in the input's units
};

struct CurveUse {
  std::uint32_t curve;
  bool reversed;  // the loop walks the curve from its last vertex to its first
};

struct SubmeshInfo {
  std::vector<std::uint32_t> faces;            // input face ids, ascending
  std::vector<std::vector<CurveUse>> loops;    // boundary loops (a disc has exactly one)
  double area = 0;
  int euler_characteristic = 0;                // V - E + F of the submesh
};

struct Partition {
  std::vector<int> face_label;        // #F: submesh id of each input face
  std::vector<SubmeshInfo> submeshes; // by id
  std::vector<Curve> curves;          // by id, in a deterministic order
};

struct PartitionOptions {
  double feature_angle_deg = 45;  // dihedral angle above which an edge is sharp (degrees, 0-180)
  double corner_angle_deg = 40;   // turning angle of a sharp chain that makes a node (degrees)
};

// Builds the curve network of a labelling. \pre labels in [0, n) with every label used, mesh
// manifold. \throw Error(kInternal) if a submesh boundary cannot be chained into loops.
Partition build_partition(const TriMesh& mesh, std::vector<int> face_label,
                          const PartitionOptions& options = {});

// Dihedral angle (degrees, 0 = flat) of an interior edge; 0 for boundary edges.
double dihedral_angle_deg(const TriMesh& mesh, OpenMesh::EdgeHandle edge);

}  // namespace dcquad
