#include "core/quad/quadrangulate_submesh.h"

#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/error.h"
#include "core/geometry/triangle_bvh.h"
#include "core/quad/frontal_placement.h"
#include "core/quad/isotropic_remesh.h"
#include "core/quad/refine_to_quads.h"

namespace dcquad {
namespace {

// The coarse triangulation, from either placement.
struct Coarse {
  TriMesh mesh;
  std::vector<std::int64_t> vertex_global_id;
  std::size_t inserted_for_deviation = 0;
  std::size_t forced_collapses = 0;
  std::string placement;
  std::optional<std::string> fallback;
};

Coarse coarse_triangulation(const SubmeshTask& task, const TriangleBVH& surface, const SubmeshQuadOptions& options) {
  Coarse coarse;
  if (options.placement == Placement::kLinfFrontal) {
    FrontalPlacementOptions frontal;
    frontal.spacing = 2 * task.edge_length;
    frontal.linf_k = options.linf_k;
    frontal.max_deviation = task.max_deviation;
    try {
      FrontalPlacementResult placed = place_frontal(task, frontal);
      coarse.mesh = std::move(placed.mesh);
      coarse.vertex_global_id = std::move(placed.vertex_global_id);
      coarse.inserted_for_deviation = placed.inserted_for_deviation;
      coarse.placement = "linf";
      return coarse;
    } catch (const Error& e) {
      coarse.fallback = std::string("linf placement fell back to isotropic: ") + e.what();
    }
  }
  FixedBoundaryRemeshOptions remesh_options;
  remesh_options.target_edge_length = 2 * task.edge_length;
  remesh_options.iterations = options.remesh_iterations;
  remesh_options.max_deviation = task.max_deviation;
  FixedBoundaryRemeshResult remeshed = remesh_with_fixed_boundary(task, surface, remesh_options);
  coarse.mesh = std::move(remeshed.mesh);
  coarse.vertex_global_id = std::move(remeshed.vertex_global_id);
  coarse.inserted_for_deviation = remeshed.inserted_for_deviation;
  coarse.forced_collapses = remeshed.forced_collapses;
  coarse.placement = "isotropic";
  return coarse;
}

// The recombined coarse mesh itself, without the full-quad split.
SubmeshQuads quad_dominant_result(const Coarse& coarse, const BlossomQuadResult& recombined) {
  SubmeshQuads out;
  for (auto v : coarse.mesh.vertices()) out.points.push_back(to_eigen(coarse.mesh.point(v)));
  out.global_id = coarse.vertex_global_id;
  for (const auto& p : recombined.polygons) {
    if (p.size() == 4) out.quads.push_back({p[0], p[1], p[2], p[3]});
    else if (p.size() == 3) out.triangles.push_back({p[0], p[1], p[2]});
    else throw Error(ErrorKind::kInternal, "blossom-quad returned a polygon of " + std::to_string(p.size()) + " sides");
  }
  return out;
}

}  // namespace

// Both overloads: projection null means task.surface.
static SubmeshQuads quadrangulate_on(const SubmeshTask& task, const SubmeshQuadOptions& options,
                                     const TriangleBVH* projection) {
  std::optional<std::string> method_fallback;
  if (options.unmatched == UnmatchedMethod::kWave) {
    if (options.quad_dominant) {
      method_fallback = "wave refused: quad-dominant mode (one edge per sample gap)";
    } else {
      try {
        return quadrangulate_wave(task, options.wave);
      } catch (const Error& e) {
        std::string reason = e.what();
        if (reason.rfind("wave: ", 0) == 0) reason.erase(0, 6);
        method_fallback = "wave refused: " + reason;
      }
    }
  }
  const TriangleBVH own_surface = projection ? TriangleBVH() : TriangleBVH(task.surface);
  const TriangleBVH& surface = projection ? *projection : own_surface;
  Coarse coarse = coarse_triangulation(task, surface, options);
  const auto recombined = blossom_quad(coarse.mesh, options.blossom);

  SubmeshQuads quads;
  if (options.quad_dominant) {
    quads = quad_dominant_result(coarse, recombined);
  } else {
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
    quads = refine_to_quads(coarse.mesh, coarse.vertex_global_id, recombined.polygons, lookup, surface);
  }
  quads.method = "blossom";
  quads.method_fallback = std::move(method_fallback);
  quads.placement = coarse.placement;
  quads.placement_fallback = coarse.fallback;
  quads.coarse_triangles = coarse.mesh.n_faces();
  quads.matched_pairs = recombined.quads;
  quads.unmatched_triangles = recombined.triangles;
  quads.inserted_for_deviation = coarse.inserted_for_deviation;
  quads.forced_collapses = coarse.forced_collapses;
  return quads;
}

SubmeshQuads quadrangulate_submesh(const SubmeshTask& task, const SubmeshQuadOptions& options) {
  return quadrangulate_on(task, options, nullptr);
}

SubmeshQuads quadrangulate_submesh(const SubmeshTask& task, const SubmeshQuadOptions& options,
                                   const TriangleBVH& projection) {
  return quadrangulate_on(task, options, &projection);
}

}  // namespace dcquad
