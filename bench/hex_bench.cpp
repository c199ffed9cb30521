// dcquad-hex-bench [MESH] [--vertices N] [--threads T] [--report R.json] [--frame axes]
// [--no-split] [--no-sampling] [--no-removal] [--no-project] [--no-fit] — issue 11: times the hex-dominant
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

int main(int argc, char** argv) {
  std::string path = std::string(DCQUAD_MESH_DIR) + "/fandisk.off";
  double vertices = 130000;
  unsigned threads = 0;
  std::string report;
  bool axes = false, split = true, project = true, sampling = true, removal = true, fit = true;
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
    const auto& t = r.timings_ms;
    std::printf("stages (ms): validate %.0f, points %.0f, tetrahedralize %.0f, recombine %.0f (hex %.0f, prism %.0f, "
                "pyramid %.0f), check %.0f\n",
                t.validate, t.points, t.tetrahedralize, t.recombine, t.hexahedra, t.prisms, t.pyramids, t.check);
    std::printf("slides (Remacle et al. 2014, Gmsh): CUBO 133,436 vertices 89.74%% hex 247 s; BLADES 133,678 83.65%% "
                "268 s; CV745 102,946 78.55%% 225 s\n");
    if (!report.empty()) std::ofstream(report) << j.dump(2) << '\n';
    return r.inverted.count == 0 ? 0 : 1;
  } catch (const dcquad::Error& e) {
    std::fprintf(stderr, "dcquad-hex-bench: %s: %s\n", dcquad::error_kind_name(e.kind()), e.what());
    return 2;
  }
}
