#include <string>
#include <vector>

#include "core/error.h"
#include "core/mesh/mesh_types.h"

namespace dcquad {
namespace {

template <class Mesh>
Mesh build(const IndexedMesh& soup) {
  Mesh mesh;
  mesh.reserve(soup.num_vertices(), soup.num_vertices() + soup.num_faces(), soup.num_faces());
  std::vector<typename Mesh::VertexHandle> vh;
  vh.reserve(soup.num_vertices());
  for (const Vec3& p : soup.points) vh.push_back(mesh.add_vertex(to_om(p)));
  std::vector<typename Mesh::VertexHandle> face;
  for (std::size_t f = 0; f < soup.num_faces(); ++f) {
    face.clear();
    for (std::uint32_t k = 0; k < soup.face_degree(f); ++k) {
      const std::uint32_t v = soup.face_begin(f)[k];
      if (v >= vh.size())
        throw Error(ErrorKind::kInvalidInput,
                    "face " + std::to_string(f) + " references vertex " + std::to_string(v) +
                        " but the mesh has " + std::to_string(vh.size()) + " vertices");
      face.push_back(vh[v]);
    }
    if (!mesh.add_face(face).is_valid())
      throw Error(ErrorKind::kTopology, "face " + std::to_string(f) +
                                            " makes the mesh non-manifold or inconsistently oriented");
  }
  return mesh;
}

template <class Mesh>
IndexedMesh flatten(const Mesh& mesh) {
  IndexedMesh soup;
  std::vector<std::uint32_t> index(mesh.n_vertices(), ~0u);
  for (auto v : mesh.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(soup.points.size());
    soup.points.push_back(to_eigen(mesh.point(v)));
  }
  for (auto f : mesh.faces()) {
    for (auto v : mesh.fv_range(f)) soup.face_vertices.push_back(index[v.idx()]);
    soup.face_offsets.push_back(static_cast<std::uint32_t>(soup.face_vertices.size()));
  }
  return soup;
}

}  // namespace

TriMesh to_trimesh(const IndexedMesh& mesh) {
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    if (mesh.face_degree(f) != 3)
      throw Error(ErrorKind::kInvalidInput,
                  "face " + std::to_string(f) + " has " + std::to_string(mesh.face_degree(f)) +
                      " vertices; a triangle mesh was expected");
  return build<TriMesh>(mesh);
}
PolyMesh to_polymesh(const IndexedMesh& mesh) { return build<PolyMesh>(mesh); }
IndexedMesh to_indexed(const TriMesh& mesh) { return flatten(mesh); }
IndexedMesh to_indexed(const PolyMesh& mesh) { return flatten(mesh); }

}  // namespace dcquad
