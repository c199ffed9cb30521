// dcquad-segment-bench — end-to-end timer of segmentation (issue 3): for each input, the wall time
// of every step of segment_mesh (method choice, proxy decimation, proxy segmentation, map-back,
// connect, boundary smoothing, discs, balance), their total, and the counts; then one timed
// segment_mesh call, checked to give the same labels as the steps. Loading is timed apart (it is
// not segmentation). Speed targets live here, never in unit tests.
//   dcquad-segment-bench MESH... [--method auto|features|sdf] [--max-faces N] [--json]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/mesh/io.h"
#include "core/mesh/repair.h"
#include "segmentation/balance.h"
#include "segmentation/proxy.h"
#include "segmentation/segment.h"

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

// User + system CPU time of the process so far, in ms (segmentation is single-threaded, so on a
// loaded machine this is the figure to compare with the wall-clock target).
double cpu_ms() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return (static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e3 +
          static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e3);
}

// The method's own segmentation with discs but no size cap, as segment_mesh runs it.
dcquad::SegmentationResult run_method(const dcquad::TriMesh& mesh, dcquad::SegmentationMethod method,
                                      const dcquad::SegmentOptions& options) {
  if (method == dcquad::SegmentationMethod::kSdf) {
    dcquad::SdfSegmentationOptions sdf = options.sdf;
    sdf.max_submesh_faces = mesh.n_faces();
    return dcquad::segment_by_sdf(mesh, sdf);
  }
  dcquad::FeatureSegmentationOptions features = options.features;
  features.max_submesh_faces = mesh.n_faces();
  return dcquad::segment_by_features(mesh, features);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dcquad segmentation benchmark"};
  std::vector<std::string> inputs;
  std::string method_name = "auto";
  std::size_t max_faces = dcquad::SegmentOptions{}.max_submesh_faces;
  bool json = false;
  app.add_option("meshes", inputs, "input meshes")->required();
  app.add_option("--method", method_name, "auto, features or sdf")->check(CLI::IsMember({"auto", "features", "sdf"}));
  app.add_option("--max-faces", max_faces, "cap on faces per submesh")->check(CLI::PositiveNumber);
  app.add_flag("--json", json, "one JSON object per input instead of a table");
  CLI11_PARSE(app, argc, argv);

  dcquad::SegmentOptions options;
  options.method = method_name == "features" ? dcquad::SegmentationMethod::kFeatures
                   : method_name == "sdf"    ? dcquad::SegmentationMethod::kSdf
                                             : dcquad::SegmentationMethod::kAuto;
  options.max_submesh_faces = max_faces;

  if (!json)
    std::printf("| mesh | faces | load ms | choose | decimate | segment | map back | connect | smooth | discs | "
                "balance | total ms | CPU ms | segment_mesh ms | CPU ms | same | method | proxy faces | submeshes | islands | "
                "smoothed | balance parts |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  int status = 0;
  for (const auto& path : inputs) {
    try {
      auto t = Clock::now();
      const dcquad::TriMesh mesh = dcquad::to_trimesh(dcquad::repair_mesh(dcquad::read_mesh(path)).mesh);
      const double load_ms = ms_since(t);

      std::map<std::string, double> step;
      const double cpu_start = cpu_ms();
      t = Clock::now();
      const dcquad::MethodChoice choice = dcquad::choose_segmentation_method(mesh, options);
      step["choose"] = ms_since(t);
      const bool sdf = choice.method == dcquad::SegmentationMethod::kSdf;
      const auto proxy_above = sdf ? options.proxy_above_faces_sdf : options.proxy_above_faces_features;
      dcquad::BalanceOptions balance;
      balance.max_faces = options.max_submesh_faces;
      balance.max_area = options.max_submesh_area;
      balance.splitter = options.balance_splitter;
      balance.imbalance = options.balance_imbalance;
      balance.seed = options.seed;
      dcquad::SegmentationResult seg;
      std::vector<int> labels;
      std::size_t islands = 0, smoothed = 0, balance_parts = 0;
      if (proxy_above && mesh.n_faces() > *proxy_above) {
        dcquad::ProxyOptions proxy;
        proxy.target_faces = sdf ? options.proxy_faces_sdf : options.proxy_faces_features;
        proxy.boundary_smoothing_passes = options.proxy_smoothing_passes;
        proxy.max_submesh_faces = options.max_submesh_faces;
        proxy.max_submesh_area = options.max_submesh_area;
        double balance_ms = 0;
        const auto result = dcquad::segment_with_proxy(
            mesh,
            [&](const dcquad::TriMesh& p, std::size_t cap) {
              dcquad::SegmentationResult on_proxy = run_method(p, choice.method, options);
              const auto tb = Clock::now();
              dcquad::BalanceOptions scaled = balance;
              scaled.max_faces = std::max<std::size_t>(1, static_cast<std::size_t>(static_cast<double>(cap) * options.proxy_cap_margin));
              if (scaled.max_area) *scaled.max_area *= options.proxy_cap_margin;
              const auto b = dcquad::balance_submeshes(p, on_proxy.face_label, scaled);
              balance_parts = b.added_parts + b.disc_bisections;
              on_proxy.face_label = b.face_label;
              balance_ms = ms_since(tb);
              return on_proxy;
            },
            proxy);
        step["decimate"] = result.timings_ms.decimate;
        step["segment"] = result.timings_ms.segment - balance_ms;
        step["balance"] = balance_ms;
        step["map_back"] = result.timings_ms.map_back;
        step["connect"] = result.timings_ms.connect;
        step["smooth"] = result.timings_ms.smooth;
        step["discs"] = result.timings_ms.discs;
        islands = result.islands;
        smoothed = result.smoothed_faces;
        seg = result.segmentation;
        labels = seg.face_label;
      } else {
        t = Clock::now();
        seg = run_method(mesh, choice.method, options);
        step["segment"] = ms_since(t);
        t = Clock::now();
        const dcquad::BalanceResult balanced = dcquad::balance_submeshes(mesh, seg.face_label, balance);
        step["balance"] = ms_since(t);
        balance_parts = balanced.added_parts + balanced.disc_bisections;
        labels = balanced.face_label;
      }
      double total = 0;
      for (const auto& [name, ms] : step) total += ms;
      const double total_cpu = cpu_ms() - cpu_start;

      const double cpu_end_to_end_start = cpu_ms();
      t = Clock::now();
      const dcquad::SegmentationResult end_to_end = dcquad::segment_mesh(mesh, options);
      const double end_to_end_ms = ms_since(t);
      const double end_to_end_cpu = cpu_ms() - cpu_end_to_end_start;
      const bool same = end_to_end.face_label == labels;
      if (!same) status = 1;

      if (json) {
        nlohmann::json row{{"mesh", path},
                           {"faces", mesh.n_faces()},
                           {"load_ms", load_ms},
                           {"steps_ms", step},
                           {"total_ms", total},
                           {"total_cpu_ms", total_cpu},
                           {"segment_mesh_ms", end_to_end_ms},
                           {"segment_mesh_cpu_ms", end_to_end_cpu},
                           {"same_labels", same},
                           {"method", dcquad::segmentation_method_name(choice.method)},
                           {"reason", choice.reason},
                           {"proxy_faces", seg.proxy_faces},
                           {"submeshes", end_to_end.submesh_count},
                           {"islands", islands},
                           {"smoothed_faces", smoothed},
                           {"balance_parts", balance_parts}};
        std::cout << row.dump() << '\n';
        continue;
      }
      auto get = [&](const char* name) { return step.count(name) ? step[name] : 0.0; };
      std::printf("| %s | %zu | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %s | %s | %zu "
                  "| %d | %zu | %zu | %zu |\n",
                  path.c_str(), mesh.n_faces(), load_ms, get("choose"), get("decimate"), get("segment"), get("map_back"),
                  get("connect"), get("smooth"), get("discs"), get("balance"), total, total_cpu, end_to_end_ms, end_to_end_cpu,
                  same ? "yes" : "NO", dcquad::segmentation_method_name(choice.method), seg.proxy_faces,
                  end_to_end.submesh_count, islands, smoothed, balance_parts);
      std::printf("|   reason: %s |\n", choice.reason.c_str());
    } catch (const dcquad::Error& e) {
      std::printf("| %s | failed (%s): %s |\n", path.c_str(), dcquad::error_kind_name(e.kind()), e.what());
      status = 1;
    }
    std::fflush(stdout);
  }
  return status;
}
