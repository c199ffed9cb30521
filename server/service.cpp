#include "server/service.h"

#include <fstream>
#include <memory>
#include <new>

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <spdlog/spdlog.h>

#include "core/error.h"
#include "core/mesh/repair.h"
#include "server/convert.h"
#include "server/status_mapping.h"

namespace dcquad::server {
namespace {

struct DigestDeleter {
  void operator()(EVP_MD_CTX* ctx) const { EVP_MD_CTX_free(ctx); }
};

std::string peer_of(const grpc::ServerContext& context) { return context.peer(); }

}  // namespace

grpc::Status RemesherService::authorize(const grpc::ServerContext& context) const {
  if (!options_.token) return grpc::Status::OK;
  const auto& md = context.client_metadata();
  const auto it = md.find("authorization");
  if (it == md.end()) return {grpc::StatusCode::UNAUTHENTICATED, "missing bearer token (authorization metadata)"};
  const std::string expected = "Bearer " + *options_.token;
  const std::string got(it->second.data(), it->second.size());
  if (got.size() != expected.size() || CRYPTO_memcmp(got.data(), expected.data(), got.size()) != 0) {
    spdlog::warn("event=auth_refused peer={}", peer_of(context));
    return {grpc::StatusCode::UNAUTHENTICATED, "invalid bearer token"};
  }
  return grpc::Status::OK;
}

grpc::Status RemesherService::Submit(grpc::ServerContext* context, grpc::ServerReader<v1::UploadRequest>* reader,
                                     v1::JobId* response) {
  if (grpc::Status s = authorize(*context); !s.ok()) return s;
  v1::UploadRequest message;
  if (!reader->Read(&message) || !message.has_spec())
    return {grpc::StatusCode::INVALID_ARGUMENT, "upload must start with a JobSpec"};
  const v1::JobSpec spec = message.spec();
  const v1::MeshHeader& header = spec.mesh();
  try {
    (void)to_core_format(header.format());
    (void)to_core_options(spec.options(), 1);
  } catch (const Error& e) {
    return to_status(e.kind(), e.what());
  }
  if (header.byte_size() > options_.max_input_bytes)
    return {grpc::StatusCode::RESOURCE_EXHAUSTED, "mesh of " + std::to_string(header.byte_size()) +
                                                      " bytes is over the server's limit of " +
                                                      std::to_string(options_.max_input_bytes) + " bytes"};
  if (header.sha256().size() != 32)
    return {grpc::StatusCode::INVALID_ARGUMENT, "mesh.sha256 must be 32 raw bytes, got " +
                                                    std::to_string(header.sha256().size())};
  std::optional<JobStore::Slot> slot = store_.reserve();
  if (!slot) {
    if (!store_.accepting()) return {grpc::StatusCode::UNAVAILABLE, "server is shutting down"};
    return {grpc::StatusCode::RESOURCE_EXHAUSTED, "job queue is full: " + store_.load_summary()};
  }

  std::string payload;
  payload.reserve(static_cast<std::size_t>(header.byte_size()));
  std::unique_ptr<EVP_MD_CTX, DigestDeleter> digest(EVP_MD_CTX_new());
  EVP_DigestInit_ex(digest.get(), EVP_sha256(), nullptr);
  bool ended = false;
  while (reader->Read(&message)) {
    if (message.has_end()) {
      ended = true;
      break;
    }
    if (!message.has_chunk()) return {grpc::StatusCode::INVALID_ARGUMENT, "a second JobSpec in one upload"};
    const v1::MeshChunk& chunk = message.chunk();
    if (chunk.offset() != payload.size())
      return {grpc::StatusCode::INVALID_ARGUMENT, "chunk at offset " + std::to_string(chunk.offset()) +
                                                      ", expected " + std::to_string(payload.size())};
    if (payload.size() + chunk.data().size() > header.byte_size())
      return {grpc::StatusCode::INVALID_ARGUMENT, "more bytes than mesh.byte_size = " +
                                                      std::to_string(header.byte_size())};
    payload += chunk.data();
    EVP_DigestUpdate(digest.get(), chunk.data().data(), chunk.data().size());
  }
  if (context->IsCancelled()) return {grpc::StatusCode::CANCELLED, "upload cancelled by the client"};
  if (!ended)
    return {grpc::StatusCode::INVALID_ARGUMENT, "upload truncated: the stream ended after " +
                                                    std::to_string(payload.size()) + " of " +
                                                    std::to_string(header.byte_size()) + " bytes, without an end marker"};
  if (payload.size() != header.byte_size())
    return {grpc::StatusCode::INVALID_ARGUMENT, "upload truncated: " + std::to_string(payload.size()) + " of " +
                                                    std::to_string(header.byte_size()) + " bytes received"};
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int md_len = 0;
  EVP_DigestFinal_ex(digest.get(), md, &md_len);
  if (std::string(reinterpret_cast<const char*>(md), md_len) != header.sha256())
    return {grpc::StatusCode::INVALID_ARGUMENT, "checksum mismatch: the payload's SHA-256 differs from mesh.sha256"};

  try {
    const std::string name = spec.name().empty() ? std::string("upload") : spec.name().substr(0, 256);
    IndexedMesh mesh = decode_mesh(header, payload, name);
    (void)repair_mesh(mesh, RemeshOptions{}.repair);  // refuses invalid input now, not in the job
    response->set_id(store_.submit(std::move(*slot), spec, payload, std::move(mesh)));
  } catch (const Error& e) {
    return to_status(e.kind(), e.what());
  } catch (const std::bad_alloc&) {
    return {grpc::StatusCode::RESOURCE_EXHAUSTED, "out of memory while reading the mesh"};
  } catch (const std::exception& e) {
    return internal_status(std::string("Submit: ") + e.what());
  }
  spdlog::info("event=job_accepted job={} bytes={} name=\"{}\" peer={}", response->id(), payload.size(), spec.name(),
               peer_of(*context));
  return grpc::Status::OK;
}

grpc::Status RemesherService::Watch(grpc::ServerContext* context, const v1::JobId* request,
                                    grpc::ServerWriter<v1::JobEvent>* writer) {
  if (grpc::Status s = authorize(*context); !s.ok()) return s;
  std::uint64_t seq = 0;
  for (;;) {
    const std::optional<EventBatch> batch = store_.wait_events(request->id(), seq, std::chrono::milliseconds(200));
    if (!batch) return {grpc::StatusCode::NOT_FOUND, "no job " + request->id()};
    for (const v1::JobEvent& e : batch->events)
      if (!writer->Write(e)) return {grpc::StatusCode::CANCELLED, "watcher went away"};
    seq = batch->last_seq;
    if (batch->terminal) return grpc::Status::OK;
    if (batch->shutting_down) return {grpc::StatusCode::UNAVAILABLE, "server is shutting down; re-attach later"};
    if (context->IsCancelled()) return {grpc::StatusCode::CANCELLED, "watch cancelled"};
  }
}

grpc::Status RemesherService::Fetch(grpc::ServerContext* context, const v1::JobId* request,
                                    grpc::ServerWriter<v1::DownloadResponse>* writer) {
  if (grpc::Status s = authorize(*context); !s.ok()) return s;
  const std::optional<JobOutcome> outcome = store_.outcome(request->id());
  if (!outcome) return {grpc::StatusCode::NOT_FOUND, "no job " + request->id()};
  switch (outcome->stage) {
    case v1::STAGE_DONE: break;
    case v1::STAGE_FAILED: return to_status(outcome->error_kind.value_or(ErrorKind::kInternal), outcome->error_message);
    case v1::STAGE_CANCELLED: return {grpc::StatusCode::CANCELLED, "job was cancelled: " + outcome->error_message};
    default: return {grpc::StatusCode::FAILED_PRECONDITION, "job " + request->id() + " is not done yet"};
  }
  std::ifstream in(outcome->result_path, std::ios::binary);
  if (!in) return internal_status("Fetch: cannot open " + outcome->result_path.string());
  v1::DownloadResponse message;
  v1::MeshHeader* header = message.mutable_header();
  header->set_format(outcome->result_format);
  header->set_byte_size(outcome->result_bytes);
  header->set_sha256(outcome->result_sha256);
  if (!writer->Write(message)) return {grpc::StatusCode::CANCELLED, "client went away"};
  std::string buffer(options_.chunk_bytes, '\0');
  std::uint64_t offset = 0;
  while (offset < outcome->result_bytes) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    if (n == 0) return internal_status("Fetch: short read of " + outcome->result_path.string());
    message.Clear();
    message.mutable_chunk()->set_offset(offset);
    message.mutable_chunk()->set_data(buffer.data(), n);
    if (!writer->Write(message)) return {grpc::StatusCode::CANCELLED, "client went away"};
    offset += n;
    if (context->IsCancelled()) return {grpc::StatusCode::CANCELLED, "fetch cancelled"};
  }
  message.Clear();
  message.mutable_end();
  if (!writer->Write(message)) return {grpc::StatusCode::CANCELLED, "client went away"};
  message.Clear();
  message.set_report_json(outcome->report_json);
  writer->Write(message);
  return grpc::Status::OK;
}

grpc::Status RemesherService::Cancel(grpc::ServerContext* context, const v1::JobId* request,
                                     v1::CancelResponse* response) {
  if (grpc::Status s = authorize(*context); !s.ok()) return s;
  const std::optional<v1::Stage> stage = store_.cancel(request->id(), std::chrono::milliseconds(2000));
  if (!stage) return {grpc::StatusCode::NOT_FOUND, "no job " + request->id()};
  response->set_stage(*stage);
  spdlog::info("event=job_cancel_requested job={} stage={}", request->id(), v1::Stage_Name(*stage));
  return grpc::Status::OK;
}

grpc::Status RemesherService::List(grpc::ServerContext* context, const v1::ListRequest*, v1::ListResponse* response) {
  if (grpc::Status s = authorize(*context); !s.ok()) return s;
  for (v1::JobInfo& info : store_.list()) *response->add_jobs() = std::move(info);
  return grpc::Status::OK;
}

}  // namespace dcquad::server
