#pragma once
// MeshLimits: the resource limits every mesh reader enforces on untrusted input, and the checks
// the readers call. A reader checks a header's declared counts (already capped by the bytes that
// are present) and the estimated memory of the arrays it is about to allocate *before* it
// reserves or resizes them, and checks incrementally growing counts (OBJ, ASCII STL) as they grow.
// Exceeding a limit throws Error(kResourceExhausted) whose message names the limit
// ("MeshLimits::max_vertices"), the value found and the limit; the server maps it to
// RESOURCE_EXHAUSTED (server/status_mapping.cpp).
// Thread-safety: plain data and pure functions.

#include <cstddef>
#include <cstdint>
#include <string>

namespace dcquad {

struct MeshLimits {
  // Largest input file or payload, in bytes (default 1 GiB).
  std::size_t max_input_bytes = std::size_t{1} << 30;
  // Most vertices a mesh may have (default 50 million; hard ceiling 2^32 - 2 for 32-bit indices).
  std::size_t max_vertices = 50'000'000;
  // Most faces a mesh may have (default 100 million).
  std::size_t max_faces = 100'000'000;
  // Most vertices of one polygon (default 1024; at least 3 to read anything).
  std::size_t max_face_degree = 1024;
  // Largest estimated memory of the arrays a reader returns (estimate_mesh_bytes), in bytes
  // (default 8 GiB). Checked before the arrays are allocated.
  std::size_t max_memory_bytes = std::size_t{8} << 30;
};

// Estimated bytes of an IndexedMesh of `vertices` points, `faces` faces and `corners` face
// corners: 24 per point, 4 per face offset, 4 per corner (saturates instead of overflowing).
std::size_t estimate_mesh_bytes(std::uint64_t vertices, std::uint64_t faces, std::uint64_t corners);

// Each throws Error(kResourceExhausted) "<name>: <what> exceeds MeshLimits::<field> = <limit>".
void check_input_bytes(std::uint64_t bytes, const MeshLimits& limits, const std::string& name);
// Vertex and face counts and the memory estimate of (vertices, faces, corners).
void check_mesh_size(std::uint64_t vertices, std::uint64_t faces, std::uint64_t corners,
                     const MeshLimits& limits, const std::string& name);
void check_face_degree(std::uint64_t degree, const MeshLimits& limits, const std::string& name);

}  // namespace dcquad
