// dcquad-remesh-bench — end-to-end timer: remeshes each input and prints, per input, the wall
// time of every stage, the thread count, the CPU time, the peak RSS and the quality figures (one
// table row per run; with --json, one JSON object per run). Speed targets live here, never in
// unit tests.
//   dcquad-remesh-bench MESH... [--target-quads N] [--threads T] [--json] [--output OUT]
// Scaling mode (issue 9): refinements of one real model (bench/large_input.h: each triangle split
// into K x K, K = 1, 2, 3, 4 by default: amo.off gives 90K, 360K, 810K and 1.44M vertices) remeshed
// at the same target quad count; per size: n (input vertices), the wall time of every stage, the
// CPU time, and t / (n log n) normalised to the first row; then the fitted exponent p of t ~ n^p
// per stage (least squares on log t, log n), next to the exponent that n log n has over the range.
//   dcquad-remesh-bench --scaling BASE_MESH [--splits 1,2,3,4] [--target-quads N] [--threads T]
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench/large_input.h"
#include "core/error.h"
#include "core/mesh/io.h"
#include "core/mesh/repair.h"
#include "core/pipeline/remesh.h"

namespace {

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// User + system CPU seconds of the process so far, all threads: on a loaded machine the figure
// to compare, next to the wall time.
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
}

// Which malloc the process runs with: TBB's scalable proxy when it is loaded (e.g. LD_PRELOAD=
// libtbbmalloc_proxy.so.2), else the system's.
std::string allocator_name() {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);)
    if (line.find("libtbbmalloc_proxy") != std::string::npos) return "tbbmalloc_proxy";
  return "system malloc";
}

// The stages of one run, in seconds; `names` are their column titles.
const std::vector<std::string> kStageNames = {"segment", "fields", "stitch", "quadrangulate", "merge", "smooth", "quality"};
std::vector<double> stage_seconds(const dcquad::StageTimings& t) {
  return {t.segment / 1e3, t.fields / 1e3, t.stitch / 1e3, t.quadrangulate / 1e3, t.merge / 1e3, t.smooth / 1e3,
          t.quality / 1e3};
}

// Least-squares slope of log y against log x (points with y <= 0 are left out); NaN with < 2 points.
double fitted_exponent(const std::vector<double>& x, const std::vector<double>& y) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(y[i] > 0) || !(x[i] > 0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    n += 1;
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  const double d = n * sxx - sx * sx;
  return n >= 2 && d > 0 ? (n * sxy - sx * sy) / d : std::nan("");
}

int run_scaling(const std::string& base_path, const std::vector<int>& splits, const dcquad::RemeshOptions& options) {
  const dcquad::IndexedMesh base = dcquad::repair_mesh(dcquad::read_mesh(base_path)).mesh;
  std::printf("scaling: %s refined K x K per triangle, allocator: %s\n\n", base_path.c_str(), allocator_name().c_str());
  std::printf("| K | n (vertices) | faces | threads | total s | CPU s |");
  for (const auto& name : kStageNames) std::printf(" %s |", name.c_str());
  std::printf(" quads | t/(n log n) | CPU/(n log n) |\n|---|---|---|---|---|---|");
  for (std::size_t i = 0; i < kStageNames.size(); ++i) std::printf("---|");
  std::printf("---|---|---|\n");
  std::vector<double> ns, totals, cpus;
  std::vector<std::vector<double>> stages(kStageNames.size());
  for (const int k : splits) {
    double n = 0;
    dcquad::RemeshReport report;
    double cpu = 0;
    {
      dcquad::RefineOptions refine;
      refine.splits = k;
      const dcquad::IndexedMesh mesh = dcquad::refine_uniformly(base, refine);
      n = static_cast<double>(mesh.num_vertices());
      const double cpu0 = cpu_seconds();
      report = dcquad::remesh(mesh, options).report;
      cpu = cpu_seconds() - cpu0;
    }
    const auto& t = report.timings_ms;
    const std::vector<double> s = stage_seconds(t);
    ns.push_back(n);
    totals.push_back(t.total / 1e3);
    cpus.push_back(cpu);
    for (std::size_t j = 0; j < s.size(); ++j) stages[j].push_back(s[j]);
    const double nlogn = n * std::log(n), first = ns.front() * std::log(ns.front());
    std::printf("| %d | %.0f | %zu | %u | %.2f | %.2f |", k, n, report.input_faces, report.threads, t.total / 1e3, cpu);
    for (double x : s) std::printf(" %.2f |", x);
    std::printf(" %zu | %.2f | %.2f |\n", report.quality ? report.quality->quads : std::size_t{0},
                (t.total / 1e3 / nlogn) / (totals.front() / first), (cpu / nlogn) / (cpus.front() / first));
    std::fflush(stdout);
  }
  if (ns.size() >= 2) {
    const double lo = ns.front(), hi = ns.back();
    // n log n between the first and the last size is n^p with this p.
    const double nlogn_p = 1 + std::log(std::log(hi) / std::log(lo)) / std::log(hi / lo);
    std::printf("\nfitted exponent p (t ~ n^p, least squares), n from %.0f to %.0f (n log n is p = %.3f here):\n", lo, hi,
                nlogn_p);
    std::printf("| total | CPU |");
    for (const auto& name : kStageNames) std::printf(" %s |", name.c_str());
    std::printf("\n|---|---|");
    for (std::size_t i = 0; i < kStageNames.size(); ++i) std::printf("---|");
    std::printf("\n| %.2f | %.2f |", fitted_exponent(ns, totals), fitted_exponent(ns, cpus));
    for (const auto& st : stages) std::printf(" %.2f |", fitted_exponent(ns, st));
    std::printf("\n");
  }
  std::printf("peak RSS %.0f MB\n", peak_rss_mb());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dcquad end-to-end remeshing benchmark"};
  std::vector<std::string> inputs;
  std::optional<std::size_t> target_quads;
  std::optional<unsigned> threads;
  std::optional<std::string> output, scaling;
  std::vector<int> splits = {1, 2, 3, 4};
  bool json = false;
  app.add_option("meshes", inputs, "input meshes");
  app.add_option("--target-quads", target_quads, "wanted output quads (default: from the input size)");
  app.add_option("--threads", threads, "worker threads (default: all cores)");
  app.add_option("--output", output, "where to write the output (default: a per-process file in /tmp, removed)");
  app.add_flag("--json", json, "one JSON object per run instead of a table");
  app.add_option("--scaling", scaling, "scaling curve: refinements of this real triangle mesh instead of MESH...");
  app.add_option("--splits", splits, "with --scaling: parts per input edge of each refinement (faces x K^2)")
      ->delimiter(',')
      ->check(CLI::Range(1, 16));
  CLI11_PARSE(app, argc, argv);

  dcquad::RemeshOptions options;
  options.target_quads = target_quads;
  options.threads = threads;
  if (scaling) {
    try {
      return run_scaling(*scaling, splits, options);
    } catch (const dcquad::Error& e) {
      std::fprintf(stderr, "dcquad-remesh-bench: %s: %s\n", dcquad::error_kind_name(e.kind()), e.what());
      return 2;
    }
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "dcquad-remesh-bench: give MESH... or --scaling BASE_MESH\n");
    return 1;
  }
  const std::string out_path = output.value_or("/tmp/dcquad_bench_out_" + std::to_string(getpid()) + ".ply");

  if (!json) std::printf("allocator: %s\n\n", allocator_name().c_str());
  if (!json)
    std::printf("| mesh | in faces | threads | load | segment | fields | stitch | quadrangulate | merge | smooth | "
                "quality | write | total s | CPU s | peak RSS MB | quads | RSD | SJ min | SJ<0 %% | N_sp | Hausdorff |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& path : inputs) {
    try {
      const double cpu0 = cpu_seconds();
      const auto result = dcquad::remesh_file(path, out_path, options);
      const double cpu = cpu_seconds() - cpu0;
      const auto& r = result.report;
      const auto& t = r.timings_ms;
      const auto& q = *r.quality;
      if (json) {
        std::cout << nlohmann::json{{"mesh", path},
                                    {"report", dcquad::report_to_json(r)},
                                    {"cpu_s", cpu},
                                    {"allocator", allocator_name()},
                                    {"peak_rss_mb", peak_rss_mb()}}
                         .dump()
                  << '\n';
        continue;
      }
      std::printf("| %s | %zu | %u | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.0f | %zu | "
                  "%.3g | %.3g | %.2f | %zu | %.3g |\n",
                  path.c_str(), r.input_faces, r.threads, t.load / 1e3, t.segment / 1e3, t.fields / 1e3, t.stitch / 1e3,
                  t.quadrangulate / 1e3, t.merge / 1e3, t.smooth / 1e3, t.quality / 1e3, t.write / 1e3, t.total / 1e3, cpu,
                  peak_rss_mb(), q.quads, q.angle_rsd, q.scaled_jacobian.min, 100 * q.sj_below_0, q.singularities,
                  q.hausdorff.value_or(-1));
    } catch (const dcquad::Error& e) {
      std::printf("| %s | failed (%s): %s |\n", path.c_str(), dcquad::error_kind_name(e.kind()), e.what());
    }
  }
  if (!output) std::remove(out_path.c_str());
  return 0;
}
