#include "core/hex/recombine.h"
#include "core/hex/recombine_exact.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <set>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/error.h"

namespace dcquad {
namespace {

constexpr double kMaxCornerCosine = 0.6;   // hex corner edges: pairwise |cos| below this
constexpr double kPositionTolerance = 0.5;  // corner search radius, in units of the mean corner edge

double tet_volume_of(const std::vector<Vec3>& p, const Tetrahedron& q) {
  return (p[q[1]] - p[q[0]]).cross(p[q[2]] - p[q[0]]).dot(p[q[3]] - p[q[0]]) / 6;
}

TriangleKey tri_key(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  TriangleKey k{a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

FaceKey face_key(const std::uint32_t* v, int n) {
  FaceKey k{v[0], v[1], v[2], n == 4 ? v[3] : kNoVertex};
  std::sort(k.begin(), k.end());
  return k;
}

// Faces of each element type, outward, as corner indices (-1 ends a triangle).
constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
constexpr int kPrismFaces[5][4] = {{0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
constexpr int kPyramidFaces[5][4] = {{0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}};

struct FaceTable {
  const int (*faces)[4];
  int count;
  std::size_t min_tets, max_tets;
};

FaceTable face_table(ElementType type) {
  switch (type) {
    case ElementType::kHexahedron: return {kHexFaces, 6, 5, 7};
    case ElementType::kPrism: return {kPrismFaces, 5, 3, 3};
    case ElementType::kPyramid: return {kPyramidFaces, 5, 2, 2};
    case ElementType::kTetrahedron: break;
  }
  return {nullptr, 0, 1, 1};
}

// Adjacency of the tetrahedral mesh, built once.
struct Topology {
  std::vector<std::uint32_t> vt_offset, vt;  // vertex -> incident tetrahedra
  std::vector<std::uint32_t> vv_offset, vv;  // vertex -> sorted edge neighbours
  std::vector<std::pair<TriangleKey, std::uint32_t>> face_tets;  // sorted by key

  Topology(std::size_t nv, const std::vector<Tetrahedron>& tets) {
    vt_offset.assign(nv + 1, 0);
    for (const Tetrahedron& t : tets)
      for (std::uint32_t v : t) ++vt_offset[v + 1];
    for (std::size_t i = 0; i < nv; ++i) vt_offset[i + 1] += vt_offset[i];
    vt.resize(vt_offset.back());
    std::vector<std::uint32_t> fill(vt_offset.begin(), vt_offset.end() - 1);
    for (std::uint32_t t = 0; t < tets.size(); ++t)
      for (std::uint32_t v : tets[t]) vt[fill[v]++] = t;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    edges.reserve(tets.size() * 12);
    for (const Tetrahedron& t : tets)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (i != j) edges.emplace_back(t[static_cast<std::size_t>(i)], t[static_cast<std::size_t>(j)]);
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    vv_offset.assign(nv + 1, 0);
    for (const auto& e : edges) ++vv_offset[e.first + 1];
    for (std::size_t i = 0; i < nv; ++i) vv_offset[i + 1] += vv_offset[i];
    vv.reserve(edges.size());
    for (const auto& e : edges) vv.push_back(e.second);
    face_tets.reserve(tets.size() * 4);
    for (std::uint32_t t = 0; t < tets.size(); ++t) {
      const Tetrahedron& q = tets[t];
      face_tets.emplace_back(tri_key(q[0], q[1], q[2]), t);
      face_tets.emplace_back(tri_key(q[0], q[1], q[3]), t);
      face_tets.emplace_back(tri_key(q[0], q[2], q[3]), t);
      face_tets.emplace_back(tri_key(q[1], q[2], q[3]), t);
    }
    std::sort(face_tets.begin(), face_tets.end());
  }
  const std::uint32_t* nbr_begin(std::uint32_t v) const { return vv.data() + vv_offset[v]; }
  const std::uint32_t* nbr_end(std::uint32_t v) const { return vv.data() + vv_offset[v + 1]; }
  bool adjacent(std::uint32_t u, std::uint32_t v) const { return std::binary_search(nbr_begin(u), nbr_end(u), v); }
  // The tetrahedra having triangle k as a face (1 or 2).
  std::pair<const std::pair<TriangleKey, std::uint32_t>*, const std::pair<TriangleKey, std::uint32_t>*> tets_of(
      const TriangleKey& k) const {
    const auto lo = std::lower_bound(face_tets.begin(), face_tets.end(), std::make_pair(k, std::uint32_t{0}));
    auto hi = lo;
    while (hi != face_tets.end() && hi->first == k) ++hi;
    return {face_tets.data() + (lo - face_tets.begin()), face_tets.data() + (hi - face_tets.begin())};
  }
};

// Builds the candidate of `type` on corners `v` if the tetrahedra spanned by its vertices tile it
// (see recombine.h) and its quality is at least min_quality.
std::optional<ElementCandidate> make_candidate(ElementType type, const std::array<std::uint32_t, 8>& v,
                                               const Topology& topo, const std::vector<Vec3>& points,
                                               const std::vector<Tetrahedron>& tets, double min_quality) {
  const int n = corner_count(type);
  const auto begin = v.begin(), end = v.begin() + n;
  std::array<std::uint32_t, 8> sorted = v;
  std::sort(sorted.begin(), sorted.begin() + n);
  if (std::adjacent_find(sorted.begin(), sorted.begin() + n) != sorted.begin() + n) return std::nullopt;
  Vec3 p[8];
  for (int i = 0; i < n; ++i) p[i] = points[v[static_cast<std::size_t>(i)]];
  const double quality = scaled_jacobian(type, p);
  if (!(quality >= min_quality)) return std::nullopt;
  const FaceTable table = face_table(type);
  // Tetrahedra with all 4 vertices among the corners.
  std::vector<std::uint32_t> inside;
  for (int i = 0; i < n; ++i) {
    const std::uint32_t c = v[static_cast<std::size_t>(i)];
    for (std::uint32_t k = topo.vt_offset[c]; k < topo.vt_offset[c + 1]; ++k) {
      const std::uint32_t t = topo.vt[k];
      bool all = true;
      for (std::uint32_t w : tets[t]) all = all && std::find(begin, end, w) != end;
      if (all) inside.push_back(t);
    }
  }
  std::sort(inside.begin(), inside.end());
  inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
  if (inside.size() < table.min_tets || inside.size() > table.max_tets) return std::nullopt;
  // Their boundary: faces used once.
  std::vector<TriangleKey> faces;
  for (std::uint32_t t : inside) {
    const Tetrahedron& q = tets[t];
    faces.push_back(tri_key(q[0], q[1], q[2]));
    faces.push_back(tri_key(q[0], q[1], q[3]));
    faces.push_back(tri_key(q[0], q[2], q[3]));
    faces.push_back(tri_key(q[1], q[2], q[3]));
  }
  std::sort(faces.begin(), faces.end());
  std::vector<TriangleKey> boundary;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j < faces.size() && faces[j] == faces[i]) ++j;
    if (j - i == 1) boundary.push_back(faces[i]);
    i = j;
  }
  const auto on_boundary = [&](const TriangleKey& k) { return std::binary_search(boundary.begin(), boundary.end(), k); };
  ElementCandidate out;
  std::size_t expected = 0;
  for (int f = 0; f < table.count; ++f) {
    const int* fc = table.faces[f];
    const int m = fc[3] < 0 ? 3 : 4;
    std::uint32_t q[4];
    for (int i = 0; i < m; ++i) q[i] = v[static_cast<std::size_t>(fc[i])];
    const FaceKey key = face_key(q, m);
    if (m == 3) {
      const TriangleKey t = tri_key(q[0], q[1], q[2]);
      if (!on_boundary(t)) return std::nullopt;
      out.boundary.emplace_back(t, key);
      expected += 1;
      continue;
    }
    const TriangleKey a0 = tri_key(q[0], q[1], q[2]), a1 = tri_key(q[0], q[2], q[3]);
    const TriangleKey b0 = tri_key(q[1], q[2], q[3]), b1 = tri_key(q[1], q[3], q[0]);
    if (on_boundary(a0) && on_boundary(a1)) {
      out.boundary.emplace_back(a0, key);
      out.boundary.emplace_back(a1, key);
    } else if (on_boundary(b0) && on_boundary(b1)) {
      out.boundary.emplace_back(b0, key);
      out.boundary.emplace_back(b1, key);
    } else {
      return std::nullopt;
    }
    expected += 2;
  }
  if (boundary.size() != expected) return std::nullopt;
  out.element.type = type;
  out.element.v = v;
  out.tets = std::move(inside);
  out.quality = quality;
  return out;
}

// Sorts by quality (descending), then tetrahedra, then corners, and keeps one candidate per
// tetrahedron set.
void rank(std::vector<ElementCandidate>& c) {
  std::sort(c.begin(), c.end(), [](const ElementCandidate& x, const ElementCandidate& y) {
    if (x.tets != y.tets) return x.tets < y.tets;
    return x.element.v < y.element.v;
  });
  c.erase(std::unique(c.begin(), c.end(),
                      [](const ElementCandidate& x, const ElementCandidate& y) { return x.tets == y.tets; }),
          c.end());
  std::stable_sort(c.begin(), c.end(),
                   [](const ElementCandidate& x, const ElementCandidate& y) { return x.quality > y.quality; });
}

// Runs body(i, out) for i in [0, n) in the arena, in blocks, and concatenates the outputs in
// block order (deterministic for any thread count).
template <class Body>
std::vector<ElementCandidate> collect(std::size_t n, unsigned threads, const Body& body) {
  constexpr std::size_t kBlock = 256;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::vector<ElementCandidate>> parts(blocks);
  tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : static_cast<int>(threads));
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
      for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) body(i, parts[b]);
    });
  });
  std::vector<ElementCandidate> all;
  for (auto& p : parts)
    for (auto& c : p) all.push_back(std::move(c));
  return all;
}

std::vector<ElementCandidate> hexahedra_from(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
                                             const Topology& topo, double min_quality, unsigned threads) {
  auto body = [&](std::size_t ia, std::vector<ElementCandidate>& out) {
    const auto a = static_cast<std::uint32_t>(ia);
    const Vec3& pa = points[a];
    const std::uint32_t* nb = topo.nbr_begin(a);
    const std::size_t deg = static_cast<std::size_t>(topo.nbr_end(a) - nb);
    std::vector<Vec3> dir(deg);
    std::vector<double> len(deg);
    for (std::size_t i = 0; i < deg; ++i) {
      len[i] = (points[nb[i]] - pa).norm();
      dir[i] = (points[nb[i]] - pa) / len[i];
    }
    // Only the lowest corner of a hexahedron searches for it.
    for (std::size_t i = 0; i < deg; ++i) {
      if (nb[i] < a) continue;
      for (std::size_t j = i + 1; j < deg; ++j) {
        if (nb[j] < a || std::abs(dir[i].dot(dir[j])) >= kMaxCornerCosine) continue;
        for (std::size_t k = j + 1; k < deg; ++k) {
          if (nb[k] < a || std::abs(dir[i].dot(dir[k])) >= kMaxCornerCosine ||
              std::abs(dir[j].dot(dir[k])) >= kMaxCornerCosine)
            continue;
          std::uint32_t b = nb[i], d = nb[j], e = nb[k];
          if (dir[i].cross(dir[j]).dot(dir[k]) < 0) std::swap(d, e);
          const double tol = kPositionTolerance * (len[i] + len[j] + len[k]) / 3;
          const Vec3 &pb = points[b], &pd = points[d], &pe = points[e];
          auto near = [&](std::uint32_t from, const Vec3& target, std::uint32_t also_adjacent) {
            std::vector<std::uint32_t> r;
            for (const std::uint32_t* q = topo.nbr_begin(from); q != topo.nbr_end(from); ++q)
              if (*q > a && (points[*q] - target).norm() < tol && topo.adjacent(*q, also_adjacent)) r.push_back(*q);
            return r;
          };
          const auto cs = near(b, pb + pd - pa, d);
          if (cs.empty()) continue;
          const auto fs = near(b, pb + pe - pa, e);
          if (fs.empty()) continue;
          const auto hs = near(d, pd + pe - pa, e);
          if (hs.empty()) continue;
          const Vec3 pg = pb + pd + pe - 2 * pa;
          for (std::uint32_t c : cs)
            for (std::uint32_t f : fs)
              for (std::uint32_t h : hs)
                for (std::uint32_t g : near(c, pg, f)) {
                  if (!topo.adjacent(g, h)) continue;
                  auto cand = make_candidate(ElementType::kHexahedron, {a, b, c, d, e, f, g, h}, topo, points, tets,
                                             min_quality);
                  if (cand) out.push_back(std::move(*cand));
                }
        }
      }
    }
  };
  auto all = collect(points.size(), threads, body);
  rank(all);
  return all;
}

std::vector<ElementCandidate> prisms_from(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
                                          const Topology& topo, const std::vector<char>& used, double min_quality,
                                          unsigned threads) {
  auto body = [&](std::size_t it2, std::vector<ElementCandidate>& out) {
    const auto t2 = static_cast<std::uint32_t>(it2);
    if (used[t2]) return;
    const Tetrahedron& q = tets[t2];
    std::vector<std::uint32_t> nbrs;
    for (const TriangleKey& k : {tri_key(q[0], q[1], q[2]), tri_key(q[0], q[1], q[3]), tri_key(q[0], q[2], q[3]),
                                 tri_key(q[1], q[2], q[3])}) {
      const auto r = topo.tets_of(k);
      for (auto p = r.first; p != r.second; ++p)
        if (p->second != t2 && !used[p->second]) nbrs.push_back(p->second);
    }
    for (std::size_t i = 0; i < nbrs.size(); ++i)
      for (std::size_t j = i + 1; j < nbrs.size(); ++j) {
        const std::uint32_t chain[3] = {nbrs[i], t2, nbrs[j]};
        std::vector<TriangleKey> faces;
        std::vector<std::uint32_t> verts;
        for (std::uint32_t t : chain) {
          const Tetrahedron& s = tets[t];
          verts.insert(verts.end(), s.begin(), s.end());
          faces.push_back(tri_key(s[0], s[1], s[2]));
          faces.push_back(tri_key(s[0], s[1], s[3]));
          faces.push_back(tri_key(s[0], s[2], s[3]));
          faces.push_back(tri_key(s[1], s[2], s[3]));
        }
        std::sort(verts.begin(), verts.end());
        verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
        if (verts.size() != 6) continue;
        std::sort(faces.begin(), faces.end());
        std::vector<TriangleKey> boundary;
        for (std::size_t a = 0; a < faces.size();) {
          std::size_t b = a;
          while (b < faces.size() && faces[b] == faces[a]) ++b;
          if (b - a == 1) boundary.push_back(faces[a]);
          a = b;
        }
        // The caps of a prism of 3 tetrahedra are faces of the two end tetrahedra.
        const auto faces_of = [&](std::uint32_t t) {
          const Tetrahedron& s = tets[t];
          std::vector<TriangleKey> r;
          for (const TriangleKey& k : {tri_key(s[0], s[1], s[2]), tri_key(s[0], s[1], s[3]), tri_key(s[0], s[2], s[3]),
                                       tri_key(s[1], s[2], s[3])})
            if (std::binary_search(boundary.begin(), boundary.end(), k)) r.push_back(k);
          return r;
        };
        const std::vector<TriangleKey> caps1 = faces_of(chain[0]), caps3 = faces_of(chain[2]);
        bool done = false;
        for (std::size_t a = 0; a < caps1.size() && !done; ++a)
          for (std::size_t b = 0; b < caps3.size() && !done; ++b) {
            const TriangleKey &P = caps1[a], &Q = caps3[b];
            bool disjoint = true;
            for (std::uint32_t x : P) disjoint = disjoint && std::find(Q.begin(), Q.end(), x) == Q.end();
            if (!disjoint) continue;
            const auto in_boundary = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
              return std::find(boundary.begin(), boundary.end(), tri_key(x, y, z)) != boundary.end();
            };
            // Lateral quad (x, y, z, w): both triangles of one of its diagonals on the boundary.
            const auto lateral = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z, std::uint32_t w) {
              return (in_boundary(x, y, z) && in_boundary(x, z, w)) || (in_boundary(y, z, w) && in_boundary(y, w, x));
            };
            std::array<std::uint32_t, 3> s{Q[0], Q[1], Q[2]};
            do {
              if (!lateral(P[0], P[1], s[1], s[0]) || !lateral(P[1], P[2], s[2], s[1]) ||
                  !lateral(P[2], P[0], s[0], s[2]))
                continue;
              std::array<std::uint32_t, 8> v{P[0], P[1], P[2], s[0], s[1], s[2], 0, 0};
              const Vec3 &p0 = points[v[0]], &p1 = points[v[1]], &p2 = points[v[2]], &p3 = points[v[3]];
              if ((p1 - p0).cross(p2 - p0).dot(p3 - p0) < 0) {
                std::swap(v[1], v[2]);
                std::swap(v[4], v[5]);
              }
              auto cand = make_candidate(ElementType::kPrism, v, topo, points, tets, min_quality);
              if (cand) {
                out.push_back(std::move(*cand));
                done = true;
              }
            } while (!done && std::next_permutation(s.begin(), s.end()));
          }
      }
  };
  auto all = collect(tets.size(), threads, body);
  rank(all);
  return all;
}

std::vector<ElementCandidate> pyramids_from(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
                                            const Topology& topo, const std::vector<char>& used,
                                            const std::vector<const ElementCandidate*>& selected, double min_quality) {
  std::vector<ElementCandidate> all;
  for (const ElementCandidate* e : selected) {
    const FaceTable table = face_table(e->element.type);
    for (int f = 0; f < table.count; ++f) {
      const int* fc = table.faces[f];
      if (fc[3] < 0) continue;
      std::array<std::uint32_t, 8> v{};
      for (int i = 0; i < 4; ++i) v[static_cast<std::size_t>(i)] = e->element.v[static_cast<std::size_t>(fc[i])];
      const FaceKey key = face_key(v.data(), 4);
      std::optional<std::uint32_t> apex;
      bool ok = true;
      int found = 0;
      for (const auto& [tri, face] : e->boundary) {
        if (face != key) continue;
        ++found;
        const auto r = topo.tets_of(tri);
        std::optional<std::uint32_t> other;
        for (auto p = r.first; p != r.second; ++p)
          if (!std::binary_search(e->tets.begin(), e->tets.end(), p->second)) other = p->second;
        if (!other || used[*other]) {
          ok = false;
          break;
        }
        std::uint32_t w = kNoVertex;
        for (std::uint32_t x : tets[*other])
          if (std::find(tri.begin(), tri.end(), x) == tri.end()) w = x;
        if (apex && *apex != w) ok = false;
        apex = w;
      }
      if (!ok || found != 2 || !apex) continue;
      v[4] = *apex;
      const Vec3 &p0 = points[v[0]], &p1 = points[v[1]], &p3 = points[v[3]], &p4 = points[v[4]];
      if ((p1 - p0).cross(p3 - p0).dot(p4 - p0) < 0) std::swap(v[1], v[3]);
      auto cand = make_candidate(ElementType::kPyramid, v, topo, points, tets, min_quality);
      if (cand) all.push_back(std::move(*cand));
    }
  }
  rank(all);
  return all;
}

}  // namespace

std::vector<std::size_t> select_compatible(const std::vector<ElementCandidate>& ranked, std::vector<char>& tet_used,
                                           FaceRegistry& faces) {
  std::vector<std::size_t> selected;
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    const ElementCandidate& c = ranked[i];
    bool ok = true;
    for (std::uint32_t t : c.tets) ok = ok && t < tet_used.size() && !tet_used[t];
    for (std::size_t k = 0; ok && k < c.boundary.size(); ++k) {
      const auto it = faces.by_triangle.find(c.boundary[k].first);
      if (it != faces.by_triangle.end() && it->second.face != c.boundary[k].second) ok = false;
    }
    if (!ok) continue;
    for (std::uint32_t t : c.tets) tet_used[t] = 1;
    for (const auto& [tri, face] : c.boundary) {
      auto& entry = faces.by_triangle[tri];
      entry.face = face;
      ++entry.uses;
    }
    selected.push_back(i);
  }
  return selected;
}

std::vector<ElementCandidate> enumerate_hexahedra(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
                                                  double min_quality, unsigned threads) {
  for (const Tetrahedron& t : tets)
    for (std::uint32_t v : t)
      if (v >= points.size()) throw Error(ErrorKind::kInvalidInput, "recombine: tetrahedron index out of range");
  const Topology topo(points.size(), tets);
  return hexahedra_from(points, tets, topo, min_quality, threads);
}

RecombineResult recombine_tetrahedra(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
                                     const RecombineOptions& options) {
  for (const Tetrahedron& t : tets)
    for (std::uint32_t v : t)
      if (v >= points.size()) throw Error(ErrorKind::kInvalidInput, "recombine: tetrahedron index out of range");
  const Topology topo(points.size(), tets);
  RecombineResult out;
  std::vector<char> used(tets.size(), 0);
  FaceRegistry registry;
  std::vector<ElementCandidate> taken;

  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
  auto t0 = Clock::now();
  auto hexes = hexahedra_from(points, tets, topo, options.min_hex_quality, options.threads);
  out.hex_candidates = hexes.size();
  if (options.hex_selection == HexSelection::kExact) {
    // The exact maximum of the hexahedra's volume; the greedy selection is Cbc's first incumbent.
    std::vector<double> weight(hexes.size(), 0.0);
    for (std::size_t i = 0; i < hexes.size(); ++i)
      for (std::uint32_t t : hexes[i].tets) weight[i] += tet_volume_of(points, tets[t]);
    std::vector<char> greedy_used(tets.size(), 0);
    FaceRegistry greedy_faces;
    const std::vector<std::size_t> greedy = select_compatible(hexes, greedy_used, greedy_faces);
    const ExactSelection exact = select_compatible_exact(hexes, weight, options.exact_time_limit_s, greedy);
    out.hex_selection_optimal = exact.proven_optimal;
    out.hex_volume_bound = exact.bound;
    std::vector<ElementCandidate> chosen;
    for (std::size_t i : exact.selected) chosen.push_back(std::move(hexes[i]));
    hexes = std::move(chosen);
  }
  for (std::size_t i : select_compatible(hexes, used, registry)) taken.push_back(std::move(hexes[i]));
  out.hex_ms = ms(t0);
  t0 = Clock::now();
  if (options.prisms) {
    auto prisms = prisms_from(points, tets, topo, used, options.min_prism_quality, options.threads);
    out.prism_candidates = prisms.size();
    for (std::size_t i : select_compatible(prisms, used, registry)) taken.push_back(std::move(prisms[i]));
  }
  out.prism_ms = ms(t0);
  t0 = Clock::now();
  if (options.pyramids) {
    std::vector<const ElementCandidate*> with_quads;
    for (const ElementCandidate& c : taken) with_quads.push_back(&c);
    auto pyramids = pyramids_from(points, tets, topo, used, with_quads, options.min_pyramid_quality);
    out.pyramid_candidates = pyramids.size();
    for (std::size_t i : select_compatible(pyramids, used, registry)) taken.push_back(std::move(pyramids[i]));
  }

  out.pyramid_ms = ms(t0);
  auto tet_volume = [&](std::uint32_t t) { return tet_volume_of(points, tets[t]); };
  out.mesh.points = points;
  std::set<FaceKey> open_quads;
  for (const ElementCandidate& c : taken) {
    out.mesh.elements.push_back(c.element);
    double vol = 0;
    for (std::uint32_t t : c.tets) vol += tet_volume(t);
    out.element_volume.push_back(vol);
    if (c.element.type == ElementType::kPyramid) continue;
    for (const auto& [tri, face] : c.boundary) {
      if (face[3] == kNoVertex) continue;
      const auto r = topo.tets_of(tri);
      if (r.second - r.first == 2 && registry.by_triangle[tri].uses < 2) open_quads.insert(face);
    }
  }
  out.nonconforming_quad_faces = open_quads.size();
  for (std::uint32_t t = 0; t < tets.size(); ++t) {
    if (used[t]) continue;
    VolumeElement e;
    e.type = ElementType::kTetrahedron;
    std::copy(tets[t].begin(), tets[t].end(), e.v.begin());
    out.mesh.elements.push_back(e);
    out.element_volume.push_back(tet_volume(t));
  }
  return out;
}

}  // namespace dcquad
