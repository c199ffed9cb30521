// libFuzzer target for one mesh reader (both encodings where the format has two), compiled once
// per format with -DDCQUAD_FUZZ_FORMAT=kObj|kOff|kPly|kStl (fuzz/CMakeLists.txt).
// Property checked beyond "no crash, no sanitizer report, no hang": a mesh the reader accepts
// is consistent (every index in range, offsets increasing) and survives an OBJ round trip with
// the same counts. Errors thrown as dcquad::Error are the expected outcome for bad input; any
// other exception escapes and is reported as a crash.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "core/error.h"
#include "core/mesh/io.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void check_consistent(const dcquad::IndexedMesh& m) {
  check(!m.face_offsets.empty() && m.face_offsets.front() == 0 &&
        m.face_offsets.back() == m.face_vertices.size());
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    check(m.face_degree(f) >= 3);
    for (std::uint32_t k = 0; k < m.face_degree(f); ++k) check(m.face_begin(f)[k] < m.num_vertices());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dcquad::MeshLimits limits;  // tighter than the defaults, so the limit paths are reached too
  limits.max_input_bytes = 1 << 20;
  limits.max_vertices = 200'000;
  limits.max_faces = 400'000;
  limits.max_face_degree = 64;
  limits.max_memory_bytes = 64 << 20;
  dcquad::IndexedMesh mesh;
  try {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size), std::ios::binary);
    mesh = dcquad::read_mesh(in, dcquad::MeshFormat::DCQUAD_FUZZ_FORMAT, "fuzz", limits);
  } catch (const dcquad::Error& e) {
    check(e.kind() == dcquad::ErrorKind::kInvalidInput ||
          e.kind() == dcquad::ErrorKind::kResourceExhausted);
    return 0;
  }
  check_consistent(mesh);
  check(mesh.num_faces() > 0);
  std::ostringstream out(std::ios::binary);
  dcquad::write_mesh(out, dcquad::MeshFormat::kObj, mesh);
  std::istringstream back(out.str(), std::ios::binary);
  const dcquad::IndexedMesh again = dcquad::read_mesh(back, dcquad::MeshFormat::kObj, "roundtrip");
  check(again.num_vertices() == mesh.num_vertices() && again.num_faces() == mesh.num_faces() &&
        again.face_vertices == mesh.face_vertices);
  return 0;
}
