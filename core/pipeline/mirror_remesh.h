#pragma once
// The mirror-symmetric run of remesh() (RemeshOptions::symmetry, core/pipeline/remesh.h): remesh()
// calls it when symmetry.mode is not kNone. Stages: repair the input; find (kAuto) or take
// (kPlane) the plane; cut the input at it (cut_at_plane, core/geometry/mirror.h); remesh the
// positive half with symmetry off (its cut is an open boundary, so its quads end on the plane with
// the counts of its curves); glue the half to its reflection (mirror_and_glue); the quality is
// computed on the whole against the input, and the output is measured against its own reflection
// (report.symmetry.output_hausdorff: 0 up to rounding).
// \throw as remesh(); Error(kInvalidInput) for kAuto when no principal plane is a symmetry plane
// (the message gives the best one and its distance), Error(kTopology) when the plane does not cut
// the input, Error(kInternal) if the half's boundary on the plane does not close.
// Thread-safety: as remesh().

#include "core/pipeline/remesh.h"

namespace dcquad {

RemeshResult remesh_mirrored(const IndexedMesh& input, const RemeshOptions& options, const RunContext& context);

}  // namespace dcquad
