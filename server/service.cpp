#include "server/service.h"

#include <algorithm>
#include <fstream>
#include <memory>
#include <new>

#include <openssl/evp.h>
#include <spdlog/spdlog.h>

#include "core/error.h"
#include "core/mesh/repair.h"
#include "server/auth.h"
#include "server/convert.h"
#include "server/status_mapping.h"
#include "server/upload.h"

namespace dcquad::server {
namespace {

std::string peer_of(const grpc::ServerContext& context) { return context.peer(); }

}  // namespace

grpc::Status RemesherService::authorize(const grpc::ServerContext& context) const {
  return check_bearer_token(context, options_.token);
}

grpc::Status RemesherService::Submit(grpc::ServerContext* context, grpc::ServerReader<v1::UploadRequest>* reader,
                                     v1::JobId* response) {
  if (grpc::Status s = authorize(*context); !s.ok()) return s;
  v1::UploadRequest message;
  if (!reader->Read(&message) || !message.has_spec())
    return {grpc::StatusCode::INVALID_ARGUMENT, "upload must start with a JobSpec"};
  v1::JobSpec spec = message.spec();
  const v1::MeshHeader& header = spec.mesh();
  if (grpc::Status s = check_upload_spec(spec, options_.max_input_bytes); !s.ok()) return s;
  if (!spec.reuse_job_id().empty()) {  // before the upload is read: resolved once, stored by value
    ReuseBasis basis = store_.reuse_basis(spec.reuse_job_id());
    switch (basis.lookup) {
      case ReuseLookup::kFound: *spec.mutable_reuse_run() = std::move(basis.run); break;
      case ReuseLookup::kUnknownJob: return {grpc::StatusCode::NOT_FOUND, basis.message};
      case ReuseLookup::kNotDone:
      case ReuseLookup::kNoIdentities: return {grpc::StatusCode::FAILED_PRECONDITION, basis.message};
    }
  }
  std::optional<JobStore::Slot> slot = store_.reserve();
  if (!slot) {
    if (!store_.accepting()) return {grpc::StatusCode::UNAVAILABLE, "server is shutting down"};
    return {grpc::StatusCode::RESOURCE_EXHAUSTED, "job queue is full: " + store_.load_summary()};
  }

  UploadAssembler upload(header);  // server/upload.h: offsets, size, SHA-256
  while (!upload.ended() && reader->Read(&message))
    if (grpc::Status s = upload.add(message); !s.ok()) return s;
  if (context->IsCancelled()) return {grpc::StatusCode::CANCELLED, "upload cancelled by the client"};
  if (grpc::Status s = upload.finish(); !s.ok()) return s;
  const std::string& payload = upload.payload();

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
  std::string result;  // verified against its stored checksum; a damaged one fails the job
  try {
    result = store_.read_result(request->id());
  } catch (const Error& e) {
    return to_status(e.kind(), e.what());
  }
  v1::DownloadResponse message;
  v1::MeshHeader* header = message.mutable_header();
  header->set_format(outcome->result_format);
  header->set_byte_size(outcome->result_bytes);
  header->set_sha256(outcome->result_sha256);
  if (!writer->Write(message)) return {grpc::StatusCode::CANCELLED, "client went away"};
  std::uint64_t offset = 0;
  while (offset < result.size()) {
    const std::size_t n = std::min<std::size_t>(options_.chunk_bytes, result.size() - offset);
    message.Clear();
    message.mutable_chunk()->set_offset(offset);
    message.mutable_chunk()->set_data(result.data() + offset, n);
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
