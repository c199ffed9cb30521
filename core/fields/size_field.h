#pragma once
// Size field (Zhang et al., sec. 3.2): the target quad edge length over the surface.
//   - uniform: h = sqrt(area / target_quads), so that quads of side h tile the area;
//   - curvature-adaptive (Remacle et al.): h_v = 2 pi R_v / Np with R_v = 1 / kbar_v, kbar_v the
//     largest absolute principal curvature (cotangent mean curvature and angle defect; creases and
//     the open boundary take their smooth neighbours' value), clamped to
//     [h / max_ratio, h * max_ratio] around the uniform h;
//   - user density: h_v proportional to 1 / sqrt(density_v).
// The adaptive fields are rescaled so that sum_f area_f / h_f^2 = target_quads.
// stitching_target() turns the field along a curve into the continuous count kappa0 of eq. (1-2)
// and the weight of eq. (14).
// Not done: the anisotropic (mu, eta) curl minimisation of Zhang et al. 2010; mu = eta = h here.
// Thread-safety: re-entrant; no global state; deterministic.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

enum class SizeFieldMode {
  kUniform,    // one h everywhere
  kCurvature,  // h = 2 pi R / Np (Remacle's rule)
  kDensity,    // from SizeFieldOptions::density
};

struct SizeFieldOptions {
  std::optional<std::size_t> target_quads;  // wanted output quads; unset: default_target_quads
  SizeFieldMode mode = SizeFieldMode::kUniform;  // how h varies
  double points_per_circle = 16;  // Np: edges per osculating circle (kCurvature), > 0
  double max_ratio = 4;           // h stays within [h / max_ratio, h * max_ratio] of the uniform h, >= 1
  std::vector<double> density;    // #V relative quad density (kDensity), > 0
  // kCurvature: edges with a dihedral angle above this are creases, not curvature (a vertex on
  // one, or on the open boundary, takes its smooth neighbours' mean curvature); unset: none.
  std::optional<double> feature_angle_deg = 45.0;
};

struct SizeField {
  double edge_length = 0;        // target quad edge length h (input units); the uniform value
  std::size_t target_quads = 0;  // the quad count it was derived from
  std::vector<double> vertex_h;  // #V edge length per vertex (empty from compute_uniform_size_field)
  // sum_v area_v / h_v^2: the quads the field asks for (below target_quads when the clamps bind).
  double expected_quads = 0;
};

// A sensible quad count for an input of `input_faces` triangles: half the triangle count,
// clamped to [2000, 20000] (peers are compared at ~20K quads; small inputs stay cheap).
std::size_t default_target_quads(std::size_t input_faces);

// \pre surface_area > 0. \throw Error(kInvalidInput) when target_quads is 0.
SizeField compute_uniform_size_field(double surface_area, std::size_t input_faces,
                                     const SizeFieldOptions& options = {});

// Per-vertex field on a triangle mesh, by options.mode.
// \throw Error(kInvalidInput) on a non-triangle face, a zero-area mesh, a bad density or option.
SizeField compute_size_field(const IndexedMesh& mesh, const SizeFieldOptions& options = {});

// eq. (1-2): kappa0 = sum_j |e_j| / mu_j along a polyline (mu_j = mean of the end sizes), and the
// diagonal of G^T H G of eq. (14) for E = sum_e (|e| / mu_e)(x_e - x0_e)^2 (x = log mu): ΔE =
// Δkappa^2 / kappa0, so weight = 2 / max(kappa0, 1). \pre sizes.size() == polyline.size() >= 2.
struct CurveTarget {
  double kappa0 = 0;
  double weight = 0;
};
CurveTarget stitching_target(const std::vector<Vec3>& polyline, const std::vector<double>& sizes);

}  // namespace dcquad
