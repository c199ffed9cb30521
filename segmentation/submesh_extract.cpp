#include "segmentation/submesh_extract.h"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "core/error.h"

namespace dcquad {

ExtractedSubmesh extract_submesh(const TriMesh& mesh, const std::vector<std::uint32_t>& faces) {
  ExtractedSubmesh out;
  out.face_to_parent = faces;
  std::sort(out.face_to_parent.begin(), out.face_to_parent.end());
  out.face_to_parent.erase(std::unique(out.face_to_parent.begin(), out.face_to_parent.end()),
                           out.face_to_parent.end());
  for (auto f : out.face_to_parent) {
    if (f >= mesh.n_faces())
      throw Error(ErrorKind::kInvalidInput, "extract_submesh: face " + std::to_string(f) + " out of range");
    for (auto v : mesh.fv_range(mesh.face_handle(static_cast<int>(f))))
      out.vertex_to_parent.push_back(static_cast<std::uint32_t>(v.idx()));
  }
  std::sort(out.vertex_to_parent.begin(), out.vertex_to_parent.end());
  out.vertex_to_parent.erase(std::unique(out.vertex_to_parent.begin(), out.vertex_to_parent.end()),
                             out.vertex_to_parent.end());
  for (auto v : out.vertex_to_parent) out.mesh.add_vertex(mesh.point(mesh.vertex_handle(static_cast<int>(v))));
  for (auto f : out.face_to_parent) {
    std::vector<TriMesh::VertexHandle> corners;
    for (auto v : mesh.fv_range(mesh.face_handle(static_cast<int>(f))))
      corners.push_back(out.mesh.vertex_handle(static_cast<int>(*local_vertex(out, static_cast<std::uint32_t>(v.idx())))));
    if (!out.mesh.add_face(corners).is_valid())
      throw Error(ErrorKind::kTopology, "extract_submesh: face " + std::to_string(f) + " refused (non-manifold subset)");
  }
  return out;
}

std::optional<std::uint32_t> local_vertex(const ExtractedSubmesh& submesh, std::uint32_t parent_vertex) {
  const auto& map = submesh.vertex_to_parent;
  const auto it = std::lower_bound(map.begin(), map.end(), parent_vertex);
  if (it == map.end() || *it != parent_vertex) return std::nullopt;
  return static_cast<std::uint32_t>(it - map.begin());
}

std::vector<SubmeshInterface> build_interfaces(const Partition& partition) {
  std::map<std::pair<int, int>, SubmeshInterface> by_pair;
  for (std::uint32_t c = 0; c < partition.curves.size(); ++c) {
    const Curve& curve = partition.curves[c];
    const int l = curve.submeshes[0], r = curve.submeshes[1];
    if (l == kOpenBoundary || r == kOpenBoundary || l == r) continue;
    auto& face = by_pair[std::minmax(l, r)];
    face.submeshes = {std::min(l, r), std::max(l, r)};
    std::vector<std::uint32_t> chain = curve.vertices;
    if (l > r) std::reverse(chain.begin(), chain.end());  // lower id on the left
    face.curves.push_back(c);
    face.ends.push_back({chain.front(), chain.back()});
    face.chains.push_back(std::move(chain));
  }
  std::vector<SubmeshInterface> out;
  out.reserve(by_pair.size());
  for (auto& [key, face] : by_pair) out.push_back(std::move(face));
  return out;
}

}  // namespace dcquad
