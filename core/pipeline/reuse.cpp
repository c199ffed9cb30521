#include "core/pipeline/reuse.h"

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace dcquad {

PreviousRun previous_run_from_json(const nlohmann::json& report) {
  auto bad = [](const std::string& what) {
    throw Error(ErrorKind::kInvalidInput, "reuse: the previous report " + what);
  };
  if (!report.is_object()) bad("is not a JSON object");
  PreviousRun run;
  try {
    const auto& target = report.at("target");
    run.edge_length = target.at("edge_length").get<double>();
    run.target_quads = target.at("quads").get<std::size_t>();
    const auto& input = report.at("input");
    if (input.contains("diagonal")) run.diagonal = input.at("diagonal").get<double>();
    for (const auto& s : report.at("submeshes")) {
      if (!s.contains("hash") || !s.contains("geometry_hash")) bad("has no submesh hashes (written before --reuse existed?)");
      PreviousSubmesh p;
      p.hash = s.at("hash").get<std::string>();
      p.geometry_hash = s.at("geometry_hash").get<std::string>();
      if (s.contains("result") && s.at("result").is_string()) p.result = s.at("result").get<std::string>();
      run.submeshes.push_back(std::move(p));
    }
    for (const auto& c : report.at("curves")) {
      if (!c.contains("identity")) bad("has no curve identities");
      run.curves.push_back({c.at("identity").get<std::string>(), c.at("kappa").get<int>()});
    }
    if (report.contains("reuse") && report.at("reuse").is_object() && report.at("reuse").contains("partition") &&
        report.at("reuse").at("partition").is_string())
      run.partition = report.at("reuse").at("partition").get<std::string>();
    if (report.contains("quality") && report.at("quality").is_object()) {
      const auto& q = report.at("quality");
      if (q.contains("hausdorff") && q.at("hausdorff").is_number()) run.hausdorff = q.at("hausdorff").get<double>();
      if (q.contains("mean_distance") && q.at("mean_distance").is_number())
        run.mean_distance = q.at("mean_distance").get<double>();
    }
  } catch (const nlohmann::json::exception& e) {
    bad(std::string("is malformed: ") + e.what());
  }
  if (!(run.edge_length > 0)) bad("has no positive target edge length");
  return run;
}

}  // namespace dcquad
