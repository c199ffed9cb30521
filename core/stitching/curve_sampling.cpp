#include "core/stitching/curve_sampling.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/geometry/triangle_bvh.h"

namespace dcquad {
namespace {

std::vector<double> cumulative_length(const std::vector<Vec3>& polyline) {
  std::vector<double> cum(polyline.size(), 0);
  for (std::size_t i = 1; i < polyline.size(); ++i) cum[i] = cum[i - 1] + (polyline[i] - polyline[i - 1]).norm();
  return cum;
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

std::vector<ArcPoint> sample_equal_arc(const std::vector<Vec3>& polyline, int segments) {
  if (polyline.size() < 2 || segments < 1) throw Error(ErrorKind::kInternal, "sample_equal_arc: bad arguments");
  const std::vector<double> cum = cumulative_length(polyline);
  std::vector<ArcPoint> out;
  out.reserve(segments + 1);
  out.push_back({0, 0, polyline.front()});
  std::size_t j = 0;
  for (int k = 1; k < segments; ++k) {
    const double s = cum.back() * k / segments;
    while (j + 2 < polyline.size() && cum[j + 1] <= s) ++j;
    const double len = cum[j + 1] - cum[j];
    double t = len > 0 ? std::clamp((s - cum[j]) / len, 0.0, 1.0) : 0.0;
    if (t < 1e-12) t = 0;
    if (t > 1 - 1e-12 && j + 2 < polyline.size()) {
      ++j;
      t = 0;
    }
    out.push_back({j, t, t == 0 ? polyline[j] : Vec3((1 - t) * polyline[j] + t * polyline[j + 1])});
  }
  out.push_back({polyline.size() - 1, 0, polyline.back()});
  return out;
}

double sampling_deviation(const std::vector<Vec3>& polyline, const std::vector<ArcPoint>& samples) {
  // Vertex i lies (by arc length) between the samples whose segments bracket it.
  double worst = 0;
  std::size_t k = 0;
  for (std::size_t i = 1; i + 1 < polyline.size(); ++i) {
    while (k + 2 < samples.size() && samples[k + 1].segment < i) ++k;
    double d = point_segment_distance(polyline[i], samples[k].position, samples[k + 1].position);
    if (k + 2 < samples.size())
      d = std::min(d, point_segment_distance(polyline[i], samples[k + 1].position, samples[k + 2].position));
    worst = std::max(worst, d);
  }
  return worst;
}

int min_segments_within(const std::vector<Vec3>& polyline, double max_deviation, int max_n) {
  int n = 1;
  while (n < max_n && sampling_deviation(polyline, sample_equal_arc(polyline, 2 * n)) > max_deviation)
    n = std::min(max_n, std::max(n + 1, n * 5 / 4));
  return n;
}

}  // namespace dcquad
