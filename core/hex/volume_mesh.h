#pragma once
// VolumeMesh: a mixed volume mesh of tetrahedra, hexahedra, prisms and pyramids (the output of
// the hex-dominant mesher, core/hex/hex_mesh.h), and the per-element measures used to check it.
//
// Corner order is Gmsh's (element types 4, 5, 6, 7), all with positive orientation:
//   tetrahedron 0..3:  det(v1-v0, v2-v0, v3-v0) > 0;
//   hexahedron 0..7:   bottom quad 0,1,2,3 counter-clockwise seen from the top 4,5,6,7 (vertex
//                      i+4 above vertex i), det(v1-v0, v3-v0, v4-v0) > 0;
//   prism 0..5:        bottom triangle 0,1,2, top 3,4,5 (i+3 above i), det(v1-v0, v2-v0, v3-v0) > 0;
//   pyramid 0..4:      base quad 0,1,2,3, apex 4, det(v1-v0, v3-v0, v4-v0) > 0.
// Scaled Jacobian of an element = min over its corners of det(e1, e2, e3) / (|e1||e2||e3|), where
// e1, e2, e3 are the corner's three edges in the right-handed order above, divided by the same value
// at that corner of the ideal element (cube, regular tetrahedron, right prism with an equilateral
// base, pyramid with equilateral triangles), so 1 is ideal and <= 0 means inverted. A pyramid is
// measured at its 4 base corners only (the apex of a linear pyramid has 4 edges and no Jacobian).
// Thread-safety: plain data and pure functions.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

enum class ElementType { kTetrahedron, kHexahedron, kPrism, kPyramid };

constexpr int kElementTypeCount = 4;
// Number of corners of an element of `type` (4, 8, 6, 5).
int corner_count(ElementType type);
// "tetrahedron", "hexahedron", "prism", "pyramid".
const char* element_type_name(ElementType type);
// Gmsh MSH element type number (4, 5, 6, 7).
int gmsh_element_type(ElementType type);

struct VolumeElement {
  ElementType type = ElementType::kTetrahedron;
  std::array<std::uint32_t, 8> v{};  // the first corner_count(type) entries are used
};

struct VolumeMesh {
  std::vector<Vec3> points;             // #V positions
  std::vector<VolumeElement> elements;  // mixed elements, corner order as above
};

// Scaled Jacobian (see above) of the element with corner positions `p[0..corner_count(type))`.
double scaled_jacobian(ElementType type, const Vec3* p);
// Scaled Jacobian of element `e` of `mesh`. \pre its indices < mesh.points.size().
double scaled_jacobian(const VolumeMesh& mesh, const VolumeElement& e);
// Volume of element `e`: the sum of the tetrahedra of a fixed decomposition (hexahedron: 6 around
// the diagonal v0-v6; prism: 3; pyramid: 2 on the diagonal v0-v2). Exact for planar faces.
double element_volume(const VolumeMesh& mesh, const VolumeElement& e);

struct InvertedElements {
  std::size_t count = 0;                 // elements with a corner Jacobian <= 0
  std::vector<std::size_t> first;        // indices of up to 10 of them, in increasing order
};
// Elements whose Jacobian is not positive at every corner (scaled Jacobian <= 0).
InvertedElements find_inverted_elements(const VolumeMesh& mesh);

}  // namespace dcquad
