// dcquad-remesh-bench — end-to-end timer: remeshes each input and prints, per input, the wall
// time of every stage, the thread count, the peak RSS and the quality figures (one table row per
// run; with --json, one JSON object per run). Speed targets live here, never in unit tests.
//   dcquad-remesh-bench MESH... [--target-quads N] [--threads T] [--json]
#include <sys/resource.h>

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/pipeline/remesh.h"

namespace {

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dcquad end-to-end remeshing benchmark"};
  std::vector<std::string> inputs;
  std::optional<std::size_t> target_quads;
  std::optional<unsigned> threads;
  bool json = false;
  app.add_option("meshes", inputs, "input meshes")->required();
  app.add_option("--target-quads", target_quads, "wanted output quads (default: from the input size)");
  app.add_option("--threads", threads, "worker threads (default: all cores)");
  app.add_flag("--json", json, "one JSON object per run instead of a table");
  CLI11_PARSE(app, argc, argv);

  if (!json)
    std::printf("| mesh | in faces | threads | load | segment | fields | stitch | quadrangulate | merge | smooth | "
                "quality | write | total s | peak RSS MB | quads | RSD | SJ min | SJ<0 %% | N_sp | Hausdorff |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& path : inputs) {
    dcquad::RemeshOptions options;
    options.target_quads = target_quads;
    options.threads = threads;
    try {
      const auto result = dcquad::remesh_file(path, "/tmp/dcquad_bench_out.ply", options);
      const auto& r = result.report;
      const auto& t = r.timings_ms;
      const auto& q = *r.quality;
      if (json) {
        std::cout << nlohmann::json{{"mesh", path}, {"report", dcquad::report_to_json(r)}, {"peak_rss_mb", peak_rss_mb()}}.dump()
                  << '\n';
        continue;
      }
      std::printf("| %s | %zu | %u | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.0f | %zu | %.3g | "
                  "%.3g | %.2f | %zu | %.3g |\n",
                  path.c_str(), r.input_faces, r.threads, t.load / 1e3, t.segment / 1e3, t.fields / 1e3, t.stitch / 1e3,
                  t.quadrangulate / 1e3, t.merge / 1e3, t.smooth / 1e3, t.quality / 1e3, t.write / 1e3, t.total / 1e3,
                  peak_rss_mb(), q.quads, q.angle_rsd, q.scaled_jacobian.min, 100 * q.sj_below_0, q.singularities,
                  q.hausdorff.value_or(-1));
    } catch (const dcquad::Error& e) {
      std::printf("| %s | failed (%s): %s |\n", path.c_str(), dcquad::error_kind_name(e.kind()), e.what());
    }
  }
  return 0;
}
