#pragma once
// Transfer of a repeated submesh's quad mesh (Zhang et al., sec. 5: "the transfer process is the
// same as remeshing a matched submesh, except that it does not need subdivision"): the quads of
// the representative are moved onto another instance of the same shape through the rigid
// correspondence found by the segmentation, so repeated parts get identical connectivity.
// Interior points are transformed and projected onto the instance's surface; boundary points
// are snapped to the instance's own samples and midpoints (its global ids), so that the
// instance's neighbours meet it. A pure function: deterministic, re-entrant, no global state.

#include <Eigen/Core>

#include "core/quad/submesh_task.h"

namespace dcquad {

// p -> rotation * p + translation, the representative's frame to the instance's.
struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // proper rotation: orthonormal, det +1
  Vec3 translation = Vec3::Zero();                          // input units
  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
};

struct TransferOptions {
  // A transformed boundary point must lie within this fraction of the instance's mean output
  // boundary edge of the sample or midpoint it is snapped to, in (0, 1].
  double snap_tolerance = 0.25;
  // Validity: every transferred quad must have a scaled Jacobian above this, in [-1, 1), or, when
  // the representative's own quad is already at or below it, above that quad's value less
  // max_jacobian_loss (>= 0): the transfer may not make a quad much worse than its original.
  double min_scaled_jacobian = 0.05;
  double max_jacobian_loss = 0.02;
};

// The representative's quads on the instance: same quads (vertex for vertex), method "transfer".
// \pre representative is an all-quad mesh whose boundary points all have global ids (as every
//      quadrangulator's output), and instance the task of the corresponding submesh.
// \throw Error(kInvalidInput) if the rotation is not proper, the loop counts differ, or a loop's
//        output edge count differs from the instance's (the message names the loop: the caller
//        re-meshes that instance and reports it), or a boundary point does not land on its
//        sample; Error(kSolver) if a transferred quad fails the validity check (folded, facing
//        against the surface, or at or below its bound: see TransferOptions).
SubmeshQuads transfer_quads(const SubmeshQuads& representative, const RigidTransform& transform,
                            const SubmeshTask& instance, const TransferOptions& options = {});

}  // namespace dcquad
