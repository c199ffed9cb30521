// STL, ASCII and binary (read only). A file is binary if its size is exactly 84 + 50 * n, n
// being the uint32 at byte 80 (binary files may start with "solid" too); otherwise it is read
// as ASCII if it starts with "solid", else as a (mis-sized) binary file, which is an error.
// ASCII files may hold several "solid ... endsolid" blocks; keywords are case-insensitive.
// Corners with bit-identical coordinates (float32 bits for binary, the parsed double's bits for
// ASCII) are welded into one vertex, numbered in order of first appearance.

#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "core/mesh/io_formats.h"

namespace dcquad::io_detail {

namespace {

constexpr std::size_t kHeaderBytes = 84;
constexpr std::size_t kTriangleBytes = 50;

struct Key {
  std::uint64_t x, y, z;
  bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    auto mix = [](std::uint64_t h) {  // splitmix64 finaliser
      h ^= h >> 30;
      h *= 0xbf58476d1ce4e5b9ULL;
      h ^= h >> 27;
      h *= 0x94d049bb133111ebULL;
      return h ^ (h >> 31);
    };
    return static_cast<std::size_t>(mix(k.x ^ mix(k.y ^ mix(k.z))));
  }
};

class Welder {
 public:
  Welder(IndexedMesh& mesh, std::size_t expected) : mesh_(mesh) { map_.reserve(expected); }
  std::uint32_t add(const Key& key, const Vec3& p) {
    auto [it, inserted] = map_.emplace(key, static_cast<std::uint32_t>(mesh_.points.size()));
    if (inserted) mesh_.points.push_back(p);
    return it->second;
  }

 private:
  IndexedMesh& mesh_;
  std::unordered_map<Key, std::uint32_t, KeyHash> map_;
};

std::uint64_t bits(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, 4);
  return b;
}

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, 8);
  return b;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (x != b[i]) return false;
  }
  return true;
}

IndexedMesh read_binary(std::string_view data, std::size_t n, const std::string& name,
                        const MeshLimits& limits) {
  check_mesh_size(n / 2 + 3, n, 3 * std::uint64_t{n}, limits, name);  // limits (welded estimate)
  IndexedMesh mesh;
  mesh.face_offsets.reserve(n + 1);
  mesh.face_vertices.reserve(3 * n);
  mesh.points.reserve(n / 2 + 3);
  Welder welder(mesh, n / 2 + 3);
  const char* p = data.data() + kHeaderBytes;
  for (std::size_t t = 0; t < n; ++t, p += kTriangleBytes) {
    std::uint32_t corner[3];
    for (int k = 0; k < 3; ++k) {
      const char* q = p + 12 + 12 * k;  // after the normal
      const float x = load<float>(q, false), y = load<float>(q + 4, false),
                  z = load<float>(q + 8, false);
      corner[k] = welder.add(Key{bits(x), bits(y), bits(z)}, Vec3(x, y, z));
    }
    if (mesh.points.size() > limits.max_vertices)  // limits: the welded count is known only now
      check_mesh_size(mesh.points.size(), n, 3 * std::uint64_t{n}, limits, name);
    mesh.add_face({corner[0], corner[1], corner[2]});
  }
  return mesh;
}

IndexedMesh read_ascii(std::string_view data, const std::string& name,
                       const MeshLimits& limits) {
  TokenCursor in(data);
  IndexedMesh mesh;
  // An ASCII facet takes well over 100 bytes.
  mesh.face_offsets.reserve(data.size() / 128 + 1);
  mesh.face_vertices.reserve(3 * (data.size() / 128));
  Welder welder(mesh, data.size() / 256);
  std::vector<std::uint32_t> corners;

  auto fail_here = [&](const std::string& what) { fail_at_line(name, in.line(), what); };
  auto expect = [&](const char* keyword) {
    const std::string_view token = in.next();
    if (token.empty()) fail_here(std::string("unexpected end of file: expected '") + keyword + "'");
    if (!iequals(token, keyword))
      fail_here(std::string("expected '") + keyword + "', found " + quote(token));
  };
  auto number = [&](const char* what) {
    const std::string_view token = in.next();
    double v = 0;
    if (token.empty()) fail_here(std::string("unexpected end of file: expected ") + what);
    if (!parse_double(token, v))
      fail_here(std::string("expected a number for ") + what + ", found " + quote(token));
    return v;
  };

  while (!in.at_end()) {
    expect("solid");
    in.skip_line();  // the solid's name
    for (;;) {
      const std::string_view token = in.next();
      if (token.empty()) fail_here("unexpected end of file: expected 'facet' or 'endsolid'");
      if (iequals(token, "endsolid")) {
        in.skip_line();
        break;
      }
      if (!iequals(token, "facet"))
        fail_here("expected 'facet' or 'endsolid', found " + quote(token));
      expect("normal");
      for (const char* c : {"normal x", "normal y", "normal z"}) number(c);
      expect("outer");
      expect("loop");
      corners.clear();
      for (;;) {
        const std::string_view t = in.next();
        if (t.empty()) fail_here("unexpected end of file: expected 'vertex' or 'endloop'");
        if (iequals(t, "endloop")) break;
        if (!iequals(t, "vertex")) fail_here("expected 'vertex' or 'endloop', found " + quote(t));
        const double x = number("vertex x"), y = number("vertex y"), z = number("vertex z");
        if (mesh.points.size() >= std::numeric_limits<std::uint32_t>::max())
          fail_here("too many vertices for a 32-bit index");
        corners.push_back(welder.add(Key{bits(x), bits(y), bits(z)}, Vec3(x, y, z)));
        check_face_degree(corners.size(), limits, name);  // limits
      }
      if (corners.size() < 3)
        fail_here("facet has " + std::to_string(corners.size()) + " vertices, expected 3");
      expect("endfacet");
      if (mesh.face_vertices.size() + corners.size() > std::numeric_limits<std::uint32_t>::max())
        fail_here("too many face corners for a 32-bit index");
      check_mesh_size(mesh.points.size(), mesh.num_faces() + 1,  // limits
                      mesh.face_vertices.size() + corners.size(), limits, name);
      mesh.add_face(corners.begin(), corners.end());
    }
  }
  return mesh;
}

bool starts_with_solid(std::string_view data) {
  skip_space(data);
  return data.size() >= 5 && iequals(data.substr(0, 5), "solid") &&
         (data.size() == 5 || is_space(data[5]));
}

bool looks_binary(std::string_view data) {
  for (std::size_t i = 0; i < data.size() && i < 512; ++i) {
    const auto c = static_cast<unsigned char>(data[i]);
    if (c == 0 || (c < 32 && !is_space(static_cast<char>(c)))) return true;
  }
  return false;
}

}  // namespace

IndexedMesh read_stl(std::string_view data, const std::string& name, const MeshLimits& limits) {
  const std::size_t size = data.size();
  const unsigned long long n =
      size >= kHeaderBytes ? load<std::uint32_t>(data.data() + 80, false) : 0;
  const unsigned long long binary_size = kHeaderBytes + kTriangleBytes * n;
  IndexedMesh mesh;
  if (size >= kHeaderBytes && binary_size == size) {
    mesh = read_binary(data, static_cast<std::size_t>(n), name, limits);
  } else if (starts_with_solid(data)) {
    try {
      mesh = read_ascii(data, name, limits);
    } catch (const Error& e) {
      if (size < kHeaderBytes || !looks_binary(data)) throw;
      throw Error(e.kind(), std::string(e.what()) +
                                " (the file starts with 'solid' but holds binary data: as a "
                                "binary STL its header says " +
                                std::to_string(n) + " triangles, which needs " +
                                std::to_string(binary_size) + " bytes, but the file has " +
                                std::to_string(size) + "; truncated?)");
    }
  } else if (size < kHeaderBytes) {
    fail(name,
         "not an STL file: no 'solid' keyword (ASCII) and shorter than the 84-byte "
         "binary header (" +
             std::to_string(size) + " bytes)");
  } else {
    fail_at_byte(name, 80,
                 "not an ASCII STL (no leading 'solid'), and as a binary STL its "
                 "header says " +
                     std::to_string(n) + " triangles, which needs exactly " +
                     std::to_string(binary_size) + " bytes, but the file has " +
                     std::to_string(size) +
                     (size < binary_size ? " (truncated)" : " (trailing bytes)"));
  }
  require_faces(mesh, name);
  return mesh;
}

}  // namespace dcquad::io_detail
