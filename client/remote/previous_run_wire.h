#pragma once
// The wire form of a previous run (JobSpec.reuse_run, proto/dcquad/v1/remesh.proto): what the remote
// client sends with `--reuse R.json` and what the server stores with a job that reuses another.
// The way back, with its checks, is server::to_core_previous_run (server/convert.h).
// Thread-safety: a pure function.

#include "core/pipeline/reuse.h"
#include "proto/dcquad/v1/remesh.pb.h"

namespace dcquad {

v1::PreviousRun previous_run_to_wire(const PreviousRun& run);

}  // namespace dcquad
