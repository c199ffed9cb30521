#include "core/mesh/repair.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/error.h"

namespace dcquad {
namespace {

// Vertex, face and corner indices. A corner is a position in face_vertices; the half-edge of a
// corner runs from its vertex to the vertex of the next corner of the same face.
using Index = std::uint32_t;
constexpr Index kNone = std::numeric_limits<Index>::max();
// A face is degenerate if |vector area * 2| <= this times its squared longest edge.
constexpr double kZeroAreaRelTolerance = 1e-14;

// ---- messages ------------------------------------------------------------------------------

std::string format_point(const Vec3& p) {
  std::ostringstream s;
  s.precision(9);
  s << '(' << p.x() << ", " << p.y() << ", " << p.z() << ')';
  return s.str();
}

// "1 face", "2 faces"; "1 vertex", "2 vertices".
std::string count_of(std::size_t n, const std::string& noun) {
  if (n == 1) return "1 " + noun;
  if (noun == "vertex") return std::to_string(n) + " vertices";
  return std::to_string(n) + " " + noun + "s";
}

const char* is_are(std::size_t n) { return n == 1 ? "is" : "are"; }

[[noreturn]] void refuse(ErrorKind kind, const std::string& message) { throw Error(kind, message); }

// ---- 1) checks -----------------------------------------------------------------------------

// Refuses what cannot be repaired safely; returns which input vertices faces refer to.
std::vector<char> check_input(const IndexedMesh& mesh, const RepairOptions& options) {
  const auto& off = mesh.face_offsets;
  if (off.empty() || off.front() != 0 || off.back() != mesh.face_vertices.size())
    refuse(ErrorKind::kInvalidInput,
           "malformed face list: face_offsets must start at 0 and end at the number of face "
           "vertices (" + std::to_string(mesh.face_vertices.size()) + ")");
  const std::size_t nf = mesh.num_faces();
  for (std::size_t f = 0; f < nf; ++f)
    if (off[f + 1] < off[f])
      refuse(ErrorKind::kInvalidInput,
             "malformed face list: face_offsets decrease at face f" + std::to_string(f));
  if (nf == 0) refuse(ErrorKind::kInvalidInput, "empty mesh: 0 faces");
  const std::size_t nv = mesh.num_vertices();
  if (nv >= kNone)
    refuse(ErrorKind::kResourceExhausted,
           "too many vertices: " + std::to_string(nv) + " (at most " + std::to_string(kNone - 1) +
               " can be indexed)");

  std::size_t small = 0, first_small = 0;
  for (std::size_t f = 0; f < nf; ++f)
    if (mesh.face_degree(f) < 3 && small++ == 0) first_small = f;
  if (small > 0)
    refuse(ErrorKind::kInvalidInput,
           "faces with fewer than 3 vertices: " + count_of(small, "face") + "; first: face f" +
               std::to_string(first_small) + " with " +
               count_of(mesh.face_degree(first_small), "vertex"));

  std::size_t out_of_range = 0, first_bad_corner = 0;
  for (std::size_t c = 0; c < mesh.face_vertices.size(); ++c)
    if (mesh.face_vertices[c] >= nv && out_of_range++ == 0) first_bad_corner = c;
  if (out_of_range > 0) {
    const auto it = std::upper_bound(off.begin(), off.end(), first_bad_corner);
    const std::size_t face = static_cast<std::size_t>(it - off.begin()) - 1;
    refuse(ErrorKind::kInvalidInput,
           "vertex index out of range: " + count_of(out_of_range, "face corner") + " refer to " +
               "vertices >= " + std::to_string(nv) + " (the vertex count); first: face f" +
               std::to_string(face) + " refers to v" +
               std::to_string(mesh.face_vertices[first_bad_corner]));
  }

  std::vector<char> referenced(nv, 0);
  for (const Index v : mesh.face_vertices) referenced[v] = 1;
  std::size_t non_finite = 0, first_non_finite = 0;
  for (std::size_t v = 0; v < nv; ++v)
    if (referenced[v] && !mesh.points[v].allFinite() && non_finite++ == 0) first_non_finite = v;
  if (non_finite > 0)
    refuse(ErrorKind::kInvalidInput,
           "non-finite coordinates: " + count_of(non_finite, "vertex") + " used by faces " +
               is_are(non_finite) + " NaN or Inf; first: v" + std::to_string(first_non_finite) +
               " at " + format_point(mesh.points[first_non_finite]));

  if (options.require_triangles) {
    std::size_t polygons = 0, first_polygon = 0;
    for (std::size_t f = 0; f < nf; ++f)
      if (mesh.face_degree(f) > 3 && polygons++ == 0) first_polygon = f;
    if (polygons > 0)
      refuse(ErrorKind::kInvalidInput,
             "non-triangle faces: " + count_of(polygons, "face") + " with more than 3 vertices " +
                 "(triangles are required); first: face f" + std::to_string(first_polygon) +
                 " with " + std::to_string(mesh.face_degree(first_polygon)) + " vertices");
  }
  return referenced;
}

// ---- 2), 3) vertex classes: referenced vertices, welded by bit-identical position ------------

struct VertexClasses {
  std::vector<Index> class_of;        // per input vertex: its class, kNone if unreferenced
  std::vector<Index> representative;  // per class: its lowest input vertex index (ascending)
};

std::uint64_t coordinate_bits(double x) {
  x += 0.0;  // -0.0 + 0.0 == +0.0: both zeros weld
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

// A bijective 64-bit mix (the splitmix64 finalizer).
std::uint64_t mix(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

VertexClasses classify_vertices(const IndexedMesh& mesh, const std::vector<char>& referenced,
                                bool weld) {
  const std::size_t nv = mesh.num_vertices();
  std::vector<Index> rep_of(nv, kNone);
  if (weld) {
    // Sorted by a 64-bit mix of the coordinates (small records, cheap compares); a run of equal
    // hashes is re-sorted by the exact coordinates, so collisions cost time, never correctness.
    struct Hashed {
      std::uint64_t hash;
      Index v;
    };
    auto bits = [&](Index v) {
      const Vec3& p = mesh.points[v];
      return std::array<std::uint64_t, 3>{coordinate_bits(p.x()), coordinate_bits(p.y()),
                                          coordinate_bits(p.z())};
    };
    std::vector<Hashed> keys;
    keys.reserve(nv);
    for (std::size_t v = 0; v < nv; ++v)
      if (referenced[v]) {
        const auto b = bits(static_cast<Index>(v));
        keys.push_back({mix(mix(mix(b[0]) ^ b[1]) ^ b[2]), static_cast<Index>(v)});
      }
    std::sort(keys.begin(), keys.end(), [](const Hashed& a, const Hashed& b) {
      return a.hash != b.hash ? a.hash < b.hash : a.v < b.v;
    });
    for (std::size_t begin = 0; begin < keys.size();) {
      std::size_t end = begin + 1;
      bool same = true;
      while (end < keys.size() && keys[end].hash == keys[begin].hash) {
        same = same && bits(keys[end].v) == bits(keys[begin].v);
        ++end;
      }
      if (!same)
        std::sort(keys.begin() + begin, keys.begin() + end, [&](const Hashed& a, const Hashed& b) {
          return std::make_pair(bits(a.v), a.v) < std::make_pair(bits(b.v), b.v);
        });
      Index rep = keys[begin].v;  // the lowest index of its position
      for (std::size_t i = begin; i < end; ++i) {
        if (i > begin && bits(keys[i].v) != bits(keys[i - 1].v)) rep = keys[i].v;
        rep_of[keys[i].v] = rep;
      }
      begin = end;
    }
  } else {
    for (std::size_t v = 0; v < nv; ++v)
      if (referenced[v]) rep_of[v] = static_cast<Index>(v);
  }
  VertexClasses classes;
  classes.class_of.assign(nv, kNone);
  for (std::size_t v = 0; v < nv; ++v) {
    if (rep_of[v] == kNone) continue;
    if (rep_of[v] == v) {
      classes.class_of[v] = static_cast<Index>(classes.representative.size());
      classes.representative.push_back(static_cast<Index>(v));
    } else {
      classes.class_of[v] = classes.class_of[rep_of[v]];  // rep_of[v] < v: already assigned
    }
  }
  return classes;
}

// ---- 4) faces over vertex classes, degenerate and duplicate faces dropped --------------------

struct FaceSoup {
  std::vector<Index> offsets{0};     // #F+1
  std::vector<Index> corners;        // per corner: vertex class
  std::vector<Index> source_vertex;  // per corner: input vertex
  std::vector<Index> source_face;    // per face: input face

  std::size_t num_faces() const { return offsets.size() - 1; }
  void append(const FaceSoup& from, std::size_t f) {
    for (Index c = from.offsets[f]; c < from.offsets[f + 1]; ++c) {
      corners.push_back(from.corners[c]);
      source_vertex.push_back(from.source_vertex[c]);
    }
    offsets.push_back(static_cast<Index>(corners.size()));
    source_face.push_back(from.source_face[f]);
  }
};

bool has_zero_area(const IndexedMesh& mesh, const Index* v, std::size_t n) {
  const Vec3& p0 = mesh.points[v[0]];
  Vec3 twice_area = Vec3::Zero();
  double longest_squared = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = mesh.points[v[i]];
    const Vec3& b = mesh.points[v[(i + 1) % n]];
    longest_squared = std::max(longest_squared, (b - a).squaredNorm());
    if (i > 0 && i + 1 < n) twice_area += (a - p0).cross(b - p0);
  }
  const double norm = twice_area.norm();
  return norm == 0.0 || norm <= kZeroAreaRelTolerance * longest_squared;
}

// Drops faces with a repeated vertex class or zero area.
FaceSoup drop_degenerate_faces(const IndexedMesh& mesh, const VertexClasses& classes,
                               std::size_t& dropped) {
  FaceSoup soup;
  soup.corners.reserve(mesh.face_vertices.size());
  soup.source_vertex.reserve(mesh.face_vertices.size());
  soup.offsets.reserve(mesh.face_offsets.size());
  soup.source_face.reserve(mesh.num_faces());
  std::vector<Index> scratch;
  dropped = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const Index* v = mesh.face_begin(f);
    const std::size_t n = mesh.face_degree(f);
    scratch.resize(n);
    for (std::size_t i = 0; i < n; ++i) scratch[i] = classes.class_of[v[i]];
    bool repeated;
    if (n == 3) {
      repeated = scratch[0] == scratch[1] || scratch[1] == scratch[2] || scratch[0] == scratch[2];
    } else {
      std::sort(scratch.begin(), scratch.end());
      repeated = std::adjacent_find(scratch.begin(), scratch.end()) != scratch.end();
    }
    if (repeated || has_zero_area(mesh, v, n)) {
      ++dropped;
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) {
      soup.corners.push_back(classes.class_of[v[i]]);
      soup.source_vertex.push_back(v[i]);
    }
    soup.offsets.push_back(static_cast<Index>(soup.corners.size()));
    soup.source_face.push_back(static_cast<Index>(f));
  }
  return soup;
}

// Stable counting sort of the items 0..keys.size()-1 by key (< num_buckets), as CSR.
struct Buckets {
  std::vector<Index> start;  // #buckets+1
  std::vector<Index> items;  // ascending within each bucket
};

Buckets bucket_by_key(const std::vector<Index>& keys, std::size_t num_buckets) {
  Buckets b;
  b.start.assign(num_buckets + 1, 0);
  for (const Index k : keys) ++b.start[k + 1];
  for (std::size_t i = 0; i < num_buckets; ++i) b.start[i + 1] += b.start[i];
  std::vector<Index> fill(b.start.begin(), b.start.end() - 1);
  b.items.resize(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) b.items[fill[keys[i]]++] = static_cast<Index>(i);
  return b;
}

// Drops every face whose vertex-class set equals that of an earlier face.
FaceSoup drop_duplicate_faces(const FaceSoup& soup, std::size_t num_classes, std::size_t& dropped) {
  const std::size_t nf = soup.num_faces();
  std::vector<Index> sorted = soup.corners;  // each face's classes, sorted
  std::vector<Index> min_class(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    std::sort(sorted.begin() + soup.offsets[f], sorted.begin() + soup.offsets[f + 1]);
    min_class[f] = sorted[soup.offsets[f]];
  }
  auto less = [&](Index a, Index b) {
    const auto a0 = sorted.begin() + soup.offsets[a], a1 = sorted.begin() + soup.offsets[a + 1];
    const auto b0 = sorted.begin() + soup.offsets[b], b1 = sorted.begin() + soup.offsets[b + 1];
    if (a1 - a0 != b1 - b0) return a1 - a0 < b1 - b0;
    const auto mismatch = std::mismatch(a0, a1, b0);
    if (mismatch.first != a1) return *mismatch.first < *mismatch.second;
    return a < b;
  };
  auto same = [&](Index a, Index b) {
    return soup.offsets[a + 1] - soup.offsets[a] == soup.offsets[b + 1] - soup.offsets[b] &&
           std::equal(sorted.begin() + soup.offsets[a], sorted.begin() + soup.offsets[a + 1],
                      sorted.begin() + soup.offsets[b]);
  };
  Buckets buckets = bucket_by_key(min_class, num_classes);
  std::vector<char> keep(nf, 1);
  dropped = 0;
  for (std::size_t k = 0; k < num_classes; ++k) {
    const auto first = buckets.items.begin() + buckets.start[k];
    const auto last = buckets.items.begin() + buckets.start[k + 1];
    if (last - first < 2) continue;
    std::sort(first, last, less);
    for (auto it = first + 1, group = first; it != last; ++it) {
      if (same(*group, *it)) {
        keep[*it] = 0;  // the group's first is its lowest face index
        ++dropped;
      } else {
        group = it;
      }
    }
  }
  if (dropped == 0) return soup;
  FaceSoup kept;
  for (std::size_t f = 0; f < nf; ++f)
    if (keep[f]) kept.append(soup, f);
  return kept;
}

// ---- 5) edges: half-edge mates, non-manifold edges refused -----------------------------------

struct Connectivity {
  std::vector<Index> face_of;  // per corner: its face
  std::vector<Index> next;     // per corner: the next corner of its face
  std::vector<Index> mate;     // per corner: the other half-edge of its edge, kNone on a boundary
};

Connectivity connect_edges(const IndexedMesh& mesh, const VertexClasses& classes,
                           const FaceSoup& soup) {
  const std::size_t nc = soup.corners.size();
  Connectivity con;
  con.face_of.resize(nc);
  con.next.resize(nc);
  for (std::size_t f = 0; f < soup.num_faces(); ++f) {
    const Index b = soup.offsets[f], e = soup.offsets[f + 1];
    for (Index c = b; c < e; ++c) {
      con.face_of[c] = static_cast<Index>(f);
      con.next[c] = c + 1 < e ? c + 1 : b;
    }
  }
  std::vector<Index> low(nc), high(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const Index a = soup.corners[c], b = soup.corners[con.next[c]];
    low[c] = std::min(a, b);
    high[c] = std::max(a, b);
  }
  Buckets buckets = bucket_by_key(low, classes.representative.size());
  con.mate.assign(nc, kNone);
  std::size_t non_manifold = 0, first_faces = 0;
  Index first_a = 0, first_b = 0;
  for (std::size_t k = 0; k + 1 < buckets.start.size(); ++k) {
    const auto first = buckets.items.begin() + buckets.start[k];
    const auto last = buckets.items.begin() + buckets.start[k + 1];
    std::sort(first, last, [&](Index x, Index y) {
      return high[x] != high[y] ? high[x] < high[y] : x < y;
    });
    for (auto run = first; run != last;) {
      auto end = run + 1;
      while (end != last && high[*end] == high[*run]) ++end;
      if (end - run == 2) {
        con.mate[run[0]] = run[1];
        con.mate[run[1]] = run[0];
      } else if (end - run > 2 && non_manifold++ == 0) {
        first_a = static_cast<Index>(k);
        first_b = high[*run];
        first_faces = static_cast<std::size_t>(end - run);
      }
      run = end;
    }
  }
  if (non_manifold > 0) {
    const Index va = classes.representative[first_a], vb = classes.representative[first_b];
    refuse(ErrorKind::kTopology,
           "non-manifold edges: " + count_of(non_manifold, "edge") + " " + is_are(non_manifold) +
               " shared by 3 or more faces; first: edge (v" + std::to_string(va) + ", v" +
               std::to_string(vb) + ") at " +
               format_point(0.5 * (mesh.points[va] + mesh.points[vb])) + ", shared by " +
               std::to_string(first_faces) + " faces");
  }
  return con;
}

// ---- 6) one output vertex per fan ----------------------------------------------------------

// Union-find whose root is the lowest element of its set.
Index find_root(std::vector<Index>& parent, Index x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

void unite(std::vector<Index>& parent, Index a, Index b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a < b) parent[b] = a;
  if (b < a) parent[a] = b;
}

struct Fans {
  std::vector<Index> vertex_of;  // per corner: output vertex
  std::vector<Index> class_of;   // per output vertex: its vertex class
};

// Output vertices: the fan holding a class's lowest corner keeps the class's place (classes
// in input order, unreferenced ones skipped); further fans are appended in the order of their
// first faces, and within one face in class order (not corner order: orientation may reverse a
// face's corners, and repairing the output must give the same numbering; found by fuzz_repair,
// see tests/reliability_test.cpp RepairFixedPoint).
Fans split_fans(const FaceSoup& soup, const Connectivity& con, std::size_t num_classes) {
  const std::size_t nc = soup.corners.size();
  std::vector<Index> parent(nc);
  for (std::size_t c = 0; c < nc; ++c) parent[c] = static_cast<Index>(c);
  for (std::size_t h = 0; h < nc; ++h) {
    const Index m = con.mate[h];
    if (m == kNone || m < h) continue;
    const Index hn = con.next[h], mn = con.next[m];
    if (soup.corners[m] == soup.corners[h]) {  // same direction
      unite(parent, static_cast<Index>(h), m);
      unite(parent, hn, mn);
    } else {
      unite(parent, static_cast<Index>(h), mn);
      unite(parent, hn, m);
    }
  }
  std::vector<Index> primary(num_classes, kNone);
  for (const Index k : soup.corners) primary[k] = 0;
  Index num_primary = 0;
  for (Index& p : primary)
    if (p == 0) p = num_primary++;
  Fans fans;
  fans.vertex_of.resize(nc);
  fans.class_of.resize(num_primary);
  std::vector<char> seen(num_classes, 0);
  struct Extra {
    Index face, cls, root;
  };
  std::vector<Extra> extra;  // fans after a class's first: (first face, class, root corner)
  Index face = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    while (soup.offsets[face + 1] <= c) ++face;
    const Index root = find_root(parent, static_cast<Index>(c));
    if (root != c) continue;
    const Index k = soup.corners[c];
    if (!seen[k]) {
      seen[k] = 1;
      fans.vertex_of[c] = primary[k];
      fans.class_of[primary[k]] = k;
    } else {
      extra.push_back({face, k, static_cast<Index>(c)});
    }
  }
  std::sort(extra.begin(), extra.end(), [](const Extra& a, const Extra& b) {
    return a.face != b.face ? a.face < b.face : a.cls < b.cls;
  });
  for (const Extra& x : extra) {
    fans.vertex_of[x.root] = static_cast<Index>(fans.class_of.size());
    fans.class_of.push_back(x.cls);
  }
  for (std::size_t c = 0; c < nc; ++c) {
    const Index root = find_root(parent, static_cast<Index>(c));
    if (root != c) fans.vertex_of[c] = fans.vertex_of[root];
  }
  return fans;
}

// ---- 7) orientation ------------------------------------------------------------------------

// Per face: whether to reverse it. BFS from each component's lowest face; closed components
// oriented outward. Refuses non-orientable components.
std::vector<char> orient(const IndexedMesh& mesh, const VertexClasses& classes,
                         const FaceSoup& soup, const Connectivity& con) {
  const std::size_t nf = soup.num_faces();
  std::vector<char> flip(nf, 0);
  std::vector<Index> component(nf, kNone);
  std::vector<Index> order;  // faces in BFS order, component by component
  order.reserve(nf);
  std::size_t num_components = 0, bad_components = 0, first_bad_face = 0;
  Index conflict_a = 0, conflict_b = 0;
  for (std::size_t seed = 0; seed < nf; ++seed) {
    if (component[seed] != kNone) continue;
    const Index id = static_cast<Index>(num_components++);
    const std::size_t begin = order.size();
    component[seed] = id;
    order.push_back(static_cast<Index>(seed));
    bool closed = true, orientable = true;
    for (std::size_t i = begin; i < order.size(); ++i) {
      const Index f = order[i];
      for (Index h = soup.offsets[f]; h < soup.offsets[f + 1]; ++h) {
        const Index m = con.mate[h];
        if (m == kNone) {
          closed = false;
          continue;
        }
        const Index g = con.face_of[m];
        const char want = static_cast<char>(flip[f] ^ (soup.corners[m] == soup.corners[h]));
        if (component[g] == kNone) {
          component[g] = id;
          flip[g] = want;
          order.push_back(g);
        } else if (flip[g] != want && orientable) {
          orientable = false;
          if (bad_components++ == 0) {
            first_bad_face = soup.source_face[seed];
            conflict_a = soup.corners[h];
            conflict_b = soup.corners[con.next[h]];
          }
        }
      }
    }
    if (!orientable || !closed) continue;
    // Signed volume (times 6) of the closed component, relative to one of its points.
    const Vec3& origin = mesh.points[soup.source_vertex[soup.offsets[seed]]];
    double volume = 0.0;
    for (std::size_t i = begin; i < order.size(); ++i) {
      const Index f = order[i];
      const Index b = soup.offsets[f], e = soup.offsets[f + 1];
      const Vec3 p0 = mesh.points[soup.source_vertex[b]] - origin;
      double face_volume = 0.0;
      for (Index c = b + 1; c + 1 < e; ++c)
        face_volume += p0.dot((mesh.points[soup.source_vertex[c]] - origin)
                                  .cross(mesh.points[soup.source_vertex[c + 1]] - origin));
      volume += flip[f] ? -face_volume : face_volume;
    }
    if (volume < 0.0)
      for (std::size_t i = begin; i < order.size(); ++i) flip[order[i]] ^= 1;
  }
  if (bad_components > 0) {
    const Index va = classes.representative[conflict_a], vb = classes.representative[conflict_b];
    refuse(ErrorKind::kTopology,
           "non-orientable component: " + count_of(bad_components, "component") + " of " +
               std::to_string(num_components) + " cannot be oriented consistently (Moebius-like); "
               "first: the component of face f" + std::to_string(first_bad_face) +
               ", conflict at edge (v" + std::to_string(va) + ", v" + std::to_string(vb) +
               ") at " + format_point(0.5 * (mesh.points[va] + mesh.points[vb])));
  }
  return flip;
}

// ---- net accounting ------------------------------------------------------------------------

// Counts what changed between input vertices and output vertices, so that a mesh whose fans
// are already separate vertices at one position (a repaired mesh) reports nothing.
struct VertexChanges {
  std::size_t unreferenced = 0;  // input vertices no kept face refers to
  std::size_t welded = 0;        // sum over output vertices of (distinct input vertices - 1)
  std::size_t split = 0;         // input vertices whose corners went to 2+ output vertices
};

VertexChanges count_vertex_changes(std::size_t num_input_vertices, const FaceSoup& soup,
                                   const Fans& fans) {
  std::vector<Index> first_out(num_input_vertices, kNone);
  std::vector<char> split(num_input_vertices, 0);
  std::vector<std::pair<Index, Index>> extra_pairs;  // (input, output) beyond the first
  VertexChanges changes;
  std::size_t used = 0;
  for (std::size_t c = 0; c < soup.corners.size(); ++c) {
    const Index s = soup.source_vertex[c], o = fans.vertex_of[c];
    if (first_out[s] == kNone) {
      first_out[s] = o;
      ++used;
    } else if (first_out[s] != o) {
      if (!split[s]) {
        split[s] = 1;
        ++changes.split;
      }
      extra_pairs.emplace_back(s, o);
    }
  }
  std::sort(extra_pairs.begin(), extra_pairs.end());
  const std::size_t distinct_pairs =
      used + static_cast<std::size_t>(std::unique(extra_pairs.begin(), extra_pairs.end()) -
                                      extra_pairs.begin());
  changes.unreferenced = num_input_vertices - used;
  changes.welded = distinct_pairs - fans.class_of.size();
  return changes;
}

}  // namespace

RepairResult repair_mesh(const IndexedMesh& input, const RepairOptions& options) {
  const std::vector<char> referenced = check_input(input, options);
  const VertexClasses classes = classify_vertices(input, referenced, options.weld_duplicates);

  std::size_t degenerate = 0, duplicate = 0;
  FaceSoup soup = drop_degenerate_faces(input, classes, degenerate);
  soup = drop_duplicate_faces(soup, classes.representative.size(), duplicate);
  if (soup.num_faces() == 0)
    refuse(ErrorKind::kInvalidInput,
           "empty mesh after repair: all " + count_of(input.num_faces(), "face") + " " +
               is_are(input.num_faces()) + " degenerate (" + std::to_string(degenerate) +
               ") or duplicate (" + std::to_string(duplicate) + ")");

  const Connectivity con = connect_edges(input, classes, soup);
  const Fans fans = split_fans(soup, con, classes.representative.size());
  const std::vector<char> flip = orient(input, classes, soup, con);
  const VertexChanges changes = count_vertex_changes(input.num_vertices(), soup, fans);

  RepairResult result;
  IndexedMesh& out = result.mesh;
  out.points.reserve(fans.class_of.size());
  for (const Index k : fans.class_of) out.points.push_back(input.points[classes.representative[k]]);
  out.face_vertices.resize(soup.corners.size());
  out.face_offsets = soup.offsets;
  std::size_t flipped = 0;
  for (std::size_t f = 0; f < soup.num_faces(); ++f) {
    const Index b = soup.offsets[f], e = soup.offsets[f + 1];
    out.face_vertices[b] = fans.vertex_of[b];
    for (Index c = b + 1; c < e; ++c)  // reversed: v0, v[n-1], ..., v1
      out.face_vertices[c] = fans.vertex_of[flip[f] ? e - (c - b) : c];
    flipped += flip[f] ? 1 : 0;
  }

  const std::pair<const char*, std::size_t> counts[] = {
      {"unreferenced_vertices", changes.unreferenced},
      {"welded_vertices", changes.welded},
      {"degenerate_faces", degenerate},
      {"duplicate_faces", duplicate},
      {"split_nonmanifold_vertices", changes.split},
      {"flipped_faces", flipped},
  };
  for (const auto& [kind, count] : counts)
    if (count > 0) result.repairs.push_back({kind, count});
  return result;
}

}  // namespace dcquad
