#pragma once
// The one conversion layer between the wire types (proto/dcquad/v1/remesh.proto) and dcquad's
// core types. Nothing else in server/ builds core types from protobuf messages.
// Every function throws Error(kInvalidInput) with a message naming the offending field for a
// value out of its documented range. Thread-safety: re-entrant.

#include <optional>
#include <string>

#include "core/mesh/indexed_mesh.h"
#include "core/mesh/io.h"
#include "core/pipeline/remesh.h"
#include "core/pipeline/reuse.h"
#include "proto/dcquad/v1/remesh.pb.h"

namespace dcquad::server {

// The library's options for a job. `max_threads` (> 0) caps options.threads and is the default.
RemeshOptions to_core_options(const v1::RemeshOptions& options, unsigned max_threads);

// The file format of a wire format; std::nullopt for PACKED. \throw for UNSPECIFIED/unknown.
std::optional<MeshFormat> to_core_format(v1::MeshFormat format);
// The wire format of an output: OBJ when unspecified. \throw for PACKED, STL (input only).
MeshFormat output_format(v1::MeshFormat format);
v1::MeshFormat to_wire_format(MeshFormat format);
// "obj", "off", ... and "bin" for PACKED (spool file names).
std::string file_extension(v1::MeshFormat format);

// Decodes an uploaded payload. PACKED: checks the header's counts against the payload size.
// File formats: read_mesh() on the bytes. Does not repair (the caller runs repair_mesh).
IndexedMesh decode_mesh(const v1::MeshHeader& header, const std::string& payload, const std::string& name);

// Incremental re-meshing (JobSpec.reuse_run). to_core_previous_run checks what a client may send:
// every identity and digest 32 lower-case hex digits, edge_length > 0 and finite, diagonal >= 0,
// kappa in [0, 2^24], distances finite and >= 0; \throw Error(kInvalidInput) naming the field.
// The way there is previous_run_to_wire (client/remote/previous_run_wire.h).
PreviousRun to_core_previous_run(const v1::PreviousRun& run);

// The wire stage of a progress label of RunContext::report ("segment", "quadrangulate", ...).
v1::Stage stage_from_label(const std::string& label);

}  // namespace dcquad::server
