#include "client/hexmesh_command.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "core/error.h"
#include "core/hex/hex_mesh.h"
#include "core/hex/io_msh_volume.h"
#include "core/mesh/io.h"

namespace dcquad::client {

HexmeshCommand::HexmeshCommand(CLI::App& app) {
  command_ = app.add_subcommand("hexmesh", "hex-dominant volume mesh of a closed surface (Gmsh .msh)");
  command_->add_option("input", input_, "closed surface, triangles or quads (.obj .off .ply .stl)")->required();
  command_->add_option("output", output_, "volume mesh to write (.msh, Gmsh 4.1)")->required();
  command_->add_option("--size", size_, "target edge length h (default: bounding-box diagonal / 20)")
      ->check(CLI::PositiveNumber);
  command_->add_option("--threads", threads_, "worker threads for recombination (default: all cores)");
  command_->add_option("--report", report_, "write the report as JSON");
  command_->add_option("--frame", frame_, "global frame: normals (principal normal directions) or axes")
      ->check(CLI::IsMember({"normals", "axes"}));
  command_->add_option("--seeding", seeding_, "point front: lattice (one front) or surface (every surface vertex)")
      ->check(CLI::IsMember({"lattice", "surface"}));
  command_->add_option("--boundary-pass", boundary_pass_,
                       "on: lattice nodes near the surface are moved onto it (thin walls; default on)")
      ->check(CLI::IsMember({"on", "off"}));
}

int HexmeshCommand::run() const {
  const auto t0 = std::chrono::steady_clock::now();
  const IndexedMesh surface = read_mesh(input_);
  const double read_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  HexMeshOptions options;
  options.size = size_;
  options.frame = frame_ == "axes" ? VolumeFrameKind::kAxisAligned : VolumeFrameKind::kPrincipalNormals;
  options.recombine.threads = threads_;
  options.seeding = seeding_ == "surface" ? PointSeeding::kSurfaceVertices : PointSeeding::kLattice;
  options.project_to_surface = boundary_pass_ != "off";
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
