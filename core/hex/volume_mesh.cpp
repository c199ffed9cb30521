#include "core/hex/volume_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dcquad {
namespace {

// Each corner: {corner, e1 end, e2 end, e3 end}, right-handed for a positive element.
constexpr int kTetCorners[4][4] = {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 0, 2, 1}};
constexpr int kHexCorners[8][4] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                   {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
constexpr int kPrismCorners[6][4] = {{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5},
                                     {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}};
constexpr int kPyramidCorners[4][4] = {{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}};

// Tetrahedra of the fixed decompositions used for volumes.
constexpr int kHexTets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                                {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
constexpr int kPrismTets[3][4] = {{0, 1, 2, 3}, {1, 2, 3, 4}, {2, 3, 4, 5}};
constexpr int kPyramidTets[2][4] = {{0, 1, 2, 4}, {0, 2, 3, 4}};

double corner_value(const Vec3* p, const int* c) {
  const Vec3 e1 = p[c[1]] - p[c[0]], e2 = p[c[2]] - p[c[0]], e3 = p[c[3]] - p[c[0]];
  const double scale = e1.norm() * e2.norm() * e3.norm();
  if (!(scale > 0)) return 0;
  return e1.cross(e2).dot(e3) / scale;
}

template <int N>
double min_corner(const Vec3* p, const int (&corners)[N][4], double ideal) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < N; ++i) m = std::min(m, corner_value(p, corners[i]) / ideal);
  return m;
}

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).cross(c - a).dot(d - a) / 6.0;
}

template <int N>
double decomposition_volume(const Vec3* p, const int (&tets)[N][4]) {
  double v = 0;
  for (int i = 0; i < N; ++i) v += tet_volume(p[tets[i][0]], p[tets[i][1]], p[tets[i][2]], p[tets[i][3]]);
  return v;
}

}  // namespace

int corner_count(ElementType type) {
  switch (type) {
    case ElementType::kTetrahedron: return 4;
    case ElementType::kHexahedron: return 8;
    case ElementType::kPrism: return 6;
    case ElementType::kPyramid: return 5;
  }
  return 0;
}

const char* element_type_name(ElementType type) {
  switch (type) {
    case ElementType::kTetrahedron: return "tetrahedron";
    case ElementType::kHexahedron: return "hexahedron";
    case ElementType::kPrism: return "prism";
    case ElementType::kPyramid: return "pyramid";
  }
  return "unknown";
}

int gmsh_element_type(ElementType type) {
  switch (type) {
    case ElementType::kTetrahedron: return 4;
    case ElementType::kHexahedron: return 5;
    case ElementType::kPrism: return 6;
    case ElementType::kPyramid: return 7;
  }
  return 0;
}

double scaled_jacobian(ElementType type, const Vec3* p) {
  switch (type) {
    case ElementType::kTetrahedron: return min_corner(p, kTetCorners, std::sqrt(0.5));
    case ElementType::kHexahedron: return min_corner(p, kHexCorners, 1.0);
    case ElementType::kPrism: return min_corner(p, kPrismCorners, std::sqrt(3.0) / 2);
    case ElementType::kPyramid: return min_corner(p, kPyramidCorners, std::sqrt(0.5));
  }
  return 0;
}

double scaled_jacobian(const VolumeMesh& mesh, const VolumeElement& e) {
  Vec3 p[8];
  for (int i = 0; i < corner_count(e.type); ++i) p[i] = mesh.points[e.v[static_cast<std::size_t>(i)]];
  return scaled_jacobian(e.type, p);
}

double element_volume(const VolumeMesh& mesh, const VolumeElement& e) {
  Vec3 p[8];
  for (int i = 0; i < corner_count(e.type); ++i) p[i] = mesh.points[e.v[static_cast<std::size_t>(i)]];
  switch (e.type) {
    case ElementType::kTetrahedron: return tet_volume(p[0], p[1], p[2], p[3]);
    case ElementType::kHexahedron: return decomposition_volume(p, kHexTets);
    case ElementType::kPrism: return decomposition_volume(p, kPrismTets);
    case ElementType::kPyramid: return decomposition_volume(p, kPyramidTets);
  }
  return 0;
}

InvertedElements find_inverted_elements(const VolumeMesh& mesh) {
  InvertedElements out;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    if (!(scaled_jacobian(mesh, mesh.elements[i]) > 0)) {
      ++out.count;
      if (out.first.size() < 10) out.first.push_back(i);
    }
  }
  return out;
}

}  // namespace dcquad
