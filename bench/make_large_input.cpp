// dcquad-make-large-input — deterministic Lucy-sized test inputs from the real scans of
// ../shared/data/meshes (bench/large_input.h): each triangle split 1:4 through its edge midpoints,
// `levels` times (4^levels x the faces), or into splits x splits on its barycentric grid; the
// geometry stays that of the real model.
//   dcquad-make-large-input IN OUT --levels L     e.g. amo.off -> 1.44M vertices with L = 2
//   dcquad-make-large-input IN OUT --splits K     e.g. amo.off -> 810K vertices with K = 3
#include <cstdio>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/large_input.h"
#include "core/error.h"
#include "core/mesh/io.h"
#include "core/mesh/repair.h"

int main(int argc, char** argv) {
  CLI::App app{"deterministic large inputs: uniform subdivision of a real mesh"};
  std::string in, out;
  int levels = 2;
  std::optional<int> splits;
  app.add_option("input", in, "a real triangle mesh")->required();
  app.add_option("output", out, "where to write the refined mesh (.ply is fastest)")->required();
  auto* levels_option = app.add_option("--levels", levels, "1:4 midpoint subdivision rounds (faces x 4 each)")
                            ->check(CLI::Range(1, 6))
                            ->capture_default_str();
  app.add_option("--splits", splits, "parts per input edge instead (faces x K^2; K = 2^L is --levels L)")
      ->check(CLI::Range(1, 64))
      ->excludes(levels_option);
  CLI11_PARSE(app, argc, argv);
  try {
    const dcquad::IndexedMesh input = dcquad::repair_mesh(dcquad::read_mesh(in)).mesh;
    dcquad::RefineOptions options;
    options.splits = splits.value_or(1 << levels);
    const dcquad::IndexedMesh mesh = dcquad::refine_uniformly(input, options);
    dcquad::write_mesh(out, mesh);
    std::printf("%s: %zu vertices, %zu faces\n", out.c_str(), mesh.num_vertices(), mesh.num_faces());
    return 0;
  } catch (const dcquad::Error& e) {
    std::fprintf(stderr, "dcquad-make-large-input: %s\n", e.what());
    return 2;
  }
}
