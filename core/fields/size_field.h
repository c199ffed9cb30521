#pragma once
// Size field (Zhang et al., sec. 3.2): the target quad edge length over the surface.
// This version is uniform: h = sqrt(area / target_quads), so that quads of side h tile the area.
// Thread-safety: re-entrant; no global state.

#include <cstddef>
#include <optional>

namespace dcquad {

struct SizeFieldOptions {
  std::optional<std::size_t> target_quads;  // wanted output quads; unset: default_target_quads
};

struct SizeField {
  double edge_length = 0;        // target quad edge length h (input units)
  std::size_t target_quads = 0;  // the quad count it was derived from
};

// A sensible quad count for an input of `input_faces` triangles: half the triangle count,
// clamped to [2000, 20000] (peers are compared at ~20K quads; small inputs stay cheap).
std::size_t default_target_quads(std::size_t input_faces);

// \pre surface_area > 0. \throw Error(kInvalidInput) when target_quads is 0.
SizeField compute_uniform_size_field(double surface_area, std::size_t input_faces,
                                     const SizeFieldOptions& options = {});

}  // namespace dcquad
