#include "core/mesh/limits.h"

#include <limits>

#include "core/error.h"

namespace dcquad {
namespace {

[[noreturn]] void exhausted(const std::string& name, const std::string& what, std::uint64_t value,
                            const char* field, std::uint64_t limit) {
  throw Error(ErrorKind::kResourceExhausted, name + ": " + what + " " + std::to_string(value) +
                                                 " exceeds MeshLimits::" + field + " = " +
                                                 std::to_string(limit));
}

std::uint64_t saturating_mul_add(std::uint64_t acc, std::uint64_t n, std::uint64_t k) {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  if (n > (kMax - acc) / k) return kMax;
  return acc + n * k;
}

}  // namespace

std::size_t estimate_mesh_bytes(std::uint64_t vertices, std::uint64_t faces,
                                std::uint64_t corners) {
  std::uint64_t bytes = saturating_mul_add(0, vertices, 24);
  bytes = saturating_mul_add(bytes, faces, 4);
  bytes = saturating_mul_add(bytes, corners, 4);
  return bytes > std::numeric_limits<std::size_t>::max() ? std::numeric_limits<std::size_t>::max()
                                                         : static_cast<std::size_t>(bytes);
}

void check_input_bytes(std::uint64_t bytes, const MeshLimits& limits, const std::string& name) {
  if (bytes > limits.max_input_bytes)
    exhausted(name, "input size (bytes)", bytes, "max_input_bytes", limits.max_input_bytes);
}

void check_mesh_size(std::uint64_t vertices, std::uint64_t faces, std::uint64_t corners,
                     const MeshLimits& limits, const std::string& name) {
  if (vertices > limits.max_vertices)
    exhausted(name, "vertex count", vertices, "max_vertices", limits.max_vertices);
  if (faces > limits.max_faces) exhausted(name, "face count", faces, "max_faces", limits.max_faces);
  const std::size_t bytes = estimate_mesh_bytes(vertices, faces, corners);
  if (bytes > limits.max_memory_bytes)
    exhausted(name, "estimated mesh memory (bytes)", bytes, "max_memory_bytes",
              limits.max_memory_bytes);
}

void check_face_degree(std::uint64_t degree, const MeshLimits& limits, const std::string& name) {
  if (degree > limits.max_face_degree)
    exhausted(name, "polygon degree", degree, "max_face_degree", limits.max_face_degree);
}

}  // namespace dcquad
