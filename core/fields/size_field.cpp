#include "core/fields/size_field.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace dcquad {

std::size_t default_target_quads(std::size_t input_faces) {
  return std::clamp<std::size_t>(input_faces / 2, 2000, 20000);
}

SizeField compute_uniform_size_field(double surface_area, std::size_t input_faces, const SizeFieldOptions& options) {
  const std::size_t quads = options.target_quads.value_or(default_target_quads(input_faces));
  if (quads == 0) throw Error(ErrorKind::kInvalidInput, "target quad count must be positive");
  if (!(surface_area > 0) || !std::isfinite(surface_area))
    throw Error(ErrorKind::kInvalidInput, "surface area must be positive and finite");
  return {std::sqrt(surface_area / static_cast<double>(quads)), quads};
}

}  // namespace dcquad
