#include <nlohmann/json.hpp>

#include "core/metrics/quality_json.h"
#include "core/pipeline/remesh_report.h"

namespace dcquad {
namespace {

template <class T>
nlohmann::json optional_json(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json report_to_json(const RemeshReport& r) {
  nlohmann::json j;
  nlohmann::json repairs = nlohmann::json::array();
  for (const auto& rep : r.repairs) repairs.push_back({{"kind", rep.kind}, {"count", rep.count}});
  j["input"] = {{"vertices", r.input_vertices}, {"faces", r.input_faces}, {"repairs", repairs},
                {"diagonal", r.input_diagonal}};
  j["target"] = {{"quads", r.target_quads}, {"edge_length", r.target_edge_length}};
  const FieldReport& f = r.fields;
  j["fields"] = {{"size_mode", f.size_mode},
                 {"anisotropic", f.anisotropic},
                 {"min_edge_length", f.min_edge_length},
                 {"max_edge_length", f.max_edge_length},
                 {"expected_quads", f.expected_quads},
                 {"cross_field", f.cross_field},
                 {"singularities", f.singularities},
                 {"total_index", f.total_index},
                 {"curl_energy_before", f.curl_energy_before},
                 {"curl_energy_after", f.curl_energy_after}};
  nlohmann::json subs = nlohmann::json::array();
  for (const auto& s : r.submeshes)
    subs.push_back({{"id", s.id},
                    {"faces", s.faces},
                    {"class", s.cls},
                    {"template", optional_json(s.tmpl)},
                    {"method", s.method},
                    {"placement", s.placement},
                    {"fallback", optional_json(s.fallback)},
                    {"representative", optional_json(s.representative)},
                    {"quads", s.quads},
                    {"ms", s.ms},
                    {"coarse_triangles", s.coarse_triangles},
                    {"matched_pairs", s.matched_pairs},
                    {"unmatched_triangles", s.unmatched_triangles},
                    {"inserted_for_deviation", s.inserted_for_deviation},
                    {"forced_collapses", s.forced_collapses},
                    {"removed_stars", s.removed_stars},
                    {"hash", s.hash},
                    {"geometry_hash", s.geometry_hash},
                    {"reused", s.reused},
                    {"reuse_reason", s.reuse_reason},
                    {"result", optional_json(s.result)}});
  j["submeshes"] = subs;
  nlohmann::json curves = nlohmann::json::array();
  for (const auto& c : r.curves)
    curves.push_back({{"id", c.id}, {"submeshes", c.submeshes}, {"kappa", c.kappa}, {"continuous", c.continuous},
                      {"objective", c.objective}, {"output_edges", c.output_edges},
                      {"identity", c.identity}, {"fixed", c.fixed}});
  j["curves"] = curves;
  j["stitching"] = {{"solver", r.stitching.solver},
                    {"n_integer_vars", r.stitching.n_integer_vars},
                    {"objective", r.stitching.objective},
                    {"solve_ms", r.stitching.solve_ms},
                    {"demoted", r.stitching.demoted}};
  const auto& t = r.timings_ms;
  j["timings_ms"] = {{"load", t.load},     {"segment", t.segment}, {"fields", t.fields},
                     {"stitch", t.stitch}, {"quadrangulate", t.quadrangulate},
                     {"merge", t.merge},   {"smooth", t.smooth},   {"quality", t.quality},
                     {"write", t.write},
                     {"patch", t.patch},
                     {"total", t.total}};
  j["threads"] = r.threads;
  j["overridden"] = r.overridden;
  if (r.symmetry) {
    const SymmetryReport& m = *r.symmetry;
    j["symmetry"] = {{"source", m.source},
                     {"plane", m.plane},
                     {"input_mean_distance", m.input_mean_distance},
                     {"input_hausdorff", m.input_hausdorff},
                     {"output_hausdorff", m.output_hausdorff},
                     {"half_faces", m.half_faces},
                     {"seam_vertices", m.seam_vertices},
                     {"seam_edges", m.seam_edges},
                     {"timings_ms", {{"cut", m.cut_ms}, {"glue", m.glue_ms}}}};
  }
  j["quality_distances"] = r.quality_distances;
  j["reuse"] = {{"requested", r.reuse.requested}, {"reused", r.reuse.reused}, {"remeshed", r.reuse.remeshed},
                {"released", r.reuse.released}, {"cached", r.reuse.cached}};
  j["reuse"]["patched"] = r.reuse.patched;
  j["reuse"]["segmentation"] = r.reuse.segmentation;
  if (r.reuse.segmentation != "full") {
    j["reuse"]["kept_submeshes"] = r.reuse.kept_submeshes;
    j["reuse"]["changed_faces"] = r.reuse.changed_faces;
  }
  if (r.reuse.partition) j["reuse"]["partition"] = *r.reuse.partition;
  j["quality"] = r.quality ? quality_to_json(*r.quality) : nlohmann::json(nullptr);
  return j;
}

}  // namespace dcquad
