// dcquad-hex-bench [MESH] [--vertices N] [--threads T] [--report R.json] [--frame axes]
// [--no-split] [--no-sampling] [--no-removal] [--no-project] [--no-fit] [--surface refine|remesh]
// [--refine-remeshed] [--surface-factor F] [--write-surface S.obj] — issue 11: times the hex-dominant
// mesher (core/hex/hex_mesh.h) on a volume of about N vertices (default 130,000, the size of the
// slides' CUBO / BLADES examples). One uniform size h, chosen so that the estimated vertex count
// (surface vertices + V / h^3, + max(0, A / h^2 - surface vertices) with the boundary pass, + the
// edge samples) is N. Prints the slides' columns and the time per stage; exits 1 if a mesh is
// invalid (inverted elements).
// --frame axes: world axes instead of the principal normal directions; --no-split: boundary edges
// are not split to 3 h; --no-project: without the lattice's boundary pass
// (HexMeshOptions::project_to_surface, on by default; --project is accepted); --no-sampling:
// boundary edges not sampled at h (edge_sampling_factor); --no-removal: recovery by splits only
// (removal_radius_factor); --no-fit: the lattice at step h from the bounding box corner instead
// of fitted to the planar faces (HexMeshOptions::fit_planes).
// --surface remesh: the boundary meshed by the surface pipeline first (HexBoundary::kRemesh,
// core/pipeline/hex_boundary.h) at the same h (still estimated from the input), the lattice's
// boundary pass and the edge sampling off unless --refine-remeshed; --surface-factor: the interior
// points' distance to the surface, x h (HexMeshOptions::surface_factor, default 0.5);
// --write-surface: the remeshed surface is also written there (by a separate call of the boundary
// mesher before the volume is meshed, so that a surface the volume mesher refuses can be looked at).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/hex/closed_surface.h"
#include "core/hex/hex_mesh.h"
#include "core/mesh/io.h"
#include "core/mesh/repair.h"
#include "core/pipeline/hex_boundary.h"

int main(int argc, char** argv) {
  std::string path = std::string(DCQUAD_MESH_DIR) + "/fandisk.off";
  double vertices = 130000;
  unsigned threads = 0;
  std::string report;
  bool axes = false, split = true, project = true, sampling = true, removal = true, fit = true;
  bool remesh_boundary = false, refine_remeshed = false;
  std::string surface_out;
  double surface_factor = dcquad::HexMeshOptions().surface_factor;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--vertices") && i + 1 < argc) {
      vertices = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) {
      threads = static_cast<unsigned>(std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--frame") && i + 1 < argc) {
      axes = !std::strcmp(argv[++i], "axes");
    } else if (!std::strcmp(argv[i], "--no-split")) {
      split = false;
    } else if (!std::strcmp(argv[i], "--no-sampling")) {
      sampling = false;
    } else if (!std::strcmp(argv[i], "--no-removal")) {
      removal = false;
    } else if (!std::strcmp(argv[i], "--project")) {
      project = true;
    } else if (!std::strcmp(argv[i], "--no-project")) {
      project = false;
    } else if (!std::strcmp(argv[i], "--no-fit")) {
      fit = false;
    } else if (!std::strcmp(argv[i], "--surface") && i + 1 < argc) {
      const std::string mode = argv[++i];
      if (mode != "refine" && mode != "remesh") {
        std::fprintf(stderr, "dcquad-hex-bench: --surface takes refine or remesh, not %s\n", mode.c_str());
        return 2;
      }
      remesh_boundary = mode == "remesh";
    } else if (!std::strcmp(argv[i], "--refine-remeshed")) {
      refine_remeshed = true;
    } else if (!std::strcmp(argv[i], "--write-surface") && i + 1 < argc) {
      surface_out = argv[++i];
    } else if (!std::strcmp(argv[i], "--surface-factor") && i + 1 < argc) {
      surface_factor = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--report") && i + 1 < argc) {
      report = argv[++i];
    } else {
      path = argv[i];
    }
  }
  try {
    const dcquad::IndexedMesh surface = dcquad::read_mesh(path);
    const dcquad::RepairResult repaired = dcquad::repair_mesh(surface);
    const dcquad::ClosedSurface domain(repaired.mesh);
    // Estimated vertices at size h: surface vertices + V / h^3 inside (+ A / h^2 on the surface with
    // the boundary pass, + L / h edge samples); h solved by bisection (the estimate decreases in h).
    double area = 0;
    std::vector<double> edge_lengths;  // each edge twice (once per triangle)
    const dcquad::IndexedMesh& m = repaired.mesh;
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      const std::uint32_t* v = m.face_begin(f);
      area += (m.points[v[1]] - m.points[v[0]]).cross(m.points[v[2]] - m.points[v[0]]).norm() / 2;
      for (int k = 0; k < 3; ++k) edge_lengths.push_back((m.points[v[(k + 1) % 3]] - m.points[v[k]]).norm());
    }
    const double volume = domain.enclosed_volume(), surface_vertices = static_cast<double>(m.num_vertices());
    const auto estimate = [&](double h) {
      double samples = 0;  // round(l / h) - 1 per edge (tetrahedralize.h, boundary_edge_spacing)
      if (sampling)
        for (const double l : edge_lengths) samples += std::max(0.0, std::round(l / h) - 1) / 2;
      // Boundary-pass points: about A / h^2, less those too near a surface vertex (about one per
      // surface vertex where the input is finer than h).
      const double on_surface = project ? std::max(0.0, area / (h * h) - surface_vertices) : 0.0;
      return surface_vertices + volume / (h * h * h) + on_surface + samples;
    };
    double lo = 1e-6 * (domain.hi() - domain.lo()).norm(), hi = (domain.hi() - domain.lo()).norm();
    for (int it = 0; it < 100; ++it) {
      const double mid = std::sqrt(lo * hi);
      (estimate(mid) > vertices ? lo : hi) = mid;
    }
    dcquad::HexMeshOptions options;
    options.size = hi;
    options.recombine.threads = threads;
    if (axes) options.frame = dcquad::VolumeFrameKind::kAxisAligned;
    if (!split) options.boundary_edge_factor.reset();
    options.project_to_surface = project;
    options.fit_planes = fit;
    if (!sampling) options.edge_sampling_factor.reset();
    if (!removal) options.removal_radius_factor.reset();
    options.surface_factor = surface_factor;
    if (remesh_boundary) {
      options.boundary = dcquad::HexBoundary::kRemesh;
      options.boundary_mesher =
          dcquad::surface_pipeline_boundary_mesher(threads ? std::optional<unsigned>(threads) : std::nullopt);
      options.refine_remeshed_boundary = refine_remeshed;
      if (!surface_out.empty()) dcquad::write_mesh(surface_out, options.boundary_mesher(repaired.mesh, hi, {}).mesh);
    }
    const dcquad::HexMeshResult r = dcquad::hex_dominant_mesh(surface, options);
    const nlohmann::json j = dcquad::hex_mesh_report_json(r);
    std::printf("hex-dominant mesh of %s, h = %.5g (target %.0f vertices), threads %s\n", path.c_str(), r.size, vertices,
                threads ? std::to_string(threads).c_str() : "all");
    std::printf("%-28s %10s %7s %7s %7s %7s %9s\n", "mesh", "#vertices", "%hex", "%prism", "%pyr", "%tet", "cpu(s)");
    const auto pct = [&](const char* t, const char* by) { return j["elements"][t][by].get<double>(); };
    std::printf("%-28s %10zu %7.2f %7.2f %7.2f %7.2f %9.2f   (by volume)\n", path.substr(path.rfind('/') + 1).c_str(),
                r.mesh.points.size(), pct("hexahedron", "percent_volume"), pct("prism", "percent_volume"),
                pct("pyramid", "percent_volume"), pct("tetrahedron", "percent_volume"), r.timings_ms.total / 1000);
    std::printf("%-28s %10s %7.2f %7.2f %7.2f %7.2f   (by count)\n", "", "", pct("hexahedron", "percent_count"),
                pct("prism", "percent_count"), pct("pyramid", "percent_count"), pct("tetrahedron", "percent_count"));
    std::printf("min scaled Jacobian: hex %.3f prism %.3f pyramid %.3f tet %.3f; inverted %zu; volume error %.4f%%\n",
                pct("hexahedron", "min_scaled_jacobian"), pct("prism", "min_scaled_jacobian"),
                pct("pyramid", "min_scaled_jacobian"), pct("tetrahedron", "min_scaled_jacobian"), r.inverted.count,
                100 * r.volume_error);
    std::printf("points: %zu surface, %zu interior, %zu on the surface; recovery: %zu split + %zu Steiner midpoints, "
                "%zu interior points removed, %zu rounds, %zu triangles missing\n",
                r.surface_vertices, r.interior_points, r.boundary_points, r.split_input_edges, r.steiner_points,
                r.removed_points, r.recovery_rounds, r.missing_boundary_triangles);
    std::printf("lattice steps %.4g %.4g %.4g (h %.4g); %.1f%% of the axis-facing plane area on lattice planes\n",
                r.lattice_step.x(), r.lattice_step.y(), r.lattice_step.z(), r.size,
                r.axis_plane_area > 0 ? 100 * r.fitted_plane_area / r.axis_plane_area : 0.0);
    if (remesh_boundary) {
      const auto& b = j["boundary"];
      const auto& p = b["pipeline"];
      std::printf("boundary: remeshed by the surface pipeline (linf%s) in %.0f ms: %zu quads, %zu triangles "
                  "(target %zu), Hausdorff %.4f%% of the diagonal, min quad SJ %.3f, %zu of %zu submeshes templates, "
                  "%zu placement fallbacks; quads as hex faces %zu (%.1f%%), as prism faces %zu\n",
                  refine_remeshed ? ", refined" : "", r.timings_ms.boundary, b["quads"].get<std::size_t>(),
                  b["triangles"].get<std::size_t>(), p["target_quads"].get<std::size_t>(),
                  100 * p.value("hausdorff", 0.0), p.value("min_scaled_jacobian", 0.0),
                  p["templates"].get<std::size_t>(), p["submeshes"].get<std::size_t>(),
                  p["placement_fallbacks"].get<std::size_t>(), r.boundary.quads_as_hex_faces,
                  r.boundary.quads ? 100.0 * static_cast<double>(r.boundary.quads_as_hex_faces) /
                                         static_cast<double>(r.boundary.quads)
                                   : 0.0,
                  r.boundary.quads_as_prism_faces);
      std::printf("volume: input encloses %.8g, the remeshed surface %.8g (%+.4f%%); meshed vs input %.4f%%\n",
                  r.boundary.input_enclosed_volume, r.enclosed_volume, 100 * b["volume_change"].get<double>(),
                  100 * b["input_volume_error"].get<double>());
    }
    const auto& t = r.timings_ms;
    std::printf("stages (ms): boundary %.0f, validate %.0f, points %.0f, tetrahedralize %.0f, recombine %.0f "
                "(hex %.0f, prism %.0f, pyramid %.0f), check %.0f\n",
                t.boundary, t.validate, t.points, t.tetrahedralize, t.recombine, t.hexahedra, t.prisms, t.pyramids,
                t.check);
    std::printf("slides (Remacle et al. 2014, Gmsh): CUBO 133,436 vertices 89.74%% hex 247 s; BLADES 133,678 83.65%% "
                "268 s; CV745 102,946 78.55%% 225 s\n");
    if (!report.empty()) std::ofstream(report) << j.dump(2) << '\n';
    return r.inverted.count == 0 ? 0 : 1;
  } catch (const dcquad::Error& e) {
    std::fprintf(stderr, "dcquad-hex-bench: %s: %s\n", dcquad::error_kind_name(e.kind()), e.what());
    return 2;
  }
}
