// build/bin/dcquad-stitching-bench [MESH] — times the stitching program (sec. 4, eq. 14) with the
// default route (exact reductions, then rounding, minimum-cost T-join or Cbc per independent part),
// with the whole program given to Cbc in one piece, and with the Bonmin MIQP reference, and prints
// the objective gaps:
//   1. the stitching problem of a real mesh (default: the largest file of ../shared/data/meshes),
//      assembled as remesh() does (uniform size field, feature segmentation, sag bounds);
//   2. synthetic torus grids of submeshes (unmatched, rectangle templates, skewed templates that
//      must be demoted, repeated pairs) with >= 1,500 integer variables, in both parity modes.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "core/error.h"
#include "core/fields/size_field.h"
#include "core/mesh/io.h"
#include "core/mesh/mesh_types.h"
#include "core/mesh/partition.h"
#include "core/mesh/repair.h"
#include "core/pipeline/remesh.h"
#include "core/stitching/curve_sampling.h"
#include "core/stitching/stitching.h"
#include "segmentation/feature_segmentation.h"

namespace {

using namespace dcquad;

StitchingInput real_mesh_problem(const std::string& path) {
  const RemeshOptions options;
  const RepairResult repaired = repair_mesh(read_mesh(path), options.repair);
  const TriMesh mesh = to_trimesh(repaired.mesh);
  SizeFieldOptions size_options;
  const SizeField size = compute_size_field(repaired.mesh, size_options);
  const double h = size.edge_length, h_half = h * std::sqrt(2.0 / std::sqrt(3.0));
  Vec3 lo = repaired.mesh.points.front(), hi = lo;
  for (const auto& p : repaired.mesh.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  FeatureSegmentationOptions seg;
  seg.feature_angle_deg = options.feature_angle_deg;
  seg.min_region_area = options.min_region_quads * h * h;
  seg.max_submesh_faces = options.max_submesh_faces;
  seg.max_submesh_area = options.max_submesh_quads * h * h;
  PartitionOptions part;
  part.feature_angle_deg = options.feature_angle_deg;
  part.corner_angle_deg = options.corner_angle_deg;
  const Partition partition = build_partition(mesh, segment_by_features(mesh, seg).face_label, part);
  StitchingInput in;
  for (const auto& c : partition.curves) {
    std::vector<Vec3> poly;
    for (auto v : c.vertices) poly.push_back(to_eigen(mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)))));
    std::vector<double> sizes;
    for (auto v : c.vertices) sizes.push_back(h_half * size.vertex_h[v] / h);
    const CurveTarget t = stitching_target(poly, sizes);
    in.curve_targets.push_back(t.kappa0);
    in.curve_weights.push_back(t.weight);
    in.curve_lengths.push_back(c.length);
    in.curve_closed.push_back(c.closed);
    in.min_segments.push_back(min_segments_within(poly, options.max_deviation * (hi - lo).norm(),
                                                  std::max(1, static_cast<int>(c.vertices.size()))));
  }
  for (const auto& s : partition.submeshes)
    for (const auto& loop : s.loops) {
      StitchingLoop l;
      for (const auto& use : loop) l.curves.push_back(use.curve);
      in.loops.push_back(l);
    }
  return in;
}

// A g x g torus of quadrilateral submeshes: cell (i, j) has bottom curve h(i, j), top h(i, j+1),
// left v(i, j), right v(i+1, j). 35% are rectangle templates (2 strips), 5% skewed templates
// (top = 2 sigma, bottom = sigma: they conflict with equal-count neighbours and get demoted), and
// 10 pairs of unmatched cells are repeated.
StitchingInput torus_grid(int g, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> target(2.0, 14.0), unit(0, 1);
  auto hcurve = [g](int i, int j) { return static_cast<std::uint32_t>(((j % g) * g + (i % g))); };
  auto vcurve = [g](int i, int j) { return static_cast<std::uint32_t>(g * g + (j % g) * g + (i % g)); };
  StitchingInput in;
  for (int c = 0; c < 2 * g * g; ++c) {
    in.curve_lengths.push_back(1);
    in.curve_closed.push_back(false);
    const double t = target(rng);
    in.curve_targets.push_back(t);
    in.curve_weights.push_back(2 / t);
  }
  std::vector<int> unmatched;
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i) {
      StitchingSubmesh s;
      const std::uint32_t b = hcurve(i, j), r = vcurve(i + 1, j), t = hcurve(i, j + 1), l = vcurve(i, j);
      s.loops.push_back({{b, r, t, l}});
      const double u = unit(rng);
      if (u < 0.35) {
        s.kind = SubmeshClass::kMatched;
        s.n_strips = 2;
        s.matched_curves = {{b, {{0, 1}}}, {t, {{0, 1}}}, {l, {{1, 1}}}, {r, {{1, 1}}}};
      } else if (u < 0.40) {
        s.kind = SubmeshClass::kMatched;
        s.n_strips = 2;
        s.matched_curves = {{b, {{0, 1}}}, {t, {{0, 2}}}, {l, {{1, 1}}}, {r, {{1, 1}}}};
      } else {
        unmatched.push_back(j * g + i);
      }
      in.submeshes.push_back(s);
    }
  for (int k = 0; k + 1 < static_cast<int>(unmatched.size()) && k < 20; k += 2) {
    const int a = unmatched[static_cast<std::size_t>(k)], b = unmatched[static_cast<std::size_t>(k + 1)];
    RepeatedPair p;
    p.a = static_cast<std::uint32_t>(a);
    p.b = static_cast<std::uint32_t>(b);
    const auto& la = in.submeshes[static_cast<std::size_t>(a)].loops[0].curves;
    const auto& lb = in.submeshes[static_cast<std::size_t>(b)].loops[0].curves;
    for (std::size_t e = 0; e < 4; ++e) p.curves.push_back({la[e], lb[e]});
    in.repeated.push_back(p);
  }
  return in;
}

double elapsed_ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Three exact routes on one problem: dcquad's default (exact reductions, then rounding, T-join or
// Cbc per independent part), the whole program to Cbc in one piece, and Bonmin's MIQP (the
// reference, time-limited; it starts from the default route's point). Gaps are (x - ref) / ref.
void run_once(const char* name, const StitchingInput& in, ParityMode parity, double bonmin_limit_s) {
  const char* mode = parity == ParityMode::kEveryCurveEven ? "every-curve-even" : "per-submesh";
  StitchingOptions fast, whole, bonmin;
  fast.parity = whole.parity = bonmin.parity = parity;
  fast.time_limit_s = whole.time_limit_s = 20;
  whole.presolve = false;
  bonmin.solver = StitchingSolver::kBonmin;
  bonmin.time_limit_s = bonmin_limit_s;
  auto t0 = std::chrono::steady_clock::now();
  const StitchingResult a = solve_stitching(in, fast);
  const double fast_ms = elapsed_ms(t0);
  std::printf("%-20s %-16s vars %5zu curves %5zu demoted %3zu | dcquad   %9.1f ms obj %.9g%s  [merged %zu; parts %zu: "
              "rounding %zu, t-join %zu, cbc %zu]\n",
              name, mode, a.n_integer_vars, in.curve_targets.size(), a.demoted.size(), fast_ms, a.objective,
              a.proven_optimal ? " (optimal)" : " (not proven)", a.merged_variables, a.components,
              a.components_by_rounding, a.components_by_t_join, a.components_by_cbc);
  t0 = std::chrono::steady_clock::now();
  const StitchingResult b = solve_stitching(in, whole);
  const double whole_ms = elapsed_ms(t0);
  std::printf("%-20s %-16s %34s | cbc-whole %8.1f ms obj %.9g%s | gap (dcquad - cbc-whole) %+.2e\n", name, mode, "",
              whole_ms, b.objective, b.proven_optimal ? " (optimal)" : " (time limit: best found)",
              (a.objective - b.objective) / std::max(1e-12, std::abs(b.objective)));
  if (bonmin_limit_s <= 0) return;
  t0 = std::chrono::steady_clock::now();
  const StitchingResult c = solve_stitching(in, bonmin);
  const double bonmin_ms = elapsed_ms(t0);  // includes the default route that bounds its boxes
  std::printf("%-20s %-16s %34s | bonmin   %9.1f ms obj %.9g%s | gap (dcquad - bonmin) %+.2e\n", name, mode, "",
              bonmin_ms, c.objective, c.proven_optimal ? " (optimal)" : " (time limit: best found)",
              (a.objective - c.objective) / std::max(1e-12, std::abs(c.objective)));
}

void run(const char* name, const StitchingInput& in, ParityMode parity, double bonmin_limit_s) {
  try {
    run_once(name, in, parity, bonmin_limit_s);
  } catch (const dcquad::Error& e) {
    std::printf("%-22s %-16s failed: %s\n", name, parity == ParityMode::kEveryCurveEven ? "every-curve-even" : "per-submesh",
                e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    std::string path = argc > 1 ? argv[1] : "";
    if (path.empty()) {  // the largest shared mesh
      std::uintmax_t best = 0;
      for (const auto& e : std::filesystem::directory_iterator(DCQUAD_MESH_DIR))
        if (e.is_regular_file() && e.file_size() > best) {
          best = e.file_size();
          path = e.path().string();
        }
    }
    const StitchingInput real = real_mesh_problem(path);
    const std::string label = std::filesystem::path(path).filename().string();
    run(label.c_str(), real, ParityMode::kEveryCurveEven, 10);
    run(label.c_str(), real, ParityMode::kPerSubmesh, 10);
    for (int g : {16, 26}) {
      const StitchingInput grid = torus_grid(g, 2026);
      const std::string name = "torus-grid-" + std::to_string(g) + "x" + std::to_string(g);
      run(name.c_str(), grid, ParityMode::kEveryCurveEven, 10);
      run(name.c_str(), grid, ParityMode::kPerSubmesh, 10);
    }
  } catch (const dcquad::Error& e) {
    std::fprintf(stderr, "stitching bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
