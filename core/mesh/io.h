#pragma once
// Mesh file readers and writers, chosen by file extension (case-insensitive).
//   read:  .obj, .off (ASCII and "OFF BINARY"), .ply (ascii, binary_little_endian,
//          binary_big_endian; extra vertex/face properties skipped), .stl (ASCII and binary)
//   write: .obj, .off (ASCII), .ply (binary little endian), .msh (Gmsh MSH 4.1 ASCII)
// Readers return the file's polygons as they are: no welding, no repair (see repair.h), except
// STL, whose facets carry no shared vertices: STL vertices with bit-identical coordinates are
// welded on read (the usual STL convention). Counts in headers are never trusted beyond the
// bytes present: a truncated or malformed file throws Error(kInvalidInput) naming the file, the
// line or byte offset and what was expected. An unknown extension throws Error(kInvalidInput);
// a file that cannot be opened or written throws Error(kIo).
// Thread-safety: all functions are re-entrant; no global state.

#include <iosfwd>
#include <string>

#include "core/mesh/indexed_mesh.h"
#include "core/mesh/limits.h"

namespace dcquad {

enum class MeshFormat { kObj, kOff, kPly, kStl, kMsh };

// The format named by a path's extension. \throw Error(kInvalidInput) for an unknown extension.
MeshFormat format_from_path(const std::string& path);

// Reads a mesh file. \throw Error as described above; Error(kResourceExhausted) naming the
// limit for input over `limits` (core/mesh/limits.h: bytes, vertices, faces, polygon degree,
// estimated memory, checked before allocating).
IndexedMesh read_mesh(const std::string& path, const MeshLimits& limits = {});
// Reads from a stream holding a file of the given format (binary-safe).
IndexedMesh read_mesh(std::istream& in, MeshFormat format, const std::string& name_for_errors,
                      const MeshLimits& limits = {});

// Writes a mesh file by extension. .stl is not written (polygons would need triangulating).
void write_mesh(const std::string& path, const IndexedMesh& mesh);
void write_mesh(std::ostream& out, MeshFormat format, const IndexedMesh& mesh);

}  // namespace dcquad
