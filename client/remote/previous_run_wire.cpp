#include "client/remote/previous_run_wire.h"

namespace dcquad {

v1::PreviousRun previous_run_to_wire(const PreviousRun& in) {
  v1::PreviousRun out;
  out.set_edge_length(in.edge_length);
  out.set_target_quads(in.target_quads);
  out.set_diagonal(in.diagonal);
  for (const PreviousSubmesh& s : in.submeshes) {
    v1::PreviousRun::Submesh* p = out.add_submeshes();
    p->set_hash(s.hash);
    p->set_geometry_hash(s.geometry_hash);
    if (s.result) p->set_result(*s.result);
  }
  for (const PreviousCurve& c : in.curves) {
    v1::PreviousRun::Curve* p = out.add_curves();
    p->set_identity(c.identity);
    p->set_kappa(c.kappa);
  }
  if (in.hausdorff) out.set_hausdorff(*in.hausdorff);
  if (in.mean_distance) out.set_mean_distance(*in.mean_distance);
  if (in.partition) out.set_partition(*in.partition);
  return out;
}

}  // namespace dcquad
