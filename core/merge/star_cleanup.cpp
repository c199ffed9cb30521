#include "core/merge/star_cleanup.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/mesh/edge_key.h"

namespace dcquad {
namespace {

using Quad = std::array<std::uint32_t, 4>;

// The quad rotated so that it starts at v (v must be one of its corners).
Quad starting_at(const Quad& q, std::uint32_t v) {
  int k = 0;
  while (q[static_cast<std::size_t>(k)] != v) ++k;
  return {q[static_cast<std::size_t>(k)], q[static_cast<std::size_t>((k + 1) % 4)],
          q[static_cast<std::size_t>((k + 2) % 4)], q[static_cast<std::size_t>((k + 3) % 4)]};
}

class Cleaner {
 public:
  Cleaner(SubmeshQuads& part, const StarCleanupOptions& options) : part_(part), options_(options) {
    alive_.assign(part.quads.size(), 1);
    incident_.resize(part.points.size());
    for (std::size_t f = 0; f < part.quads.size(); ++f) add_quad(f);
  }

  StarCleanupResult run() {
    StarCleanupResult result;
    for (int pass = 0; pass < options_.max_passes; ++pass) {
      bool changed = false;
      for (std::uint32_t v = 0; v < part_.points.size(); ++v) {
        if (part_.global_id[v] >= 0 || removed_point(v)) continue;
        const std::size_t valence = incident_[v].size();
        if (valence == 2 && try_valence2(v, result)) changed = true;
        if (valence == 3 && try_valence3(v, result)) changed = true;
      }
      if (!changed) break;
    }
    compact();
    return result;
  }

 private:
  double sj(const Quad& q) const {
    const auto& p = part_.points;
    return quad_scaled_jacobian(p[q[0]], p[q[1]], p[q[2]], p[q[3]]);
  }
  bool removed_point(std::uint32_t v) const { return incident_[v].empty(); }

  void add_quad(std::size_t f) {
    const Quad& q = part_.quads[f];
    for (int k = 0; k < 4; ++k) {
      incident_[q[static_cast<std::size_t>(k)]].push_back(f);
      ++edges_[edge_key(q[static_cast<std::size_t>(k)], q[static_cast<std::size_t>((k + 1) % 4)])];
    }
  }
  void remove_quad(std::size_t f) {
    const Quad& q = part_.quads[f];
    for (int k = 0; k < 4; ++k) {
      auto& inc = incident_[q[static_cast<std::size_t>(k)]];
      inc.erase(std::find(inc.begin(), inc.end(), f));
      const auto e = edges_.find(edge_key(q[static_cast<std::size_t>(k)], q[static_cast<std::size_t>((k + 1) % 4)]));
      if (--e->second == 0) edges_.erase(e);
    }
    alive_[f] = 0;
  }
  // Replaces the star's quads (`old`) by `fresh`, which reuse the first old slots.
  void replace(const std::vector<std::size_t>& old, const std::vector<Quad>& fresh) {
    for (auto f : old) remove_quad(f);
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      part_.quads[old[i]] = fresh[i];
      alive_[old[i]] = 1;
      add_quad(old[i]);
    }
  }
  double star_worst(const std::vector<std::size_t>& star) const {
    double worst = 1;
    for (auto f : star) worst = std::min(worst, sj(part_.quads[f]));
    return worst;
  }
  bool try_valence2(std::uint32_t v, StarCleanupResult& result) {
    const std::vector<std::size_t> star = incident_[v];
    const double before = star_worst(star);
    if (before > options_.max_scaled_jacobian) return false;
    const Quad q1 = starting_at(part_.quads[star[0]], v), q2 = starting_at(part_.quads[star[1]], v);
    // q1 = (v, a, b, c), q2 = (v, c, d, a): the outline is (a, b, c, d).
    if (q2[1] != q1[3] || q2[3] != q1[1]) return false;
    const Quad merged{q1[1], q1[2], q1[3], q2[2]};
    if (merged[1] == merged[3]) return false;  // the two quads are the same outline
    const double after = sj(merged);
    if (!(after > before)) return false;
    replace({star[0], star[1]}, {merged});
    ++result.removed_valence2;
    result.worst_before = std::min(result.worst_before, before);
    result.worst_after = std::min(result.worst_after, after);
    return true;
  }

  bool try_valence3(std::uint32_t v, StarCleanupResult& result) {
    const std::vector<std::size_t> star = incident_[v];
    const double before = star_worst(star);
    if (before > options_.max_scaled_jacobian) return false;
    // Order the star around v: (v, a, b, c), then the quad starting (v, c, ...), then (v, e, ...).
    std::array<Quad, 3> q{starting_at(part_.quads[star[0]], v), {}, {}};
    std::array<std::size_t, 3> slot{star[0], 0, 0};
    for (int i = 1; i < 3; ++i) {
      bool found = false;
      for (auto f : star) {
        const Quad r = starting_at(part_.quads[f], v);
        if (r[1] == q[static_cast<std::size_t>(i - 1)][3]) {
          q[static_cast<std::size_t>(i)] = r;
          slot[static_cast<std::size_t>(i)] = f;
          found = true;
          break;
        }
      }
      if (!found) return false;  // not a disc star (cannot happen inside a manifold submesh)
    }
    if (q[2][3] != q[0][1]) return false;
    const std::array<std::uint32_t, 6> h{q[0][1], q[0][2], q[0][3], q[1][2], q[1][3], q[2][2]};
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (h[static_cast<std::size_t>(i)] == h[static_cast<std::size_t>(j)]) return false;
    double best = -2;
    std::array<Quad, 2> chosen{};
    for (int d = 0; d < 3; ++d) {
      const auto at = [&](int k) { return h[static_cast<std::size_t>((d + k) % 6)]; };
      if (edges_.count(edge_key(at(0), at(3))) != 0) continue;  // the diagonal exists elsewhere
      const Quad x{at(0), at(1), at(2), at(3)}, y{at(3), at(4), at(5), at(0)};
      const double worst = std::min(sj(x), sj(y));
      if (worst > best) {
        best = worst;
        chosen = {x, y};
      }
    }
    if (!(best > before)) return false;
    replace({slot[0], slot[1], slot[2]}, {chosen[0], chosen[1]});
    ++result.removed_valence3;
    result.worst_before = std::min(result.worst_before, before);
    result.worst_after = std::min(result.worst_after, best);
    return true;
  }

  // Drops the removed quads and points, keeping the order of the others.
  void compact() {
    std::vector<Quad> quads;
    for (std::size_t f = 0; f < part_.quads.size(); ++f)
      if (alive_[f]) quads.push_back(part_.quads[f]);
    std::vector<std::uint32_t> index(part_.points.size(), 0);
    std::vector<Vec3> points;
    std::vector<std::int64_t> global;
    for (std::uint32_t v = 0; v < part_.points.size(); ++v) {
      if (part_.global_id[v] < 0 && removed_point(v)) continue;
      index[v] = static_cast<std::uint32_t>(points.size());
      points.push_back(part_.points[v]);
      global.push_back(part_.global_id[v]);
    }
    for (auto& q : quads)
      for (auto& u : q) u = index[u];
    part_.quads = std::move(quads);
    part_.points = std::move(points);
    part_.global_id = std::move(global);
  }

  SubmeshQuads& part_;
  const StarCleanupOptions& options_;
  std::vector<char> alive_;
  std::vector<std::vector<std::size_t>> incident_;
  std::unordered_map<std::uint64_t, int> edges_;  // undirected edge -> quads using it
};

}  // namespace

StarCleanupResult remove_folded_stars(SubmeshQuads& part, const StarCleanupOptions& options) {
  if (options.max_passes < 1) throw Error(ErrorKind::kInvalidInput, "star cleanup: max_passes must be >= 1");
  if (!(options.max_scaled_jacobian >= -1 && options.max_scaled_jacobian <= 1))
    throw Error(ErrorKind::kInvalidInput, "star cleanup: max_scaled_jacobian must be in [-1, 1]");
  if (!part.triangles.empty())
    throw Error(ErrorKind::kInvalidInput, "star cleanup: the submesh has triangles (quad-dominant)");
  if (part.global_id.size() != part.points.size())
    throw Error(ErrorKind::kInvalidInput, "star cleanup: global ids and points differ in size");
  for (const auto& q : part.quads)
    for (auto u : q)
      if (u >= part.points.size())
        throw Error(ErrorKind::kInvalidInput, "star cleanup: a quad names point " + std::to_string(u) + " of " +
                                                  std::to_string(part.points.size()));
  return Cleaner(part, options).run();
}

}  // namespace dcquad
