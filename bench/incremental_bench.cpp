// build/bin/dcquad-incremental-bench [--threads T] [--repeats R] [--target-quads N] [--markdown] [MESH...] — issue 13:
// incremental re-meshing after a local edit ([--edit largest|median] [--out DIR] [--no-patches]
// [--max-submesh-quads Q]: smaller submeshes, so that an edit re-meshes a smaller part). Per CAD mesh (default: the CAD meshes of
// ../shared/data/meshes): a first full run fills a fresh result cache; the edit pushes a smooth
// bump (radius 3h, height 0.3h) into the middle of the largest (or median-sized) submesh and splits one triangle
// there (new geometry and connectivity); then the edited part is remeshed in full (no reuse) and
// incrementally (--reuse of the first run's report). Prints both times, the speed-up, the
// fraction of submeshes reused and the incremental run's stage times; checks both outputs are
// closed all-quad meshes. Times are wall-clock medians of --repeats runs (default 3), with the
// process CPU time (all threads) of the same runs, and the load average before and after each
// mesh (the machine may be shared); --markdown prints the README table's rows as well. A changed submesh that
// continues a previous one re-meshes only the patch around the edit ("patched",
// core/pipeline/patch_remesh.h); the per-submesh reasons of the patched and wholly re-meshed ones follow.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/mesh/io.h"
#include "core/pipeline/remesh.h"

namespace {

using namespace dcquad;
using Clock = std::chrono::steady_clock;

// A smooth bump along the vertex normals within `radius` of `centre` (vertices on sharp edges
// stay), and one triangle inside it split 1:3.
IndexedMesh bump(const IndexedMesh& in, const Vec3& centre, double radius, double height) {
  IndexedMesh out = in;
  const std::size_t nv = in.num_vertices();
  std::vector<Vec3> normal(nv, Vec3::Zero());
  std::vector<double> min_dot(nv, 1.0);
  std::vector<Vec3> face_normal(in.num_faces());
  for (std::size_t f = 0; f < in.num_faces(); ++f) {
    const auto* v = in.face_begin(f);
    face_normal[f] = (in.points[v[1]] - in.points[v[0]]).cross(in.points[v[2]] - in.points[v[0]]).normalized();
    for (int k = 0; k < 3; ++k) normal[v[k]] += face_normal[f];
  }
  for (std::size_t f = 0; f < in.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto v = in.face_begin(f)[k];
      min_dot[v] = std::min(min_dot[v], face_normal[f].dot(normal[v].normalized()));
    }
  std::vector<bool> moved(nv, false);
  for (std::size_t v = 0; v < nv; ++v) {
    const double d = (in.points[v] - centre).norm();
    if (d >= radius || min_dot[v] < 0.985) continue;
    out.points[v] += height * 0.5 * (1 + std::cos(M_PI * d / radius)) * normal[v].normalized();
    moved[v] = true;
  }
  for (std::size_t f = 0; f < in.num_faces(); ++f) {
    const auto* v = in.face_begin(f);
    if (!(moved[v[0]] && moved[v[1]] && moved[v[2]])) continue;
    const std::uint32_t a = v[0], b = v[1], c = v[2];
    const auto m = static_cast<std::uint32_t>(out.points.size());
    IndexedMesh split;
    split.points = out.points;
    split.points.push_back((out.points[a] + out.points[b] + out.points[c]) / 3);
    for (std::size_t g = 0; g < in.num_faces(); ++g) {
      const auto* w = in.face_begin(g);
      if (g == f)
        split.add_face({a, b, m});
      else
        split.add_face({w[0], w[1], w[2]});
    }
    split.add_face({b, c, m});
    split.add_face({c, a, m});
    return split;
  }
  return out;
}

// The process's CPU time so far (user + system, all threads), in ms.
double cpu_ms() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto ms = [](const timeval& t) { return 1e3 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_usec); };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

// The 1-minute load average, or -1.
double load_average() {
  double load[1] = {-1};
  return getloadavg(load, 1) == 1 ? load[0] : -1;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

bool valid(const RemeshResult& r) {
  const auto& q = r.report.quality;
  return q && q->quads == q->faces && q->boundary_edges == 0 && q->non_manifold_edges == 0 && q->orientation_consistent;
}

}  // namespace

int main(int argc, char** argv) {
  unsigned threads = 2;
  int repeats = 3;
  std::optional<std::size_t> target_quads;
  std::optional<double> max_submesh_quads;  // RemeshOptions::max_submesh_quads (a finer split: smaller submeshes)
  std::vector<std::string> meshes;
  std::optional<std::string> out_dir;
  bool markdown = false;  // --markdown: also print each mesh's README table row
  std::vector<std::string> rows;
  bool patches = true;  // --no-patches: RemeshOptions::reuse_patches off (changed submeshes re-meshed whole)
  bool edit_median = false;  // --edit median: bump the median-sized submesh instead of the largest  // writes NAME-edited.obj, NAME-full.obj, NAME-incremental.obj
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
      repeats = std::max(1, std::stoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--edit") && i + 1 < argc)
      edit_median = std::string(argv[++i]) == "median";
    else if (!std::strcmp(argv[i], "--markdown"))
      markdown = true;
    else if (!std::strcmp(argv[i], "--no-patches"))
      patches = false;
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
      out_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--target-quads") && i + 1 < argc)
      target_quads = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--max-submesh-quads") && i + 1 < argc)
      max_submesh_quads = std::stod(argv[++i]);
    else
      meshes.push_back(argv[i]);
  }
  if (meshes.empty())
    for (const char* name : {"fandisk.off", "rocker-arm.obj", "flange.stl", "t13_data.stl", "1002_tray_bottom.STL"})
      meshes.push_back(std::string(DCQUAD_MESH_DIR) + "/" + name);
  std::printf("threads %u, median of %d runs, edit in the %s submesh; full = the edited part remeshed without reuse\n",
              threads, repeats, edit_median ? "median-sized" : "largest");
  std::printf("%-22s %5s %9s %9s %7s %8s %7s %7s %9s %9s %7s %11s   incremental stages (ms): segment+fields stitch patch quad merge smooth quality other\n",
              "mesh", "subs", "full ms", "incr ms", "speedup", "reused", "patched", "valid", "full cpu", "incr cpu",
              "cpu x", "load");
  int status = 0;
  for (const auto& path : meshes) {
    if (!std::filesystem::exists(path)) {
      std::printf("%-22s missing\n", std::filesystem::path(path).filename().c_str());
      continue;
    }
    try {
      const double load_before = load_average();
      const IndexedMesh input = read_mesh(path);
      const auto cache_dir = std::filesystem::temp_directory_path() /
                             ("dcquad-incremental-bench-" + std::to_string(::getpid()));
      std::filesystem::remove_all(cache_dir);
      RemeshOptions options;
      options.threads = threads;
      options.target_quads = target_quads;
      if (max_submesh_quads) options.max_submesh_quads = *max_submesh_quads;
      options.cache = std::make_shared<ResultCache>(ResultCacheOptions{cache_dir});
      const RemeshResult first = remesh(input, options);
      const PreviousRun previous =
          previous_run_from_json(nlohmann::json::parse(report_to_json(first.report).dump()));
      // The edit, in the middle of the largest (or median-sized) submesh.
      const auto& subs = first.report.submeshes;
      std::vector<int> by_size(subs.size());
      for (std::size_t k = 0; k < subs.size(); ++k) by_size[k] = static_cast<int>(k);
      std::stable_sort(by_size.begin(), by_size.end(), [&](int a, int b) { return subs[a].quads < subs[b].quads; });
      // From the chosen submesh on (the largest downwards, the median upwards), the first whose
      // bump moves a vertex (a narrow submesh along sharp edges may have none that can move).
      const double h = first.report.target_edge_length;
      IndexedMesh edited;
      int edited_submesh = -1;
      for (std::size_t rank = 0; rank < by_size.size() && edited_submesh < 0; ++rank) {
        const std::size_t at = edit_median ? (by_size.size() / 2 + rank) % by_size.size() : by_size.size() - 1 - rank;
        const int target = by_size[at];
        Vec3 centre = Vec3::Zero();
        double n = 0;
        for (std::size_t f = 0; f < first.mesh.num_faces(); ++f)
          if (first.face_submesh[f] == target) {
            centre += first.mesh.points[first.mesh.face_begin(f)[0]];
            n += 1;
          }
        if (n == 0) continue;
        centre /= n;
        // The input vertex nearest that centroid (the centroid of a curved patch may lie off it).
        Vec3 best = input.points.front();
        for (const auto& p : input.points)
          if ((p - centre).squaredNorm() < (best - centre).squaredNorm()) best = p;
        edited = bump(input, best, 3 * h, 0.3 * h);
        if (edited.num_faces() != input.num_faces() || edited.points != input.points) edited_submesh = target;
      }
      if (edited_submesh < 0) throw Error(ErrorKind::kInternal, "no submesh can take the bump");

      std::vector<double> full_ms, incremental_ms, full_cpu, incremental_cpu;
      RemeshResult full, incremental;
      RemeshOptions full_options = options;
      full_options.cache.reset();  // a plain full run
      RemeshOptions incremental_options = options;
      incremental_options.reuse = previous;
      incremental_options.reuse_patches = patches;
      for (int r = 0; r < repeats; ++r) {
        auto t0 = Clock::now();
        double c0 = cpu_ms();
        full = remesh(edited, full_options);
        full_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        full_cpu.push_back(cpu_ms() - c0);
        t0 = Clock::now();
        c0 = cpu_ms();
        incremental = remesh(edited, incremental_options);
        incremental_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        incremental_cpu.push_back(cpu_ms() - c0);
        // Each incremental run rewrites the re-meshed entries; the next one still reuses `previous`'s.
      }
      if (out_dir) {
        const std::string stem = *out_dir + "/" + std::filesystem::path(path).stem().string();
        write_mesh(stem + "-edited.obj", edited);
        write_mesh(stem + "-full.obj", full.mesh);
        write_mesh(stem + "-incremental.obj", incremental.mesh);
      }
      const auto& rep = incremental.report;
      const double f = median(full_ms), i = median(incremental_ms);
      const double fc = median(full_cpu), ic = median(incremental_cpu);
      const double load_after = load_average();
      const bool ok = valid(full) && valid(incremental);
      if (!ok) status = 1;
      const auto& t = rep.timings_ms;
      // other: the rest of the run's total (classification, repeat detection, caching, the report)
      const double other = t.total - (t.segment + t.fields + t.stitch + t.patch + t.quadrangulate + t.merge + t.smooth + t.quality);
      std::printf("%-22s %5zu %9.0f %9.0f %6.1fx %3zu/%-3zu %7zu %7s %9.0f %9.0f %6.1fx %5.1f-%-5.1f   %.0f %.0f %.0f %.0f %.0f %.0f %.0f %.0f\n",
                  std::filesystem::path(path).filename().c_str(), rep.submeshes.size(), f, i, f / i, rep.reuse.reused,
                  rep.submeshes.size(), rep.reuse.patched, ok ? "yes" : "NO", fc, ic, fc / ic, load_before, load_after,
                  t.segment + t.fields, t.stitch, t.patch, t.quadrangulate, t.merge, t.smooth, t.quality, other);
      std::printf("%-22s full hausdorff %.5f, incremental (remeshed part + previous) %.5f; min SJ %.3f vs %.3f\n", "",
                  full.report.quality->hausdorff.value_or(-1), rep.quality->hausdorff.value_or(-1),
                  full.report.quality->scaled_jacobian.min, rep.quality->scaled_jacobian.min);
      std::size_t remeshed_faces = 0, patched_faces = 0, faces = 0;
      for (const auto& sr : rep.submeshes) {
        faces += sr.faces;
        const bool patched = sr.reuse_reason.rfind("patch re-meshed", 0) == 0;
        if (!sr.reused && !patched) remeshed_faces += sr.faces;
        if (patched) patched_faces += sr.faces;
      }
      std::printf(
          "%-22s re-meshed whole %.1f%% of the input faces, patched submeshes %.1f%%; segmentation %s (%zu of %zu "
          "previous submeshes untouched, %zu faces changed)\n",
          "", 100.0 * static_cast<double>(remeshed_faces) / static_cast<double>(faces),
          100.0 * static_cast<double>(patched_faces) / static_cast<double>(faces), rep.reuse.segmentation.c_str(),
          rep.reuse.kept_submeshes, first.report.submeshes.size(), rep.reuse.changed_faces);
      if (markdown) {
        char row[512];
        std::snprintf(row, sizeof row, "| %s | %zu | %s | %.1f %% / %.1f %% | %.0f | %.0f | %.1fx | %zu/%zu | %zu |",
                      std::filesystem::path(path).filename().c_str(), rep.submeshes.size(),
                      edit_median ? "median" : "largest",
                      100.0 * static_cast<double>(remeshed_faces) / static_cast<double>(faces),
                      100.0 * static_cast<double>(patched_faces) / static_cast<double>(faces), f, i, f / i,
                      rep.reuse.reused, rep.submeshes.size(), rep.reuse.patched);
        rows.push_back(row);
      }
      for (const auto& sr : rep.submeshes)
        if (sr.reuse_reason.rfind("patch re-meshed", 0) == 0 || sr.reuse_reason.rfind("re-meshed whole", 0) == 0)
          std::printf("%-22s submesh %d (%zu faces): %s\n", "", sr.id, sr.faces, sr.reuse_reason.c_str());
      const auto& ft = full.report.timings_ms;
      std::printf(
          "%-22s full run stages (ms): segment %.0f fields %.0f stitch %.0f quad %.0f merge %.0f smooth %.0f "
          "quality %.0f; incremental: segment %.0f fields %.0f, stitch solve %.0f ms\n",
          "", ft.segment, ft.fields, ft.stitch, ft.quadrangulate, ft.merge, ft.smooth, ft.quality, t.segment, t.fields,
          rep.stitching.solve_ms);
      std::map<std::string, int> reasons;
      for (const auto& sr : rep.submeshes) ++reasons[sr.reuse_reason.substr(0, 40)];
      std::printf("%-22s reasons:", "");
      for (const auto& [reason, count] : reasons) std::printf(" %s x%d;", reason.c_str(), count);
      std::printf("\n");
      std::fflush(stdout);
      std::filesystem::remove_all(cache_dir);
    } catch (const Error& e) {
      std::printf("%-22s error: %s\n", std::filesystem::path(path).filename().c_str(), e.what());
      status = 1;
    }
  }
  for (const auto& row : rows) std::printf("%s\n", row.c_str());
  return status;
}
