#include "core/merge/untangle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/geometry/quad_shape.h"

namespace dcquad {

namespace {

constexpr int kStepLevels = 8;      // pattern-search step halvings
constexpr int kMovesPerLevel = 4;   // accepted steps at one step length before halving
constexpr int kDirections = 8;      // tangent directions tried per step
constexpr int kEscapes = 2;         // relaxations tried after the maximin rounds stall
constexpr double kEscapeFocus = 0.15;  // a relaxation moves the vertices of quads this close to the worst

// The worst quad of a star, and the sum of squared shortfalls below the target (tie-break).
struct StarScore {
  double worst = std::numeric_limits<double>::infinity();
  double shortfall = 0;
};

// The two kinds of round: maximin moves never lower the star's worst quad (so the mesh minimum
// never decreases); relaxing moves lower the star's sum of squared shortfalls, whatever its
// worst quad does, to leave the maximin rounds' local optimum (run() keeps a relaxation only if
// the maximin rounds after it end at a better mesh minimum).
enum class Phase { kMaximin, kRelax };

bool better(const StarScore& a, const StarScore& b, Phase phase) {
  const bool less_shortfall = a.shortfall < b.shortfall * (1 - 1e-6) - 1e-15;
  if (phase == Phase::kRelax) return less_shortfall;
  if (a.worst > b.worst + 1e-9) return true;
  return a.worst >= b.worst && less_shortfall;
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// An input polyline parametrised by arc length.
struct ArcPolyline {
  std::vector<Vec3> points;
  std::vector<double> arc;  // arc[i]: length from points[0] to points[i]

  double length() const { return arc.back(); }
  Vec3 at(double s) const {
    const auto it = std::upper_bound(arc.begin(), arc.end(), s);
    std::size_t i = it == arc.begin() ? 0 : static_cast<std::size_t>(it - arc.begin()) - 1;
    i = std::min(i, points.size() - 2);
    const double len = arc[i + 1] - arc[i];
    const double t = len > 0 ? std::clamp((s - arc[i]) / len, 0.0, 1.0) : 0.0;
    return points[i] + t * (points[i + 1] - points[i]);
  }
  // Arc length of p's closest point on segments [first, end): the first segment within `tol`
  // of p (curve points lie on their polyline), else the closest one.
  std::pair<double, std::size_t> locate(const Vec3& p, std::size_t first, double tol) const {
    double best_d = std::numeric_limits<double>::infinity(), best_s = arc[first];
    std::size_t best_seg = first;
    for (std::size_t i = first; i + 1 < points.size(); ++i) {
      const Vec3 ab = points[i + 1] - points[i];
      const double len2 = ab.squaredNorm();
      const double t = len2 > 0 ? std::clamp((p - points[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const double d = (points[i] + t * ab - p).norm();
      if (d < best_d) {
        best_d = d;
        best_s = arc[i] + t * (arc[i + 1] - arc[i]);
        best_seg = i;
      }
      if (d <= tol) break;
    }
    return {best_s, best_seg};
  }
};

// A curve point that may slide: its curve and its place on it.
struct CurveSlot {
  std::uint32_t curve = 0, index = 0;
};

class Untangler {
 public:
  Untangler(IndexedMesh& mesh, const std::vector<Vec3>& anchors, const std::vector<int>& owner,
            const std::vector<const TriangleBVH*>& surfaces, const std::vector<SlidingCurve>& curves,
            const UntangleOptions& options)
      : mesh_(mesh), pts_(mesh.points), anchors_(anchors), owner_(owner), surfaces_(surfaces), options_(options) {
    build_stars();
    build_curves(curves);
  }

  double mesh_min() const {
    double m = 1;
    for (std::size_t f = 0; f < mesh_.num_faces(); ++f) m = std::min(m, face_sj(static_cast<std::uint32_t>(f)));
    return m;
  }

  void run(UntangleResult& result) {
    run_rounds(Phase::kMaximin, options_.target_scaled_jacobian, result);
    for (int escape = 0; escape < kEscapes; ++escape) {
      const double reached = mesh_min();
      if (reached >= options_.target_scaled_jacobian) break;
      // Only around the worst quads: the rest has settled.
      const double focus = std::min(options_.target_scaled_jacobian, reached + kEscapeFocus);
      const std::vector<Vec3> kept_points = pts_;
      const std::vector<std::vector<double>> kept_arcs = arc_;
      const std::size_t kept_moves = result.moves, kept_curve_moves = result.curve_moves;
      run_rounds(Phase::kRelax, focus, result);
      run_rounds(Phase::kMaximin, focus, result);
      if (mesh_min() > reached + 1e-9) continue;
      pts_ = kept_points;  // the relaxation did not pay: back to the maximin optimum
      arc_ = kept_arcs;
      result.moves = kept_moves;
      result.curve_moves = kept_curve_moves;
      break;
    }
  }

 private:
  // Rounds over the vertices of quads below `focus`, until nothing moves.
  void run_rounds(Phase phase, double focus, UntangleResult& result) {
    phase_ = phase;
    const std::size_t nv = pts_.size();
    std::vector<char> dirty(nv, 1);
    for (int round = 0; round < options_.max_rounds; ++round) {
      std::size_t moved = 0;
      for (std::size_t v = 0; v < nv; ++v) {
        if (!dirty[v] || !movable(v)) continue;
        dirty[v] = 0;
        if (star_score(v).worst >= focus) continue;
        const bool sliding = slot_[v] >= 0;
        if (!(sliding ? optimise_curve_point(v) : optimise_surface_point(v))) continue;
        ++moved;
        ++result.moves;
        if (sliding) ++result.curve_moves;
        for (auto i = vf_off_[v]; i < vf_off_[v + 1]; ++i) {
          const auto* q = mesh_.face_begin(vf_[i]);
          for (int k = 0; k < 4; ++k) dirty[q[k]] = 1;
        }
      }
      ++result.rounds;
      if (moved == 0) break;
    }
  }

  void build_stars() {
    const std::size_t nv = pts_.size(), nf = mesh_.num_faces();
    vf_off_.assign(nv + 1, 0);
    for (std::size_t f = 0; f < nf; ++f) {
      if (mesh_.face_degree(f) != 4) throw Error(ErrorKind::kInvalidInput, "untangle: the mesh must be all-quad");
      for (int k = 0; k < 4; ++k) {
        const std::uint32_t v = mesh_.face_begin(f)[k];
        if (v >= nv) throw Error(ErrorKind::kInvalidInput, "untangle: face index out of range");
        ++vf_off_[v + 1];
      }
    }
    for (std::size_t v = 0; v < nv; ++v) vf_off_[v + 1] += vf_off_[v];
    vf_.resize(vf_off_[nv]);
    std::vector<std::uint32_t> fill(vf_off_.begin(), vf_off_.end() - 1);
    for (std::size_t f = 0; f < nf; ++f)
      for (int k = 0; k < 4; ++k) vf_[fill[mesh_.face_begin(f)[k]]++] = static_cast<std::uint32_t>(f);
  }

  void build_curves(const std::vector<SlidingCurve>& curves) {
    const std::size_t nv = pts_.size();
    slot_.assign(nv, -1);
    std::vector<char> conflict(nv, 0);
    for (std::uint32_t c = 0; c < curves.size(); ++c) {
      const auto& cv = curves[c];
      for (auto v : cv.vertices)
        if (v >= nv) throw Error(ErrorKind::kInvalidInput, "untangle: a curve names vertex " + std::to_string(v));
      if (cv.vertices.size() < 3 || cv.polyline.size() < 2) continue;
      ArcPolyline line;
      line.points = cv.polyline;
      line.arc.assign(line.points.size(), 0);
      for (std::size_t i = 1; i < line.points.size(); ++i)
        line.arc[i] = line.arc[i - 1] + (line.points[i] - line.points[i - 1]).norm();
      if (!(line.length() > 0)) continue;
      // Arc positions of the curve's points, in order; a curve whose points do not follow
      // its polyline (or that has a point off it) does not slide.
      const double tol = 1e-9 * line.length();
      std::vector<double> s(cv.vertices.size(), 0);
      s.back() = line.length();
      std::size_t seg = 0;
      bool ordered = true;
      for (std::size_t k = 1; k + 1 < cv.vertices.size() && ordered; ++k) {
        const auto [at, at_seg] = line.locate(pts_[cv.vertices[k]], seg, tol);
        const double off = (line.at(at) - pts_[cv.vertices[k]]).norm();
        ordered = at > s[k - 1] && at < s.back() && off <= 1e-6 * line.length();
        s[k] = at;
        seg = at_seg;
      }
      if (!ordered) continue;
      const auto id = static_cast<std::uint32_t>(lines_.size());
      lines_.push_back(std::move(line));
      arc_.push_back(std::move(s));
      curve_vertices_.push_back(cv.vertices);
      for (std::uint32_t k = 1; k + 1 < cv.vertices.size(); ++k) {
        const std::uint32_t v = cv.vertices[k];
        if (owner_[v] >= 0) continue;
        if (slot_[v] >= 0) conflict[v] = 1;
        slot_[v] = static_cast<std::int64_t>(slots_.size());
        slots_.push_back({id, k});
      }
    }
    for (std::size_t v = 0; v < nv; ++v)
      if (conflict[v]) slot_[v] = -1;  // interior to two curves: sliding along one breaks the other
  }

  bool movable(std::size_t v) const {
    if (vf_off_[v] == vf_off_[v + 1]) return false;
    return owner_[v] >= 0 || slot_[v] >= 0;
  }

  double face_sj(std::uint32_t f) const {
    const auto* q = mesh_.face_begin(f);
    return quad_scaled_jacobian(pts_[q[0]], pts_[q[1]], pts_[q[2]], pts_[q[3]]);
  }

  StarScore star_score(std::size_t v) const {
    StarScore s;
    for (auto i = vf_off_[v]; i < vf_off_[v + 1]; ++i) {
      const double sj = face_sj(vf_[i]);
      s.worst = std::min(s.worst, sj);
      const double gap = options_.target_scaled_jacobian - sj;
      if (gap > 0) s.shortfall += gap * gap;
    }
    return s;
  }

  // Distance from the vertex's anchor to its incident quads (two triangles each).
  double anchor_distance(std::size_t v) const {
    double best = std::numeric_limits<double>::infinity();
    for (auto i = vf_off_[v]; i < vf_off_[v + 1]; ++i) {
      const auto* q = mesh_.face_begin(vf_[i]);
      for (int t = 0; t < 2; ++t)
        best = std::min(best, closest_point_on_triangle(anchors_[v], pts_[q[0]], pts_[q[1 + t]], pts_[q[2 + t]])
                                  .squared_distance);
    }
    return std::sqrt(best);
  }

  bool within_deviation(std::size_t v, double before) const {
    return options_.max_deviation <= 0 || anchor_distance(v) <= std::max(options_.max_deviation, before);
  }

  // The farthest centre of the vertex's quads from the surface (a surface vertex's quads lie
  // in its own submesh): the quads themselves must stay near the surface, not only the anchor.
  double quad_deviation(std::size_t v, const TriangleBVH& surface) const {
    double worst = 0;
    for (auto i = vf_off_[v]; i < vf_off_[v + 1]; ++i) {
      const auto* q = mesh_.face_begin(vf_[i]);
      const Vec3 centre = 0.25 * (pts_[q[0]] + pts_[q[1]] + pts_[q[2]] + pts_[q[3]]);
      worst = std::max(worst, surface.closest_point(centre).squared_distance);
    }
    return std::sqrt(worst);
  }

  // Pattern search over the tangent plane, candidates projected onto the owner's surface.
  bool optimise_surface_point(std::size_t v) {
    const auto owner = static_cast<std::size_t>(owner_[v]);
    if (owner >= surfaces_.size() || surfaces_[owner] == nullptr || surfaces_[owner]->empty())
      throw Error(ErrorKind::kInvalidInput, "untangle: vertex " + std::to_string(v) + " has no surface");
    const TriangleBVH& surface = *surfaces_[owner];
    Vec3 normal = Vec3::Zero();
    double step = 0;
    int edges = 0;
    for (auto i = vf_off_[v]; i < vf_off_[v + 1]; ++i) {
      const auto* q = mesh_.face_begin(vf_[i]);
      normal += (pts_[q[2]] - pts_[q[0]]).cross(pts_[q[3]] - pts_[q[1]]);
      for (int k = 0; k < 4; ++k)
        if (q[k] == v) {
          step += (pts_[q[(k + 1) % 4]] - pts_[v]).norm();
          ++edges;
        }
    }
    if (!(normal.squaredNorm() > 0) || edges == 0) return false;
    normal.normalize();
    step = 0.5 * step / edges;
    const Vec3 u = normal.unitOrthogonal(), w = normal.cross(u);
    const Vec3 start = pts_[v];
    const double deviation_before = options_.max_deviation > 0 ? anchor_distance(v) : 0;
    const double quads_before = options_.max_deviation > 0 ? quad_deviation(v, surface) : 0;
    StarScore best = star_score(v);
    Vec3 best_pos = start;
    std::optional<std::uint32_t> hint;
    for (int level = 0; level < kStepLevels; ++level, step *= 0.5) {
      for (int repeat = 0; repeat < kMovesPerLevel; ++repeat) {
        const Vec3 from = best_pos;
        bool found = false;
        for (int d = 0; d < kDirections; ++d) {
          const double a = (d + 0.6180339887 * level) * (2 * 3.14159265358979323846 / kDirections);
          const ClosestPoint c = surface.closest_point(from + step * (std::cos(a) * u + std::sin(a) * w), hint);
          hint = c.triangle;
          pts_[v] = c.point;
          const StarScore score = star_score(v);
          if (better(score, best, phase_) && within_deviation(v, deviation_before) &&
              (options_.max_deviation <= 0 ||
               quad_deviation(v, surface) <= std::max(options_.max_deviation, quads_before))) {
            best = score;
            best_pos = c.point;
            found = true;
          }
        }
        pts_[v] = best_pos;
        if (!found) break;
      }
    }
    pts_[v] = best_pos;
    return best_pos != start;
  }

  // The sag of the curve's chords at slot (k-1, k) and (k, k+1) from the polyline between them.
  double chord_sag(const CurveSlot& slot) const {
    const auto& line = lines_[slot.curve];
    const auto& s = arc_[slot.curve];
    const auto& cv = curve_vertices_[slot.curve];
    const Vec3& a = pts_[cv[slot.index - 1]];
    const Vec3& b = pts_[cv[slot.index]];
    const Vec3& c = pts_[cv[slot.index + 1]];
    double sag = 0;
    auto i = static_cast<std::size_t>(std::upper_bound(line.arc.begin(), line.arc.end(), s[slot.index - 1]) -
                                      line.arc.begin());
    for (; i < line.points.size() && line.arc[i] < s[slot.index + 1]; ++i)
      sag = std::max(sag, line.arc[i] <= s[slot.index] ? point_segment_distance(line.points[i], a, b)
                                                       : point_segment_distance(line.points[i], b, c));
    return sag;
  }

  // Search along the curve between the point's neighbours.
  bool optimise_curve_point(std::size_t v) {
    const CurveSlot slot = slots_[static_cast<std::size_t>(slot_[v])];
    const auto& line = lines_[slot.curve];
    auto& s = arc_[slot.curve];
    const double lo = s[slot.index - 1], hi = s[slot.index + 1];
    const double margin = 1e-3 * (hi - lo);
    const double start = s[slot.index];
    const Vec3 start_pos = pts_[v];
    const double deviation_before = options_.max_deviation > 0 ? anchor_distance(v) : 0;
    const double sag_before = options_.max_curve_sag > 0 ? chord_sag(slot) : 0;
    StarScore best = star_score(v);
    double best_s = start;
    double step = 0.25 * (hi - lo);
    auto try_at = [&](double at) {
      s[slot.index] = at;
      pts_[v] = line.at(at);
      const StarScore score = star_score(v);
      return better(score, best, phase_) && within_deviation(v, deviation_before) &&
                     (options_.max_curve_sag <= 0 || chord_sag(slot) <= std::max(sag_before, options_.max_curve_sag))
                 ? std::optional<StarScore>(score)
                 : std::nullopt;
    };
    for (int level = 0; level < kStepLevels + 2; ++level, step *= 0.5) {
      for (int repeat = 0; repeat < kMovesPerLevel; ++repeat) {
        const double from = best_s;
        bool found = false;
        for (const double sign : {-1.0, 1.0}) {
          const double at = std::clamp(from + sign * step, lo + margin, hi - margin);
          if (at == from) continue;
          if (const auto score = try_at(at)) {
            best = *score;
            best_s = at;
            found = true;
          }
        }
        if (!found) break;
      }
    }
    s[slot.index] = best_s;
    pts_[v] = best_s == start ? start_pos : line.at(best_s);
    return best_s != start;
  }

  IndexedMesh& mesh_;
  std::vector<Vec3>& pts_;
  const std::vector<Vec3>& anchors_;
  const std::vector<int>& owner_;
  const std::vector<const TriangleBVH*>& surfaces_;
  const UntangleOptions& options_;
  std::vector<std::uint32_t> vf_off_, vf_;  // vertex -> incident faces (CSR)
  std::vector<ArcPolyline> lines_;          // per sliding curve
  std::vector<std::vector<double>> arc_;    // per sliding curve: arc position of each point
  std::vector<std::vector<std::uint32_t>> curve_vertices_;
  std::vector<CurveSlot> slots_;
  std::vector<std::int64_t> slot_;  // per vertex: index into slots_, or -1
  Phase phase_ = Phase::kMaximin;
};

}  // namespace

UntangleResult untangle_quad_mesh(const IndexedMesh& mesh, const std::vector<Vec3>& anchors,
                                  const std::vector<int>& vertex_owner,
                                  const std::vector<const TriangleBVH*>& surfaces,
                                  const std::vector<SlidingCurve>& curves, const UntangleOptions& options) {
  if (vertex_owner.size() != mesh.num_vertices() || anchors.size() != mesh.num_vertices())
    throw Error(ErrorKind::kInvalidInput, "untangle: one owner and one anchor per vertex expected");
  for (const int o : vertex_owner)
    if (o >= static_cast<int>(surfaces.size()))
      throw Error(ErrorKind::kInvalidInput, "untangle: owner " + std::to_string(o) + " has no surface");
  UntangleResult result;
  result.mesh = mesh;
  Untangler untangler(result.mesh, anchors, vertex_owner, surfaces, curves, options);
  result.min_scaled_jacobian_before = untangler.mesh_min();
  if (options.max_rounds > 0) untangler.run(result);
  result.min_scaled_jacobian_after = untangler.mesh_min();
  return result;
}

}  // namespace dcquad
