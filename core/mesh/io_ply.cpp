// Stanford PLY: ascii, binary_little_endian and binary_big_endian. The "vertex" element must
// have scalar x, y, z properties (any numeric type; other properties are skipped); faces come
// from the "face" element's list property "vertex_indices" (or "vertex_index"), of any count
// and index type, or from a "tristrips" element (strips separated by -1). Every other element
// and property, including list properties, is skipped. Type names: char/int8, uchar/uint8,
// short/int16, ushort/uint16, int/int32, uint/uint32, float/float32, double/float64, and the
// non-standard int64/uint64.

#include <algorithm>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/mesh/io_formats.h"

namespace dcquad::io_detail {

namespace {

enum class PlyType {
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kFloat32,
  kFloat64
};

std::optional<PlyType> parse_type(std::string_view t) {
  if (t == "char" || t == "int8") return PlyType::kInt8;
  if (t == "uchar" || t == "uint8") return PlyType::kUint8;
  if (t == "short" || t == "int16") return PlyType::kInt16;
  if (t == "ushort" || t == "uint16") return PlyType::kUint16;
  if (t == "int" || t == "int32") return PlyType::kInt32;
  if (t == "uint" || t == "uint32") return PlyType::kUint32;
  if (t == "int64" || t == "long") return PlyType::kInt64;
  if (t == "uint64" || t == "ulong") return PlyType::kUint64;
  if (t == "float" || t == "float32") return PlyType::kFloat32;
  if (t == "double" || t == "float64") return PlyType::kFloat64;
  return std::nullopt;
}

std::size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUint8: return 1;
    case PlyType::kInt16:
    case PlyType::kUint16: return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32: return 4;
    case PlyType::kInt64:
    case PlyType::kUint64:
    case PlyType::kFloat64: return 8;
  }
  return 1;
}

bool is_integer(PlyType t) { return t != PlyType::kFloat32 && t != PlyType::kFloat64; }

enum class Role { kSkip, kX, kY, kZ, kIndices };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;  // of the value (of each item for a list)
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
  Role role = Role::kSkip;
};

enum class ElementKind { kOther, kVertex, kFace, kTristrips };

struct PlyElement {
  std::string name;
  unsigned long long count = 0;
  std::vector<PlyProperty> properties;
  ElementKind kind = ElementKind::kOther;
  std::size_t line = 0;  // header line, for errors
};

enum class PlyEncoding { kAscii, kLittle, kBig };

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::kAscii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  // first byte after "end_header\n"
  std::size_t body_line = 0;    // line number of the first body line (ascii)
};

PlyHeader parse_header(std::string_view data, const std::string& name) {
  LineReader lines(data);
  std::string_view line;
  lines.next(line);
  {
    std::string_view s = line;
    if (next_token(s) != "ply" || !next_token(s).empty())
      fail_at_line(name, 1, "expected the PLY magic line 'ply', found " + quote(line));
  }
  PlyHeader header;
  bool have_format = false;
  for (;;) {
    if (!lines.next(line)) fail(name, "unexpected end of file: expected 'end_header'");
    const std::size_t n = lines.line_number();
    std::string_view s = line;
    const std::string_view keyword = next_token(s);
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") break;
    if (keyword == "format") {
      const std::string_view enc = next_token(s);
      if (enc == "ascii")
        header.encoding = PlyEncoding::kAscii;
      else if (enc == "binary_little_endian")
        header.encoding = PlyEncoding::kLittle;
      else if (enc == "binary_big_endian")
        header.encoding = PlyEncoding::kBig;
      else
        fail_at_line(name, n,
                     "expected 'ascii', 'binary_little_endian' or 'binary_big_endian' "
                     "after 'format', found " +
                         quote(enc));
      have_format = true;
    } else if (keyword == "element") {
      PlyElement element;
      element.name = std::string(next_token(s));
      const std::string_view count = next_token(s);
      long long value = 0;
      if (element.name.empty() || !parse_int(count, value) || value < 0)
        fail_at_line(name, n, "expected 'element <name> <count>', found " + quote(line));
      element.count = static_cast<unsigned long long>(value);
      element.line = n;
      if (element.name == "vertex") element.kind = ElementKind::kVertex;
      if (element.name == "face") element.kind = ElementKind::kFace;
      if (element.name == "tristrips") element.kind = ElementKind::kTristrips;
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) fail_at_line(name, n, "'property' before any 'element'");
      PlyProperty prop;
      std::string_view type = next_token(s);
      if (type == "list") {
        prop.is_list = true;
        const std::string_view count_type = next_token(s);
        const std::optional<PlyType> ct = parse_type(count_type);
        if (!ct || !is_integer(*ct))
          fail_at_line(name, n, "expected an integer list count type, found " + quote(count_type));
        prop.count_type = *ct;
        type = next_token(s);
      }
      const std::optional<PlyType> t = parse_type(type);
      if (!t) fail_at_line(name, n, "unknown property type " + quote(type));
      prop.type = *t;
      prop.name = std::string(next_token(s));
      if (prop.name.empty()) fail_at_line(name, n, "expected a property name");
      PlyElement& element = header.elements.back();
      if (element.kind == ElementKind::kVertex) {
        if (prop.name == "x") prop.role = Role::kX;
        if (prop.name == "y") prop.role = Role::kY;
        if (prop.name == "z") prop.role = Role::kZ;
        if (prop.role != Role::kSkip && prop.is_list)
          fail_at_line(name, n, "vertex property '" + prop.name + "' must not be a list");
      } else if (element.kind == ElementKind::kFace || element.kind == ElementKind::kTristrips) {
        if (prop.is_list && (prop.name == "vertex_indices" || prop.name == "vertex_index")) {
          if (!is_integer(prop.type))
            fail_at_line(name, n, "'" + prop.name + "' must have an integer index type");
          prop.role = Role::kIndices;
        }
      }
      element.properties.push_back(std::move(prop));
    } else {
      fail_at_line(name, n, "unexpected PLY header line " + quote(line));
    }
  }
  if (!have_format) fail(name, "PLY header has no 'format' line");
  header.body_offset = lines.offset();
  header.body_line = lines.line_number() + 1;

  bool have_vertex = false;
  for (const PlyElement& e : header.elements) {
    if (e.kind == ElementKind::kVertex) {
      if (have_vertex) fail_at_line(name, e.line, "a second 'vertex' element");
      have_vertex = true;
      for (Role r : {Role::kX, Role::kY, Role::kZ})
        if (std::none_of(e.properties.begin(), e.properties.end(),
                         [&](const PlyProperty& p) { return p.role == r; }))
          fail_at_line(name, e.line,
                       std::string("the vertex element has no property '") +
                           (r == Role::kX   ? "x"
                            : r == Role::kY ? "y"
                                            : "z") +
                           "'");
    }
    if ((e.kind == ElementKind::kFace || e.kind == ElementKind::kTristrips) &&
        std::none_of(e.properties.begin(), e.properties.end(),
                     [](const PlyProperty& p) { return p.role == Role::kIndices; }))
      fail_at_line(name, e.line,
                   "the '" + e.name + "' element has no list property 'vertex_indices'");
  }
  if (!have_vertex) fail(name, "PLY header has no 'vertex' element");
  return header;
}

// ---- body sources ---------------------------------------------------------------------------

class BinarySource {
 public:
  BinarySource(std::string_view data, std::size_t pos, bool big_endian, const std::string& name)
      : data_(data), pos_(pos), big_(big_endian), name_(name) {}

  double read_double(PlyType t, const char* what) {
    need(type_size(t), what);
    const char* p = data_.data() + pos_;
    pos_ += type_size(t);
    switch (t) {
      case PlyType::kFloat32: return load<float>(p, big_);
      case PlyType::kFloat64: return load<double>(p, big_);
      default: return static_cast<double>(integer(t, p));
    }
  }
  long long read_int(PlyType t, const char* what) {
    need(type_size(t), what);
    const char* p = data_.data() + pos_;
    pos_ += type_size(t);
    return integer(t, p);
  }
  void skip(PlyType t, unsigned long long n, const char* what) {
    const unsigned long long bytes = n * type_size(t);
    if (bytes / type_size(t) != n || bytes > data_.size() - pos_)
      fail(std::string("unexpected end of file: expected ") + what);
    pos_ += static_cast<std::size_t>(bytes);
  }
  // Minimal bytes one instance of e takes (lists count as their count only).
  static std::size_t min_size(const PlyElement& e) {
    std::size_t s = 0;
    for (const PlyProperty& p : e.properties) s += type_size(p.is_list ? p.count_type : p.type);
    return s;
  }
  std::size_t remaining() const { return data_.size() - pos_; }
  std::size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const { fail_at_byte(name_, pos_, what); }
  std::string where() const { return "byte offset " + std::to_string(pos_); }

 private:
  void need(std::size_t n, const char* what) const {
    if (data_.size() - pos_ < n) fail(std::string("unexpected end of file: expected ") + what);
  }
  long long integer(PlyType t, const char* p) const {
    switch (t) {
      case PlyType::kInt8: return load<std::int8_t>(p, big_);
      case PlyType::kUint8: return load<std::uint8_t>(p, big_);
      case PlyType::kInt16: return load<std::int16_t>(p, big_);
      case PlyType::kUint16: return load<std::uint16_t>(p, big_);
      case PlyType::kInt32: return load<std::int32_t>(p, big_);
      case PlyType::kUint32: return load<std::uint32_t>(p, big_);
      case PlyType::kInt64: return load<std::int64_t>(p, big_);
      case PlyType::kUint64: {
        const std::uint64_t v = load<std::uint64_t>(p, big_);
        return v > static_cast<std::uint64_t>(std::numeric_limits<long long>::max())
                   ? std::numeric_limits<long long>::max()
                   : static_cast<long long>(v);
      }
      case PlyType::kFloat32: return static_cast<long long>(load<float>(p, big_));
      case PlyType::kFloat64: return static_cast<long long>(load<double>(p, big_));
    }
    return 0;
  }

  std::string_view data_;
  std::size_t pos_;
  bool big_;
  const std::string& name_;
};

class AsciiSource {
 public:
  AsciiSource(std::string_view body, std::size_t first_line, const std::string& name)
      : cursor_(body, first_line), name_(name) {}

  double read_double(PlyType, const char* what) {
    const std::string_view token = next(what);
    double v = 0;
    if (!parse_double(token, v))
      fail(std::string("expected a number for ") + what + ", found " + quote(token));
    return v;
  }
  long long read_int(PlyType, const char* what) {
    const std::string_view token = next(what);
    long long v = 0;
    if (!parse_int(token, v))
      fail(std::string("expected an integer for ") + what + ", found " + quote(token));
    return v;
  }
  void skip(PlyType, unsigned long long n, const char* what) {
    for (unsigned long long i = 0; i < n; ++i) next(what);
  }
  static std::size_t min_size(const PlyElement& e) { return 2 * e.properties.size(); }
  std::size_t remaining() const { return cursor_.remaining(); }
  [[noreturn]] void fail(const std::string& what) const {
    fail_at_line(name_, cursor_.line(), what);
  }

 private:
  std::string_view next(const char* what) {
    const std::string_view token = cursor_.next();
    if (token.empty()) fail(std::string("unexpected end of file: expected ") + what);
    return token;
  }
  TokenCursor cursor_;
  const std::string& name_;
};

// ---- body -----------------------------------------------------------------------------------

template <class Source>
class BodyReader {
 public:
  BodyReader(Source& src, const PlyHeader& header, const std::string& name,
             const MeshLimits& limits)
      : src_(src), header_(header), name_(name), limits_(limits) {}

  IndexedMesh read() {
    for (const PlyElement& e : header_.elements)
      if (e.kind == ElementKind::kVertex) nv_ = e.count;
    if (nv_ > std::numeric_limits<std::uint32_t>::max())
      fail(name_, "vertex count " + std::to_string(nv_) + " is too large for 32-bit indices");
    for (const PlyElement& e : header_.elements) {
      if (e.properties.empty()) continue;  // nothing stored, whatever the count
      const std::size_t min = Source::min_size(e);
      // (+1: the last ascii token needs no separator after it)
      if (e.count > (src_.remaining() + 1) / min)
        src_.fail("header declares " + std::to_string(e.count) + " '" + e.name +
                  "' elements of at least " + std::to_string(min) + " bytes each, but only " +
                  std::to_string(src_.remaining()) + " bytes are left");
      if (e.kind == ElementKind::kVertex)  // limits
        check_mesh_size(e.count, 0, 0, limits_, name_);
      if (e.kind == ElementKind::kFace) check_mesh_size(nv_, e.count, 3 * e.count, limits_, name_);
      switch (e.kind) {
        case ElementKind::kVertex: read_vertices(e); break;
        case ElementKind::kFace: read_faces(e, false); break;
        case ElementKind::kTristrips: read_faces(e, true); break;
        case ElementKind::kOther: skip_element(e); break;
      }
    }
    return std::move(mesh_);
  }

 private:
  void skip_property(const PlyProperty& p) {
    if (p.is_list) {
      const long long n = src_.read_int(p.count_type, "a list count");
      if (n < 0) src_.fail("negative list count " + std::to_string(n));
      src_.skip(p.type, static_cast<unsigned long long>(n), "list items");
    } else {
      src_.skip(p.type, 1, "a property value");
    }
  }

  void skip_element(const PlyElement& e) {
    for (unsigned long long i = 0; i < e.count; ++i)
      for (const PlyProperty& p : e.properties) skip_property(p);
  }

  void read_vertices(const PlyElement& e) {
    mesh_.points.resize(static_cast<std::size_t>(e.count));
    for (Vec3& point : mesh_.points) {
      for (const PlyProperty& p : e.properties) {
        switch (p.role) {
          case Role::kX: point.x() = src_.read_double(p.type, "vertex coordinate x"); break;
          case Role::kY: point.y() = src_.read_double(p.type, "vertex coordinate y"); break;
          case Role::kZ: point.z() = src_.read_double(p.type, "vertex coordinate z"); break;
          default: skip_property(p); break;
        }
      }
    }
  }

  void read_faces(const PlyElement& e, bool strips) {
    const std::size_t cap = src_.remaining() / std::max<std::size_t>(1, Source::min_size(e));
    mesh_.face_offsets.reserve(std::min<std::size_t>(static_cast<std::size_t>(e.count), cap) + 1);
    mesh_.face_vertices.reserve(3 * std::min<std::size_t>(static_cast<std::size_t>(e.count), cap));
    for (unsigned long long f = 0; f < e.count; ++f) {
      for (const PlyProperty& p : e.properties) {
        if (p.role != Role::kIndices) {
          skip_property(p);
          continue;
        }
        const long long n = src_.read_int(p.count_type, "the vertex count of a face");
        if (n < 0 || static_cast<unsigned long long>(n) > src_.remaining())
          src_.fail("implausible list count " + std::to_string(n) + " for " + e.name + " " +
                    std::to_string(f));
        if (!strips) check_face_degree(static_cast<std::uint64_t>(n), limits_, name_);  // limits
        corners_.clear();
        for (long long k = 0; k < n; ++k) {
          const long long v = src_.read_int(p.type, "a vertex index");
          if (strips && v == -1) {
            corners_.push_back(kRestart);
            continue;
          }
          if (v < 0 || static_cast<unsigned long long>(v) >= nv_)
            src_.fail(std::string(strips ? "strip " : "face ") + std::to_string(f) +
                      " references vertex " + std::to_string(v) + ", but the mesh has " +
                      std::to_string(nv_) + " vertices");
          corners_.push_back(static_cast<std::uint32_t>(v));
        }
        if (strips) {
          add_strips();
        } else {
          if (n < 3)
            src_.fail("face " + std::to_string(f) + " has " + std::to_string(n) +
                      " vertices, expected at least 3");
          add(corners_.data(), corners_.size());
        }
      }
    }
  }

  void add(const std::uint32_t* v, std::size_t n) {
    if (mesh_.face_vertices.size() + n > std::numeric_limits<std::uint32_t>::max())
      src_.fail("too many face corners for a 32-bit index");
    check_mesh_size(nv_, mesh_.num_faces() + 1, mesh_.face_vertices.size() + n, limits_,  // limits
                    name_);
    mesh_.add_face(v, v + n);
  }

  // Triangles of strips separated by kRestart; orientation alternates along a strip.
  void add_strips() {
    std::size_t start = 0;
    for (std::size_t i = 0; i <= corners_.size(); ++i) {
      if (i < corners_.size() && corners_[i] != kRestart) continue;
      for (std::size_t k = start; k + 2 < i; ++k) {
        std::uint32_t t[3] = {corners_[k], corners_[k + 1], corners_[k + 2]};
        if ((k - start) % 2 == 1) std::swap(t[0], t[1]);
        add(t, 3);
      }
      start = i + 1;
    }
  }

  static constexpr std::uint32_t kRestart = std::numeric_limits<std::uint32_t>::max();
  Source& src_;
  const PlyHeader& header_;
  const std::string& name_;
  const MeshLimits& limits_;
  unsigned long long nv_ = 0;
  IndexedMesh mesh_;
  std::vector<std::uint32_t> corners_;
};

}  // namespace

IndexedMesh read_ply(std::string_view data, const std::string& name, const MeshLimits& limits) {
  const PlyHeader header = parse_header(data, name);
  IndexedMesh mesh;
  if (header.encoding == PlyEncoding::kAscii) {
    AsciiSource src(data.substr(header.body_offset), header.body_line, name);
    mesh = BodyReader<AsciiSource>(src, header, name, limits).read();
  } else {
    BinarySource src(data, header.body_offset, header.encoding == PlyEncoding::kBig, name);
    mesh = BodyReader<BinarySource>(src, header, name, limits).read();
  }
  require_faces(mesh, name);
  return mesh;
}

void write_ply(std::ostream& out, const IndexedMesh& mesh) {
  std::uint32_t max_degree = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    max_degree = std::max(max_degree, mesh.face_degree(f));
  const bool wide_count = max_degree > 255;
  const bool wide_index =
      mesh.num_vertices() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  OutBuffer buf(out);
  buf.put("ply\nformat binary_little_endian 1.0\ncomment written by dcquad\nelement vertex ");
  buf.put_uint(mesh.num_vertices());
  buf.put("\nproperty double x\nproperty double y\nproperty double z\nelement face ");
  buf.put_uint(mesh.num_faces());
  buf.put(wide_count ? "\nproperty list int " : "\nproperty list uchar ");
  buf.put(wide_index ? "uint vertex_indices\nend_header\n" : "int vertex_indices\nend_header\n");
  for (const Vec3& p : mesh.points) {
    buf.put_le(p.x());
    buf.put_le(p.y());
    buf.put_le(p.z());
  }
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::uint32_t n = mesh.face_degree(f);
    if (wide_count)
      buf.put_le(static_cast<std::int32_t>(n));
    else
      buf.put_le(static_cast<std::uint8_t>(n));
    const std::uint32_t* v = mesh.face_begin(f);
    for (std::uint32_t k = 0; k < n; ++k) {
      if (wide_index)
        buf.put_le(v[k]);
      else
        buf.put_le(static_cast<std::int32_t>(v[k]));
    }
  }
  buf.flush();
}

}  // namespace dcquad::io_detail
