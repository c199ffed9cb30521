#include "core/quad/wave_pattern.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/geometry/triangle_bvh.h"
#include "core/param/harmonic_map.h"
#include "core/quad/wave_boundary.h"
#include "core/quad/wave_quad.h"
#include "core/quad/wave_untangle.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxCandidates = 10;  // star corners are chosen among this many strongest candidates

[[noreturn]] void invalid(const std::string& why) { throw Error(ErrorKind::kInvalidInput, "wave: " + why); }

std::size_t wrap(long k, std::size_t n) {
  const long m = static_cast<long>(n);
  return static_cast<std::size_t>(((k % m) + m) % m);
}

// ---- the boundary: turns and corners ---------------------------------------------------------

// Per output vertex k: the turn of the output boundary polygon there, about the surface normal
// (positive = convex, the mesh on the left), between the chords from vertex k - window to k and
// from k to k + window (window 1: the polygon's own turn; wider: the turn of the smoothed loop, so
// that a zig-zag of the triangle-edge boundary makes no corner).
std::vector<double> boundary_turns(const SubmeshTask& task, const std::vector<std::uint32_t>& loop,
                                   const WaveOutputBoundary& out, const std::vector<double>& vertex_arc, int window) {
  const IndexedMesh& m = task.surface;
  std::vector<Vec3> normal(m.num_vertices(), Vec3::Zero());
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto* v = m.face_begin(f);
    const Vec3 a = (m.points[v[1]] - m.points[v[0]]).cross(m.points[v[2]] - m.points[v[0]]);
    for (int k = 0; k < 3; ++k) normal[v[k]] += a;
  }
  // The normal at an output vertex: that of the loop vertex nearest along the arc.
  std::vector<std::pair<double, std::uint32_t>> by_arc;
  for (const std::uint32_t v : loop) by_arc.emplace_back(vertex_arc[v], v);
  std::sort(by_arc.begin(), by_arc.end());
  const std::size_t n = out.points.size();
  std::vector<double> turn(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double s = std::fmod(out.arc[k], out.length);
    auto it = std::lower_bound(by_arc.begin(), by_arc.end(), std::make_pair(s, std::uint32_t{0}));
    std::uint32_t v = it == by_arc.end() ? by_arc.front().second : it->second;
    if (it != by_arc.begin() && (it == by_arc.end() || s - std::prev(it)->first < it->first - s)) v = std::prev(it)->second;
    const Vec3 nrm = normal[v].normalized();
    const std::size_t w = std::min(static_cast<std::size_t>(window), std::max<std::size_t>(1, n / 4));
    const Vec3 din = out.points[k].position - out.points[wrap(static_cast<long>(k) - static_cast<long>(w), n)].position;
    const Vec3 dout = out.points[(k + w) % n].position - out.points[k].position;
    turn[k] = std::atan2(nrm.dot(din.cross(dout)), din.dot(dout));
  }
  return turn;
}

// Corner candidates: local maxima of the turn above the threshold, strongest first (ties: lower index).
std::vector<std::size_t> corner_candidates(const std::vector<double>& turn, double threshold) {
  const std::size_t n = turn.size();
  std::vector<std::size_t> c;
  for (std::size_t k = 0; k < n; ++k) {
    const double prev = turn[wrap(static_cast<long>(k) - 1, n)], next = turn[(k + 1) % n];
    if (turn[k] > threshold && turn[k] >= prev && turn[k] > next) c.push_back(k);
  }
  std::stable_sort(c.begin(), c.end(), [&](std::size_t a, std::size_t b) { return turn[a] > turn[b]; });
  return c;
}

// ---- the layout: vertices with domain positions, quads as grids ------------------------------

struct Layout {
  std::vector<Vec2> domain;       // per layout vertex: its domain position
  std::vector<std::int64_t> out;  // per layout vertex: its output boundary index, or -1
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::string name;
  std::size_t singularities = 0;  // interior vertices of valence != 4 by construction

  std::uint32_t add(const Vec2& p, std::int64_t boundary = -1) {
    domain.push_back(p);
    out.push_back(boundary);
    return static_cast<std::uint32_t>(domain.size() - 1);
  }
  // A chain of n edges from a to b (both given), the inner vertices on the segment.
  std::vector<std::uint32_t> chain(std::uint32_t a, std::uint32_t b, int n) {
    std::vector<std::uint32_t> ids{a};
    for (int t = 1; t < n; ++t) ids.push_back(add(domain[a] + (static_cast<double>(t) / n) * (domain[b] - domain[a])));
    ids.push_back(b);
    return ids;
  }
  // An nu x nv grid: bottom (v = 0) and top (v = nv) run along u, left (u = 0) and right (u = nu)
  // along v; (u, v) counter-clockwise. Inner vertices by Coons interpolation of the sides.
  void grid(const std::vector<std::uint32_t>& bottom, const std::vector<std::uint32_t>& right,
            const std::vector<std::uint32_t>& top, const std::vector<std::uint32_t>& left) {
    const int nu = static_cast<int>(bottom.size()) - 1, nv = static_cast<int>(left.size()) - 1;
    if (nu < 1 || nv < 1 || static_cast<int>(top.size()) != nu + 1 || static_cast<int>(right.size()) != nv + 1 ||
        bottom.front() != left.front() || bottom.back() != right.front() || top.front() != left.back() ||
        top.back() != right.back())
      throw Error(ErrorKind::kInternal, "wave pattern: a grid's sides do not meet");
    std::vector<std::uint32_t> id(static_cast<std::size_t>((nu + 1) * (nv + 1)));
    auto at = [&](int u, int v) -> std::uint32_t& { return id[static_cast<std::size_t>(v * (nu + 1) + u)]; };
    for (int u = 0; u <= nu; ++u) at(u, 0) = bottom[static_cast<std::size_t>(u)], at(u, nv) = top[static_cast<std::size_t>(u)];
    for (int v = 0; v <= nv; ++v) at(0, v) = left[static_cast<std::size_t>(v)], at(nu, v) = right[static_cast<std::size_t>(v)];
    const Vec2 c00 = domain[bottom.front()], c10 = domain[bottom.back()], c01 = domain[top.front()], c11 = domain[top.back()];
    for (int v = 1; v < nv; ++v)
      for (int u = 1; u < nu; ++u) {
        const double s = static_cast<double>(u) / nu, t = static_cast<double>(v) / nv;
        const Vec2 p = (1 - t) * domain[bottom[static_cast<std::size_t>(u)]] + t * domain[top[static_cast<std::size_t>(u)]] +
                       (1 - s) * domain[left[static_cast<std::size_t>(v)]] + s * domain[right[static_cast<std::size_t>(v)]] -
                       ((1 - s) * (1 - t) * c00 + s * (1 - t) * c10 + (1 - s) * t * c01 + s * t * c11);
        at(u, v) = add(p);
      }
    for (int v = 0; v < nv; ++v)
      for (int u = 0; u < nu; ++u) quads.push_back({at(u, v), at(u + 1, v), at(u + 1, v + 1), at(u, v + 1)});
  }
};

// Output vertices [from, from + count] (cyclic) as a chain of layout ids.
std::vector<std::uint32_t> boundary_chain(const std::vector<std::uint32_t>& boundary_id, long from, long count, long step) {
  std::vector<std::uint32_t> ids;
  for (long m = 0; m <= count; ++m) ids.push_back(boundary_id[wrap(from + step * m, boundary_id.size())]);
  return ids;
}

// Star-c: the spokes s (sum = n / 2) and the first corner's output index, nearest the detected corners.
struct StarCounts {
  std::vector<long> s;
  long first = 0;
};

// init (optional; spokes in the order of the sorted corners, entries >= 1): the local search starts
// there (brought to sum n / 2) instead of at equal spokes.
StarCounts star_counts(std::vector<std::size_t> corners, std::size_t n, const std::vector<long>* init = nullptr) {
  std::sort(corners.begin(), corners.end());
  const std::size_t c = corners.size();
  const long g = static_cast<long>(n / 2);
  std::vector<double> target(c);  // unwrapped increasing
  for (std::size_t i = 0; i < c; ++i) target[i] = static_cast<double>(corners[i]);
  const double mean_s = static_cast<double>(g) / static_cast<double>(c);
  auto evaluate = [&](const std::vector<long>& s, long* first) {
    std::vector<double> prefix(c, 0.0);
    for (std::size_t i = 1; i < c; ++i) prefix[i] = prefix[i - 1] + static_cast<double>(s[(i + c - 2) % c] + s[i % c]);
    // side i-1 = s[i-2] + s[i]; prefix[i] = sum of sides 0..i-1
    double mean = 0;
    for (std::size_t i = 0; i < c; ++i) mean += target[i] - prefix[i];
    mean /= static_cast<double>(c);
    double best = std::numeric_limits<double>::max();
    for (long o = static_cast<long>(std::floor(mean)); o <= static_cast<long>(std::floor(mean)) + 1; ++o) {
      double cost = 0;
      for (std::size_t i = 0; i < c; ++i) {
        const double d = static_cast<double>(o) + prefix[i] - target[i];
        cost += d * d;
      }
      for (std::size_t i = 0; i < c; ++i) cost += 1e-3 * (static_cast<double>(s[i]) - mean_s) * (static_cast<double>(s[i]) - mean_s);
      if (cost < best) best = cost, *first = o;
    }
    return best;
  };
  StarCounts r;
  r.s.assign(c, g / static_cast<long>(c));
  for (std::size_t i = 0; i < static_cast<std::size_t>(g % static_cast<long>(c)); ++i) ++r.s[i];
  if (init && init->size() == c) {  // the given spokes, brought to sum g one edge at a time (largest / smallest first, lowest index)
    std::vector<long> s = *init;
    long sum = 0;
    for (const long v : s) sum += v;
    while (sum != g) {
      std::size_t pick = 0;
      for (std::size_t i = 1; i < c; ++i)
        if (sum > g ? s[i] > s[pick] : s[i] < s[pick]) pick = i;
      if (sum > g && s[pick] <= 1) break;
      s[pick] += sum > g ? -1 : 1;
      sum += sum > g ? -1 : 1;
    }
    if (sum == g) r.s = std::move(s);  // else (c > g) the equal spokes stand
  }
  double cost = evaluate(r.s, &r.first);
  for (int iteration = 0; iteration < 10000; ++iteration) {
    double best = cost;
    std::size_t ba = 0, bb = 0;
    for (std::size_t a = 0; a < c; ++a)
      for (std::size_t b = 0; b < c; ++b) {
        if (a == b || r.s[b] <= 1) continue;
        ++r.s[a], --r.s[b];
        long o = 0;
        const double e = evaluate(r.s, &o);
        --r.s[a], ++r.s[b];
        if (e < best - 1e-12) best = e, ba = a, bb = b;
      }
    if (!(best < cost)) break;
    ++r.s[ba], --r.s[bb];
    cost = evaluate(r.s, &r.first);
  }
  return r;
}

// The star pattern on output vertices 0..n-1 (n even): corners near the given ones.
// The output indices of a star's corners.
std::vector<long> star_corners(const StarCounts& counts) {
  const std::size_t c = counts.s.size();
  std::vector<long> corner(c);
  corner[0] = counts.first;
  for (std::size_t i = 1; i < c; ++i) corner[i] = corner[i - 1] + counts.s[(i + c - 2) % c] + counts.s[i];
  return corner;
}

// The best star-c whose corners come from the strongest candidates: every c-subset of the first
// max_candidates candidates gets its counts (star_counts), and the one whose actual corners turn
// the most in total wins (each actual corner counted up to a right angle); nullopt when every
// subset puts a corner where the boundary turns by less than min_turn.
std::optional<StarCounts> best_star(const std::vector<std::size_t>& candidates, const std::vector<double>& turn,
                                    std::size_t c, double min_turn, std::size_t max_candidates) {
  const std::size_t n = turn.size(), k = std::min(candidates.size(), max_candidates);
  if (c < 3 || c > k || c > n / 2) return std::nullopt;
  std::optional<StarCounts> best;
  double best_score = -std::numeric_limits<double>::max();
  std::vector<char> pick(k, 0);
  std::fill(pick.begin(), pick.begin() + static_cast<long>(c), 1);
  do {  // subsets in lexicographic order of the pick mask: deterministic
    std::vector<std::size_t> subset;
    for (std::size_t i = 0; i < k; ++i)
      if (pick[i]) subset.push_back(candidates[i]);
    const StarCounts counts = star_counts(subset, n);
    double score = 0;
    bool ok = true;
    for (const long corner : star_corners(counts)) {
      const double t = turn[wrap(corner, n)];
      if (t < min_turn) ok = false;
      score += std::min(t, 0.5 * kPi);
    }
    if (ok && score > best_score + 1e-12) best_score = score, best = counts;
  } while (std::prev_permutation(pick.begin(), pick.end()));
  return best;
}

// The star's patches on a loop of layout vertices (boundary_id, laid out on a convex polygon in
// the domain) whose corner i is at loop index corner[i], spokes s (s[i-1] + s[i+1] edges on side i).
void star_patches(Layout& l, const std::vector<std::uint32_t>& boundary_id, const std::vector<long>& s,
                  const std::vector<long>& corner) {
  const std::size_t c = s.size(), n = boundary_id.size();
  // Side midpoints M_i (s[i-1] edges from corner i), the centre, the spokes M_i -> centre (s[i] edges).
  std::vector<std::uint32_t> mid(c);
  Vec2 centre = Vec2::Zero();
  for (std::size_t i = 0; i < c; ++i) {
    mid[i] = boundary_id[wrap(corner[i] + s[(i + c - 1) % c], n)];
    centre += l.domain[mid[i]] / static_cast<double>(c);
  }
  const std::uint32_t o = l.add(centre);
  std::vector<std::vector<std::uint32_t>> spoke(c);
  for (std::size_t i = 0; i < c; ++i) spoke[i] = l.chain(mid[i], o, static_cast<int>(s[i]));
  for (std::size_t i = 0; i < c; ++i) {
    const std::size_t prev = (i + c - 1) % c;
    const std::vector<std::uint32_t> bottom = boundary_chain(boundary_id, corner[i], s[prev], 1);  // corner -> M_i
    const std::vector<std::uint32_t> left = boundary_chain(boundary_id, corner[i], s[i], -1);      // corner -> M_{i-1}
    l.grid(bottom, spoke[i], spoke[prev], left);
  }
}

// The padding layer (Takayama et al. sec. 4): one row of quads along the output boundary, around
// an inner loop on the domain polygon shrunk by `depth` towards its centre. Boundary vertex k
// gets kind[k] quads of the row:
//  - kCorner (1): its two boundary edges make one quad; the inner vertices on either side merge
//    into that quad's inner corner (the boundary vertex keeps valence 1: a spike or a pattern
//    corner), where the inner loop turns;
//  - kSide (2): one inner edge (the plain row);
//  - kReflex (3): two inner edges and a middle quad between them whose inner corner lies one more
//    row deep (a concave corner: near 360 degrees inside, each quad gets about a third).
// The inner loop has n - 2 #corners + 2 #reflex vertices.
// \pre no two corners adjacent (cyclically), not every second vertex a corner.
enum PadKind : int { kCorner = 1, kSide = 2, kReflex = 3 };

struct InnerLoop {
  std::vector<std::uint32_t> loop;  // layout vertices, in the outer loop's order
  std::vector<long> at;             // per boundary vertex: the loop index of its first inner vertex (a corner: the merged one)
};

InnerLoop padding_layer(Layout& l, const std::vector<std::uint32_t>& boundary_id, const std::vector<int>& kind, double depth) {
  const std::size_t n = boundary_id.size();
  Vec2 centre = Vec2::Zero();
  for (const std::uint32_t b : boundary_id) centre += l.domain[b] / static_cast<double>(n);
  auto pos = [&](std::size_t k) { return l.domain[boundary_id[k % n]]; };
  auto shrink = [&](const Vec2& p, double d) { return static_cast<std::int64_t>(l.add(centre + (1 - d) * (p - centre))); };
  std::size_t start = 0;  // a vertex that neither is nor follows a corner
  while (start < n && (kind[start] == kCorner || kind[(start + n - 1) % n] == kCorner)) ++start;
  if (start == n) throw Error(ErrorKind::kSolver, "wave: the padding row has no side vertex");
  for (std::size_t k = 0; k < n; ++k)
    if (kind[k] == kCorner && kind[(k + 1) % n] == kCorner) throw Error(ErrorKind::kInternal, "wave pattern: adjacent padding corners");
  // in[k] / out[k]: the inner vertex of the quad over edge (k-1, k) / (k, k+1) at k; mid[k] (reflex):
  // the middle quad's inner corner. A corner merges out[k-1] and in[k+1].
  std::vector<std::int64_t> in(n, -1), out(n, -1), mid(n, -1);
  std::int64_t pending = -1;
  for (std::size_t m = 0; m < n; ++m) {
    const std::size_t k = (start + m) % n, next = (k + 1) % n, prev = (k + n - 1) % n;
    if (kind[k] == kCorner) {
      pending = out[prev];
      continue;
    }
    const bool before_corner = kind[next] == kCorner;
    if (kind[k] == kSide) {
      in[k] = out[k] = pending >= 0 ? pending : shrink(before_corner ? pos(next) : pos(k), depth);
    } else {
      in[k] = pending >= 0 ? pending : shrink(0.7 * pos(k) + 0.3 * pos(prev), depth);
      mid[k] = shrink(pos(k), 2 * depth);
      out[k] = shrink(before_corner ? pos(next) : Vec2(0.7 * pos(k) + 0.3 * pos(next)), depth);
    }
    pending = -1;
  }
  auto id = [](std::int64_t v) { return static_cast<std::uint32_t>(v); };
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n, prev = (k + n - 1) % n;
    if (kind[k] == kCorner) {
      l.quads.push_back({boundary_id[prev], boundary_id[k], boundary_id[next], id(out[prev])});
      continue;
    }
    if (kind[k] == kReflex) l.quads.push_back({boundary_id[k], id(out[k]), id(mid[k]), id(in[k])});
    if (kind[next] == kCorner) continue;
    l.quads.push_back({boundary_id[k], boundary_id[next], id(in[next]), id(out[k])});
  }
  InnerLoop r;
  r.at.assign(n, -1);
  for (std::size_t m = 0; m < n; ++m) {
    const std::size_t k = (start + m) % n;
    if (kind[k] == kCorner) {
      r.at[k] = static_cast<long>(r.loop.size()) - 1;  // out[k - 1], appended just before
      continue;
    }
    if (r.loop.empty() || r.loop.back() != id(in[k])) r.loop.push_back(id(in[k]));
    r.at[k] = static_cast<long>(r.loop.size()) - 1;
    if (kind[k] == kReflex) {
      r.loop.push_back(id(mid[k]));
      r.loop.push_back(id(out[k]));
    }
  }
  return r;
}

// The padding kinds of the output vertices for a padded pattern: kCorner at the pattern's corners
// and where the polygon's interior angle is below spike_deg (a spike), kReflex where it is above
// reflex_deg; of two adjacent corners the sharper stays (a pattern corner always), the other
// becomes a side.
std::vector<int> padding_kinds(const std::vector<double>& own_turn, const std::vector<long>& pattern_corner, double spike_deg,
                               double reflex_deg) {
  const std::size_t n = own_turn.size();
  std::vector<int> kind(n, kSide);
  std::vector<char> forced(n, 0);
  for (const long c : pattern_corner) forced[wrap(c, n)] = 1;
  std::vector<double> inside(n);
  for (std::size_t k = 0; k < n; ++k) {
    inside[k] = (kPi - own_turn[k]) * 180 / kPi;
    if (forced[k] || inside[k] < spike_deg) kind[k] = kCorner;
    else if (inside[k] > reflex_deg) kind[k] = kReflex;
  }
  // Adjacent corners: by increasing priority (forced first, then sharper, then lower index) each
  // corner removes its non-forced corner neighbours.
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < n; ++k)
    if (kind[k] == kCorner) order.push_back(k);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (forced[a] != forced[b]) return forced[a] > forced[b];
    return inside[a] < inside[b];
  });
  for (const std::size_t k : order) {
    if (kind[k] != kCorner) continue;
    for (const std::size_t o : {(k + n - 1) % n, (k + 1) % n})
      if (kind[o] == kCorner && !forced[o]) kind[o] = kSide;
  }
  return kind;
}

// The number of interior vertices whose valence is not 4 (boundary vertices: out >= 0).
std::size_t layout_singularities(const Layout& l) {
  std::vector<int> valence(l.domain.size(), 0);
  for (const auto& q : l.quads)
    for (const std::uint32_t v : q) ++valence[v];
  std::size_t s = 0;
  for (std::size_t v = 0; v < l.domain.size(); ++v)
    if (l.out[v] < 0 && valence[v] != 4) ++s;
  return s;
}

// The star-c layout on output vertices 0..n-1 (n even), optionally (pad_kind non-empty: the
// padding kinds of padding_kinds) inside a padding layer; the star inside it then gets its
// counts anew on the inner loop, its corners nearest the inner corners of the pattern's corners.
Layout star_layout(const StarCounts& counts, std::size_t n, const std::vector<int>& pad_kind) {
  const std::size_t c = counts.s.size();
  const auto& s = counts.s;
  const bool padded = !pad_kind.empty();
  std::vector<long> side(c), corner(c);  // side i from corner i to corner i+1: s[i-1] + s[i+1]
  for (std::size_t i = 0; i < c; ++i) side[i] = s[(i + c - 1) % c] + s[(i + 1) % c];
  corner[0] = counts.first;
  for (std::size_t i = 1; i < c; ++i) corner[i] = corner[i - 1] + side[i - 1];
  // The domain: the corners inscribed in the unit circle at their output index fractions, the
  // central angles blended towards the regular polygon until none exceeds 0.8 pi (convex).
  std::vector<double> theta(c);
  double lambda = 1;
  for (std::size_t i = 0; i < c; ++i) {
    theta[i] = 2 * kPi * static_cast<double>(side[i]) / static_cast<double>(n);
    const double uniform = 2 * kPi / static_cast<double>(c);
    if (theta[i] > 0.8 * kPi) lambda = std::min(lambda, (0.8 * kPi - uniform) / (theta[i] - uniform));
  }
  Layout l;
  bool spiky = false;
  for (std::size_t k = 0; k < pad_kind.size() && !spiky; ++k) spiky = pad_kind[k] == kReflex;
  if (padded && !spiky) {
    std::size_t corners = 0;
    for (const int k : pad_kind) corners += k == kCorner ? 1 : 0;
    spiky = corners > c;
  }
  l.name = std::string(!padded ? "pattern:star-" : spiky ? "pattern:spike-padded-star-" : "pattern:padded-star-") + std::to_string(c);
  std::vector<Vec2> p(c);
  double phi = 2 * kPi * static_cast<double>(wrap(corner[0], n)) / static_cast<double>(n);
  for (std::size_t i = 0; i < c; ++i) {
    p[i] = Vec2(std::cos(phi), std::sin(phi));
    phi += lambda * theta[i] + (1 - lambda) * 2 * kPi / static_cast<double>(c);
  }
  std::vector<std::uint32_t> boundary_id(n);
  for (std::size_t i = 0; i < c; ++i)
    for (long m = 0; m < side[i]; ++m) {
      const std::size_t k = wrap(corner[i] + m, n);
      boundary_id[k] = l.add(p[i] + (static_cast<double>(m) / static_cast<double>(side[i])) * (p[(i + 1) % c] - p[i]),
                             static_cast<std::int64_t>(k));
    }
  if (!padded) {
    star_patches(l, boundary_id, s, corner);
    l.singularities = layout_singularities(l);
    return l;
  }
  const InnerLoop inner = padding_layer(l, boundary_id, pad_kind, 2 * kPi / static_cast<double>(n));  // one boundary edge deep
  const std::size_t m = inner.loop.size();
  std::vector<long> inner_s(s);
  for (long& v : inner_s) --v;
  long inner_sum = 0;
  for (const long v : inner_s) inner_sum += v;
  if (m % 2 != 0 || *std::min_element(inner_s.begin(), inner_s.end()) < 1 || static_cast<long>(m / 2) < static_cast<long>(c) ||
      (!spiky && inner_sum != static_cast<long>(m / 2)))
    throw Error(ErrorKind::kSolver, "wave: the padded star does not fit inside its padding row");
  std::vector<long> inner_corner(c);
  for (std::size_t i = 0; i < c; ++i) inner_corner[i] = inner.at[wrap(corner[i], n)];
  if (!spiky) {  // the plain row: every spoke one edge shorter, exactly
    star_patches(l, inner.loop, inner_s, inner_corner);
  } else {  // spikes / reflex vertices changed the inner sides: the counts anew, from the shortened spokes
    std::vector<std::size_t> targets;
    for (const long k : inner_corner) targets.push_back(static_cast<std::size_t>(k));
    // star_counts sorts the corners: the spokes rotated to start at the lowest inner corner.
    const std::size_t lowest = static_cast<std::size_t>(std::min_element(inner_corner.begin(), inner_corner.end()) - inner_corner.begin());
    std::vector<long> init(c);
    for (std::size_t i = 0; i < c; ++i) init[i] = inner_s[(i + lowest) % c];
    const StarCounts fit = star_counts(targets, m, &init);
    star_patches(l, inner.loop, fit.s, star_corners(fit));
  }
  l.singularities = layout_singularities(l);
  return l;
}

// The ring's patches on a loop of layout vertices laid out around the domain's origin: an a x b
// rectangle (2 (a + b) = loop size) in a ring of depth t, the rectangle's corners at sigma x the
// loop's vertices 0, a, a + b, 2a + b.
void ring_patches(Layout& l, const std::vector<std::uint32_t>& boundary_id, long a, long b, long depth, double sigma) {
  const std::array<long, 4> count{a, b, a, b};
  std::array<long, 5> start{0, a, a + b, 2 * a + b, 2 * (a + b)};
  std::array<std::uint32_t, 4> q{};
  for (std::size_t j = 0; j < 4; ++j) q[j] = l.add(sigma * l.domain[boundary_id[static_cast<std::size_t>(start[j])]]);
  std::array<std::vector<std::uint32_t>, 4> radial, side;
  for (std::size_t j = 0; j < 4; ++j) radial[j] = l.chain(boundary_id[static_cast<std::size_t>(start[j])], q[j], static_cast<int>(depth));
  for (std::size_t j = 0; j < 4; ++j) side[j] = l.chain(q[j], q[(j + 1) % 4], static_cast<int>(count[j]));
  for (std::size_t j = 0; j < 4; ++j)
    l.grid(boundary_chain(boundary_id, start[j], count[j], 1), radial[(j + 1) % 4], side[j], radial[j]);
  std::vector<std::uint32_t> top(side[2].rbegin(), side[2].rend()), left(side[3].rbegin(), side[3].rend());
  l.grid(side[0], side[1], top, left);
}

// The ring pattern: an a x b rectangle (a + b = n / 2) in a ring of depth t, on the unit circle;
// a, b and t fit the quad count to area_quads (the submesh's area in output edges squared). With
// pad_kind non-empty, the ring sits inside a padding row of those kinds (spikes and reflex
// vertices of the output boundary; no pattern corner), its counts from the inner loop.
Layout ring_layout(std::size_t n, double sigma, double area_quads, const std::vector<int>& pad_kind) {
  Layout l;
  l.name = pad_kind.empty() ? "pattern:ring" : "pattern:padded-ring";
  std::vector<std::uint32_t> boundary_id(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double phi = 2 * kPi * static_cast<double>(k) / static_cast<double>(n);
    boundary_id[k] = l.add(Vec2(std::cos(phi), std::sin(phi)), static_cast<std::int64_t>(k));
  }
  std::vector<std::uint32_t> loop = boundary_id;
  double radius = 1;
  if (!pad_kind.empty()) {
    const double depth = 2 * kPi / static_cast<double>(n);
    const InnerLoop inner = padding_layer(l, boundary_id, pad_kind, depth);
    area_quads -= static_cast<double>(l.quads.size());
    radius = 1 - depth;
    loop = inner.loop;
    if (loop.size() % 2 != 0 || loop.size() < 4) throw Error(ErrorKind::kSolver, "wave: the padded ring does not fit inside its padding row");
  }
  const std::size_t m = loop.size();
  const long g = static_cast<long>(m / 2);
  const double h_natural = 0.5 * radius * (2 * kPi + 4 * std::sqrt(2.0) * sigma) / static_cast<double>(m);
  const long t_natural = std::max(1L, std::lround(0.9 * radius * (1 - sigma) / h_natural));
  long a = std::max(1L, g / 2), b = g - a, depth = t_natural;
  double best = std::numeric_limits<double>::max();
  for (long t = 1; t <= t_natural; ++t)
    for (long bb = 1; bb <= g / 2; ++bb) {
      const double quads = static_cast<double>((g - bb) * bb + 2 * t * g);
      const double fit = (quads - area_quads) / std::max(area_quads, 1.0);
      const double cost = fit * fit + 0.05 * std::pow(static_cast<double>(t - t_natural) / static_cast<double>(t_natural), 2);
      if (cost < best) best = cost, a = g - bb, b = bb, depth = t;
    }
  ring_patches(l, loop, a, b, depth, sigma);
  l.singularities = layout_singularities(l);
  return l;
}

// ---- lifting, smoothing, scoring -------------------------------------------------------------

struct Lifted {
  SubmeshQuads quads;
  double rsd = 0;
  std::size_t singularities = 0;
};

double angle_rsd(const SubmeshQuads& q) {
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (const auto& f : q.quads)
    for (int k = 0; k < 4; ++k) {
      const Vec3 e1 = q.points[f[(k + 1) % 4]] - q.points[f[k]], e0 = q.points[f[(k + 3) % 4]] - q.points[f[k]];
      const double a = std::atan2(e1.cross(e0).norm(), e1.dot(e0));
      sum += a, sum2 += a * a, ++n;
    }
  if (n == 0) return 0;
  const double mean = sum / static_cast<double>(n);
  return std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - mean * mean)) / mean;
}

// Laplacian sweeps of the vertices with global_id -1 (Jacobi order: deterministic), projected.
void smooth(SubmeshQuads& q, const TriangleBVH& surface, int iterations) {
  const std::size_t np = q.points.size();
  std::vector<std::vector<std::uint32_t>> nb(np);
  for (const auto& f : q.quads)
    for (int k = 0; k < 4; ++k) {
      nb[f[k]].push_back(f[(k + 1) % 4]);
      nb[f[k]].push_back(f[(k + 3) % 4]);
    }
  for (auto& v : nb) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  for (int it = 0; it < iterations; ++it) {
    std::vector<Vec3> next = q.points;
    for (std::size_t p = 0; p < np; ++p) {
      if (q.global_id[p] >= 0 || nb[p].empty()) continue;
      Vec3 c = Vec3::Zero();
      for (const std::uint32_t o : nb[p]) c += q.points[o];
      next[p] = surface.closest_point(c / static_cast<double>(nb[p].size())).point;
    }
    q.points = std::move(next);
  }
}

// What check_submesh_quads asks of one quad, as one number (valid when above the Jacobian bound):
// the minimum of its scaled Jacobian, the cosine between its normal and the surface's under its
// centroid, and 1 - (distance of its centroid and edge midpoints to the surface) / max_deviation.
struct QuadScore {
  const SubmeshTask& task;
  const TriangleBVH& surface;
  double operator()(const SubmeshQuads& q, std::uint32_t f) const {
    const auto& v = q.quads[f];
    const Vec3 &a = q.points[v[0]], &b = q.points[v[1]], &c = q.points[v[2]], &d = q.points[v[3]];
    double score = quad_scaled_jacobian(a, b, c, d);
    const Vec3 centroid = 0.25 * (a + b + c + d);
    const ClosestPoint cp = surface.closest_point(centroid);
    const auto* t = task.surface.face_begin(surface.triangle_to_face(cp.triangle));
    const Vec3 n = (task.surface.points[t[1]] - task.surface.points[t[0]]).cross(task.surface.points[t[2]] - task.surface.points[t[0]]);
    const Vec3 m = (c - a).cross(d - b);
    if (n.norm() > 0 && m.norm() > 0) score = std::min(score, n.dot(m) / (n.norm() * m.norm()));
    if (task.max_deviation > 0) {
      double worst = cp.squared_distance;
      const std::array<Vec3, 4> mids{0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + d), 0.5 * (d + a)};
      for (const Vec3& p : mids) worst = std::max(worst, surface.closest_point(p).squared_distance);
      score = std::min(score, 1 - std::sqrt(worst) / task.max_deviation);
    }
    return score;
  }
  double min_of(const SubmeshQuads& q, const std::vector<std::uint32_t>& quads) const {
    double m = 1;
    for (const std::uint32_t f : quads) m = std::min(m, (*this)(q, f));
    return m;
  }
};

// Local repair of the quads whose QuadScore is at or below target: each interior vertex of such a
// quad (from the second round on, of the quads around it too; ascending id, Gauss-Seidel) moves to the best of 8 tangent directions at shrinking steps,
// projected onto the surface, while the minimum score of its quads improves.
void untangle(SubmeshQuads& q, const QuadScore& score_of, double target, int rounds) {
  const TriangleBVH& surface = score_of.surface;
  const std::size_t np = q.points.size();
  std::vector<std::vector<std::uint32_t>> incident(np);
  for (std::uint32_t f = 0; f < q.quads.size(); ++f)
    for (const std::uint32_t v : q.quads[f]) incident[v].push_back(f);
  for (int round = 0; round < rounds; ++round) {
    std::vector<char> bad_vertex(np, 0);
    bool any = false;
    for (std::uint32_t f = 0; f < q.quads.size(); ++f)
      if (quad_scaled_jacobian(q.points[q.quads[f][0]], q.points[q.quads[f][1]], q.points[q.quads[f][2]], q.points[q.quads[f][3]]) <= target ||
          score_of(q, f) <= target) {
        any = true;
        for (const std::uint32_t v : q.quads[f])
          if (q.global_id[v] < 0) bad_vertex[v] = 1;
      }
    if (!any) return;
    // The bad quads' vertices and, from the second round on, their quads' other vertices: room
    // for a fold that one vertex alone cannot open.
    std::vector<char> moving = bad_vertex;
    if (round > 0)
      for (std::uint32_t v = 0; v < np; ++v)
        if (bad_vertex[v])
          for (const std::uint32_t f : incident[v])
            for (const std::uint32_t w : q.quads[f])
              if (q.global_id[w] < 0) moving[w] = 1;
    bool moved = false;
    for (std::uint32_t v = 0; v < np; ++v) {
      if (!moving[v] || incident[v].empty()) continue;
      Vec3 normal = Vec3::Zero();
      double edge = 0;
      for (const std::uint32_t f : incident[v]) {
        const auto& c = q.quads[f];
        normal += (q.points[c[2]] - q.points[c[0]]).cross(q.points[c[3]] - q.points[c[1]]);
        for (int k = 0; k < 4; ++k) edge += (q.points[c[(k + 1) % 4]] - q.points[c[k]]).norm();
      }
      if (!(normal.norm() > 0)) continue;
      normal.normalize();
      edge /= 4.0 * static_cast<double>(incident[v].size());
      const Vec3 t1 = normal.unitOrthogonal(), t2 = normal.cross(t1);
      double score = score_of.min_of(q, incident[v]);
      // First the parallelogram completion of each incident quad, and the neighbours' centroid.
      std::vector<Vec3> tries;
      Vec3 centroid = Vec3::Zero();
      for (const std::uint32_t f : incident[v]) {
        const auto& c = q.quads[f];
        int k = 0;
        while (c[static_cast<std::size_t>(k)] != v) ++k;
        const Vec3& next = q.points[c[static_cast<std::size_t>((k + 1) % 4)]];
        const Vec3& prev = q.points[c[static_cast<std::size_t>((k + 3) % 4)]];
        tries.push_back(next + prev - q.points[c[static_cast<std::size_t>((k + 2) % 4)]]);
        centroid += 0.5 * (next + prev) / static_cast<double>(incident[v].size());
      }
      tries.push_back(centroid);
      {
        const Vec3 here = q.points[v];
        Vec3 best_point = here;
        for (const Vec3& t : tries) {
          q.points[v] = surface.closest_point(t).point;
          const double e = score_of.min_of(q, incident[v]);
          if (e > score + 1e-9) score = e, best_point = q.points[v], moved = true;
        }
        q.points[v] = best_point;
      }
      for (double step = 0.5 * edge; step > 0.01 * edge;) {
        const Vec3 here = q.points[v];
        Vec3 best_point = here;
        double best = score;
        for (int d = 0; d < 8; ++d) {
          const double a = d * kPi / 4;
          q.points[v] = surface.closest_point(here + step * (std::cos(a) * t1 + std::sin(a) * t2)).point;
          const double e = score_of.min_of(q, incident[v]);
          if (e > best + 1e-9) best = e, best_point = q.points[v];
        }
        q.points[v] = best_point;
        if (best > score) score = best, moved = true;
        else step *= 0.5;
      }
    }
    if (!moved) return;
  }
}

// Where the worst quad (QuadScore) of a result lies: ", worst quad at output vertex k (interior
// angle a deg)" for its boundary vertex of the sharpest or widest angle, ", worst quad inside" else.
std::string worst_place(const SubmeshQuads& q, const QuadScore& score, const std::vector<double>& own_turn, std::size_t n) {
  std::uint32_t worst = 0;
  double low = std::numeric_limits<double>::max();
  for (std::uint32_t f = 0; f < q.quads.size(); ++f) {
    const double e = score(q, f);
    if (e < low) low = e, worst = f;
  }
  if (q.quads.empty()) return "";
  long at = -1;
  for (const std::uint32_t v : q.quads[worst])
    if (v < n && (at < 0 || std::abs(own_turn[v]) > std::abs(own_turn[static_cast<std::size_t>(at)]))) at = v;
  if (at < 0) return ", worst quad " + std::to_string(worst) + " inside";
  char angle[32];
  std::snprintf(angle, sizeof angle, "%.0f", (kPi - own_turn[static_cast<std::size_t>(at)]) * 180 / kPi);
  return ", worst quad " + std::to_string(worst) + " at output vertex " + std::to_string(at) + " (interior angle " + angle + " deg)";
}

// The layout lifted to the surface through the harmonic map of the submesh onto its domain.
SubmeshQuads lift(const SubmeshTask& task, const WaveOutputBoundary& out, const std::vector<std::uint32_t>& loop,
                  const std::vector<double>& vertex_arc, const Layout& layout) {
  const std::size_t n = out.points.size();
  std::vector<Vec2> d(n);
  for (std::size_t v = 0; v < layout.domain.size(); ++v)
    if (layout.out[v] >= 0) d[static_cast<std::size_t>(layout.out[v])] = layout.domain[v];
  DiscParamOptions param;
  param.weights = HarmonicWeights::kMeanValue;
  std::vector<Vec2> boundary_uv;
  for (const std::uint32_t v : loop) {
    const double s = out.index_of(vertex_arc[v]);
    const std::size_t k = std::min(static_cast<std::size_t>(s), n - 1);
    const double t = s - static_cast<double>(k);
    boundary_uv.push_back((1 - t) * d[k] + t * d[(k + 1) % n]);
  }
  param.boundary_uv = std::move(boundary_uv);
  const DiscParameterization map = parameterize_disc(task.surface, param);
  const UvLocator locator(task.surface, map.uv);
  SubmeshQuads q;
  std::vector<std::uint32_t> index(layout.domain.size());
  for (std::size_t k = 0; k < n; ++k) {
    q.points.push_back(out.points[k].position);
    q.global_id.push_back(out.points[k].global_id);
  }
  for (std::size_t v = 0; v < layout.domain.size(); ++v) {
    if (layout.out[v] >= 0) {
      index[v] = static_cast<std::uint32_t>(layout.out[v]);
      continue;
    }
    const auto where = locator.locate(layout.domain[v]);
    index[v] = static_cast<std::uint32_t>(q.points.size());
    q.points.push_back(locator.point(where ? *where : locator.locate_nearest(layout.domain[v])));
    q.global_id.push_back(-1);
  }
  for (const auto& f : layout.quads) q.quads.push_back({index[f[0]], index[f[1]], index[f[2]], index[f[3]]});
  q.method = "wave";
  q.placement = layout.name;
  return q;
}

// The lifted layout smoothed (`sweeps`) and repaired when that is valid, else as lifted; when
// neither is valid, Error naming the repaired one's problem and where its worst quad is.
Lifted finish(const SubmeshTask& task, const SubmeshQuads& lifted, const Layout& layout, const TriangleBVH& surface,
              const WavePatternOptions& options, const std::vector<double>& own_turn, int sweeps) {
  const std::size_t n = 2 * task.loops[0].size();
  SubmeshQuads smoothed = lifted;
  smooth(smoothed, surface, sweeps);
  const QuadScore score{task, surface};
  // The global untangling first (core/quad/wave_untangle.h), then the local repair.
  SubmeshQuads repaired = smoothed;
  if (options.untangle_sweeps > 0) {
    WaveUntangleOptions global;
    global.max_sweeps = options.untangle_sweeps;
    (void)untangle_wave_quads(repaired, task.surface, surface, global);
  }
  untangle(repaired, score, options.min_scaled_jacobian + 0.02, options.repair_rounds);
  std::optional<SubmeshQuads> best;
  std::optional<Error> problem;
  try {
    check_submesh_quads(task, repaired, options.min_scaled_jacobian);
    best = std::move(repaired);
  } catch (const Error& e) {
    problem = Error(e.kind(), std::string(e.what()) + worst_place(repaired, score, own_turn, n));
  }
  // A layout that lifts without a fold may keep its lifted shape better with the local repair
  // alone (the untangling squares the quads, which can cost angle RSD where the pattern's patches
  // are meant to be skewed): that too, and the lower angle RSD of the valid ones wins.
  bool unfolded = options.untangle_sweeps > 0;
  for (const auto& f : smoothed.quads)
    if (unfolded && !(quad_scaled_jacobian(smoothed.points[f[0]], smoothed.points[f[1]], smoothed.points[f[2]], smoothed.points[f[3]]) > 0)) unfolded = false;
  if (unfolded) {
    untangle(smoothed, score, options.min_scaled_jacobian + 0.02, options.repair_rounds);
    try {
      check_submesh_quads(task, smoothed, options.min_scaled_jacobian);
      if (!best || angle_rsd(smoothed) < angle_rsd(*best) - 1e-12) best = std::move(smoothed);
    } catch (const Error&) {
    }
  }
  if (!best) {
    try {
      check_submesh_quads(task, lifted, options.min_scaled_jacobian);
      best = lifted;
    } catch (const Error&) {
      throw *problem;
    }
  }
  Lifted r;
  r.quads = std::move(*best);
  r.rsd = angle_rsd(r.quads);
  r.singularities = layout.singularities;
  return r;
}

}  // namespace

SubmeshQuads quadrangulate_wave_pattern(const SubmeshTask& task, const WavePatternOptions& options) {
  if (!(options.corner_angle_deg >= 0 && options.corner_angle_deg < 180) || options.max_star_corners < 3 ||
      !(options.ring_inner_fraction > 0 && options.ring_inner_fraction < 1) || options.corner_window < 1 || options.smoothing_iterations < 0 || options.repair_rounds < 0 || options.untangle_sweeps < 0 ||
      !(options.min_scaled_jacobian >= -1 && options.min_scaled_jacobian < 1) ||
      options.retry_smoothing < 0 || !(options.spike_angle_deg >= 0 && options.spike_angle_deg <= 180) || !(options.reflex_angle_deg >= 180 && options.reflex_angle_deg <= 360))
    invalid("pattern options out of range");
  if (task.loops.size() != 1 || task.midpoints.size() != 1)
    throw Error(ErrorKind::kSolver, "wave: a disc with one boundary loop is needed, the task has " + std::to_string(task.loops.size()));
  if (task.loops[0].size() < 2 || task.midpoints[0].size() != task.loops[0].size())
    invalid("loop 0 needs at least 2 samples and one midpoint per sample gap");
  const std::size_t nv = task.surface.num_vertices();
  for (const auto& s : task.loops[0])
    if (s.from >= nv || s.to >= nv || !(s.t >= 0 && s.t < 1)) invalid("a sample names a vertex out of range");
  const std::vector<std::uint32_t> loop = disc_boundary_loop(task.surface);
  std::vector<double> vertex_arc(nv, 0.0);
  double length = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    vertex_arc[loop[i]] = length;
    length += (task.surface.points[loop[(i + 1) % loop.size()]] - task.surface.points[loop[i]]).norm();
  }
  if (!(length > 0)) invalid("the boundary loop has zero length");
  const WaveOutputBoundary out = wave_output_boundary(task, loop, vertex_arc, length);
  const std::size_t n = out.points.size();
  // The candidates: star-c (c = 3..max_star_corners) on the corners of the polygon's own turn and
  // on those of the smoothed loop's turn (corner_window), each plain, padded, and padded with the
  // spikes' and reflex vertices' own kinds; then the ring, plain and inside such a padding row.
  std::vector<Layout> layouts;
  std::string reasons;
  auto add_layout = [&](const std::string& name, auto&& make) {
    if (!options.only.empty() && ("pattern:" + name).rfind(options.only, 0) != 0) return;
    try {
      layouts.push_back(make());
    } catch (const Error& e) {  // a candidate that cannot be laid out (kSolver; kInternal would be a bug here, named in the reason)
      if (e.kind() == ErrorKind::kInvalidInput) throw;
      reasons += (reasons.empty() ? "" : "; ") + std::string("pattern:") + name + ": " + e.what();
    }
  };
  const std::vector<double> own_turn = boundary_turns(task, loop, out, vertex_arc, 1);
  const std::vector<int> plain_row(n, kSide);
  const std::vector<int> spike_row = padding_kinds(own_turn, {}, options.spike_angle_deg, options.reflex_angle_deg);
  std::vector<std::pair<std::vector<long>, long>> seen;  // (spokes, first corner) of the stars made
  for (const int window : {1, options.corner_window}) {
    if (window == 1 && options.corner_window == 1 && !seen.empty()) break;
    const std::vector<double> turn = window == 1 ? own_turn : boundary_turns(task, loop, out, vertex_arc, window);
    const std::vector<std::size_t> found = corner_candidates(turn, options.corner_angle_deg * kPi / 180);
    for (std::size_t c = 3; c <= static_cast<std::size_t>(options.max_star_corners); ++c) {
      const auto counts = best_star(found, turn, c, 0.5 * options.corner_angle_deg * kPi / 180, kMaxCandidates);
      if (!counts) continue;
      const std::pair<std::vector<long>, long> key{counts->s, wrap(counts->first, n)};
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
      seen.push_back(key);
      const std::string name = "star-" + std::to_string(c);
      add_layout(name, [&] { return star_layout(*counts, n, {}); });
      if (options.padding == PatternPadding::kTry && *std::min_element(counts->s.begin(), counts->s.end()) >= 2) {
        const std::vector<long> corners = star_corners(*counts);
        const std::vector<int> plain = padding_kinds(std::vector<double>(n, 0.0), corners, 0, 360);
        const std::vector<int> spiky = padding_kinds(own_turn, corners, options.spike_angle_deg, options.reflex_angle_deg);
        add_layout("padded-" + name, [&] { return star_layout(*counts, n, plain); });
        if (spiky != plain) add_layout("spike-padded-" + name, [&] { return star_layout(*counts, n, spiky); });
      }
    }
    if (options.corner_window == 1) break;
  }
  double area = 0;
  for (std::size_t f = 0; f < task.surface.num_faces(); ++f) {
    const auto* v = task.surface.face_begin(f);
    const auto& p = task.surface.points;
    area += 0.5 * (p[v[1]] - p[v[0]]).cross(p[v[2]] - p[v[0]]).norm();
  }
  const double area_quads = area / (out.mean_chord * out.mean_chord);
  if (n >= 4) {
    add_layout("ring", [&] { return ring_layout(n, options.ring_inner_fraction, area_quads, {}); });
    if (options.padding == PatternPadding::kTry && spike_row != plain_row)
      add_layout("padded-ring", [&] { return ring_layout(n, options.ring_inner_fraction, area_quads, spike_row); });
  }

  const TriangleBVH surface(task.surface);
  std::optional<Lifted> best;
  // Pass 1: every candidate smoothed by smoothing_iterations sweeps and repaired; pass 2, only
  // when none is valid: every candidate again from its lifted layout with retry_smoothing, then
  // 3 x retry_smoothing sweeps (smoothing first can move a tangle out of the repair's local optimum).
  auto better = [](const Lifted& r, const std::optional<Lifted>& b) {
    return !b || r.rsd < b->rsd - 1e-12 || (std::abs(r.rsd - b->rsd) <= 1e-12 && r.singularities < b->singularities);
  };
  std::vector<std::optional<SubmeshQuads>> lifted(layouts.size());
  for (std::size_t i = 0; i < layouts.size(); ++i) {
    try {
      lifted[i] = lift(task, out, loop, vertex_arc, layouts[i]);
      Lifted r = finish(task, *lifted[i], layouts[i], surface, options, own_turn, options.smoothing_iterations);
      if (better(r, best)) best = std::move(r);
    } catch (const Error& e) {
      reasons += (reasons.empty() ? "" : "; ") + layouts[i].name + ": " + e.what();
    }
  }
  if (!best && options.retry_smoothing > 0) {
    std::string retried;
    for (std::size_t i = 0; i < layouts.size(); ++i) {
      if (!lifted[i]) continue;
      for (const int sweeps : {options.retry_smoothing, 3 * options.retry_smoothing}) {
        try {
          Lifted r = finish(task, *lifted[i], layouts[i], surface, options, own_turn, sweeps);
          if (better(r, best)) best = std::move(r);
          break;
        } catch (const Error& e) {
          if (sweeps != options.retry_smoothing) retried += (retried.empty() ? "" : "; ") + layouts[i].name + ": " + e.what();
        }
      }
    }
    if (!best) reasons += "; smoothed " + std::to_string(options.retry_smoothing) + " / " + std::to_string(3 * options.retry_smoothing) + " sweeps: " + retried;
  }
  if (!best)
    throw Error(ErrorKind::kSolver, "wave: no pattern gives a valid mesh (" + (reasons.empty() ? std::string("no candidate") : reasons) + ")");
  return std::move(best->quads);
}

}  // namespace dcquad
