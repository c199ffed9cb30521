// dcquad-make-large-input — deterministic Lucy-sized test inputs from the real scans of
// ../shared/data/meshes: each triangle split 1:4 through its edge midpoints, `levels` times
// (4^levels x the faces; the geometry stays that of the real model).
//   dcquad-make-large-input IN OUT --levels L     e.g. amo.off -> 1.44M vertices with L = 2
#include <cstdio>
#include <string>
#include <unordered_map>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "core/mesh/io.h"
#include "core/mesh/repair.h"

namespace {

dcquad::IndexedMesh subdivide(const dcquad::IndexedMesh& m) {
  dcquad::IndexedMesh out;
  out.points = m.points;
  std::unordered_map<std::uint64_t, std::uint32_t> mid;
  mid.reserve(m.num_faces() * 2);
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    const auto [it, inserted] = mid.emplace(key, static_cast<std::uint32_t>(out.points.size()));
    if (inserted) out.points.push_back(0.5 * (m.points[a] + m.points[b]));
    return it->second;
  };
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const std::uint32_t* v = m.face_begin(f);
    const std::uint32_t ab = midpoint(v[0], v[1]), bc = midpoint(v[1], v[2]), ca = midpoint(v[2], v[0]);
    out.add_face({v[0], ab, ca});
    out.add_face({v[1], bc, ab});
    out.add_face({v[2], ca, bc});
    out.add_face({ab, bc, ca});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"deterministic large inputs: 1:4 midpoint subdivision of a real mesh"};
  std::string in, out;
  int levels = 2;
  app.add_option("input", in, "a real triangle mesh")->required();
  app.add_option("output", out, "where to write the refined mesh (.ply is fastest)")->required();
  app.add_option("--levels", levels, "subdivision levels (faces x 4 each)")->check(CLI::Range(1, 6))->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    dcquad::IndexedMesh mesh = dcquad::repair_mesh(dcquad::read_mesh(in)).mesh;
    for (int l = 0; l < levels; ++l) mesh = subdivide(mesh);
    dcquad::write_mesh(out, mesh);
    std::printf("%s: %zu vertices, %zu faces\n", out.c_str(), mesh.num_vertices(), mesh.num_faces());
    return 0;
  } catch (const dcquad::Error& e) {
    std::fprintf(stderr, "dcquad-make-large-input: %s\n", e.what());
    return 2;
  }
}
