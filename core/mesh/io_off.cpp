// Object File Format (Geomview), ASCII and binary.
//   ASCII: "[ST][C][N][4][n]OFF", then "nv nf [ne]", nv vertex lines (the first 3 numbers are
//   x y z; extra values such as normals or colours are ignored; "4OFF" divides by w), nf face
//   lines "n i0 ... i(n-1) [colour]". '#' starts a comment; blank lines are skipped.
//   Binary ("OFF BINARY"): int32 nv nf ne, then float32 vertex records, then per face int32 n
//   and n int32 indices, then (Geomview layout) an int32 colour count and that many float32
//   colour components. Geomview writes big-endian; many tools (e.g. the pmp-library files)
//   write little-endian and omit the per-face colour count. The reader tries the layouts in
//   the order (little, no colour count), (little, colour count), (big, colour count),
//   (big, no colour count) and keeps the first that accounts for every byte of the file; if
//   none does, it reports the failure that got furthest into the file.

#include <algorithm>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/mesh/io_formats.h"

namespace dcquad::io_detail {

namespace {

constexpr long long kMaxIndexCount = std::numeric_limits<std::uint32_t>::max();

// The flags of the "[ST][C][N][4][n]OFF" keyword.
struct OffKeyword {
  bool texture = false;      // ST: 2 texture coordinates per vertex
  bool colour = false;       // C: a colour per vertex
  bool normal = false;       // N: a normal per vertex
  bool homogeneous = false;  // 4: a 4th (w) coordinate
  bool ndim = false;         // n: the dimension is given after the keyword
};

std::optional<OffKeyword> parse_keyword(std::string_view k) {
  OffKeyword kw;
  auto eat = [&](std::string_view prefix) {
    if (k.substr(0, prefix.size()) != prefix) return false;
    k.remove_prefix(prefix.size());
    return true;
  };
  kw.texture = eat("ST");
  kw.colour = eat("C");
  kw.normal = eat("N");
  kw.homogeneous = eat("4");
  kw.ndim = eat("n");
  if (k != "OFF") return std::nullopt;
  return kw;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'a' && x <= 'z') x = static_cast<char>(x - 'a' + 'A');
    if (y >= 'a' && y <= 'z') y = static_cast<char>(y - 'a' + 'A');
    if (x != y) return false;
  }
  return true;
}

// ---- ASCII ----------------------------------------------------------------------------------

class OffText {
 public:
  OffText(std::string_view text, const std::string& name) : lines_(text), name_(name) {}

  // The next line that holds something other than a comment; false at the end.
  bool next(std::string_view& line) {
    while (lines_.next(line)) {
      if (const void* hash = std::memchr(line.data(), '#', line.size()))
        line =
            line.substr(0, static_cast<std::size_t>(static_cast<const char*>(hash) - line.data()));
      skip_space(line);
      if (!line.empty()) return true;
    }
    return false;
  }
  std::size_t line() const { return lines_.line_number(); }
  std::size_t remaining() const { return lines_.remaining(); }
  std::size_t offset() const { return lines_.offset(); }
  [[noreturn]] void fail(const std::string& what) const { fail_at_line(name_, line(), what); }

  long long count(std::string_view& s, const char* what) {
    std::string_view token = next_token(s);
    long long value = 0;
    if (token.empty()) fail(std::string("expected the ") + what + " count");
    if (!parse_int(token, value) || value < 0)
      fail(std::string("expected a non-negative integer for the ") + what + " count, found " +
           quote(token));
    return value;
  }

 private:
  LineReader lines_;
  const std::string& name_;
};

IndexedMesh read_off_ascii(OffText& text, const OffKeyword& kw, std::string_view header_rest,
                           const std::string& name, const MeshLimits& limits) {
  std::string_view s = header_rest;
  skip_space(s);
  long long dim = 3;
  if (kw.ndim) {
    if (s.empty() && !text.next(s)) text.fail("unexpected end of file: expected the dimension");
    dim = text.count(s, "dimension");
    skip_space(s);
  }
  if (kw.homogeneous) ++dim;
  if (s.empty() && !text.next(s))
    text.fail("unexpected end of file: expected the vertex and face counts");
  const long long nv = text.count(s, "vertex");
  const long long nf = text.count(s, "face");
  if (nv > kMaxIndexCount) text.fail("vertex count " + std::to_string(nv) + " is too large");
  if (nf > kMaxIndexCount) text.fail("face count " + std::to_string(nf) + " is too large");

  IndexedMesh mesh;
  // Each vertex line takes at least 6 bytes, each face line 8: never reserve beyond the data.
  const std::size_t rem = text.remaining();
  // limits: on the counts the bytes present can hold (more is a truncation, reported as such)
  check_mesh_size(std::min<std::uint64_t>(static_cast<std::uint64_t>(nv), rem / 6),
                  std::min<std::uint64_t>(static_cast<std::uint64_t>(nf), rem / 8),
                  std::min<std::uint64_t>(3 * static_cast<std::uint64_t>(nf), rem / 2), limits, name);
  mesh.points.reserve(std::min<std::size_t>(static_cast<std::size_t>(nv), rem / 6));
  mesh.face_offsets.reserve(std::min<std::size_t>(static_cast<std::size_t>(nf), rem / 8) + 1);
  mesh.face_vertices.reserve(std::min<std::size_t>(static_cast<std::size_t>(nf) * 3, rem / 2));

  std::string_view line;
  for (long long i = 0; i < nv; ++i) {
    if (!text.next(line))
      text.fail("unexpected end of file: expected vertex " + std::to_string(i) + " of " +
                std::to_string(nv));
    double c[4] = {0, 0, 0, 1};
    const int wanted = static_cast<int>(std::min<long long>(dim, kw.homogeneous ? 4 : 3));
    for (int k = 0; k < wanted; ++k) {
      std::string_view token = next_token(line);
      if (token.empty())
        text.fail("expected " + std::to_string(wanted) + " coordinates for vertex " +
                  std::to_string(i) + ", found " + std::to_string(k));
      if (!parse_double(token, c[k]))
        text.fail("expected a number for coordinate " + std::to_string(k + 1) + " of vertex " +
                  std::to_string(i) + ", found " + quote(token));
    }
    if (kw.homogeneous && wanted == 4 && c[3] != 0.0) {
      c[0] /= c[3];
      c[1] /= c[3];
      c[2] /= c[3];
    }
    mesh.points.emplace_back(c[0], c[1], c[2]);
  }

  std::vector<std::uint32_t> corners;
  for (long long f = 0; f < nf; ++f) {
    if (!text.next(line))
      text.fail("unexpected end of file: expected face " + std::to_string(f) + " of " +
                std::to_string(nf));
    std::string_view token = next_token(line);
    long long n = 0;
    if (!parse_int(token, n) || n < 0)
      text.fail("expected the vertex count of face " + std::to_string(f) + ", found " +
                quote(token));
    if (n < 3)
      text.fail("face " + std::to_string(f) + " has " + std::to_string(n) +
                " vertices, expected at least 3");
    if (static_cast<std::size_t>(n) > line.size())  // each index takes at least 2 bytes
      text.fail("face " + std::to_string(f) + " claims " + std::to_string(n) +
                " vertices but its line is too short");
    check_face_degree(static_cast<std::uint64_t>(n), limits, name);  // limits
    corners.clear();
    for (long long k = 0; k < n; ++k) {
      token = next_token(line);
      long long v = 0;
      if (token.empty())
        text.fail("expected " + std::to_string(n) + " vertex indices for face " +
                  std::to_string(f) + ", found " + std::to_string(k));
      if (!parse_int(token, v))
        text.fail("expected a vertex index for face " + std::to_string(f) + ", found " +
                  quote(token));
      if (v < 0 || v >= nv)
        text.fail("face " + std::to_string(f) + " references vertex " + std::to_string(v) +
                  ", but the mesh has " + std::to_string(nv) + " vertices");
      corners.push_back(static_cast<std::uint32_t>(v));
    }
    if (mesh.face_vertices.size() + corners.size() > static_cast<std::size_t>(kMaxIndexCount))
      text.fail("too many face corners for a 32-bit index");
    check_mesh_size(static_cast<std::uint64_t>(nv), static_cast<std::uint64_t>(f) + 1,  // limits
                    mesh.face_vertices.size() + corners.size(), limits, name);
    mesh.add_face(corners.begin(), corners.end());  // any colour values after are ignored
  }
  return mesh;
}

// ---- binary ---------------------------------------------------------------------------------

struct BinaryFailure {
  std::size_t offset;
  std::string what;
};

struct BinaryLayout {
  bool big_endian;
  bool colour_count;  // faces end with an int32 colour count and float32 colours
};

std::optional<BinaryFailure> parse_off_binary(std::string_view data, std::size_t pos,
                                              const OffKeyword& kw, BinaryLayout layout,
                                              const MeshLimits& limits, const std::string& name,
                                              IndexedMesh& mesh) {
  mesh.clear();
  const char* p = data.data();
  const std::size_t size = data.size();
  auto i32 = [&](std::size_t at) { return load<std::int32_t>(p + at, layout.big_endian); };
  auto truncated = [&](const std::string& what) {
    return BinaryFailure{pos, "unexpected end of file: expected " + what};
  };
  const std::size_t header = kw.ndim ? 16 : 12;
  if (size - pos < header) return truncated("the binary OFF counts (int32 nv nf ne)");
  long long dim = 3;
  if (kw.ndim) {
    dim = i32(pos);
    pos += 4;
    if (dim < 1 || dim > 64)
      return BinaryFailure{pos - 4, "implausible dimension " + std::to_string(dim)};
  }
  const long long nv = i32(pos), nf = i32(pos + 4);
  if (nv < 0 || nf < 0)
    return BinaryFailure{pos, "negative count in header (" + std::to_string(nv) + " vertices, " +
                                  std::to_string(nf) + " faces)"};
  pos += 12;
  const long long floats = dim + (kw.homogeneous ? 1 : 0) + (kw.normal ? 3 : 0) +
                           (kw.colour ? 4 : 0) + (kw.texture ? 2 : 0);
  const std::size_t vertex_bytes = static_cast<std::size_t>(floats) * 4;
  const std::size_t min_face_bytes = layout.colour_count ? 20 : 16;
  const unsigned long long needed = static_cast<unsigned long long>(nv) * vertex_bytes +
                                    static_cast<unsigned long long>(nf) * min_face_bytes;
  if (needed > size - pos)
    return BinaryFailure{pos - 12, "header claims " + std::to_string(nv) + " vertices and " +
                                       std::to_string(nf) + " faces (at least " +
                                       std::to_string(needed) + " bytes), but only " +
                                       std::to_string(size - pos) + " bytes follow"};

  check_mesh_size(static_cast<std::uint64_t>(nv), static_cast<std::uint64_t>(nf),  // limits
                  3 * static_cast<std::uint64_t>(nf), limits, name);
  mesh.points.resize(static_cast<std::size_t>(nv));
  for (auto& point : mesh.points) {
    float c[4] = {0, 0, 0, 1};
    const std::size_t used = static_cast<std::size_t>(std::min<long long>(dim, 3));
    for (std::size_t k = 0; k < used; ++k) c[k] = load<float>(p + pos + 4 * k, layout.big_endian);
    if (kw.homogeneous) {
      const float w = load<float>(p + pos + 4 * static_cast<std::size_t>(dim), layout.big_endian);
      if (w != 0.0f)
        for (float& x : c) x /= w;  // c[3] (= 1) is not used
    }
    point = Vec3(c[0], c[1], c[2]);
    pos += vertex_bytes;
  }

  mesh.face_offsets.reserve(static_cast<std::size_t>(nf) + 1);
  mesh.face_vertices.reserve(static_cast<std::size_t>(nf) * 3);
  for (long long f = 0; f < nf; ++f) {
    if (size - pos < 4) return truncated("the vertex count of face " + std::to_string(f));
    const long long n = i32(pos);
    if (n < 3)
      return BinaryFailure{pos, "face " + std::to_string(f) + " has " + std::to_string(n) +
                                    " vertices, expected at least 3"};
    pos += 4;
    if (static_cast<unsigned long long>(n) * 4 > size - pos)
      return truncated(std::to_string(n) + " vertex indices of face " + std::to_string(f));
    check_face_degree(static_cast<std::uint64_t>(n), limits, name);  // limits
    if (mesh.face_vertices.size() + static_cast<std::size_t>(n) > kMaxIndexCount)
      return BinaryFailure{pos, "too many face corners for a 32-bit index"};
    check_mesh_size(static_cast<std::uint64_t>(nv), static_cast<std::uint64_t>(nf),  // limits
                    mesh.face_vertices.size() + static_cast<std::uint64_t>(n), limits, name);
    for (long long k = 0; k < n; ++k, pos += 4) {
      const long long v = i32(pos);
      if (v < 0 || v >= nv)
        return BinaryFailure{pos, "face " + std::to_string(f) + " references vertex " +
                                      std::to_string(v) + ", but the mesh has " +
                                      std::to_string(nv) + " vertices"};
      mesh.face_vertices.push_back(static_cast<std::uint32_t>(v));
    }
    mesh.face_offsets.push_back(static_cast<std::uint32_t>(mesh.face_vertices.size()));
    if (layout.colour_count) {
      if (size - pos < 4) return truncated("the colour count of face " + std::to_string(f));
      const long long nc = i32(pos);
      if (nc < 0 || nc > 4)
        return BinaryFailure{pos, "face " + std::to_string(f) + " has colour count " +
                                      std::to_string(nc) + ", expected 0 to 4"};
      pos += 4;
      if (static_cast<std::size_t>(nc) * 4 > size - pos)
        return truncated("the colour of face " + std::to_string(f));
      pos += static_cast<std::size_t>(nc) * 4;
    }
  }
  std::size_t end = pos;
  while (end < size && is_space(data[end])) ++end;
  if (end != size)
    return BinaryFailure{
        pos, std::to_string(size - pos) + " bytes left after the last face (layout mismatch?)"};
  return std::nullopt;
}

IndexedMesh read_off_binary(std::string_view data, std::size_t start, const OffKeyword& kw,
                            const std::string& name, const MeshLimits& limits) {
  const BinaryLayout layouts[] = {{false, false}, {false, true}, {true, true}, {true, false}};
  std::optional<BinaryFailure> best;
  const char* best_layout = "";
  IndexedMesh mesh;
  for (const BinaryLayout& layout : layouts) {
    std::optional<BinaryFailure> failure = parse_off_binary(data, start, kw, layout, limits, name, mesh);
    if (!failure) return mesh;
    if (!best || failure->offset > best->offset) {
      best = std::move(failure);
      best_layout =
          layout.big_endian
              ? (layout.colour_count ? "big-endian with colour counts" : "big-endian")
              : (layout.colour_count ? "little-endian with colour counts" : "little-endian");
    }
  }
  fail_at_byte(name, best->offset, "binary OFF: " + best->what + " (read as " + best_layout + ")");
}

}  // namespace

IndexedMesh read_off(std::string_view data, const std::string& name, const MeshLimits& limits) {
  OffText text(data, name);
  std::string_view line;
  if (!text.next(line)) fail(name, "empty file (only comments)");
  std::string_view keyword = next_token(line);
  const std::optional<OffKeyword> kw = parse_keyword(keyword);
  if (!kw)
    text.fail("expected an OFF header ('OFF', 'COFF', 'NOFF', ... or 'OFF BINARY'), found " +
              quote(keyword));
  std::string_view rest = line;
  std::string_view second = next_token(rest);
  IndexedMesh mesh;
  if (iequals(second, "BINARY")) {
    // The binary data starts right after the header line's '\n'.
    mesh = read_off_binary(data, text.offset(), *kw, name, limits);
  } else {
    mesh = read_off_ascii(text, *kw, line, name, limits);
  }
  require_faces(mesh, name);
  return mesh;
}

void write_off(std::ostream& out, const IndexedMesh& mesh) {
  OutBuffer buf(out);
  buf.put("OFF\n");
  buf.put_uint(mesh.num_vertices());
  buf.put(' ');
  buf.put_uint(mesh.num_faces());
  buf.put(" 0\n");
  for (const Vec3& p : mesh.points) {
    buf.put_point(p);
    buf.put('\n');
  }
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    buf.put_uint(mesh.face_degree(f));
    const std::uint32_t* v = mesh.face_begin(f);
    for (std::uint32_t k = 0; k < mesh.face_degree(f); ++k) {
      buf.put(' ');
      buf.put_uint(v[k]);
    }
    buf.put('\n');
  }
  buf.flush();
}

}  // namespace dcquad::io_detail
