// build/bin/dcquad-wave-bench [--threads T] [--target-quads N] [--pattern-smoothing K] [--no-pattern]
//                            [--dump DIR] MESH... | --synthetic | [--obj DIR] --load TASK... — issue 6: the wave path vs
// the Blossom path on the same unmatched submeshes. Each mesh runs through remesh() (templates on,
// so only unmatched submeshes become tasks); the submesh executor runs both quadrangulate_wave()
// and the Blossom path on every task and records: whether the wave succeeded (and the refusal
// reason otherwise), quad count, interior singularities, angle RSD and minimum scaled Jacobian
// of both results (core/metrics/quality.h definitions, per submesh). The pipeline itself carries
// on with the Blossom result. Prints one line per submesh, then totals and the reasons.
// --synthetic: the same comparison on procedural 4-sided patches (planar, sphere) instead.
// --pattern-smoothing K, --repair-rounds K, --untangle-sweeps K: WavePatternOptions::smoothing_iterations,
// repair_rounds, untangle_sweeps; --only PREFIX (with --load): WavePatternOptions::only; --no-pattern: the single-chart
// slice only (WaveSingular::kRefuse), for comparison.
// --dump DIR: every task the wave refuses is written to DIR/<mesh>-<id>.task (text: the task's
// surface, field, samples and midpoints); --load FILE... (last option): re-runs the wave on dumped
// tasks and prints the result or the reason, for looking at refusals one by one; with --obj DIR
// the valid results are written as DIR/<id>.obj. --dump-all DIR: every unmatched task is written
// (taken or not, for --load), the wave and the comparison are skipped.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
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
  Shape blossom, wave, blossom_equal;  // blossom_equal: Blossom at the wave's quad count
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

// A task as text (full precision), and back.
void write_task(const SubmeshTask& t, const std::string& path) {
  std::ofstream o(path);
  o.precision(17);
  o << "task " << t.id << "\nedge_length " << t.edge_length << "\nmax_deviation " << t.max_deviation << "\n";
  o << "points " << t.surface.points.size() << "\n";
  for (const Vec3& p : t.surface.points) o << p.x() << " " << p.y() << " " << p.z() << "\n";
  o << "faces " << t.surface.num_faces() << "\n";
  for (std::size_t f = 0; f < t.surface.num_faces(); ++f) {
    const auto* v = t.surface.face_begin(f);
    o << v[0] << " " << v[1] << " " << v[2] << "\n";
  }
  o << "directions " << t.face_direction.size() << "\n";
  for (const Vec3& d : t.face_direction) o << d.x() << " " << d.y() << " " << d.z() << "\n";
  o << "loops " << t.loops.size() << "\n";
  for (std::size_t l = 0; l < t.loops.size(); ++l) {
    o << "samples " << t.loops[l].size() << "\n";
    for (const BoundarySample& b : t.loops[l])
      o << b.point.global_id << " " << b.point.position.x() << " " << b.point.position.y() << " " << b.point.position.z() << " "
        << b.from << " " << b.to << " " << b.t << "\n";
    for (const SharedPoint& m : t.midpoints[l])
      o << m.global_id << " " << m.position.x() << " " << m.position.y() << " " << m.position.z() << "\n";
  }
}

SubmeshTask read_task(const std::string& path) {
  std::ifstream in(path);
  SubmeshTask t;
  std::string word;
  std::size_t n = 0;
  in >> word >> t.id >> word >> t.edge_length >> word >> t.max_deviation >> word >> n;
  t.surface.points.resize(n);
  for (Vec3& p : t.surface.points) in >> p.x() >> p.y() >> p.z();
  in >> word >> n;
  for (std::size_t f = 0; f < n; ++f) {
    std::uint32_t a = 0, b = 0, c = 0;
    in >> a >> b >> c;
    t.surface.add_face({a, b, c});
  }
  in >> word >> n;
  t.face_direction.resize(n);
  for (Vec3& d : t.face_direction) in >> d.x() >> d.y() >> d.z();
  in >> word >> n;
  t.loops.resize(n);
  t.midpoints.resize(n);
  for (std::size_t l = 0; l < t.loops.size(); ++l) {
    in >> word >> n;
    t.loops[l].resize(n);
    t.midpoints[l].resize(n);
    for (BoundarySample& b : t.loops[l])
      in >> b.point.global_id >> b.point.position.x() >> b.point.position.y() >> b.point.position.z() >> b.from >> b.to >> b.t;
    for (SharedPoint& m : t.midpoints[l]) in >> m.global_id >> m.position.x() >> m.position.y() >> m.position.z();
  }
  if (!in) throw Error(ErrorKind::kInvalidInput, "cannot read task " + path);
  return t;
}

void write_obj(const SubmeshQuads& q, const std::string& path) {
  std::ofstream o(path);
  o.precision(10);
  for (const Vec3& p : q.points) o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& f : q.quads) o << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << " " << f[3] + 1 << "\n";
}

// --load: the wave on dumped tasks, one line each.
int load(const std::vector<std::string>& files, const WaveOptions& options, const std::string& obj_dir) {
  std::size_t ok = 0;
  for (const std::string& file : files) {
    const SubmeshTask task = read_task(file);
    const auto start = std::chrono::steady_clock::now();
    auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    try {
      const SubmeshQuads q = quadrangulate_wave(task, options);
      const Shape s = shape_of(q, 0);
      ++ok;
      std::printf("%s: ok %s quads %zu sing %zu rsd %.3f minSJ %.3f (%.1f s)\n", file.c_str(), q.placement.c_str(), s.quads,
                  s.singularities, s.rsd, s.min_sj, seconds());
      if (!obj_dir.empty()) write_obj(q, obj_dir + "/" + std::to_string(task.id) + ".obj");
    } catch (const Error& e) {
      std::printf("%s: refused (%.1f s): %s\n", file.c_str(), seconds(), e.what());
    }
  }
  std::printf("wave succeeded on %zu of %zu tasks\n", ok, files.size());
  return 0;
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
  std::optional<int> pattern_smoothing, repair_rounds, untangle_sweeps;
  std::string only;
  bool pattern_off = false;
  std::string dump_dir, dump_all_dir, obj_dir;
  std::vector<std::string> loads;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc) threads = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (a == "--target-quads" && i + 1 < argc) target_quads = static_cast<std::size_t>(std::atoll(argv[++i]));
    else if (a == "--pattern-smoothing" && i + 1 < argc) pattern_smoothing = std::atoi(argv[++i]);
    else if (a == "--repair-rounds" && i + 1 < argc) repair_rounds = std::atoi(argv[++i]);
    else if (a == "--untangle-sweeps" && i + 1 < argc) untangle_sweeps = std::atoi(argv[++i]);
    else if (a == "--only" && i + 1 < argc) only = argv[++i];
    else if (a == "--no-pattern") pattern_off = true;
    else if (a == "--synthetic") return synthetic();
    else if (a == "--dump" && i + 1 < argc) dump_dir = argv[++i];
    else if (a == "--dump-all" && i + 1 < argc) dump_all_dir = argv[++i];
    else if (a == "--obj" && i + 1 < argc) obj_dir = argv[++i];
    else if (a == "--load") {
      while (i + 1 < argc) loads.push_back(argv[++i]);
    }
    else meshes.push_back(a);
  }
  if (!loads.empty()) {
    WaveOptions wave_options;
    if (pattern_smoothing) wave_options.pattern.smoothing_iterations = *pattern_smoothing;
    if (repair_rounds) wave_options.pattern.repair_rounds = *repair_rounds;
    if (untangle_sweeps) wave_options.pattern.untangle_sweeps = *untangle_sweeps;
    wave_options.pattern.only = only;
    if (pattern_off) wave_options.singular = WaveSingular::kRefuse;
    return load(loads, wave_options, obj_dir);
  }
  if (meshes.empty()) {
    std::fprintf(stderr, "usage: dcquad-wave-bench [--threads T] [--target-quads N] [--pattern-smoothing K] [--repair-rounds K] [--untangle-sweeps K] [--no-pattern] [--dump DIR | --dump-all DIR] MESH... | --synthetic | [--obj DIR] --load TASK...\n");
    return 1;
  }
  // Totals per mesh and over all meshes (the last entry), over the submeshes the wave took.
  struct Totals {
    std::string name;
    std::size_t all = 0, ok = 0, equal = 0, b_sing = 0, w_sing = 0, e_sing = 0, b_quads = 0, w_quads = 0, e_quads = 0;
    std::size_t ew_sing = 0, ew_quads = 0;  // the wave on the equal-count submeshes
    double b_rsd = 0, w_rsd = 0, e_rsd = 0, ew_rsd = 0;
  };
  std::vector<Totals> totals;
  Totals sum;
  sum.name = "all";
  std::map<std::string, std::size_t> reasons;
  for (const std::string& path : meshes) {
    std::vector<Row> rows;
    std::mutex mutex;
    RemeshOptions options;
    options.threads = threads;
    options.target_quads = target_quads;
    options.compute_quality = false;
    std::size_t dumped = 0;
    options.submesh_executor = [&](const SubmeshTask& task, const SubmeshQuadOptions& quad_options) {
      using Clock = std::chrono::steady_clock;
      if (!dump_all_dir.empty()) {  // every task written, Blossom only (no comparison)
        const std::size_t slash = path.find_last_of('/');
        write_task(task, dump_all_dir + "/" + path.substr(slash == std::string::npos ? 0 : slash + 1) + "-" + std::to_string(task.id) + ".task");
        {
          std::lock_guard<std::mutex> lock(mutex);
          ++dumped;
        }
        return quadrangulate_submesh(task, quad_options);
      }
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
        if (repair_rounds) wave_options.pattern.repair_rounds = *repair_rounds;
        if (untangle_sweeps) wave_options.pattern.untangle_sweeps = *untangle_sweeps;
        if (pattern_off) wave_options.singular = WaveSingular::kRefuse;
        const SubmeshQuads wave = quadrangulate_wave(task, wave_options);
        row.wave = shape_of(wave, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        row.wave_ok = true;
      } catch (const Error& e) {
        row.reason = e.what();
        if (!dump_dir.empty()) {
          const std::size_t slash = path.find_last_of('/');
          write_task(task, dump_dir + "/" + path.substr(slash == std::string::npos ? 0 : slash + 1) + "-" + std::to_string(task.id) + ".task");
        }
      }
      // Blossom at the wave's quad count: the same task (same boundary samples) with its interior
      // edge length scaled by sqrt(last count / wave's count), up to 8 times, the closest kept,
      // until within 5 %.
      if (row.wave_ok) {
        SubmeshTask scaled = task;
        Shape best = row.blossom, last = row.blossom;
        auto off = [&](const Shape& s) { return std::abs(static_cast<double>(s.quads) / static_cast<double>(row.wave.quads) - 1); };
        for (int round = 0; round < 8 && off(best) > 0.05; ++round) {
          scaled.edge_length *= std::sqrt(static_cast<double>(last.quads) / static_cast<double>(row.wave.quads));
          try {
            last = shape_of(quadrangulate_submesh(scaled, quad_options), 0);
          } catch (const Error&) {
            break;
          }
          if (off(last) < off(best)) best = last;
        }
        row.blossom_equal = best;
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
    if (!dump_all_dir.empty()) {
      std::printf("%s: %zu tasks written to %s\n", path.c_str(), dumped, dump_all_dir.c_str());
      continue;
    }
    std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.id < b.id; });
    Totals t;
    t.name = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
    std::printf("== %s: %zu unmatched submeshes\n", path.c_str(), rows.size());
    std::printf("  id  faces | blossom quads sing   rsd  minSJ     ms | wave quads sing   rsd  minSJ     ms | blossom at wave's count: quads sing   rsd | reason\n");
    for (const Row& r : rows) {
      ++t.all;
      std::printf("%4u %6zu | %13zu %4zu %5.3f %6.3f %6.0f |", r.id, r.faces, r.blossom.quads, r.blossom.singularities,
                  r.blossom.rsd, r.blossom.min_sj, r.blossom.ms);
      if (r.wave_ok) {
        ++t.ok;
        t.b_sing += r.blossom.singularities;
        t.w_sing += r.wave.singularities;
        t.b_quads += r.blossom.quads;
        t.w_quads += r.wave.quads;
        t.b_rsd += r.blossom.rsd;
        t.w_rsd += r.wave.rsd;
        const bool equal = std::abs(static_cast<double>(r.blossom_equal.quads) / static_cast<double>(r.wave.quads) - 1) <= 0.05;
        if (equal) {
          ++t.equal;
          t.e_sing += r.blossom_equal.singularities;
          t.e_quads += r.blossom_equal.quads;
          t.e_rsd += r.blossom_equal.rsd;
          t.ew_sing += r.wave.singularities;
          t.ew_quads += r.wave.quads;
          t.ew_rsd += r.wave.rsd;
        }
        std::printf(" %10zu %4zu %5.3f %6.3f %6.0f | %29zu %4zu %5.3f | %s\n", r.wave.quads, r.wave.singularities, r.wave.rsd,
                    r.wave.min_sj, r.wave.ms, r.blossom_equal.quads, r.blossom_equal.singularities, r.blossom_equal.rsd,
                    equal ? "" : "(count not matched within 5 %)");
      } else {
        ++reasons[reason_class(r.reason)];
        std::printf("          - refused                  |                                         | %s\n", r.reason.c_str());
      }
    }
    totals.push_back(t);
    sum.all += t.all, sum.ok += t.ok, sum.equal += t.equal, sum.b_sing += t.b_sing, sum.w_sing += t.w_sing;
    sum.e_sing += t.e_sing, sum.b_quads += t.b_quads, sum.w_quads += t.w_quads, sum.e_quads += t.e_quads;
    sum.b_rsd += t.b_rsd, sum.w_rsd += t.w_rsd, sum.e_rsd += t.e_rsd;
    sum.ew_sing += t.ew_sing, sum.ew_quads += t.ew_quads, sum.ew_rsd += t.ew_rsd;
  }
  totals.push_back(sum);
  std::printf("\nmesh               | unmatched  wave taken | on those: quads B / W  sing B / W  mean RSD B / W | at equal count (n): quads B / W  sing B / W  mean RSD B / W\n");
  for (const Totals& t : totals) {
    const double ok = std::max<double>(1.0, static_cast<double>(t.ok));
    const double equal = std::max<double>(1.0, static_cast<double>(t.equal));
    std::printf("%-18s | %9zu %5zu (%3.0f%%) | %8zu / %-6zu %5zu / %-4zu %5.3f / %5.3f | (%3zu) %7zu / %-6zu %5zu / %-4zu %5.3f / %5.3f\n", t.name.c_str(),
                t.all, t.ok, t.all ? 100.0 * static_cast<double>(t.ok) / static_cast<double>(t.all) : 0.0, t.b_quads, t.w_quads,
                t.b_sing, t.w_sing, t.b_rsd / ok, t.w_rsd / ok, t.equal, t.e_quads, t.ew_quads, t.e_sing, t.ew_sing,
                t.e_rsd / equal, t.ew_rsd / equal);
  }
  std::printf("\nwave succeeded on %zu of %zu unmatched submeshes (%.1f%%), fell back on %zu\n", sum.ok, sum.all,
              sum.all ? 100.0 * static_cast<double>(sum.ok) / static_cast<double>(sum.all) : 0.0, sum.all - sum.ok);
  for (const auto& [why, n] : reasons) std::printf("  refused %3zu x  %s\n", n, why.c_str());
  return 0;
}
