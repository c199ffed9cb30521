#pragma once
// The output boundary of a one-loop submesh task along its input boundary loop, shared by the two
// wave extractions (core/quad/wave_quad.h, core/quad/wave_pattern.h): where each output boundary
// vertex (the task's samples and midpoints, alternating: 2 output edges per sample gap) lies, as an
// arc position along the input loop.
// A pure function of its inputs: deterministic, re-entrant, no global state.

#include <cstdint>
#include <vector>

#include "core/quad/submesh_task.h"

namespace dcquad {

struct WaveOutputBoundary {
  std::vector<SharedPoint> points;  // samples and midpoints alternating, loop order
  std::vector<double> arc;          // unwrapped arc position of each, increasing; arc.back() < arc[0] + length
  double length = 0;                // input loop length
  double mean_chord = 0;            // mean 3D length of the output boundary edges
  // Fractional output index of an arc position: k + t between output vertices k and k + 1.
  double index_of(double s) const;
};

// \pre loop = disc_boundary_loop(task.surface) (mesh on the left); vertex_arc[v] = arc position of
//      loop vertex v from loop[0] (any value elsewhere); length = the loop's length > 0;
//      task.loops[0] and task.midpoints[0] of equal size >= 2.
// \throw Error(kInvalidInput) when a sample is not on a boundary edge in loop order, the samples
//        do not run once around the loop, or a midpoint is not between its samples.
WaveOutputBoundary wave_output_boundary(const SubmeshTask& task, const std::vector<std::uint32_t>& loop,
                                        const std::vector<double>& vertex_arc, double length);

}  // namespace dcquad
