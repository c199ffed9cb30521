#pragma once
// The one conversion between a submesh task on the wire (proto/dcquad/v1/task.proto) and the
// core types it carries (core/quad/submesh_task.h, core/quad/quadrangulate_submesh.h). Doubles
// travel as doubles, so from_wire(to_wire(x)) == x bit for bit: a task gives the same result on a
// worker as in the coordinator's own pool.
// The from_wire functions check shapes and index ranges of untrusted input and throw
// Error(kInvalidInput) naming the field. Thread-safety: re-entrant.

#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/quad/quadrangulate_submesh.h"
#include "core/quad/submesh_task.h"
#include "proto/dcquad/v1/task.pb.h"

namespace dcquad::server {

// A decoded task request.
struct WireTask {
  SubmeshTask task;
  SubmeshQuadOptions options;
  std::uint64_t seed = 1;
  std::string job_id;
};

v1::SubmeshTaskRequest to_wire(const SubmeshTask& task, const SubmeshQuadOptions& options, std::uint64_t seed,
                               const std::string& job_id);
// \throw Error(kInvalidInput) for a request of another format, ragged arrays, or an index out of range.
WireTask from_wire(const v1::SubmeshTaskRequest& request);

v1::SubmeshTaskResult to_wire(std::uint32_t submesh_id, const SubmeshQuads& quads);
// A failed task: the error in the result, no quads.
v1::SubmeshTaskResult to_wire_error(std::uint32_t submesh_id, const Error& error);
// The quads of a result; rethrows a carried TaskError as the dcquad::Error it was.
// \throw Error(kInvalidInput) for ragged arrays or quad indices out of range.
SubmeshQuads from_wire(const v1::SubmeshTaskResult& result);

// The kind named by error_kind_name(); kInternal for an unknown name.
ErrorKind error_kind_from_name(const std::string& name);

}  // namespace dcquad::server
