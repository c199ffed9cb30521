#include "core/stitching/stitching.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace dcquad {

StitchingResult solve_stitching(const StitchingInput& input, const StitchingOptions& options) {
  if (!(input.edge_length > 0)) throw Error(ErrorKind::kInvalidInput, "stitching: edge length must be positive");
  if (input.curve_closed.size() != input.curve_lengths.size() ||
      (!input.min_segments.empty() && input.min_segments.size() != input.curve_lengths.size()))
    throw Error(ErrorKind::kInvalidInput, "stitching: one closed flag (and minimum) per curve expected");
  const std::size_t n_curves = input.curve_lengths.size();
  std::vector<double> target(n_curves), weight(n_curves);
  std::vector<int> n(n_curves);
  for (std::size_t c = 0; c < n_curves; ++c) {
    target[c] = input.curve_lengths[c] / (2 * input.edge_length);
    weight[c] = 1.0 / std::max(1.0, target[c]);
    n[c] = std::max(input.curve_closed[c] ? options.min_loop_segments : 1, static_cast<int>(std::lround(target[c])));
    if (!input.min_segments.empty()) n[c] = std::max(n[c], input.min_segments[c]);
  }
  for (const auto& loop : input.loops)
    for (auto c : loop.curves)
      if (c >= n_curves) throw Error(ErrorKind::kInvalidInput, "stitching: loop names an unknown curve");
  auto raise_cost = [&](std::uint32_t c) {
    const double a = n[c] - target[c], b = a + 1;
    return weight[c] * (b * b - a * a);
  };
  StitchingResult result;
  // Loops are revisited until none is deficient: a raise only helps other loops.
  bool changed = true;
  while (changed) {
    changed = false;
    for (const auto& loop : input.loops) {
      int sum = 0;
      for (auto c : loop.curves) sum += n[c];
      while (sum < options.min_loop_segments) {
        std::uint32_t best = loop.curves.front();
        for (auto c : loop.curves)
          if (raise_cost(c) < raise_cost(best) || (raise_cost(c) == raise_cost(best) && c < best)) best = c;
        ++n[best];
        ++sum;
        ++result.raised;
        changed = true;
      }
    }
  }
  result.kappa.resize(n_curves);
  for (std::size_t c = 0; c < n_curves; ++c) {
    result.kappa[c] = 2 * n[c];
    const double d = n[c] - target[c];
    result.objective += weight[c] * d * d;
  }
  result.solver = "greedy-rounding";
  result.n_integer_vars = n_curves;
  return result;
}

}  // namespace dcquad
