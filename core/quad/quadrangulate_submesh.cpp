#include "core/quad/quadrangulate_submesh.h"

#include <unordered_map>

#include "core/geometry/triangle_bvh.h"
#include "core/quad/isotropic_remesh.h"
#include "core/quad/refine_to_quads.h"

namespace dcquad {

SubmeshQuads quadrangulate_submesh(const SubmeshTask& task, const SubmeshQuadOptions& options) {
  const TriangleBVH surface(task.surface);
  FixedBoundaryRemeshOptions remesh_options;
  remesh_options.target_edge_length = 2 * task.edge_length;
  remesh_options.iterations = options.remesh_iterations;
  remesh_options.max_deviation = task.max_deviation;
  const auto coarse = remesh_with_fixed_boundary(task, surface, remesh_options);
  const auto recombined = blossom_quad(coarse.mesh, options.blossom);

  // Shared midpoints of boundary sample gaps, keyed by the (ordered) pair of sample ids.
  std::unordered_map<std::uint64_t, SharedPoint> mid;
  for (std::size_t l = 0; l < task.loops.size(); ++l) {
    const auto& loop = task.loops[l];
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const std::uint64_t a = loop[k].point.global_id, b = loop[(k + 1) % loop.size()].point.global_id;
      mid.emplace((std::min(a, b) << 32) | std::max(a, b), task.midpoints[l][k]);
    }
  }
  auto lookup = [&](std::uint32_t a, std::uint32_t b) -> std::optional<SharedPoint> {
    auto it = mid.find((std::uint64_t{std::min(a, b)} << 32) | std::max(a, b));
    if (it == mid.end()) return std::nullopt;
    return it->second;
  };
  SubmeshQuads quads = refine_to_quads(coarse.mesh, coarse.vertex_global_id, recombined.polygons, lookup, surface);
  quads.method = "blossom";
  quads.coarse_triangles = coarse.mesh.n_faces();
  quads.matched_pairs = recombined.quads;
  quads.unmatched_triangles = recombined.triangles;
  quads.inserted_for_deviation = coarse.inserted_for_deviation;
  quads.forced_collapses = coarse.forced_collapses;
  return quads;
}

}  // namespace dcquad
