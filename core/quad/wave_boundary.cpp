#include "core/quad/wave_boundary.h"

#include <algorithm>
#include <limits>
#include <string>
#include <unordered_map>

#include "core/error.h"

namespace dcquad {
namespace {

[[noreturn]] void invalid(const std::string& why) { throw Error(ErrorKind::kInvalidInput, "wave: " + why); }

}  // namespace

double WaveOutputBoundary::index_of(double s) const {
  if (s < arc[0]) s += length;
  const std::size_t n = arc.size();
  std::size_t k = static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
  k = k == 0 ? 0 : k - 1;
  const double next = k + 1 < n ? arc[k + 1] : arc[0] + length;
  return static_cast<double>(k) + std::clamp((s - arc[k]) / (next - arc[k]), 0.0, 1.0);
}

WaveOutputBoundary wave_output_boundary(const SubmeshTask& task, const std::vector<std::uint32_t>& loop,
                                        const std::vector<double>& vertex_arc, double length) {
  WaveOutputBoundary out;
  out.length = length;
  const auto& samples = task.loops[0];
  const std::size_t n = loop.size();
  std::unordered_map<std::uint32_t, std::size_t> position;
  for (std::size_t i = 0; i < n; ++i) position[loop[i]] = i;
  auto sample_arc = [&](const BoundarySample& s) {
    const auto from = position.find(s.from), to = position.find(s.to);
    if (from == position.end() || to == position.end() || loop[(from->second + 1) % n] != s.to)
      invalid("sample " + std::to_string(s.point.global_id) + " is not on a boundary edge in loop order");
    return vertex_arc[s.from] + s.t * (task.surface.points[s.to] - task.surface.points[s.from]).norm();
  };
  // The closest point of the loop to p between arc positions lo and hi (unwrapped), as an arc.
  auto project = [&](const Vec3& p, double lo, double hi) {
    double best = std::numeric_limits<double>::max(), best_arc = 0.5 * (lo + hi);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t a = loop[i], b = loop[(i + 1) % n];
      const Vec3 ab = task.surface.points[b] - task.surface.points[a];
      const double len = ab.norm();
      if (len <= 0) continue;
      const double t = std::clamp((p - task.surface.points[a]).dot(ab) / (len * len), 0.0, 1.0);
      double s = vertex_arc[a] + t * len;
      while (s < lo) s += length;
      if (s > hi) continue;
      const double d = (task.surface.points[a] + t * ab - p).squaredNorm();
      if (d < best) best = d, best_arc = s;
    }
    return best_arc;
  };
  const std::size_t g = samples.size();
  std::vector<double> sample_pos(g);
  for (std::size_t k = 0; k < g; ++k) {
    sample_pos[k] = sample_arc(samples[k]);
    if (k > 0)
      while (sample_pos[k] <= sample_pos[k - 1]) sample_pos[k] += length;
  }
  if (g > 1 && sample_pos[g - 1] >= sample_pos[0] + length) invalid("the samples do not run once around the loop");
  for (std::size_t k = 0; k < g; ++k) {
    const double next = k + 1 < g ? sample_pos[k + 1] : sample_pos[0] + length;
    out.points.push_back(samples[k].point);
    out.arc.push_back(sample_pos[k]);
    out.points.push_back(task.midpoints[0][k]);
    out.arc.push_back(project(task.midpoints[0][k].position, sample_pos[k], next));
    if (!(out.arc.back() > sample_pos[k] && out.arc.back() < next))
      invalid("midpoint " + std::to_string(task.midpoints[0][k].global_id) + " is not between its samples");
  }
  double chord = 0;
  for (std::size_t k = 0; k < out.points.size(); ++k)
    chord += (out.points[(k + 1) % out.points.size()].position - out.points[k].position).norm();
  out.mean_chord = chord / static_cast<double>(out.points.size());
  return out;
}

}  // namespace dcquad
