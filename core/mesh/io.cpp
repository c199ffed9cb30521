#include "core/mesh/io.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <ostream>
#include <string_view>

#include "core/error.h"
#include "core/mesh/io_formats.h"

namespace dcquad {

namespace io_detail {

void fail(const std::string& name, const std::string& what) {
  throw Error(ErrorKind::kInvalidInput, name + ": " + what);
}

void fail_at_line(const std::string& name, std::size_t line, const std::string& what) {
  throw Error(ErrorKind::kInvalidInput, name + ", line " + std::to_string(line) + ": " + what);
}

void fail_at_byte(const std::string& name, std::size_t offset, const std::string& what) {
  throw Error(ErrorKind::kInvalidInput,
              name + ", byte offset " + std::to_string(offset) + ": " + what);
}

void require_faces(const IndexedMesh& mesh, const std::string& name) {
  if (mesh.num_faces() == 0)
    fail(name, "no faces found (" + std::to_string(mesh.num_vertices()) +
                   " vertices); expected a surface mesh");
}

std::string quote(std::string_view token) {
  constexpr std::size_t kMax = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    auto c = static_cast<unsigned char>(token[i]);
    if (c >= 32 && c < 127) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02x", c);
      out += hex;
    }
  }
  if (token.size() > kMax) out += "...";
  return out + "'";
}

OutBuffer::OutBuffer(std::ostream& out) : out_(out) { buf_.reserve(kChunk + 256); }

OutBuffer::~OutBuffer() = default;

void OutBuffer::put_double(double v) {
  char tmp[32];
  auto r = std::to_chars(tmp, tmp + sizeof(tmp), v);  // shortest round-trip form
  put(std::string_view(tmp, static_cast<std::size_t>(r.ptr - tmp)));
}

void OutBuffer::flush() {
  if (!buf_.empty()) {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }
  if (!out_) throw Error(ErrorKind::kIo, "mesh output stream: write failed");
}

}  // namespace io_detail

namespace {

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

const char* format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::kObj: return "OBJ";
    case MeshFormat::kOff: return "OFF";
    case MeshFormat::kPly: return "PLY";
    case MeshFormat::kStl: return "STL";
    case MeshFormat::kMsh: return "MSH";
  }
  return "unknown";
}

IndexedMesh read_bytes(std::string_view data, MeshFormat format, const std::string& name,
                       const MeshLimits& limits) {
  check_input_bytes(data.size(), limits, name);  // limits
  std::size_t first = 0;
  while (first < data.size() && io_detail::is_space(data[first])) ++first;
  if (first == data.size())
    io_detail::fail(name, data.empty() ? "empty file" : "empty file (only whitespace)");
  switch (format) {
    case MeshFormat::kObj: return io_detail::read_obj(data, name, limits);
    case MeshFormat::kOff: return io_detail::read_off(data, name, limits);
    case MeshFormat::kPly: return io_detail::read_ply(data, name, limits);
    case MeshFormat::kStl: return io_detail::read_stl(data, name, limits);
    case MeshFormat::kMsh: break;
  }
  io_detail::fail(name, std::string(format_name(format)) +
                            " is not a supported input format (read .obj, .off, .ply, .stl)");
}

// Rejects meshes whose arrays are inconsistent, so that no writer reads out of bounds.
void check_mesh_for_writing(const IndexedMesh& mesh) {
  auto fail = [](const std::string& what) {
    throw Error(ErrorKind::kInvalidInput, "cannot write mesh: " + what);
  };
  const auto& off = mesh.face_offsets;
  if (off.empty() || off.front() != 0 || off.back() != mesh.face_vertices.size())
    fail("face_offsets must start at 0 and end at face_vertices.size()");
  for (std::size_t f = 0; f + 1 < off.size(); ++f)
    if (off[f + 1] < off[f]) fail("face_offsets decrease at face " + std::to_string(f));
  const std::size_t n = mesh.num_vertices();
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    for (std::uint32_t k = off[f]; k < off[f + 1]; ++k)
      if (mesh.face_vertices[k] >= n)
        fail("face " + std::to_string(f) + " references vertex " +
             std::to_string(mesh.face_vertices[k]) + ", mesh has " + std::to_string(n));
}

}  // namespace

MeshFormat format_from_path(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = file.find_last_of('.');
  if (dot == std::string::npos || dot + 1 == file.size())
    throw Error(ErrorKind::kInvalidInput,
                "'" + path + "' has no file extension (expected .obj, .off, .ply, .stl, .msh)");
  const std::string ext = lower(file.substr(dot + 1));
  if (ext == "obj") return MeshFormat::kObj;
  if (ext == "off") return MeshFormat::kOff;
  if (ext == "ply") return MeshFormat::kPly;
  if (ext == "stl") return MeshFormat::kStl;
  if (ext == "msh") return MeshFormat::kMsh;
  throw Error(ErrorKind::kInvalidInput, "'" + path + "': unknown mesh file extension '." +
                                            file.substr(dot + 1) +
                                            "' (expected .obj, .off, .ply, .stl, .msh)");
}

IndexedMesh read_mesh(const std::string& path, const MeshLimits& limits) {
  const MeshFormat format = format_from_path(path);
  if (format == MeshFormat::kMsh)
    throw Error(ErrorKind::kInvalidInput,
                path + ": MSH is not a supported input format (read .obj, .off, .ply, .stl)");
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file)
    throw Error(ErrorKind::kIo, "cannot open '" + path + "' for reading: " + std::strerror(errno));
  std::string data;
  if (std::fseek(file, 0, SEEK_END) == 0) {
    const long size = std::ftell(file);
    if (size > 0 && static_cast<unsigned long>(size) > limits.max_input_bytes) {  // limits
      std::fclose(file);
      check_input_bytes(static_cast<std::uint64_t>(size), limits, path);
    }
    if (size > 0) data.reserve(static_cast<std::size_t>(size));
    std::rewind(file);
  }
  char chunk[1 << 16];
  std::size_t got;
  while ((got = std::fread(chunk, 1, sizeof(chunk), file)) > 0) data.append(chunk, got);
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) throw Error(ErrorKind::kIo, "cannot read '" + path + "': read error");
  return read_bytes(data, format, path, limits);
}

IndexedMesh read_mesh(std::istream& in, MeshFormat format, const std::string& name_for_errors,
                      const MeshLimits& limits) {
  std::string data;
  char chunk[1 << 16];
  while (in) {
    in.read(chunk, sizeof(chunk));
    data.append(chunk, static_cast<std::size_t>(in.gcount()));
    check_input_bytes(data.size(), limits, name_for_errors);  // limits: stop reading early
  }
  if (in.bad()) throw Error(ErrorKind::kIo, name_for_errors + ": stream read error");
  return read_bytes(data, format, name_for_errors, limits);
}

void write_mesh(std::ostream& out, MeshFormat format, const IndexedMesh& mesh) {
  if (format == MeshFormat::kStl)
    throw Error(ErrorKind::kInvalidInput,
                "STL is not a supported output format (polygons would need triangulating); "
                "write .obj, .off, .ply or .msh");
  check_mesh_for_writing(mesh);
  switch (format) {
    case MeshFormat::kObj: io_detail::write_obj(out, mesh); break;
    case MeshFormat::kOff: io_detail::write_off(out, mesh); break;
    case MeshFormat::kPly: io_detail::write_ply(out, mesh); break;
    case MeshFormat::kMsh: io_detail::write_msh(out, mesh); break;
    case MeshFormat::kStl: break;
  }
  out.flush();
  if (!out) throw Error(ErrorKind::kIo, "mesh output stream: write failed");
}

void write_mesh(const std::string& path, const IndexedMesh& mesh) {
  const MeshFormat format = format_from_path(path);
  if (format == MeshFormat::kStl)
    throw Error(ErrorKind::kInvalidInput,
                path +
                    ": STL is not a supported output format (polygons would need "
                    "triangulating); write .obj, .off, .ply or .msh");
  check_mesh_for_writing(mesh);  // before truncating an existing file
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw Error(ErrorKind::kIo, "cannot open '" + path + "' for writing: " + std::strerror(errno));
  try {
    errno = 0;
    write_mesh(out, format, mesh);
    out.close();
    if (!out) throw Error(ErrorKind::kIo, "write failed");
  } catch (const Error& e) {
    out.close();
    std::remove(path.c_str());  // leave no partial file behind
    if (e.kind() == ErrorKind::kIo)
      throw Error(ErrorKind::kIo, "cannot write '" + path +
                                      "': " + (errno != 0 ? std::strerror(errno) : "write failed"));
    throw;
  }
}

}  // namespace dcquad
