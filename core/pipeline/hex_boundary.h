#pragma once
// surface_pipeline_boundary_mesher: the BoundaryMesher of the hex-dominant mesher's
// HexBoundary::kRemesh (core/hex/hex_mesh.h, issue 11: "the boundary is meshed by the surface
// pipeline's frontal L-infinity path so that boundary triangles pair into the quads that hex faces
// need"). It runs remesh() (core/pipeline/remesh.h) on the validated input with
//   - the frontal L-infinity placement (quad.placement = kLinfFrontal: Remacle et al. 2013) and
//     full-quad output (quad.quad_dominant off), templates on (rectangles and discs of a CAD part
//     become regular grids);
//   - a uniform size field whose quad count is round(A / h^2) (A: the surface area), so that the
//     quads' side is h (size_field.h: h = sqrt(A / target_quads)), the volume's size;
//   - the quality report on (its Hausdorff distance to the input goes to the hex report);
// the other options as `base` gives them (threads: the pipeline's pool; unset = all cores).
// summary: {target_quads, target_edge_length, quads, triangles, hausdorff, mean_distance (x the
// input's bounding-box diagonal), min_scaled_jacobian (of the quads), submeshes, templates,
// linf_placements, placement_fallbacks, method_fallbacks, ms}.
// Header-only, so that core/hex does not depend on the pipeline: a caller links dcquad::pipeline.
// \throw as remesh() (Error(kCancelled) via the context); Error(kInvalidInput) if h <= 0 or the
// surface has no area.
// Thread-safety: the returned function is re-entrant (it copies `base`).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/hex/hex_mesh.h"
#include "core/pipeline/remesh.h"

namespace dcquad {

inline BoundaryMesher surface_pipeline_boundary_mesher(std::optional<unsigned> threads, RemeshOptions base = {}) {
  base.threads = threads;
  base.quad.placement = Placement::kLinfFrontal;
  base.quad.quad_dominant = false;
  base.templates = TemplateMode::kOn;
  base.size.mode = SizeFieldMode::kUniform;
  base.compute_quality = true;
  return [base](const IndexedMesh& surface, double h, const RunContext& context) {
    if (!(h > 0) || !std::isfinite(h))
      throw Error(ErrorKind::kInvalidInput, "hex boundary: the size must be positive and finite");
    double area = 0;
    for (std::size_t f = 0; f < surface.num_faces(); ++f) {
      const std::uint32_t* v = surface.face_begin(f);
      const Vec3& o = surface.points[v[0]];
      for (std::uint32_t k = 1; k + 1 < surface.face_degree(f); ++k)
        area += (surface.points[v[k]] - o).cross(surface.points[v[k + 1]] - o).norm() / 2;
    }
    if (!(area > 0)) throw Error(ErrorKind::kInvalidInput, "hex boundary: the surface has no area");
    RemeshOptions options = base;
    options.target_quads = static_cast<std::size_t>(std::max(1.0, std::round(area / (h * h))));
    const auto t0 = std::chrono::steady_clock::now();
    RemeshResult r = remesh(surface, options, context);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::size_t templates = 0, linf = 0, placement_fallbacks = 0, method_fallbacks = 0;
    for (const SubmeshReport& s : r.report.submeshes) {
      templates += s.method.rfind("template", 0) == 0;
      linf += s.method.rfind("template", 0) != 0 && s.placement == "linf";
      placement_fallbacks += s.method.rfind("template", 0) != 0 && s.placement != "linf";
      method_fallbacks += s.fallback.has_value();
    }
    RemeshedBoundary out;
    out.summary = {{"target_quads", r.report.target_quads}, {"target_edge_length", r.report.target_edge_length},
                   {"submeshes", r.report.submeshes.size()}, {"templates", templates}, {"linf_placements", linf},
                   {"placement_fallbacks", placement_fallbacks}, {"method_fallbacks", method_fallbacks}, {"ms", ms}};
    if (r.report.quality) {
      const QualityReport& q = *r.report.quality;
      out.summary["quads"] = q.quads;
      out.summary["triangles"] = q.triangles;
      out.summary["min_scaled_jacobian"] = q.scaled_jacobian.min;
      out.summary["singularities"] = q.singularities;
      if (q.hausdorff) out.summary["hausdorff"] = *q.hausdorff;
      if (q.mean_distance) out.summary["mean_distance"] = *q.mean_distance;
    }
    out.mesh = std::move(r.mesh);
    return out;
  };
}

}  // namespace dcquad
