#include "server/upload.h"

#include <openssl/evp.h>

#include "core/error.h"
#include "server/convert.h"
#include "server/status_mapping.h"

namespace dcquad::server {

grpc::Status check_upload_spec(const v1::JobSpec& spec, std::size_t max_input_bytes) {
  const v1::MeshHeader& header = spec.mesh();
  try {
    (void)to_core_format(header.format());
    (void)to_core_options(spec.options(), 1);
    if (spec.has_reuse_run()) {
      if (!spec.reuse_job_id().empty())
        return {grpc::StatusCode::INVALID_ARGUMENT, "reuse_job_id and reuse_run are exclusive; send one"};
      (void)to_core_previous_run(spec.reuse_run());
    }
  } catch (const Error& e) {
    return to_status(e.kind(), e.what());
  }
  if (header.byte_size() > max_input_bytes)
    return {grpc::StatusCode::RESOURCE_EXHAUSTED, "mesh of " + std::to_string(header.byte_size()) +
                                                      " bytes is over the server's limit of " +
                                                      std::to_string(max_input_bytes) + " bytes"};
  if (header.sha256().size() != 32)
    return {grpc::StatusCode::INVALID_ARGUMENT, "mesh.sha256 must be 32 raw bytes, got " +
                                                    std::to_string(header.sha256().size())};
  return grpc::Status::OK;
}

struct UploadAssembler::Digest {
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  ~Digest() { EVP_MD_CTX_free(ctx); }
};

UploadAssembler::UploadAssembler(const v1::MeshHeader& header)
    : header_(header), digest_(std::make_unique<Digest>()) {
  EVP_DigestInit_ex(digest_->ctx, EVP_sha256(), nullptr);
  payload_.reserve(static_cast<std::size_t>(header.byte_size()));  // <= max_input_bytes
}

UploadAssembler::~UploadAssembler() = default;

grpc::Status UploadAssembler::add(const v1::UploadRequest& message) {
  if (ended_) return {grpc::StatusCode::INVALID_ARGUMENT, "a message after the end marker"};
  if (message.has_end()) {
    ended_ = true;
    return grpc::Status::OK;
  }
  if (!message.has_chunk()) return {grpc::StatusCode::INVALID_ARGUMENT, "a second JobSpec in one upload"};
  const v1::MeshChunk& chunk = message.chunk();
  if (chunk.offset() != payload_.size())
    return {grpc::StatusCode::INVALID_ARGUMENT, "chunk at offset " + std::to_string(chunk.offset()) +
                                                    ", expected " + std::to_string(payload_.size())};
  if (payload_.size() + chunk.data().size() > header_.byte_size())
    return {grpc::StatusCode::INVALID_ARGUMENT, "more bytes than mesh.byte_size = " +
                                                    std::to_string(header_.byte_size())};
  payload_ += chunk.data();
  EVP_DigestUpdate(digest_->ctx, chunk.data().data(), chunk.data().size());
  return grpc::Status::OK;
}

grpc::Status UploadAssembler::finish() {
  if (!ended_)
    return {grpc::StatusCode::INVALID_ARGUMENT, "upload truncated: the stream ended after " +
                                                    std::to_string(payload_.size()) + " of " +
                                                    std::to_string(header_.byte_size()) +
                                                    " bytes, without an end marker"};
  if (payload_.size() != header_.byte_size())
    return {grpc::StatusCode::INVALID_ARGUMENT, "upload truncated: " + std::to_string(payload_.size()) + " of " +
                                                    std::to_string(header_.byte_size()) + " bytes received"};
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int md_len = 0;
  EVP_DigestFinal_ex(digest_->ctx, md, &md_len);
  if (std::string(reinterpret_cast<const char*>(md), md_len) != header_.sha256())
    return {grpc::StatusCode::INVALID_ARGUMENT, "checksum mismatch: the payload's SHA-256 differs from mesh.sha256"};
  return grpc::Status::OK;
}

}  // namespace dcquad::server
