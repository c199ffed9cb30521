#pragma once
// IndexedMesh: a polygon soup in compressed-row form, the format every reader produces, every
// writer consumes, and the metrics read. It can hold what OpenMesh cannot (non-manifold edges,
// duplicate faces), which is what validation and `dcquad metrics` must be able to look at.
// Indices are 0-based. Coordinates are in the input's units. Faces are oriented by vertex order
// (counter-clockwise seen from outside).

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products on Vec3

namespace dcquad {

using Vec3 = Eigen::Vector3d;

struct IndexedMesh {
  std::vector<Vec3> points;                 // #V positions
  std::vector<std::uint32_t> face_offsets{0};  // #F+1: face f is face_vertices[off[f], off[f+1])
  std::vector<std::uint32_t> face_vertices;    // concatenated vertex indices

  std::size_t num_vertices() const { return points.size(); }
  std::size_t num_faces() const { return face_offsets.size() - 1; }
  std::uint32_t face_degree(std::size_t f) const { return face_offsets[f + 1] - face_offsets[f]; }
  const std::uint32_t* face_begin(std::size_t f) const { return face_vertices.data() + face_offsets[f]; }

  void add_face(std::initializer_list<std::uint32_t> vertices) {
    face_vertices.insert(face_vertices.end(), vertices.begin(), vertices.end());
    face_offsets.push_back(static_cast<std::uint32_t>(face_vertices.size()));
  }
  template <class It>
  void add_face(It first, It last) {
    face_vertices.insert(face_vertices.end(), first, last);
    face_offsets.push_back(static_cast<std::uint32_t>(face_vertices.size()));
  }
  void clear() {
    points.clear();
    face_offsets.assign(1, 0);
    face_vertices.clear();
  }
};

}  // namespace dcquad
