// build/bin/dcquad-wave-bench [--threads T] [--target-quads N] [--pattern-smoothing K] [--no-pattern]
//                            MESH... | --synthetic — issue 6: the wave path vs
// the Blossom path on the same unmatched submeshes. Each mesh runs through remesh() (templates on,
// so only unmatched submeshes become tasks); the submesh executor runs both quadrangulate_wave()
// and the Blossom path on every task and records: whether the wave succeeded (and the refusal
// reason otherwise), quad count, interior singularities, angle RSD and minimum scaled Jacobian
// of both results (core/metrics/quality.h definitions, per submesh). The pipeline itself carries
// on with the Blossom result. Prints one line per submesh, then totals and the reasons.
// --synthetic: the same comparison on procedural 4-sided patches (planar, sphere) instead.
// --pattern-smoothing K: WavePatternOptions::smoothing_iterations; --no-pattern: the single-chart
// slice only (WaveSingular::kRefuse), for comparison.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/mesh/io.h"
#include "core/metrics/quality.h"
#include "core/pipeline/remesh.h"
#include "core/quad/boundary_sampling.h"
#include "core/quad/quadrangulate_submesh.h"
#include "core/quad/wave_quad.h"

namespace {

using namespace dcquad;

struct Shape {
  std::size_t quads = 0, singularities = 0;
  double rsd = 0, min_sj = 0, ms = 0;
};

Shape shape_of(const SubmeshQuads& q, double ms) {
  IndexedMesh m;
  m.points = q.points;
  for (const auto& f : q.quads) m.add_face(f.begin(), f.end());
  const QualityReport r = compute_quality(m);
  return {r.quads, r.singularities, r.angle_rsd, r.scaled_jacobian.min, ms};
}

struct Row {
  std::uint32_t id = 0;
  std::size_t faces = 0;
  Shape blossom, wave;
  bool wave_ok = false;
  std::string reason;
};

// The refusal without its varying numbers: digit runs become N, text after '(' is dropped.
std::string reason_class(const std::string& why) {
  std::string r;
  for (char c : why) {
    if (c == '(') break;
    if (c >= '0' && c <= '9') {
      if (r.empty() || r.back() != 'N') r += 'N';
      continue;
    }
    r += c;
  }
  return r;
}

// A triangulated n x n grid over [-1, 1]^2 (interior vertices jittered), optionally lifted onto
// a sphere of radius 2 (a curved 4-sided patch).
IndexedMesh square_patch(int n, bool sphere) {
  IndexedMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && j > 0 && i < n && j < n;
      const double v = static_cast<double>(j * (n + 1) + i);
      Vec3 p(-1 + 2.0 * i / n + (inner ? 0.3 / n * std::sin(3 * v) : 0.0), -1 + 2.0 * j / n + (inner ? 0.3 / n * std::cos(5 * v) : 0.0), 0);
      if (sphere) p.z() = std::sqrt(4 - p.x() * p.x() - p.y() * p.y());
      m.points.push_back(p);
    }
  auto id = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.add_face({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// The procedural 4-sided patches where the wave's single chart applies: Blossom vs wave.
int synthetic() {
  std::printf("patch                 gaps    | blossom quads sing   rsd  minSJ | wave quads sing   rsd  minSJ | wave method\n");
  for (const bool sphere : {false, true})
    for (const std::array<int, 4> gaps : {std::array<int, 4>{2, 2, 2, 2}, std::array<int, 4>{4, 4, 4, 4},
                                           std::array<int, 4>{6, 3, 6, 3}, std::array<int, 4>{8, 8, 8, 8}}) {
      const int n = 24;
      BoundarySamplingInput input;
      input.surface = square_patch(n, sphere);
      input.curves = {{0, gaps[0]}, {static_cast<std::uint32_t>(n), gaps[1]},
                      {static_cast<std::uint32_t>((n + 1) * (n + 1) - 1), gaps[2]}, {static_cast<std::uint32_t>(n * (n + 1)), gaps[3]}};
      std::map<std::array<long long, 3>, std::uint32_t> ids;
      input.global_id = [&ids](const Vec3& p) {
        const std::array<long long, 3> k{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9)};
        return ids.emplace(k, static_cast<std::uint32_t>(ids.size())).first->second;
      };
      input.edge_length = 2.0 / (2 * gaps[0]);
      input.max_deviation = 0.02;
      const SubmeshTask task = sample_task_boundary(input).task;
      SubmeshQuadOptions options;
      const Shape b = shape_of(quadrangulate_submesh(task, options), 0);
      options.unmatched = UnmatchedMethod::kWave;
      const SubmeshQuads wq = quadrangulate_submesh(task, options);
      const Shape w = shape_of(wq, 0);
      std::printf("%-21s %2d,%2d,%2d,%2d | %13zu %4zu %5.3f %6.3f | %10zu %4zu %5.3f %6.3f | %s\n",
                  sphere ? "sphere square r=2" : "planar square", gaps[0], gaps[1], gaps[2], gaps[3], b.quads,
                  b.singularities, b.rsd, b.min_sj, w.quads, w.singularities, w.rsd, w.min_sj,
                  wq.method_fallback.value_or(wq.method).c_str());
    }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  unsigned threads = 1;
  std::optional<std::size_t> target_quads;
  std::optional<int> pattern_smoothing;
  bool pattern_off = false;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc) threads = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (a == "--target-quads" && i + 1 < argc) target_quads = static_cast<std::size_t>(std::atoll(argv[++i]));
    else if (a == "--pattern-smoothing" && i + 1 < argc) pattern_smoothing = std::atoi(argv[++i]);
    else if (a == "--no-pattern") pattern_off = true;
    else if (a == "--synthetic") return synthetic();
    else meshes.push_back(a);
  }
  if (meshes.empty()) {
    std::fprintf(stderr, "usage: dcquad-wave-bench [--threads T] [--target-quads N] [--pattern-smoothing K] [--no-pattern] MESH... | --synthetic\n");
    return 1;
  }
  std::size_t all = 0, ok = 0, b_sing = 0, w_sing = 0, b_quads = 0, w_quads = 0;
  double b_rsd = 0, w_rsd = 0;
  std::map<std::string, std::size_t> reasons;
  for (const std::string& path : meshes) {
    std::vector<Row> rows;
    std::mutex mutex;
    RemeshOptions options;
    options.threads = threads;
    options.target_quads = target_quads;
    options.compute_quality = false;
    options.submesh_executor = [&](const SubmeshTask& task, const SubmeshQuadOptions& quad_options) {
      using Clock = std::chrono::steady_clock;
      Row row;
      row.id = task.id;
      row.faces = task.surface.num_faces();
      auto t0 = Clock::now();
      SubmeshQuads blossom = quadrangulate_submesh(task, quad_options);
      row.blossom = shape_of(blossom, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      t0 = Clock::now();
      try {
        WaveOptions wave_options = quad_options.wave;
        if (pattern_smoothing) wave_options.pattern.smoothing_iterations = *pattern_smoothing;
        if (pattern_off) wave_options.singular = WaveSingular::kRefuse;
        const SubmeshQuads wave = quadrangulate_wave(task, wave_options);
        row.wave = shape_of(wave, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        row.wave_ok = true;
      } catch (const Error& e) {
        row.reason = e.what();
      }
      std::lock_guard<std::mutex> lock(mutex);
      rows.push_back(row);
      return blossom;
    };
    try {
      (void)remesh(read_mesh(path), options);
    } catch (const Error& e) {
      std::printf("%s: remesh failed: %s\n", path.c_str(), e.what());
      continue;
    }
    std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.id < b.id; });
    std::printf("== %s: %zu unmatched submeshes\n", path.c_str(), rows.size());
    std::printf("  id  faces | blossom quads sing   rsd  minSJ     ms | wave quads sing   rsd  minSJ     ms | reason\n");
    for (const Row& r : rows) {
      ++all;
      std::printf("%4u %6zu | %13zu %4zu %5.3f %6.3f %6.0f |", r.id, r.faces, r.blossom.quads, r.blossom.singularities,
                  r.blossom.rsd, r.blossom.min_sj, r.blossom.ms);
      if (r.wave_ok) {
        ++ok;
        b_sing += r.blossom.singularities;
        w_sing += r.wave.singularities;
        b_quads += r.blossom.quads;
        w_quads += r.wave.quads;
        b_rsd += r.blossom.rsd;
        w_rsd += r.wave.rsd;
        std::printf(" %10zu %4zu %5.3f %6.3f %6.0f |\n", r.wave.quads, r.wave.singularities, r.wave.rsd, r.wave.min_sj, r.wave.ms);
      } else {
        ++reasons[reason_class(r.reason)];
        std::printf("          - refused                  | %s\n", r.reason.c_str());
      }
    }
  }
  std::printf("\nwave succeeded on %zu of %zu unmatched submeshes (%.1f%%), fell back on %zu\n", ok, all,
              all ? 100.0 * static_cast<double>(ok) / static_cast<double>(all) : 0.0, all - ok);
  if (ok > 0)
    std::printf("on those %zu: quads blossom %zu / wave %zu; singularities blossom %zu / wave %zu; mean angle RSD blossom %.3f / wave %.3f\n",
                ok, b_quads, w_quads, b_sing, w_sing, b_rsd / static_cast<double>(ok), w_rsd / static_cast<double>(ok));
  for (const auto& [why, n] : reasons) std::printf("  refused %3zu x  %s\n", n, why.c_str());
  return 0;
}
