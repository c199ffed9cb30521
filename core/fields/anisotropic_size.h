#pragma once
// Anisotropic size field by curl minimisation (Zhang, Huang, Liu and Bao, "Wave-based anisotropic
// quadrangulation", SIGGRAPH 2010; used by Zhang et al., sec. 3.2). A quad mesh aligned with the
// cross field (X, Y) and with edge lengths mu along X and eta along Y is the iso-line net of two
// functions whose gradients are X / mu and Y / eta. Gradients are curl-free, so mu and eta are
// chosen to make those two fields as curl-free as possible while staying close to the isotropic
// target h0 (a size field of core/fields/size_field.h). Per face, a = -log mu and b = -log eta:
//   min  sum_v sum_family r_v(a, b)^2  +  lambda sum_f (A_f / mean A) [ (a_f - a0_f)^2 + (b_f - b0_f)^2 ],
// r_v the discrete curl at interior vertex v: the circulation of the per-face constant field
// e^a X (resp. e^b Y) along the loop through the midpoints of v's edges, divided by the loop's
// length and multiplied by the mean h0 (dimensionless). Around v the cross field is combed from
// one face to the next (each neighbour unfolded about the shared edge, best of the four
// rotations), so a face's X may be matched with its neighbour's Y; a vertex whose combing does
// not close (a singularity of the field) or that lies on the boundary gives no term. The problem
// is solved by Gauss-Newton iterations (one sparse SPD solve each, Eigen's SimplicialLDLT). The
// result is rescaled so that sum_f A_f / (mu_f eta_f) equals the isotropic target's quad count,
// and clamped to [h0_f / max_ratio, h0_f * max_ratio].
// On the polar field of a planar annulus this recovers eta ~ r for the angular direction (the
// angle's iso-lines), on a constant field it keeps mu = eta = h0.
// Thread-safety: re-entrant; no global state. Deterministic (serial assembly and solve).

#include <vector>

#include "core/fields/cross_field.h"
#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct AnisotropicSizeOptions {
  double regularisation = 1e-3;  // lambda: pull towards the isotropic target, > 0
  double max_ratio = 4;          // mu, eta stay within [h0 / max_ratio, h0 * max_ratio], >= 1
  int iterations = 8;            // Gauss-Newton steps, >= 1
};

struct AnisotropicSizeField {
  std::vector<double> mu;   // #F edge length along the face's cross-field direction X
  std::vector<double> eta;  // #F edge length along Y = n x X
  // sum_v r_v^2 over both families (dimensionless; 0 for an integrable field), before (mu = eta =
  // h0) and after (the returned, rescaled and clamped field).
  double curl_energy_before = 0;
  double curl_energy_after = 0;
  std::size_t vertices_used = 0;  // interior vertices whose combing closes (terms in the energy)
};

// `field` from compute_cross_field on the same mesh; `face_h` the isotropic target per face
// (e.g. the mean of SizeField::vertex_h at its corners, or the uniform h everywhere).
// \pre mesh is all-triangle, manifold, consistently oriented.
// \throw Error(kInvalidInput) on a non-triangle face, sizes that do not match the mesh, h0 <= 0 or
//        a bad option; Error(kSolver) when the factorisation fails.
AnisotropicSizeField minimise_curl(const IndexedMesh& mesh, const CrossField& field, const std::vector<double>& face_h,
                                   const AnisotropicSizeOptions& options = {});

}  // namespace dcquad
