#pragma once
// Recombination of a tetrahedral mesh into hexahedra, prisms and pyramids (the indirect approach:
// Yamakawa & Shimada 2003; Meshkat & Talmor 2000; Baudouin, Remacle et al. 2014 and the slides'
// "indirect hex meshing viewed as a clique problem", solved by a greedy pass).
//
// 1. Hexahedra. From every vertex a and every right-handed triple (b, d, e) of its edge
//    neighbours with pairwise |cos| < 0.6, the corners c, f, h, g are searched among common edge
//    neighbours near the parallelepiped positions (within half the mean edge of the corner). A
//    candidate (a,b,c,d,e,f,g,h) is a hexahedron when the tetrahedra whose 4 vertices are all among
//    its 8 are 5, 6 or 7 and their boundary is exactly its 6 quads, each split in 2 triangles by one
//    diagonal: this covers every pattern of the literature (5 tets: 4 corners + 1 central; 6: around
//    one long diagonal or two prisms; 7: the slides' 7-tet hexahedron with a degenerate face) and
//    nothing else, whatever the vertex labelling.
// 2. Prisms: chains t1-t2-t3 of face-adjacent left-over tetrahedra on 6 vertices whose boundary is
//    2 triangles and 3 quads.
// 3. Pyramids: two left-over tetrahedra behind an interior quad face of a selected hexahedron or
//    prism, sharing their 4th vertex (the apex): they close the quad face.
// Each kind is ranked by quality (scaled Jacobian, core/hex/volume_mesh.h), descending, ties by
// tetrahedron ids, and selected greedily by select_compatible(). Candidate enumeration runs in a
// TBB arena of `threads` workers; candidates are collected then sorted, so the result is identical
// for any thread count.
// Thread-safety: re-entrant.

#include <array>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/hex/volume_mesh.h"

namespace dcquad {

using Tetrahedron = std::array<std::uint32_t, 4>;  // positively oriented point indices
using TriangleKey = std::array<std::uint32_t, 3>;  // sorted vertex ids
using FaceKey = std::array<std::uint32_t, 4>;      // sorted vertex ids; a triangle ends with kNoVertex
constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();

struct ElementCandidate {
  VolumeElement element;             // type and corners (Gmsh order)
  std::vector<std::uint32_t> tets;   // the tetrahedra it replaces, sorted ids
  double quality = 0;                // scaled Jacobian
  // Every boundary triangle of the tetrahedra, with the element face that holds it.
  std::vector<std::pair<TriangleKey, FaceKey>> boundary;
};

// Greedy compatible selection in the given order: a candidate is taken unless (1) one of its
// tetrahedra is already used, or (2) one of its boundary triangles already belongs to a selected
// element's face that differs from the candidate's face there (two quads sharing a triangle but
// not their 4th vertex, or a quad against a triangle face). Faces that match (a quad meeting the
// same quad) are fine. `tet_used` has one flag per tetrahedron and is updated; `faces` holds the
// faces of elements selected so far (pass the same map to successive calls).
// Returns the indices of the selected candidates, in order.
struct TriangleKeyHash {
  std::size_t operator()(const TriangleKey& k) const {
    std::uint64_t h = k[0];
    h = h * 0x9E3779B97F4A7C15ull ^ k[1];
    h = h * 0x9E3779B97F4A7C15ull ^ k[2];
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};
struct FaceRegistry {
  struct Entry {
    FaceKey face;             // the element face holding the triangle
    std::uint32_t uses = 0;   // selected elements that have this face here (2 = matched)
  };
  std::unordered_map<TriangleKey, Entry, TriangleKeyHash> by_triangle;
};
std::vector<std::size_t> select_compatible(const std::vector<ElementCandidate>& ranked,
                                           std::vector<char>& tet_used, FaceRegistry& faces);

// Hexahedron candidates (step 1), ranked, one per distinct set of tetrahedra, quality >= min_quality.
std::vector<ElementCandidate> enumerate_hexahedra(const std::vector<Vec3>& points,
                                                  const std::vector<Tetrahedron>& tets, double min_quality,
                                                  unsigned threads = 1);

// How the hexahedra are chosen among the candidates: the greedy pass (quality order, what the
// slides' O(n log n) heuristic does) or the exact maximum of the hexahedra's volume under the same
// compatibility rules (core/hex/recombine_exact.h: a 0-1 program solved by Cbc; for small meshes,
// or to check the greedy pass). Prisms and pyramids are chosen greedily after either.
enum class HexSelection { kGreedy, kExact };

struct RecombineOptions {
  HexSelection hex_selection = HexSelection::kGreedy;
  double exact_time_limit_s = 60;    // kExact: Cbc's limit (then its best selection is used)
  double min_hex_quality = 0.3;      // minimum scaled Jacobian of a hexahedron, (0, 1]
  double min_prism_quality = 0.3;    // of a prism
  double min_pyramid_quality = 0.2;  // of a pyramid
  bool prisms = true;                // step 2 on
  bool pyramids = true;              // step 3 on
  unsigned threads = 0;              // TBB workers for enumeration; 0 = all cores
};

struct RecombineResult {
  VolumeMesh mesh;                     // hexahedra, then prisms, pyramids, left-over tetrahedra
  std::vector<double> element_volume;  // per element: the sum of its tetrahedra's volumes
  std::size_t hex_candidates = 0, prism_candidates = 0, pyramid_candidates = 0;
  // Interior quad faces of hexahedra and prisms not met by the same quad of another element (they
  // face two tetrahedra: a non-conforming quad-triangle interface).
  std::size_t nonconforming_quad_faces = 0;
  double hex_ms = 0, prism_ms = 0, pyramid_ms = 0;  // time of each step (enumerate + select)
  // kExact: whether Cbc proved the hexahedra's volume optimal, and its bound on that volume.
  bool hex_selection_optimal = false;
  double hex_volume_bound = 0;
};

// \pre every index < points.size(); tetrahedra positive and forming a conforming mesh.
// \throw Error(kInvalidInput) if an index is out of range.
RecombineResult recombine_tetrahedra(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
                                     const RecombineOptions& options = {});

}  // namespace dcquad
