// Wavefront OBJ: "v x y z [w | r g b]" and "f i[/t[/n]] ..." lines (also "i//n"); negative
// indices count back from the last vertex defined so far. Everything else (vt, vn, vp, o, g, s,
// usemtl, mtllib, l, p, free-form geometry) is ignored; '#' starts a comment; lines ending in
// '\' continue on the next line.

#include <cstring>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "core/mesh/io_formats.h"

namespace dcquad::io_detail {

namespace {

// Parses the "v" line body s (keyword removed) into p.
void parse_vertex(std::string_view s, const std::string& name, std::size_t line, Vec3& p) {
  for (int k = 0; k < 3; ++k) {
    std::string_view token = next_token(s);
    if (token.empty())
      fail_at_line(name, line, "expected 3 coordinates after 'v', found " + std::to_string(k));
    if (!parse_double(token, p[k]))
      fail_at_line(name, line,
                   "expected a number for coordinate " + std::to_string(k + 1) + " of 'v', found " +
                       quote(token));
  }
}

struct ObjParser {
  const std::string& name;
  const MeshLimits& limits;
  IndexedMesh mesh;
  std::vector<std::size_t> face_lines;  // line of each face, for range errors at the end
  std::vector<std::uint32_t> corners;   // scratch

  void parse_face(std::string_view s, std::size_t line) {
    corners.clear();
    const long long nv = static_cast<long long>(mesh.points.size());
    for (;;) {
      std::string_view token = next_token(s);
      if (token.empty()) break;
      std::string_view rest = token;
      long long index = 0;
      if (!parse_leading_int(rest, index) || (!rest.empty() && rest[0] != '/'))
        fail_at_line(
            name, line,
            "expected a vertex index (i, i/t, i/t/n or i//n) in 'f', found " + quote(token));
      if (index == 0) fail_at_line(name, line, "vertex index 0 in 'f' (OBJ indices start at 1)");
      if (index < 0) {
        if (-index > nv)
          fail_at_line(name, line,
                       "relative vertex index " + std::to_string(index) +
                           " in 'f' reaches before the first vertex (" + std::to_string(nv) +
                           " vertices defined so far)");
        index += nv;
      } else {
        index -= 1;
        if (index >= static_cast<long long>(std::numeric_limits<std::uint32_t>::max()))
          fail_at_line(name, line, "vertex index " + std::to_string(index + 1) + " is too large");
      }
      corners.push_back(static_cast<std::uint32_t>(index));
      check_face_degree(corners.size(), limits, name);  // limits
    }
    if (corners.size() < 3)
      fail_at_line(
          name, line,
          "expected at least 3 vertex indices in 'f', found " + std::to_string(corners.size()));
    if (mesh.face_vertices.size() + corners.size() > std::numeric_limits<std::uint32_t>::max())
      fail_at_line(name, line, "too many face corners for a 32-bit index");
    check_mesh_size(mesh.points.size(), mesh.num_faces() + 1,  // limits
                    mesh.face_vertices.size() + corners.size(), limits, name);
    mesh.add_face(corners.begin(), corners.end());
    face_lines.push_back(line);
  }

  void parse_line(std::string_view s, std::size_t line) {
    if (const void* hash = std::memchr(s.data(), '#', s.size()))
      s = s.substr(0, static_cast<std::size_t>(static_cast<const char*>(hash) - s.data()));
    std::string_view keyword = next_token(s);
    if (keyword.size() != 1) return;  // empty, comment, vt, vn, usemtl, ...: ignored
    if (keyword[0] == 'v') {
      Vec3 p;
      parse_vertex(s, name, line, p);
      if (mesh.points.size() >= std::numeric_limits<std::uint32_t>::max())
        fail_at_line(name, line, "too many vertices for a 32-bit index");
      check_mesh_size(mesh.points.size() + 1, mesh.num_faces(), mesh.face_vertices.size(),  // limits
                      limits, name);
      mesh.points.push_back(p);
    } else if (keyword[0] == 'f') {
      parse_face(s, line);
    }
  }
};

}  // namespace

IndexedMesh read_obj(std::string_view data, const std::string& name, const MeshLimits& limits) {
  ObjParser parser{name, limits, {}, {}, {}};
  // A rough guess from the size; the vectors grow as needed, never beyond what the data holds.
  parser.mesh.points.reserve(data.size() / 80);
  parser.mesh.face_offsets.reserve(data.size() / 40);
  parser.mesh.face_vertices.reserve(data.size() / 14);
  parser.face_lines.reserve(data.size() / 40);

  LineReader lines(data);
  std::string_view line;
  std::string joined;  // a logical line made of '\'-continued physical lines
  while (lines.next(line)) {
    const std::size_t number = lines.line_number();
    if (!line.empty() && line.back() == '\\') {
      joined.assign(line.data(), line.size() - 1);
      while (lines.next(line)) {
        joined += ' ';
        if (!line.empty() && line.back() == '\\') {
          joined.append(line.data(), line.size() - 1);
        } else {
          joined.append(line.data(), line.size());
          break;
        }
      }
      parser.parse_line(joined, number);
    } else {
      parser.parse_line(line, number);
    }
  }

  IndexedMesh& mesh = parser.mesh;
  if (mesh.points.empty() && mesh.num_faces() == 0)
    fail(name, "no 'v' or 'f' lines found: not an OBJ mesh");
  const std::size_t nv = mesh.points.size();
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    for (const std::uint32_t* v = mesh.face_begin(f); v != mesh.face_begin(f) + mesh.face_degree(f);
         ++v)
      if (*v >= nv)
        fail_at_line(name, parser.face_lines[f],
                     "face " + std::to_string(f) + " references vertex " + std::to_string(*v + 1) +
                         " (1-based), but the file has " + std::to_string(nv) + " vertices");
  }
  require_faces(mesh, name);
  return std::move(parser.mesh);
}

void write_obj(std::ostream& out, const IndexedMesh& mesh) {
  OutBuffer buf(out);
  buf.put("# dcquad: ");
  buf.put_uint(mesh.num_vertices());
  buf.put(" vertices, ");
  buf.put_uint(mesh.num_faces());
  buf.put(" faces\n");
  for (const Vec3& p : mesh.points) {
    buf.put("v ");
    buf.put_point(p);
    buf.put('\n');
  }
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    buf.put('f');
    const std::uint32_t* v = mesh.face_begin(f);
    for (std::uint32_t k = 0; k < mesh.face_degree(f); ++k) {
      buf.put(' ');
      buf.put_uint(static_cast<std::uint64_t>(v[k]) + 1);
    }
    buf.put('\n');
  }
  buf.flush();
}

}  // namespace dcquad::io_detail
