#pragma once
// Equal-arc-length sampling of a curve polyline: where the stitched points of a curve lie, and
// how many segments a curve needs for its chords to stay within a distance of the curve.
// Thread-safety: re-entrant; no global state.

#include <cstddef>
#include <vector>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct ArcPoint {
  std::size_t segment;  // polyline segment (vertex segment -> segment + 1) it lies on
  double t;             // parameter in [0, 1); exactly 0 when it falls on vertex `segment`
  Vec3 position;
};

// segments + 1 points at equal arc length, the first and last at the polyline's ends (the last
// reported as segment = size - 1, t = 0). \pre polyline.size() >= 2, segments >= 1.
std::vector<ArcPoint> sample_equal_arc(const std::vector<Vec3>& polyline, int segments);

// Largest distance from a polyline vertex to the polyline through `samples`.
double sampling_deviation(const std::vector<Vec3>& polyline, const std::vector<ArcPoint>& samples);

// A small n >= 1 such that 2n equal-arc segments (the output edges of a curve with n coarse
// segments) stay within max_deviation of every polyline vertex: n grows by steps of
// max(1, n/4) from 1 until it does, so it is at most 25% above the smallest; capped at max_n.
int min_segments_within(const std::vector<Vec3>& polyline, double max_deviation, int max_n);

}  // namespace dcquad
