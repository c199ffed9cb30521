// build/bin/dcquad-template-bench [--repeats R] [--only SUBSTRING] [--cpu-time] [--template-only] — issue 5: the template path
// (quadrangulate_template, core/quad/template_quad.h) against the general full-quad path
// (quadrangulate_submesh, core/quad/quadrangulate_submesh.h) on the same procedural submeshes
// (square patch, curved rectangle, disc cap, open cylinder wall; several sizes): time per output
// quad (median of R runs each), their ratio, and the quality of both results (min scaled
// Jacobian, interior irregular vertices). Single-threaded; the figures depend on the machine.
// build/bin/dcquad-template-bench --mesh FILE [--mesh FILE...]: the same comparison on the real
// matched submeshes of a model: remesh() with templates on and off (1 thread, no cache), and for
// every submesh that took a template with templates on, the same submesh (same id and input faces)
// in the run with templates off; time per quad from the job report (`ms`: a template's time
// includes its computation before the parallel loop) in each run, and their ratio.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/mesh/io.h"
#include "core/pipeline/remesh.h"
#include "core/geometry/quad_shape.h"
#include "core/quad/boundary_sampling.h"
#include "core/quad/quadrangulate_submesh.h"
#include "core/quad/template_quad.h"

namespace {

using dcquad::IndexedMesh;
using dcquad::Vec3;
constexpr double kPi = 3.14159265358979323846;

struct Case {
  std::string name;
  dcquad::SubmeshTask task;
  dcquad::TemplateSpec spec;
};

// nx-by-ny grid of unit squares split into triangles, mapped by f.
IndexedMesh grid(int nx, int ny, const std::function<Vec3(double, double)>& f) {
  IndexedMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.points.push_back(f(i, j));
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      m.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.add_face({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// Open cylinder of radius 1: nu around, nv along, height h (vertex 0 at angle 0, z = 0).
IndexedMesh cylinder(int nu, int nv, double h) {
  IndexedMesh m;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i)
      m.points.emplace_back(std::cos(2 * kPi * i / nu), std::sin(2 * kPi * i / nu), h * j / nv);
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * nu + (i % nu)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.add_face({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// Disc cap on the sphere of radius 2 over the unit disc: a centre fan and rings of `segments`.
IndexedMesh cap(int rings, int segments) {
  IndexedMesh m;
  m.points.emplace_back(0, 0, 2);
  for (int r = 1; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * kPi * s / segments, rho = static_cast<double>(r) / rings;
      m.points.emplace_back(rho * std::cos(a), rho * std::sin(a), std::sqrt(4 - rho * rho));
    }
  auto id = [&](int r, int s) { return r == 0 ? 0u : static_cast<std::uint32_t>(1 + (r - 1) * segments + s % segments); };
  for (int s = 0; s < segments; ++s) m.add_face({0, id(1, s), id(1, s + 1)});
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      m.add_face({id(r, s), id(r + 1, s), id(r + 1, s + 1)});
      m.add_face({id(r, s), id(r + 1, s + 1), id(r, s + 1)});
    }
  return m;
}

dcquad::BoundarySamplingResult sample(const IndexedMesh& m, const std::vector<dcquad::CurveStart>& curves, double h) {
  dcquad::BoundarySamplingInput input;
  input.surface = m;
  input.curves = curves;
  std::uint32_t next = 0;
  input.global_id = [&next](const Vec3&) { return next++; };
  input.edge_length = h;
  Vec3 lo = m.points[0], hi = m.points[0];
  for (const auto& p : m.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  input.max_deviation = 0.005 * (hi - lo).norm();  // the pipeline's default: 0.005 x bbox diagonal
  return dcquad::sample_task_boundary(input);
}

// Each shape at output sizes k = 1, 2, 4 and input density r: r input edges per output edge
// (r = 1: input triangles ~ 2 x output quads; r = 4: ~ 32 x).
std::vector<Case> cases() {
  std::vector<Case> out;
  // Tiny rectangles of 2 input triangles (most of cheese's matched submeshes: 2-20 input faces,
  // 4-16 quads), where fixed costs per submesh dominate both paths.
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{{2, 1}, {2, 2}}) {
    const IndexedMesh m = grid(1, 1, [](double x, double y) { return Vec3(2 * x, y, 0); });
    const auto s = sample(m, {{0, a}, {1, b}, {3, a}, {2, b}}, 0.5);
    dcquad::TemplateSpec spec;
    spec.corners = s.curve_first_sample;
    out.push_back({"tiny-rectangle/" + std::to_string(a) + "x" + std::to_string(b), s.task, spec});
  }
  for (int r : {1, 4}) {
    for (int k : {1, 2, 4}) {
      const int n = 8 * k * r;  // input segments per side
      const std::string tag = "/k" + std::to_string(k) + "r" + std::to_string(r);
      {  // flat square, 4k gaps per side
        const IndexedMesh m = grid(n, n, [](double x, double y) { return Vec3(x, y, 0); });
        const auto s = sample(m, {{0, 4 * k}, {static_cast<std::uint32_t>(n), 4 * k},
                                  {static_cast<std::uint32_t>((n + 1) * (n + 1) - 1), 4 * k},
                                  {static_cast<std::uint32_t>(n * (n + 1)), 4 * k}},
                              n / (8.0 * k));
        dcquad::TemplateSpec spec;
        spec.corners = s.curve_first_sample;
        out.push_back({"square" + tag, s.task, spec});
      }
      {  // a quarter cylinder of radius 1 and height pi/4: a bent rectangle, 4k x 2k gaps
        const IndexedMesh m = grid(n, n / 2, [n](double x, double y) {
          const double a = 0.5 * kPi * x / n;
          return Vec3(std::cos(a), std::sin(a), 0.5 * kPi * y / n);
        });
        const auto s = sample(m, {{0, 4 * k}, {static_cast<std::uint32_t>(n), 2 * k},
                                  {static_cast<std::uint32_t>((n + 1) * (n / 2 + 1) - 1), 4 * k},
                                  {static_cast<std::uint32_t>((n + 1) * (n / 2)), 2 * k}},
                              0.5 * kPi / (8.0 * k));
        dcquad::TemplateSpec spec;
        spec.corners = s.curve_first_sample;
        out.push_back({"bent-rectangle" + tag, s.task, spec});
      }
      {  // disc cap, 8k gaps around
        const IndexedMesh m = cap(std::max(2, n / 2), 2 * n);
        const auto s = sample(m, {{static_cast<std::uint32_t>(1 + (std::max(2, n / 2) - 1) * 2 * n), 8 * k}},
                              2 * kPi / (16.0 * k));
        dcquad::TemplateSpec spec;
        spec.kind = dcquad::QuadTemplate::kDisc;
        out.push_back({"disc-cap" + tag, s.task, spec});
      }
      {  // open cylinder wall of radius 1 and height 2, 8k gaps around
        const IndexedMesh m = cylinder(2 * n, n / 2, 2.0);
        const auto s = sample(m, {{0, 8 * k}, {static_cast<std::uint32_t>(2 * n * (n / 2)), 8 * k}}, 2 * kPi / (16.0 * k));
        dcquad::TemplateSpec spec;
        spec.kind = dcquad::QuadTemplate::kOpenCylinder;
        out.push_back({"cylinder" + tag, s.task, spec});
      }
    }
  }
  return out;
}

struct Quality {
  double min_sj = 1;
  std::size_t irregular = 0;
};
Quality quality(const dcquad::SubmeshQuads& q) {
  Quality out;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& f : q.quads) {
    out.min_sj = std::min(out.min_sj, dcquad::quad_scaled_jacobian(q.points[f[0]], q.points[f[1]], q.points[f[2]], q.points[f[3]]));
    for (int k = 0; k < 4; ++k) ++edges[{std::min(f[k], f[(k + 1) % 4]), std::max(f[k], f[(k + 1) % 4])}];
  }
  std::vector<int> valence(q.points.size(), 0);
  std::vector<bool> boundary(q.points.size(), false);
  for (const auto& [e, n] : edges) {
    ++valence[e.first], ++valence[e.second];
    if (n == 1) boundary[e.first] = boundary[e.second] = true;
  }
  for (std::size_t v = 0; v < valence.size(); ++v) out.irregular += !boundary[v] && valence[v] != 4;
  return out;
}

// This thread's CPU time in ms (the machine is shared: CPU time is the fairer comparison).
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

bool g_cpu_time = false;  // --cpu-time: thread CPU time instead of wall time

// Median time (ms; wall, or CPU with --cpu-time) of `repeats` runs, and the last result.
template <class F>
double median_ms(int repeats, F&& run, dcquad::SubmeshQuads& result) {
  std::vector<double> ms;
  for (int r = 0; r < repeats; ++r) {
    const double c0 = thread_cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    result = run();
    ms.push_back(g_cpu_time ? thread_cpu_ms() - c0
                            : std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// --mesh: templated submeshes of one model against the same submeshes on the general path.
// Returns the smallest ratio (general / template time per quad) over them; prints one row each.
struct MeshComparison {
  std::size_t pairs = 0;
  double template_ms = 0, template_quads = 0, general_ms = 0, general_quads = 0;
  std::vector<double> ratios;
};
// The report of `repeats` runs, each submesh's ms replaced by its median over the runs (the
// runs are deterministic: the same submeshes, methods and quads each time).
dcquad::RemeshReport median_report(const IndexedMesh& input, const dcquad::RemeshOptions& options, int repeats) {
  dcquad::RemeshReport first = dcquad::remesh(input, options).report;
  std::vector<std::vector<double>> ms(first.submeshes.size());
  for (std::size_t s = 0; s < ms.size(); ++s) ms[s].push_back(first.submeshes[s].ms);
  for (int r = 1; r < repeats; ++r) {
    const dcquad::RemeshReport again = dcquad::remesh(input, options).report;
    for (std::size_t s = 0; s < ms.size() && s < again.submeshes.size(); ++s) ms[s].push_back(again.submeshes[s].ms);
  }
  for (std::size_t s = 0; s < ms.size(); ++s) {
    std::sort(ms[s].begin(), ms[s].end());
    first.submeshes[s].ms = ms[s][ms[s].size() / 2];
  }
  return first;
}

MeshComparison compare_on_mesh(const std::string& path, int repeats) {
  const IndexedMesh input = dcquad::read_mesh(path);
  dcquad::RemeshOptions options;
  options.threads = 1;
  options.templates = dcquad::TemplateMode::kOn;
  dcquad::RemeshResult on, off;
  on.report = median_report(input, options, repeats);
  options.templates = dcquad::TemplateMode::kOff;
  off.report = median_report(input, options, repeats);
  MeshComparison out;
  std::printf("%s\n%-6s %-20s %7s %8s %10s | %8s %10s %8s\n", path.c_str(), "id", "method", "faces", "quads",
              "tmpl_us/q", "quads", "gen_us/q", "ratio");
  for (const auto& t : on.report.submeshes) {
    if (t.method.rfind("template", 0) != 0 || t.quads == 0) continue;
    const auto g = std::find_if(off.report.submeshes.begin(), off.report.submeshes.end(),
                                [&](const dcquad::SubmeshReport& r) { return r.id == t.id && r.faces == t.faces; });
    if (g == off.report.submeshes.end() || g->quads == 0) {
      std::printf("%-6d %-20s %7zu %8zu  (no same submesh with templates off)\n", t.id, t.method.c_str(), t.faces, t.quads);
      continue;
    }
    const double tpq = 1e3 * t.ms / static_cast<double>(t.quads), gpq = 1e3 * g->ms / static_cast<double>(g->quads);
    std::printf("%-6d %-20s %7zu %8zu %10.2f | %8zu %10.2f %7.1fx\n", t.id, t.method.c_str(), t.faces, t.quads, tpq,
                g->quads, gpq, gpq / tpq);
    ++out.pairs;
    out.template_ms += t.ms;
    out.template_quads += static_cast<double>(t.quads);
    out.general_ms += g->ms;
    out.general_quads += static_cast<double>(g->quads);
    out.ratios.push_back(gpq / tpq);
  }
  return out;
}

int run_on_meshes(const std::vector<std::string>& meshes, int repeats) {
  MeshComparison all;
  for (const std::string& path : meshes) {
    MeshComparison m;
    try {
      m = compare_on_mesh(path, repeats);
    } catch (const dcquad::Error& e) {
      std::printf("%s failed: %s\n", path.c_str(), e.what());
      return 1;
    }
    if (m.pairs == 0) continue;
    std::sort(m.ratios.begin(), m.ratios.end());
    std::printf("%s: %zu templated submeshes; per quad: template %.2f us, general %.2f us (x%.1f over the sum); "
                "per submesh: smallest x%.1f, median x%.1f\n",
                path.c_str(), m.pairs, 1e3 * m.template_ms / m.template_quads, 1e3 * m.general_ms / m.general_quads,
                (m.general_ms / m.general_quads) / (m.template_ms / m.template_quads), m.ratios.front(),
                m.ratios[m.ratios.size() / 2]);
    all.pairs += m.pairs;
    all.template_ms += m.template_ms;
    all.template_quads += m.template_quads;
    all.general_ms += m.general_ms;
    all.general_quads += m.general_quads;
    all.ratios.insert(all.ratios.end(), m.ratios.begin(), m.ratios.end());
  }
  if (all.pairs == 0) return 0;
  std::sort(all.ratios.begin(), all.ratios.end());
  const auto below = std::count_if(all.ratios.begin(), all.ratios.end(), [](double r) { return r < 10; });
  std::printf("all: %zu templated submeshes, x%.1f per quad over the sum, smallest x%.1f, median x%.1f, %td below x10\n",
              all.pairs, (all.general_ms / all.general_quads) / (all.template_ms / all.template_quads), all.ratios.front(),
              all.ratios[all.ratios.size() / 2], below);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> meshes;  // --mesh FILE: real matched submeshes instead of the procedural cases
  int repeats = 5;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--mesh") == 0) meshes.push_back(argv[++i]);
    else if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
  }
  if (!meshes.empty()) return run_on_meshes(meshes, repeats);
  std::string only;             // --only SUBSTRING: the cases whose name contains it
  bool template_only = false;   // --template-only: skip the general path (for profiling the template path)
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--template-only") == 0) template_only = true;
    if (std::strcmp(argv[i], "--cpu-time") == 0) g_cpu_time = true;
    if (i + 1 >= argc) continue;
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--only") == 0) only = argv[i + 1];
  }
  std::printf("%-20s %7s %9s %9s %8s %8s %6s %6s | %7s %9s %9s %8s %6s\n", "case", "in_tri", "tmpl_ms", "tmpl_us/q",
              "quads", "min_sj", "irreg", "", "quads", "gen_ms", "gen_us/q", "min_sj", "irreg");
  double worst_ratio = 1e300;
  for (const Case& c : cases()) {
    if (!only.empty() && c.name.find(only) == std::string::npos) continue;
    dcquad::SubmeshQuads tmpl, general;
    double t_ms = 0, g_ms = 0;
    try {
      t_ms = median_ms(repeats, [&] { return dcquad::quadrangulate_template(c.task, c.spec); }, tmpl);
      if (template_only) {
        std::printf("%-20s %7zu %9.2f %9.2f %8zu %8.3f %6zu\n", c.name.c_str(), c.task.surface.num_faces(), t_ms,
                    1e3 * t_ms / static_cast<double>(tmpl.quads.size()), tmpl.quads.size(), quality(tmpl).min_sj,
                    quality(tmpl).irregular);
        continue;
      }
      g_ms = median_ms(repeats, [&] { return dcquad::quadrangulate_submesh(c.task); }, general);
    } catch (const dcquad::Error& e) {
      std::printf("%-20s failed: %s\n", c.name.c_str(), e.what());
      continue;
    }
    const Quality qt = quality(tmpl), qg = quality(general);
    const double tpq = 1e3 * t_ms / static_cast<double>(tmpl.quads.size());
    const double gpq = 1e3 * g_ms / static_cast<double>(general.quads.size());
    worst_ratio = std::min(worst_ratio, gpq / tpq);
    std::printf("%-20s %7zu %9.2f %9.2f %8zu %8.3f %6zu %6s | %7zu %9.2f %9.2f %8.3f %6zu  x%.1f\n", c.name.c_str(),
                c.task.surface.num_faces(), t_ms, tpq, tmpl.quads.size(), qt.min_sj, qt.irregular, "", general.quads.size(),
                g_ms, gpq, qg.min_sj, qg.irregular, gpq / tpq);
  }
  if (template_only) return 0;
  if (worst_ratio == 1e300) {
    std::printf("no case compared\n");
    return 1;
  }
  std::printf("smallest speed-up per quad (general / template): x%.1f\n", worst_ratio);
  return 0;
}
