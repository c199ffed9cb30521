#include "core/metrics/quality_json.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace dcquad {
namespace {

// Finite numbers as they are; anything else as null (JSON has no NaN).
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

nlohmann::json stats(const ScalarStats& s) {
  return {{"min", number(s.min)}, {"mean", number(s.mean)}, {"max", number(s.max)}};
}

nlohmann::json optional_number(const std::optional<double>& x) {
  return x ? number(*x) : nlohmann::json();
}

[[gnu::format(printf, 1, 2)]] std::string format(const char* fmt, ...) {
  char buffer[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return buffer;
}

}  // namespace

nlohmann::json quality_to_json(const QualityReport& r) {
  nlohmann::json j;
  j["vertices"] = r.vertices;
  j["unreferenced_vertices"] = r.unreferenced_vertices;
  j["faces"] = r.faces;
  j["quads"] = r.quads;
  j["triangles"] = r.triangles;
  j["other_polygons"] = r.other_polygons;
  j["quad_fraction"] = number(r.quad_fraction);
  j["boundary_edges"] = r.boundary_edges;
  j["boundary_loops"] = r.boundary_loops;
  j["non_manifold_edges"] = r.non_manifold_edges;
  j["non_manifold_vertices"] = r.non_manifold_vertices;
  j["degenerate_faces"] = r.degenerate_faces;
  j["components"] = r.components;
  j["orientation_consistent"] = r.orientation_consistent;
  j["euler_characteristic"] = r.euler_characteristic;
  j["closed"] = is_closed(r);
  j["manifold"] = is_manifold(r);
  j["corner_angle_deg"] = stats(r.corner_angle_deg);
  j["angle_rsd"] = number(r.angle_rsd);
  j["scaled_jacobian"] = stats(r.scaled_jacobian);
  j["sj_below_0_3"] = number(r.sj_below_0_3);
  j["sj_below_0"] = number(r.sj_below_0);
  j["sj_histogram"] = r.sj_histogram;
  j["valence_histogram"] = r.valence_histogram;
  j["singularities"] = r.singularities;
  j["edge_length"] = stats(r.edge_length);
  j["hausdorff"] = optional_number(r.hausdorff);
  j["mean_distance"] = optional_number(r.mean_distance);
  return j;
}

std::string quality_to_text(const QualityReport& r) {
  std::string s;
  s += format("elements   %zu vertices (%zu unreferenced), %zu faces: %zu quads, %zu triangles, "
              "%zu other (quad fraction %.4g)\n",
              r.vertices, r.unreferenced_vertices, r.faces, r.quads, r.triangles,
              r.other_polygons, r.quad_fraction);
  s += format("topology   %s, %s, %s; %zu components, Euler characteristic %lld\n",
              is_closed(r) ? "closed" : "open", is_manifold(r) ? "manifold" : "non-manifold",
              r.orientation_consistent ? "consistently oriented" : "inconsistently oriented",
              r.components, r.euler_characteristic);
  s += format("defects    %zu boundary edges in %zu loops, %zu non-manifold edges, "
              "%zu non-manifold vertices, %zu degenerate faces\n",
              r.boundary_edges, r.boundary_loops, r.non_manifold_edges, r.non_manifold_vertices,
              r.degenerate_faces);
  s += format("angles     min %.4g  mean %.4g  max %.4g deg, RSD %.4g\n", r.corner_angle_deg.min,
              r.corner_angle_deg.mean, r.corner_angle_deg.max, r.angle_rsd);
  s += format("scaled J   min %.4g  mean %.4g  max %.4g; below 0.3: %.3g%%, below 0: %.3g%%\n",
              r.scaled_jacobian.min, r.scaled_jacobian.mean, r.scaled_jacobian.max,
              100 * r.sj_below_0_3, 100 * r.sj_below_0);
  s += "SJ bins    ";
  for (std::size_t i = 0; i < r.sj_histogram.size(); ++i)
    s += format("%s%zu", i ? " " : "", r.sj_histogram[i]);
  s += "  (width 0.2 from -1)\n";
  s += format("valence    %zu singularities;", r.singularities);
  for (std::size_t v = 0; v < r.valence_histogram.size(); ++v)
    if (r.valence_histogram[v] > 0)
      s += format(" %zu%s:%zu", v, v + 1 == r.valence_histogram.size() ? "+" : "",
                  r.valence_histogram[v]);
  s += "\n";
  s += format("edges      min %.4g  mean %.4g  max %.4g\n", r.edge_length.min, r.edge_length.mean,
              r.edge_length.max);
  if (r.hausdorff || r.mean_distance)
    s += format("distance   Hausdorff %.4g, mean %.4g (of the reference's bbox diagonal)\n",
                r.hausdorff.value_or(0.0), r.mean_distance.value_or(0.0));
  return s;
}

}  // namespace dcquad
