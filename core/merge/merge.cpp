#include "core/merge/merge.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace dcquad {

MergedMesh merge_submeshes(const std::vector<Vec3>& shared_points, const std::vector<SubmeshQuads>& parts) {
  MergedMesh out;
  out.mesh.points = shared_points;
  out.vertex_owner.assign(shared_points.size(), -1);
  std::vector<char> shared_used(shared_points.size(), 0);
  std::vector<std::uint32_t> index;
  for (std::size_t s = 0; s < parts.size(); ++s) {
    const auto& part = parts[s];
    index.assign(part.points.size(), 0);
    for (std::size_t i = 0; i < part.points.size(); ++i) {
      const std::int64_t g = part.global_id[i];
      if (g >= 0) {
        if (static_cast<std::size_t>(g) >= shared_points.size())
          throw Error(ErrorKind::kInternal, "merge: submesh " + std::to_string(s) + " names unknown point " + std::to_string(g));
        index[i] = static_cast<std::uint32_t>(g);
        shared_used[g] = 1;
      } else {
        index[i] = static_cast<std::uint32_t>(out.mesh.points.size());
        out.mesh.points.push_back(part.points[i]);
        out.vertex_owner.push_back(static_cast<int>(s));
      }
    }
    for (const auto& q : part.quads) out.mesh.add_face({index[q[0]], index[q[1]], index[q[2]], index[q[3]]});
    for (const auto& t : part.triangles) out.mesh.add_face({index[t[0]], index[t[1]], index[t[2]]});
  }
  const auto unused = std::count(shared_used.begin(), shared_used.end(), 0);
  if (unused > 0)
    throw Error(ErrorKind::kInternal, "merge: " + std::to_string(unused) + " curve points are used by no submesh");

  // Conformity: each directed edge at most once (orientation), each undirected edge at most twice.
  std::vector<std::uint64_t> directed;
  directed.reserve(out.mesh.face_vertices.size());
  for (std::size_t f = 0; f < out.mesh.num_faces(); ++f) {
    const auto* v = out.mesh.face_begin(f);
    const std::uint32_t n = out.mesh.face_degree(f);
    for (std::uint32_t k = 0; k < n; ++k) directed.push_back((std::uint64_t{v[k]} << 32) | v[(k + 1) % n]);
  }
  std::sort(directed.begin(), directed.end());
  const auto dup = std::adjacent_find(directed.begin(), directed.end());
  if (dup != directed.end())
    throw Error(ErrorKind::kInternal, "merge: edge (" + std::to_string(*dup >> 32) + ", " +
                                          std::to_string(*dup & 0xffffffffu) +
                                          ") is used twice in the same direction: the pieces do not conform");
  return out;
}

}  // namespace dcquad
