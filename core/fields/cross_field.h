#pragma once
// Cross field (Zhang et al., sec. 3.2, step 2): a smooth 4-RoSy direction field on a triangle mesh,
// aligned with feature curves and submesh boundaries (hard constraints) and with the principal
// curvature directions where they are reliable (soft). Complex representation (Knöppel et al. 2013,
// Bommes et al. 2009): per face u_f = exp(4 i theta_f) in a local frame; one sparse solve of
//   min sum_{interior edges fg} |u_g - r_fg u_f|^2 + lambda sum_f w_f |u_f - q_f|^2,
// r_fg the discrete Levi-Civita transport, q_f the curvature cross, w_f its anisotropy (reliability).
// Singularities: per interior vertex, index k/4 with k = (sum of field jumps + 4 K_v) / 2 pi, K_v the
// angle defect; the indices sum to the Euler characteristic of a closed surface (Poincaré-Hopf).
// Not done here: the anisotropic size-field curl minimisation of Zhang et al. 2010.
// Thread-safety: re-entrant; no global state. Deterministic (no randomness, serial solve).

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct CrossFieldOptions {
  std::optional<double> feature_angle_deg = 45.0;  // dihedral angle above which an edge is constrained; unset: none
  double curvature_weight = 0.1;       // lambda, relative to the smoothness term (0 turns alignment off)
  double reliable_anisotropy = 0.25;   // |k1 - k2| / (|k1| + |k2|) a face needs to be aligned (0..1)
};

struct Singularity {
  std::uint32_t vertex = 0;
  int index_quarters = 0;  // index = index_quarters / 4 (+1: valence-3 like, -1: valence-5 like)
};

struct CrossField {
  std::vector<Vec3> direction;             // #F unit vectors; the cross is direction rotated by k pi/2
  std::vector<bool> constrained;           // #F faces fixed by a constrained edge
  std::vector<Singularity> singularities;  // interior vertices with non-zero index, by vertex id
  double total_index = 0;                  // sum of the indices (Euler characteristic when closed)
};

// \pre mesh is all-triangle, manifold, consistently oriented; constrained_edges are vertex pairs
//      (feature curves, submesh boundaries); open-boundary edges are always constrained.
// \throw Error(kInvalidInput) on a non-triangle face or an unknown vertex; Error(kSolver) when the
//        factorisation fails.
CrossField compute_cross_field(const IndexedMesh& mesh,
                               const std::vector<std::array<std::uint32_t, 2>>& constrained_edges = {},
                               const CrossFieldOptions& options = {});

}  // namespace dcquad
