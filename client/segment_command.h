#pragma once
// `dcquad segment IN --out SEG.ply [--report R.json] [--method auto|features|sdf]
//                   [--feature-angle D] [--keep-cylinders] [--merge I,J,...]... [--target-quads N]`
// Step 1 of the pipeline on its own: validate and repair the input, segment it (segment_mesh,
// with the caps remesh() uses, from the size field), build the curve network, classify every
// submesh (segmentation/classify.h) and find the repeated ones (segmentation/repeats.h). Writes
// the repaired input as a binary PLY with one face colour per submesh, and optionally a JSON
// report: input {vertices, faces, repairs}, method {requested, used, reason}, submeshes [{id,
// faces, area, class, template, corners, representative}], curves [{id, submeshes, length,
// closed, feature, ends}], timings_ms {load, segment, classify, repeats, write, total}.
// Prints a one-paragraph summary on stdout (the CLI is the only code that prints).

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/mesh/indexed_mesh.h"

namespace dcquad::client {

class SegmentCommand {
 public:
  // Adds the `segment` subcommand and its options to `app`.
  explicit SegmentCommand(CLI::App& app);
  // True if the parsed command line chose `segment`.
  bool selected() const { return command_->parsed(); }
  // Runs it; returns the exit code. \throw dcquad::Error (the caller maps kinds to exit codes).
  int run() const;

 private:
  CLI::App* command_ = nullptr;
  std::string input_, output_, method_ = "auto";
  std::optional<std::string> report_;
  std::optional<std::size_t> target_quads_;
  double feature_angle_deg_ = 45;
  double corner_angle_deg_ = 40;
  bool keep_cylinders_ = false;
  bool quiet_ = false;
  std::vector<std::string> merge_;
};

// Writes `mesh` (all triangles or polygons) as binary little-endian PLY with a uchar RGB colour
// per face: submesh `face_label[f]` gets a fixed, well-spread colour. \throw Error(kIo).
void write_labelled_ply(const std::string& path, const IndexedMesh& mesh, const std::vector<int>& face_label);

}  // namespace dcquad::client
