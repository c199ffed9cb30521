#pragma once
// `dcquad hexmesh IN OUT.msh [--size H] [--threads T] [--report R.json] [--frame axes|normals|field]
//                 [--seeding lattice|surface] [--boundary-pass on|off] [--surface refine|remesh]
//                 [--recombine greedy|exact]`
// Hex-dominant volume mesh of a closed surface (core/hex/hex_mesh.h): writes Gmsh MSH 4.1 with
// hexahedra, prisms, pyramids and tetrahedra, prints the slides' columns (vertices, % hex / prism /
// pyramid / tet by count and by volume, min scaled Jacobian per type, time per stage) and
// optionally writes them as JSON (hex_mesh_report_json). The CLI is the only code that prints.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace dcquad::client {

class HexmeshCommand {
 public:
  // Adds the `hexmesh` subcommand and its options to `app`.
  explicit HexmeshCommand(CLI::App& app);
  // True if the parsed command line chose `hexmesh`.
  bool selected() const { return command_->parsed(); }
  // Runs it; returns the exit code. \throw dcquad::Error (the caller maps kinds to exit codes).
  int run() const;

 private:
  CLI::App* command_ = nullptr;
  std::string input_, output_, frame_ = "normals", seeding_ = "lattice", boundary_pass_ = "on";
  std::optional<std::string> report_;
  std::string surface_ = "refine";
  std::string recombine_ = "greedy";  // --recombine: greedy pass, or the exact 0-1 program (recombine_exact.h)  // --surface: the boundary refined, or remeshed by the surface pipeline first
  std::optional<double> size_;
  unsigned threads_ = 0;
};

}  // namespace dcquad::client
