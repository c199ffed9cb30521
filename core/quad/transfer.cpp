#include "core/quad/transfer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include <Eigen/LU>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/geometry/triangle_bvh.h"

namespace dcquad {
namespace {

[[noreturn]] void fail(ErrorKind kind, const std::string& what) { throw Error(kind, "transfer_quads: " + what); }

// The boundary loops of a quad mesh (a quad on the left of each edge), each from its lowest vertex.
std::vector<std::vector<std::uint32_t>> quad_boundary_loops(const SubmeshQuads& quads) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& q : quads.quads)
    for (int k = 0; k < 4; ++k) {
      if (q[k] >= quads.points.size()) fail(ErrorKind::kInvalidInput, "a quad names a point out of range");
      ++directed[{q[k], q[(k + 1) % 4]}];
    }
  std::map<std::uint32_t, std::uint32_t> next;
  for (const auto& [edge, count] : directed) {
    if (directed.count({edge.second, edge.first})) continue;
    if (count > 1 || !next.emplace(edge.first, edge.second).second)
      fail(ErrorKind::kInvalidInput, "the representative's boundary is not a set of simple loops");
  }
  std::vector<std::vector<std::uint32_t>> loops;
  std::map<std::uint32_t, bool> seen;
  for (const auto& [v0, unused] : next) {
    if (seen[v0]) continue;
    loops.emplace_back();
    std::uint32_t v = v0;
    do {
      seen[v] = true;
      loops.back().push_back(v);
      auto it = next.find(v);
      if (it == next.end() || loops.back().size() > next.size())
        fail(ErrorKind::kInvalidInput, "the representative's boundary does not close");
      v = it->second;
    } while (v != v0);
  }
  return loops;
}

}  // namespace

SubmeshQuads transfer_quads(const SubmeshQuads& representative, const RigidTransform& transform,
                            const SubmeshTask& instance, const TransferOptions& options) {
  const Eigen::Matrix3d& r = transform.rotation;
  if (!r.allFinite() || !transform.translation.allFinite() ||
      (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-6 || r.determinant() <= 0)
    fail(ErrorKind::kInvalidInput, "the transform is not a proper rigid motion");
  if (!(options.max_jacobian_loss >= 0)) fail(ErrorKind::kInvalidInput, "max_jacobian_loss below 0");
  if (!(options.snap_tolerance > 0 && options.snap_tolerance <= 1))
    fail(ErrorKind::kInvalidInput, "snap_tolerance outside (0, 1]");
  if (representative.global_id.size() != representative.points.size())
    fail(ErrorKind::kInvalidInput, "the representative has no global id per point");
  if (instance.midpoints.size() != instance.loops.size())
    fail(ErrorKind::kInvalidInput, "the instance has not one midpoint list per loop");

  const auto rep_loops = quad_boundary_loops(representative);
  if (rep_loops.size() != instance.loops.size())
    fail(ErrorKind::kInvalidInput, "the instance has " + std::to_string(instance.loops.size()) +
                                       " boundary loops, the representative " + std::to_string(rep_loops.size()));
  std::vector<Vec3> moved(representative.points.size());
  for (std::size_t v = 0; v < moved.size(); ++v) moved[v] = transform.apply(representative.points[v]);

  // The instance's output boundary per loop (samples and midpoints interleaved), and its scale.
  std::vector<std::vector<SharedPoint>> out(instance.loops.size());
  double edge_sum = 0;
  std::size_t edge_count = 0;
  for (std::size_t l = 0; l < instance.loops.size(); ++l) {
    if (instance.midpoints[l].size() != instance.loops[l].size())
      fail(ErrorKind::kInvalidInput, "instance loop " + std::to_string(l) + " has not one midpoint per gap");
    for (std::size_t k = 0; k < instance.loops[l].size(); ++k) {
      out[l].push_back(instance.loops[l][k].point);
      out[l].push_back(instance.midpoints[l][k]);
    }
    for (std::size_t k = 0; k < out[l].size(); ++k, ++edge_count)
      edge_sum += (out[l][(k + 1) % out[l].size()].position - out[l][k].position).norm();
  }
  const double tolerance = options.snap_tolerance * (edge_count > 0 ? edge_sum / static_cast<double>(edge_count) : 0);

  SubmeshQuads result;
  result.points.resize(moved.size());
  result.global_id.assign(moved.size(), -1);
  std::vector<bool> snapped(moved.size(), false), used(rep_loops.size(), false);
  for (std::size_t l = 0; l < out.size(); ++l) {
    if (out[l].empty()) fail(ErrorKind::kInvalidInput, "instance loop " + std::to_string(l) + " has no sample");
    // The representative's boundary point nearest to the instance's sample 0.
    double best = std::numeric_limits<double>::max();
    std::size_t best_loop = 0, best_at = 0;
    for (std::size_t rl = 0; rl < rep_loops.size(); ++rl)
      for (std::size_t i = 0; i < rep_loops[rl].size(); ++i) {
        const double d = (moved[rep_loops[rl][i]] - out[l][0].position).norm();
        if (d < best) best = d, best_loop = rl, best_at = i;
      }
    const auto& loop = rep_loops[best_loop];
    if (used[best_loop] || loop.size() != out[l].size())
      fail(ErrorKind::kInvalidInput, "instance loop " + std::to_string(l) + " has " + std::to_string(out[l].size()) +
                                         " output edges, the representative's " + std::to_string(loop.size()) +
                                         ": re-mesh this instance");
    used[best_loop] = true;
    for (std::size_t k = 0; k < out[l].size(); ++k) {
      const std::uint32_t v = loop[(best_at + k) % loop.size()];
      if ((moved[v] - out[l][k].position).norm() > tolerance)
        fail(ErrorKind::kInvalidInput, "instance loop " + std::to_string(l) + ": boundary point " + std::to_string(k) +
                                           " does not land on its sample: re-mesh this instance");
      result.points[v] = out[l][k].position;
      result.global_id[v] = out[l][k].global_id;
      snapped[v] = true;
    }
  }

  const TriangleBVH surface(instance.surface);
  if (surface.empty()) fail(ErrorKind::kInvalidInput, "the instance has no surface");
  for (std::size_t v = 0; v < moved.size(); ++v) {
    if (snapped[v]) continue;
    if (representative.global_id[v] >= 0)
      fail(ErrorKind::kInvalidInput, "a shared point of the representative is not on its boundary");
    result.points[v] = surface.closest_point(moved[v]).point;
  }
  result.quads = representative.quads;
  for (std::size_t q = 0; q < result.quads.size(); ++q) {
    const auto& f = result.quads[q];
    const Vec3 &a = result.points[f[0]], &b = result.points[f[1]], &c = result.points[f[2]], &d = result.points[f[3]];
    const double sj = quad_scaled_jacobian(a, b, c, d);
    const auto& o = representative.quads[q];
    const double original = quad_scaled_jacobian(representative.points[o[0]], representative.points[o[1]],
                                                 representative.points[o[2]], representative.points[o[3]]);
    const double bound = std::min(options.min_scaled_jacobian, original - options.max_jacobian_loss);
    if (!(sj > bound))
      fail(ErrorKind::kSolver, "quad " + std::to_string(q) + " has scaled Jacobian " + std::to_string(sj));
    const ClosestPoint at = surface.closest_point(0.25 * (a + b + c + d));
    const std::uint32_t face = surface.triangle_to_face(at.triangle);
    const std::uint32_t* t = instance.surface.face_begin(face);
    const Vec3 normal = (instance.surface.points[t[1]] - instance.surface.points[t[0]])
                            .cross(instance.surface.points[t[2]] - instance.surface.points[t[0]]);
    if ((c - a).cross(d - b).dot(normal) <= 0) fail(ErrorKind::kSolver, "quad " + std::to_string(q) + " faces against the surface");
  }
  result.method = "transfer";
  return result;
}

}  // namespace dcquad
