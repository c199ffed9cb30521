#pragma once
// The chunked-upload decoder of Submit, callable without a live gRPC call (the service feeds it
// the stream's messages; fuzz/fuzz_upload.cpp and the tests feed it bytes).
//
// An upload is: one UploadRequest holding a JobSpec (check_upload_spec), then chunks whose
// offsets are contiguous from 0 and whose sizes add up to mesh.byte_size, then an end marker.
// UploadAssembler checks each message as it arrives (offsets, size, a second spec) and, at the
// end, the total size and the SHA-256 of the payload against mesh.sha256.
// Every check returns a grpc::Status (INVALID_ARGUMENT / RESOURCE_EXHAUSTED with a message
// naming the field), never throws. Thread-safety: an assembler is used by one thread.

#include <cstddef>
#include <memory>
#include <string>

#include <grpcpp/support/status.h>

#include "proto/dcquad/v1/remesh.pb.h"

namespace dcquad::server {

// The checks of a JobSpec before any byte is read: format and options in range, byte_size at
// most `max_input_bytes`, a 32-byte sha256, a well-formed reuse_run and not both reuse_run and
// reuse_job_id (whether that job exists is the store's business: RemesherService::Submit).
grpc::Status check_upload_spec(const v1::JobSpec& spec, std::size_t max_input_bytes);

class UploadAssembler {
 public:
  // \pre check_upload_spec(spec of `header`) was OK.
  explicit UploadAssembler(const v1::MeshHeader& header);
  ~UploadAssembler();
  UploadAssembler(const UploadAssembler&) = delete;
  UploadAssembler& operator=(const UploadAssembler&) = delete;

  // Takes the next message after the spec. Non-OK: the upload is refused (stop reading).
  grpc::Status add(const v1::UploadRequest& message);
  bool ended() const { return ended_; }  // the end marker arrived
  // After the stream ended: checks the end marker, the total size and the SHA-256.
  grpc::Status finish();
  const std::string& payload() const { return payload_; }

 private:
  struct Digest;
  const v1::MeshHeader& header_;
  std::string payload_;
  std::unique_ptr<Digest> digest_;
  bool ended_ = false;
};

}  // namespace dcquad::server
