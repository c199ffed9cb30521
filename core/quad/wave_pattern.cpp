#include "core/quad/wave_pattern.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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

StarCounts star_counts(std::vector<std::size_t> corners, std::size_t n) {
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
// an inner loop on the domain polygon shrunk by `depth` towards its centre. A corner's two
// boundary edges make one quad whose inner corner is the inner loop's corner (the boundary corner
// keeps valence 1, no singularity), every other boundary edge one quad; the inner loop has
// n - 2c vertices.
// \pre corners increasing, at least 3 apart cyclically.
struct InnerLoop {
  std::vector<std::uint32_t> loop;  // layout vertices, in the outer loop's order
  std::vector<long> corner;         // corner i's index on the loop
};

InnerLoop padding_layer(Layout& l, const std::vector<std::uint32_t>& boundary_id, const std::vector<long>& corner, double depth) {
  const std::size_t n = boundary_id.size(), c = corner.size();
  Vec2 centre = Vec2::Zero();
  for (const std::uint32_t b : boundary_id) centre += l.domain[b] / static_cast<double>(n);
  auto shrink = [&](std::uint32_t b) { return Vec2(centre + (1 - depth) * (l.domain[b] - centre)); };
  std::vector<char> is_corner(n, 0);
  for (const long k : corner) is_corner[wrap(k, n)] = 1;
  // partner[k]: the inner vertex under boundary vertex k (corners: none; their neighbours: the inner corner).
  std::vector<std::int64_t> partner(n, -1);
  InnerLoop r;
  std::vector<std::uint32_t>& inner = r.loop;
  r.corner.assign(c, 0);
  const std::size_t start = wrap(corner[0] - 1, n);  // the inner loop starts at inner corner 0
  for (std::size_t m = 0; m < n; ++m) {
    const std::size_t k = (start + m) % n;
    if (is_corner[k]) continue;
    const std::size_t next = (k + 1) % n, prev = (k + n - 1) % n;
    if (is_corner[prev]) continue;  // right after a corner: the inner corner, made before
    if (is_corner[next]) {  // right before a corner: the inner corner
      const std::uint32_t v = l.add(shrink(boundary_id[next]));
      partner[k] = v;
      partner[(next + 1) % n] = v;
      for (std::size_t i = 0; i < c; ++i)
        if (wrap(corner[i], n) == next) r.corner[i] = static_cast<long>(inner.size());
      inner.push_back(v);
      continue;
    }
    const std::uint32_t v = l.add(shrink(boundary_id[k]));
    partner[k] = v;
    inner.push_back(v);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n;
    if (is_corner[k]) {
      const std::size_t prev = (k + n - 1) % n;
      l.quads.push_back({boundary_id[prev], boundary_id[k], boundary_id[next], static_cast<std::uint32_t>(partner[prev])});
      continue;
    }
    if (is_corner[next]) continue;
    l.quads.push_back({boundary_id[k], boundary_id[next], static_cast<std::uint32_t>(partner[next]), static_cast<std::uint32_t>(partner[k])});
  }
  return r;
}

// The star-c layout on output vertices 0..n-1 (n even), optionally with a padding layer (then
// every spoke is one shorter inside it: \pre every s_i >= 2).
Layout star_layout(const StarCounts& counts, std::size_t n, bool padded) {
  const std::size_t c = counts.s.size();
  const auto& s = counts.s;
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
  l.name = std::string(padded ? "pattern:padded-star-" : "pattern:star-") + std::to_string(c);
  l.singularities = c == 4 ? 0 : 1;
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
    return l;
  }
  const InnerLoop inner = padding_layer(l, boundary_id, corner, 2 * kPi / static_cast<double>(n));  // one boundary edge deep
  std::vector<long> inner_s(s);
  for (long& v : inner_s) --v;
  star_patches(l, inner.loop, inner_s, inner.corner);
  return l;
}

// The ring pattern: an a x b rectangle (a + b = n / 2) in a ring of depth t, on the unit circle;
// a, b and t fit the quad count to area_quads (the submesh's area in output edges squared).
Layout ring_layout(std::size_t n, double sigma, double area_quads) {
  const long g = static_cast<long>(n / 2);
  const double h_natural = 0.5 * (2 * kPi + 4 * std::sqrt(2.0) * sigma) / static_cast<double>(n);
  const long t_natural = std::max(1L, std::lround(0.9 * (1 - sigma) / h_natural));
  long a = std::max(1L, g / 2), b = g - a, depth = t_natural;
  double best = std::numeric_limits<double>::max();
  for (long t = 1; t <= t_natural; ++t)
    for (long bb = 1; bb <= g / 2; ++bb) {
      const double quads = static_cast<double>((g - bb) * bb + 2 * t * g);
      const double fit = (quads - area_quads) / std::max(area_quads, 1.0);
      const double cost = fit * fit + 0.05 * std::pow(static_cast<double>(t - t_natural) / static_cast<double>(t_natural), 2);
      if (cost < best) best = cost, a = g - bb, b = bb, depth = t;
    }
  Layout l;
  l.name = "pattern:ring";
  l.singularities = 4;
  std::vector<std::uint32_t> boundary_id(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double phi = 2 * kPi * static_cast<double>(k) / static_cast<double>(n);
    boundary_id[k] = l.add(Vec2(std::cos(phi), std::sin(phi)), static_cast<std::int64_t>(k));
  }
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

Lifted lift(const SubmeshTask& task, const WaveOutputBoundary& out, const std::vector<std::uint32_t>& loop,
            const std::vector<double>& vertex_arc, const Layout& layout, const TriangleBVH& surface,
            const WavePatternOptions& options) {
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
  Lifted r;
  SubmeshQuads& q = r.quads;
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
  // The smoothed and repaired layout when it is valid, else the lifted one.
  std::optional<SubmeshQuads> repaired = q;
  smooth(*repaired, surface, options.smoothing_iterations);
  untangle(*repaired, QuadScore{task, surface}, options.min_scaled_jacobian + 0.02, options.repair_rounds);
  try {
    check_submesh_quads(task, *repaired, options.min_scaled_jacobian);
  } catch (const Error&) {
    repaired.reset();
  }
  if (repaired) q = std::move(*repaired);
  else check_submesh_quads(task, q, options.min_scaled_jacobian);
  r.rsd = angle_rsd(q);
  r.singularities = layout.singularities;
  return r;
}

}  // namespace

SubmeshQuads quadrangulate_wave_pattern(const SubmeshTask& task, const WavePatternOptions& options) {
  if (!(options.corner_angle_deg >= 0 && options.corner_angle_deg < 180) || options.max_star_corners < 3 ||
      !(options.ring_inner_fraction > 0 && options.ring_inner_fraction < 1) || options.corner_window < 1 || options.smoothing_iterations < 0 || options.repair_rounds < 0 ||
      !(options.min_scaled_jacobian >= -1 && options.min_scaled_jacobian < 1))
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
  // on those of the smoothed loop's turn (corner_window), each plain and padded; then the ring.
  std::vector<Layout> layouts;
  std::vector<std::pair<std::vector<long>, long>> seen;  // (spokes, first corner) of the stars made
  for (const int window : {1, options.corner_window}) {
    if (window == 1 && options.corner_window == 1 && !seen.empty()) break;
    const std::vector<double> turn = boundary_turns(task, loop, out, vertex_arc, window);
    const std::vector<std::size_t> found = corner_candidates(turn, options.corner_angle_deg * kPi / 180);
    for (std::size_t c = 3; c <= static_cast<std::size_t>(options.max_star_corners); ++c) {
      const auto counts = best_star(found, turn, c, 0.5 * options.corner_angle_deg * kPi / 180, kMaxCandidates);
      if (!counts) continue;
      const std::pair<std::vector<long>, long> key{counts->s, wrap(counts->first, n)};
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
      seen.push_back(key);
      layouts.push_back(star_layout(*counts, n, false));
      if (options.padding == PatternPadding::kTry && *std::min_element(counts->s.begin(), counts->s.end()) >= 2)
        layouts.push_back(star_layout(*counts, n, true));
    }
    if (options.corner_window == 1) break;
  }
  double area = 0;
  for (std::size_t f = 0; f < task.surface.num_faces(); ++f) {
    const auto* v = task.surface.face_begin(f);
    const auto& p = task.surface.points;
    area += 0.5 * (p[v[1]] - p[v[0]]).cross(p[v[2]] - p[v[0]]).norm();
  }
  if (n >= 4) layouts.push_back(ring_layout(n, options.ring_inner_fraction, area / (out.mean_chord * out.mean_chord)));

  const TriangleBVH surface(task.surface);
  std::optional<Lifted> best;
  std::string reasons;
  for (const Layout& layout : layouts) {
    try {
      Lifted r = lift(task, out, loop, vertex_arc, layout, surface, options);
      if (!best || r.rsd < best->rsd - 1e-12 || (std::abs(r.rsd - best->rsd) <= 1e-12 && r.singularities < best->singularities))
        best = std::move(r);
    } catch (const Error& e) {
      reasons += (reasons.empty() ? "" : "; ") + layout.name + ": " + e.what();
    }
  }
  if (!best)
    throw Error(ErrorKind::kSolver, "wave: no pattern gives a valid mesh (" + (reasons.empty() ? std::string("no candidate") : reasons) + ")");
  return std::move(best->quads);
}

}  // namespace dcquad
