#include "core/merge/smooth.h"

#include <algorithm>
#include <limits>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/merge/untangle.h"

namespace dcquad {

namespace {

// Closest point on polyline segments [first, last) to p; returns the point and its segment.
std::pair<Vec3, std::size_t> closest_on_polyline(const std::vector<Vec3>& line, const Vec3& p, std::size_t first,
                                                 std::size_t last) {
  Vec3 best = line[first];
  std::size_t best_seg = first;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = first; i < last; ++i) {
    const Vec3 ab = line[i + 1] - line[i];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - line[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec3 q = line[i] + t * ab;
    const double d = (q - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = q;
      best_seg = i;
    }
  }
  return {best, best_seg};
}

}  // namespace

SmoothResult smooth_quad_mesh(const IndexedMesh& mesh, const std::vector<int>& vertex_owner,
                              const std::vector<const TriangleBVH*>& surfaces, const SmoothOptions& options,
                              const std::vector<SlidingCurve>& curves) {
  if (vertex_owner.size() != mesh.num_vertices())
    throw Error(ErrorKind::kInvalidInput, "smooth: one owner per vertex expected");
  SmoothResult result;
  result.mesh = mesh;
  auto& pts = result.mesh.points;
  const std::size_t nv = mesh.num_vertices(), nf = mesh.num_faces();
  // Vertex -> incident faces and neighbours (CSR).
  std::vector<std::uint32_t> vf_off(nv + 1, 0), vf;
  for (std::size_t f = 0; f < nf; ++f) {
    if (mesh.face_degree(f) != 4) throw Error(ErrorKind::kInvalidInput, "smooth: the mesh must be all-quad");
    for (int k = 0; k < 4; ++k) ++vf_off[mesh.face_begin(f)[k] + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) vf_off[v + 1] += vf_off[v];
  vf.resize(vf_off[nv]);
  {
    std::vector<std::uint32_t> fill(vf_off.begin(), vf_off.end() - 1);
    for (std::size_t f = 0; f < nf; ++f)
      for (int k = 0; k < 4; ++k) vf[fill[mesh.face_begin(f)[k]]++] = static_cast<std::uint32_t>(f);
  }
  auto face_sj = [&](std::uint32_t f) {
    const auto* q = result.mesh.face_begin(f);
    return quad_scaled_jacobian(pts[q[0]], pts[q[1]], pts[q[2]], pts[q[3]]);
  };
  auto min_sj_around = [&](std::size_t v) {
    double m = std::numeric_limits<double>::infinity();
    for (auto i = vf_off[v]; i < vf_off[v + 1]; ++i) m = std::min(m, face_sj(vf[i]));
    return m;
  };
  // The quality guard, quad by quad: no incident quad may end below min(its value before,
  // min_scaled_jacobian). (A guard on the star's minimum alone lets a good quad sink to the
  // level of a folded neighbour, and the star settle at a negative minimum.)
  std::vector<double> star_before;
  auto record_star = [&](std::size_t v) {
    star_before.clear();
    for (auto i = vf_off[v]; i < vf_off[v + 1]; ++i) star_before.push_back(face_sj(vf[i]));
  };
  auto star_kept = [&](std::size_t v) {
    for (auto i = vf_off[v]; i < vf_off[v + 1]; ++i)
      if (face_sj(vf[i]) < std::min(star_before[i - vf_off[v]], options.min_scaled_jacobian)) return false;
    return true;
  };
  const std::vector<Vec3> original = mesh.points;
  // Distance from the vertex's original position to its incident quads (two triangles each).
  auto original_distance = [&](std::size_t v) {
    double best = std::numeric_limits<double>::infinity();
    for (auto i = vf_off[v]; i < vf_off[v + 1]; ++i) {
      const auto* q = result.mesh.face_begin(vf[i]);
      for (int t = 0; t < 2; ++t) {
        const auto c = closest_point_on_triangle(original[v], pts[q[0]], pts[q[1 + t]], pts[q[2 + t]]);
        best = std::min(best, c.squared_distance);
      }
    }
    return std::sqrt(best);
  };
  // Where each sliding curve point is: its curve, its place, and its polyline segment.
  struct CurveSlot {
    std::uint32_t curve, index;
    std::size_t segment;
  };
  std::vector<CurveSlot> slots;
  std::vector<std::vector<std::size_t>> segment_of(curves.size());  // per curve point: its segment
  for (std::uint32_t c = 0; c < curves.size(); ++c) {
    const auto& cv = curves[c];
    if (cv.vertices.size() < 3 || cv.polyline.size() < 2) continue;
    segment_of[c].assign(cv.vertices.size(), 0);
    segment_of[c].back() = cv.polyline.size() - 1;
    for (std::uint32_t k = 1; k + 1 < cv.vertices.size(); ++k) {
      const std::size_t seg = closest_on_polyline(cv.polyline, pts[cv.vertices[k]], 0, cv.polyline.size() - 1).second;
      segment_of[c][k] = seg;
      slots.push_back({c, k, seg});
    }
  }
  auto point_segment = [](const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
  };
  // How far the polyline between curve points k-1 and k+1 strays from the two edges at k.
  auto chord_sag = [&](const CurveSlot& slot) {
    const auto& cv = curves[slot.curve];
    const Vec3& a = pts[cv.vertices[slot.index - 1]];
    const Vec3& b = pts[cv.vertices[slot.index]];
    const Vec3& c = pts[cv.vertices[slot.index + 1]];
    double sag = 0;
    for (std::size_t i = segment_of[slot.curve][slot.index - 1] + 1; i <= segment_of[slot.curve][slot.index + 1]; ++i)
      sag = std::max(sag, std::min(point_segment(cv.polyline[i], a, b), point_segment(cv.polyline[i], b, c)));
    return sag;
  };
  auto slide = [&](CurveSlot& slot) {
    const auto& cv = curves[slot.curve];
    const std::uint32_t v = cv.vertices[slot.index];
    const Vec3 mid = 0.5 * (pts[cv.vertices[slot.index - 1]] + pts[cv.vertices[slot.index + 1]]);
    const Vec3 target = pts[v] + options.lambda * (mid - pts[v]);
    // Search the polyline near the current segment (a few output edges' worth of segments).
    const std::size_t segments = cv.polyline.size() - 1;
    const std::size_t window = 2 + 2 * segments / (cv.vertices.size() - 1);
    const std::size_t first = slot.segment > window ? slot.segment - window : 0;
    const std::size_t last = std::min(segments, slot.segment + window + 1);
    const auto [q, seg] = closest_on_polyline(cv.polyline, target, first, last);
    const Vec3 old = pts[v];
    record_star(v);
    const double sag_before = options.max_curve_sag > 0 ? chord_sag(slot) : 0;
    pts[v] = q;
    if (star_kept(v) &&
        (options.max_deviation <= 0 || original_distance(v) <= options.max_deviation) &&
        (options.max_curve_sag <= 0 || chord_sag(slot) <= std::max(sag_before, options.max_curve_sag))) {
      slot.segment = seg;
      segment_of[slot.curve][slot.index] = seg;
      ++result.moves;
      ++result.curve_moves;
    } else {
      pts[v] = old;
      ++result.rejected;
    }
  };
  for (int it = 0; it < options.iterations; ++it) {
    for (auto& slot : slots) slide(slot);
    for (std::size_t v = 0; v < nv; ++v) {
      const int owner = vertex_owner[v];
      if (owner < 0 || vf_off[v] == vf_off[v + 1]) continue;
      // Centroid of the edge neighbours (each appears in two incident quads).
      Vec3 c = Vec3::Zero();
      int count = 0;
      for (auto i = vf_off[v]; i < vf_off[v + 1]; ++i) {
        const auto* q = result.mesh.face_begin(vf[i]);
        for (int k = 0; k < 4; ++k)
          if (q[k] == v) {
            c += pts[q[(k + 1) % 4]] + pts[q[(k + 3) % 4]];
            count += 2;
          }
      }
      const Vec3 old = pts[v];
      const double before = min_sj_around(v);
      record_star(v);
      const Vec3 target = old + options.lambda * (c / count - old);
      auto near_anchor = [&] { return options.max_deviation <= 0 || original_distance(v) <= options.max_deviation; };
      pts[v] = surfaces[owner]->closest_point(target).point;
      if (star_kept(v) && near_anchor()) {
        ++result.moves;
        continue;
      }
      // Untangling: a folded or flat quad whose projected move fails may still improve by the
      // plain (unprojected) move, if that stays within max_deviation of the surface.
      pts[v] = target;
      const bool near_surface = options.max_deviation > 0 &&
                                surfaces[owner]->closest_point(target).squared_distance <=
                                    options.max_deviation * options.max_deviation;
      if (before < options.min_scaled_jacobian && near_surface && min_sj_around(v) >= before + 1e-9 && near_anchor()) {
        ++result.moves;
        ++result.untangled;
        continue;
      }
      pts[v] = old;
      ++result.rejected;
    }
  }
  // Untangling: vertices of quads still below min_scaled_jacobian move to where their worst
  // quad is best (core/merge/untangle.h), against the same anchors and bounds.
  UntangleOptions untangle;
  untangle.target_scaled_jacobian = options.min_scaled_jacobian;
  untangle.max_rounds = options.untangle_rounds;
  untangle.max_deviation = options.max_deviation;
  untangle.max_curve_sag = options.max_curve_sag;
  UntangleResult untangled = untangle_quad_mesh(result.mesh, original, vertex_owner, surfaces, curves, untangle);
  result.mesh = std::move(untangled.mesh);
  result.untangled += untangled.moves;
  result.curve_moves += untangled.curve_moves;
  return result;
}

}  // namespace dcquad
