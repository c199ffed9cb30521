#include "core/merge/smooth.h"

#include <algorithm>
#include <cmath>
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

// The triangles' counterpart of the quad scaled Jacobian: the minimum over the corners of
// ((e_next x e_prev) . n) / (|e_next| |e_prev|), scaled by 2/sqrt(3) so that an equilateral
// triangle gives 1; n is a fixed reference normal (the triangle's before smoothing), so that a
// folded triangle gives a negative value. A zero-length edge counts 0.
double triangle_scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) {
  const Vec3* p[3] = {&a, &b, &c};
  double worst = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const Vec3 e_next = *p[(i + 1) % 3] - *p[i], e_prev = *p[(i + 2) % 3] - *p[i];
    const double len = e_next.norm() * e_prev.norm();
    worst = std::min(worst, len > 0 ? e_next.cross(e_prev).dot(n) / len : 0.0);
  }
  return worst * 2 / std::sqrt(3.0);
}

// For the untangling, which moves quad vertices only: the quads alone (same vertices), vertices
// of triangles pinned (owner -1), and each sliding curve cut at its pinned points (a pinned
// point becomes a curve end, which never moves).
struct QuadPart {
  IndexedMesh quads;
  std::vector<int> owner;
  std::vector<SlidingCurve> curves;
};

QuadPart quads_only(const IndexedMesh& mesh, const std::vector<int>& vertex_owner,
                    const std::vector<SlidingCurve>& curves) {
  QuadPart part;
  part.quads.points = mesh.points;
  part.owner = vertex_owner;
  std::vector<char> pinned(mesh.num_vertices(), 0);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto* v = mesh.face_begin(f);
    if (mesh.face_degree(f) == 4) {
      part.quads.add_face({v[0], v[1], v[2], v[3]});
    } else {
      for (std::uint32_t k = 0; k < mesh.face_degree(f); ++k) pinned[v[k]] = 1;
    }
  }
  for (std::size_t v = 0; v < pinned.size(); ++v)
    if (pinned[v]) part.owner[v] = -1;
  for (const auto& curve : curves) {
    SlidingCurve piece;
    piece.polyline = curve.polyline;
    for (std::size_t k = 0; k < curve.vertices.size(); ++k) {
      piece.vertices.push_back(curve.vertices[k]);
      if (k + 1 < curve.vertices.size() && k > 0 && pinned[curve.vertices[k]]) {
        part.curves.push_back(piece);
        piece.vertices = {curve.vertices[k]};
      }
    }
    if (piece.vertices.size() >= 2) part.curves.push_back(std::move(piece));
  }
  return part;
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
  bool mixed = false;
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t d = mesh.face_degree(f);
    if (d != 4 && d != 3) throw Error(ErrorKind::kInvalidInput, "smooth: the mesh must have quads and triangles only");
    mixed = mixed || d == 3;
    for (std::uint32_t k = 0; k < d; ++k) ++vf_off[mesh.face_begin(f)[k] + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) vf_off[v + 1] += vf_off[v];
  vf.resize(vf_off[nv]);
  {
    std::vector<std::uint32_t> fill(vf_off.begin(), vf_off.end() - 1);
    for (std::size_t f = 0; f < nf; ++f)
      for (std::uint32_t k = 0; k < mesh.face_degree(f); ++k)
        vf[fill[mesh.face_begin(f)[k]]++] = static_cast<std::uint32_t>(f);
  }
  // Triangles (quad-dominant meshes) are judged against their normal before smoothing.
  std::vector<Vec3> reference_normal(mixed ? nf : 0, Vec3::Zero());
  for (std::size_t f = 0; mixed && f < nf; ++f) {
    const auto* t = mesh.face_begin(f);
    if (mesh.face_degree(f) != 3) continue;
    const Vec3 n = (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
    if (n.norm() > 0) reference_normal[f] = n.normalized();
  }
  auto face_sj = [&](std::uint32_t f) {
    const auto* q = result.mesh.face_begin(f);
    if (result.mesh.face_degree(f) == 3)
      return triangle_scaled_jacobian(pts[q[0]], pts[q[1]], pts[q[2]], reference_normal[f]);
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
  // Distance from the vertex's original position to its incident faces (a quad is two triangles).
  auto original_distance = [&](std::size_t v) {
    double best = std::numeric_limits<double>::infinity();
    for (auto i = vf_off[v]; i < vf_off[v + 1]; ++i) {
      const auto* q = result.mesh.face_begin(vf[i]);
      const int fans = static_cast<int>(result.mesh.face_degree(vf[i])) - 2;
      for (int t = 0; t < fans; ++t) {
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
      // Centroid of the edge neighbours (each appears in two incident faces).
      Vec3 c = Vec3::Zero();
      int count = 0;
      for (auto i = vf_off[v]; i < vf_off[v + 1]; ++i) {
        const auto* q = result.mesh.face_begin(vf[i]);
        const std::uint32_t d = result.mesh.face_degree(vf[i]);
        for (std::uint32_t k = 0; k < d; ++k)
          if (q[k] == v) {
            c += pts[q[(k + 1) % d]] + pts[q[(k + d - 1) % d]];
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
  if (!mixed) {
    UntangleResult untangled = untangle_quad_mesh(result.mesh, original, vertex_owner, surfaces, curves, untangle);
    result.mesh = std::move(untangled.mesh);
    result.untangled += untangled.moves;
    result.curve_moves += untangled.curve_moves;
    return result;
  }
  const QuadPart part = quads_only(result.mesh, vertex_owner, curves);
  UntangleResult untangled = untangle_quad_mesh(part.quads, original, part.owner, surfaces, part.curves, untangle);
  result.mesh.points = std::move(untangled.mesh.points);
  result.untangled += untangled.moves;
  result.curve_moves += untangled.curve_moves;
  return result;
}

}  // namespace dcquad
