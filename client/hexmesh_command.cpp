#include "client/hexmesh_command.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "core/error.h"
#include "core/hex/hex_mesh.h"
#include "core/hex/io_msh_volume.h"
#include "core/mesh/io.h"
#include "core/pipeline/hex_boundary.h"

namespace dcquad::client {

HexmeshCommand::HexmeshCommand(CLI::App& app) {
  command_ = app.add_subcommand("hexmesh", "hex-dominant volume mesh of a closed surface (Gmsh .msh)");
  command_->add_option("input", input_, "closed surface, triangles or quads (.obj .off .ply .stl)")->required();
  command_->add_option("output", output_, "volume mesh to write (.msh, Gmsh 4.1)")->required();
  command_->add_option("--size", size_, "target edge length h (default: bounding-box diagonal / 20)")
      ->check(CLI::PositiveNumber);
  command_->add_option("--threads", threads_, "worker threads for recombination (default: all cores)");
  command_->add_option("--report", report_, "write the report as JSON");
  command_->add_option("--frame", frame_,
                       "frame: normals (global, principal normal directions), axes (global, world axes) or field "
                       "(the volume frame field: with --seeding surface the front along it, with lattice the hybrid)")
      ->check(CLI::IsMember({"normals", "axes", "field"}));
  command_->add_option("--seeding", seeding_, "point front: lattice (one front) or surface (every surface vertex)")
      ->check(CLI::IsMember({"lattice", "surface"}));
  command_->add_option("--boundary-pass", boundary_pass_,
                       "on: lattice nodes near the surface are moved onto it (thin walls; default on)")
      ->check(CLI::IsMember({"on", "off"}));
  command_->add_option("--surface", surface_,
                       "boundary: refine (the input triangles, refined; default) or remesh (the surface pipeline's "
                       "frontal L-infinity quads at size h first, kept whole as hex faces)")
      ->check(CLI::IsMember({"refine", "remesh"}));
  command_->add_option("--recombine", recombine_,
                       "hexahedra chosen by greedy (quality order, default) or exact (the largest hexahedra volume "
                       "under the same rules, Cbc 0-1 program; small meshes, 60 s limit)")
      ->check(CLI::IsMember({"greedy", "exact"}));
}

int HexmeshCommand::run() const {
  const auto t0 = std::chrono::steady_clock::now();
  const IndexedMesh surface = read_mesh(input_);
  const double read_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  HexMeshOptions options;
  options.size = size_;
  options.frame = frame_ == "axes"    ? VolumeFrameKind::kAxisAligned
                  : frame_ == "field" ? VolumeFrameKind::kField
                                      : VolumeFrameKind::kPrincipalNormals;
  options.recombine.threads = threads_;
  options.recombine.hex_selection = recombine_ == "exact" ? HexSelection::kExact : HexSelection::kGreedy;
  options.seeding = seeding_ == "surface" ? PointSeeding::kSurfaceVertices : PointSeeding::kLattice;
  options.project_to_surface = boundary_pass_ != "off";
  if (surface_ == "remesh") {
    options.boundary = HexBoundary::kRemesh;
    options.boundary_mesher =
        surface_pipeline_boundary_mesher(threads_ ? std::optional<unsigned>(threads_) : std::nullopt);
  }
  const HexMeshResult r = hex_dominant_mesh(surface, options);
  const auto t1 = std::chrono::steady_clock::now();
  write_volume_msh(output_, r.mesh);
  const double write_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();

  nlohmann::json j = hex_mesh_report_json(r);
  j["input"] = input_;
  j["timings_ms"]["read"] = read_ms;
  j["timings_ms"]["write"] = write_ms;
  std::printf("%s: %zu vertices (%zu surface), h = %g, %zu elements\n", input_.c_str(), r.mesh.points.size(),
              r.surface_vertices, r.size, r.mesh.elements.size());
  std::printf("%-12s %10s %8s %8s %8s\n", "type", "count", "%count", "%volume", "minSJ");
  for (const char* t : {"hexahedron", "prism", "pyramid", "tetrahedron"}) {
    const auto& e = j["elements"][t];
    std::printf("%-12s %10zu %8.2f %8.2f %8.3f\n", t, e["count"].get<std::size_t>(), e["percent_count"].get<double>(),
                e["percent_volume"].get<double>(), e["min_scaled_jacobian"].get<double>());
  }
  std::printf("volume: meshed %.6g, enclosed %.6g, error %.4f%%; inverted elements %zu; non-conforming quad faces %zu\n",
              r.meshed_volume, r.enclosed_volume, 100 * r.volume_error, r.inverted.count, r.nonconforming_quad_faces);
  std::printf("boundary: %zu lattice points moved onto the surface, %zu edge samples + %zu midpoints, %zu interior "
              "points removed, %zu triangles not recovered\n",
              r.boundary_points, r.split_input_edges, r.steiner_points, r.removed_points, r.missing_boundary_triangles);
  if (options.boundary == HexBoundary::kRemesh)
    std::printf("surface: remeshed in %.0f ms, %zu quads + %zu triangles (Hausdorff %.4f%% of the diagonal), %zu quads "
                "as hex faces; encloses %.8g, the input %.8g (%+.4f%%)\n",
                r.timings_ms.boundary, r.boundary.quads, r.boundary.triangles,
                100 * r.boundary.pipeline.value("hausdorff", 0.0), r.boundary.quads_as_hex_faces, r.enclosed_volume,
                r.boundary.input_enclosed_volume,
                100 * (r.enclosed_volume - r.boundary.input_enclosed_volume) / r.boundary.input_enclosed_volume);
  const auto& t = r.timings_ms;
  std::printf("time: %.0f ms (points %.0f, tetrahedralize %.0f, recombine %.0f, check %.0f; read %.0f, write %.0f)\n",
              t.total, t.points, t.tetrahedralize, t.recombine, t.check, read_ms, write_ms);
  if (report_) {
    std::ofstream out(*report_);
    if (!out) throw Error(ErrorKind::kIo, "cannot open " + *report_ + " for writing");
    out << j.dump(2) << '\n';
    if (!out) throw Error(ErrorKind::kIo, "cannot write " + *report_);
  }
  return 0;
}

}  // namespace dcquad::client
