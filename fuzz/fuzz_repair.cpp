// libFuzzer target for validation and repair (core/mesh/repair.h). The input bytes describe a
// small polygon soup: byte 0: vertex count - 1 (1..64 vertices) and flags; then per vertex 3
// bytes, small integer coordinates (so that welds, duplicates and degenerate faces are common;
// flag bit 0 makes a byte of 0xff a NaN); then faces, each a degree byte (0..7: some invalid)
// followed by that many index bytes (taken modulo nv + 2, so some are out of range).
// Properties: repair_mesh either throws dcquad::Error of a documented kind or returns a mesh
// that is consistent, manifold-free of index errors, and a fixed point (repairing it again
// reports no repairs and returns the same arrays), as repair.h documents.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "core/error.h"
#include "core/mesh/repair.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::size_t pos = 0;
  const std::uint8_t head = data[pos++];
  const std::size_t nv = (head & 63) + 1;
  const bool nan_bytes = (head & 64) != 0;
  dcquad::RepairOptions options;
  options.require_triangles = (head & 128) == 0;
  dcquad::IndexedMesh mesh;
  for (std::size_t v = 0; v < nv && pos + 3 <= size; ++v, pos += 3) {
    double c[3];
    for (int k = 0; k < 3; ++k)
      c[k] = nan_bytes && data[pos + k] == 0xff ? std::numeric_limits<double>::quiet_NaN()
                                                : static_cast<double>(data[pos + k] % 16);
    mesh.points.emplace_back(c[0], c[1], c[2]);
  }
  while (pos < size) {
    const std::size_t degree = data[pos++] % 8;
    std::vector<std::uint32_t> face;
    for (std::size_t k = 0; k < degree && pos < size; ++k)
      face.push_back(static_cast<std::uint32_t>(data[pos++] % (mesh.points.size() + 2)));
    mesh.add_face(face.begin(), face.end());
  }
  dcquad::RepairResult result;
  try {
    result = dcquad::repair_mesh(mesh, options);
  } catch (const dcquad::Error& e) {
    check(e.kind() == dcquad::ErrorKind::kInvalidInput || e.kind() == dcquad::ErrorKind::kTopology);
    return 0;
  }
  const dcquad::IndexedMesh& out = result.mesh;
  check(out.num_faces() > 0 && out.face_offsets.back() == out.face_vertices.size());
  for (std::size_t f = 0; f < out.num_faces(); ++f) {
    check(out.face_degree(f) >= 3);
    if (options.require_triangles) check(out.face_degree(f) == 3);
    for (std::uint32_t k = 0; k < out.face_degree(f); ++k) check(out.face_begin(f)[k] < out.num_vertices());
  }
  for (const auto& p : out.points) check(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
  const dcquad::RepairResult again = dcquad::repair_mesh(out, options);  // must not throw
  check(again.repairs.empty());
  check(again.mesh.face_vertices == out.face_vertices && again.mesh.face_offsets == out.face_offsets &&
        again.mesh.points == out.points);
  return 0;
}
