#pragma once
// RemoteClient: the client side of dcquad-server (proto/dcquad/v1/remesh.proto), used by
// `dcquad remesh --server`, `dcquad jobs|attach|cancel`, the tests and bench/load_test.
// It speaks in dcquad's own types; protobuf and gRPC stay inside remote_client.cpp.
// Every call throws RemoteError with the server's status code and message on failure.
// Thread-safety: one RemoteClient may be used from several threads at once (one channel).

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/mesh/indexed_mesh.h"
#include "core/mesh/io.h"
#include "core/pipeline/remesh.h"
#include "core/pipeline/reuse.h"

namespace dcquad::remote {

struct ConnectOptions {
  std::string address = "127.0.0.1:50051";       // host:port
  std::optional<std::string> token;              // bearer token (sent as "authorization")
  std::optional<std::string> tls_ca_pem;         // set: TLS, trusting this CA (PEM)
  std::optional<std::string> tls_cert_pem;       // client certificate for mutual TLS (PEM)
  std::optional<std::string> tls_key_pem;        // its key
  std::optional<std::string> tls_target_name;    // name to verify the server certificate against
  std::optional<std::chrono::milliseconds> deadline;  // per call; unset: none
  std::size_t chunk_bytes = std::size_t{1} << 20;     // upload chunk size (<= 1 MiB recommended)
};

// A failed call: the gRPC status code (grpc::StatusCode's value) and the server's message.
class RemoteError : public std::runtime_error {
 public:
  RemoteError(int code, const std::string& code_name, const std::string& message)
      : std::runtime_error(message), code_(code), code_name_(code_name) {}
  int code() const { return code_; }
  const std::string& code_name() const { return code_name_; }  // "INVALID_ARGUMENT", ...

 private:
  int code_;
  std::string code_name_;
};

// What to upload: a mesh file's bytes in `format`, or (format unset) the PACKED arrays of
// packed_payload() with their counts.
struct JobRequest {
  std::string payload;
  std::optional<MeshFormat> format;
  std::uint64_t vertex_count = 0, face_count = 0;  // PACKED only
  std::uint32_t face_degree = 3;                   // PACKED only
  RemeshOptions options;  // sent: target_quads, threads, seed, feature_angle_deg, smooth.iterations
  MeshFormat output_format = MeshFormat::kObj;
  std::optional<double> timeout_seconds;  // the job's own budget on the server
  std::string name;                       // label shown by `dcquad jobs`
  // Incremental re-meshing (at most one of the two; both: INVALID_ARGUMENT): a DONE job of the
  // same server whose unchanged submeshes to reuse (unknown: NOT_FOUND), or a previous run by
  // value, read from its report with previous_run_from_json() (core/pipeline/reuse.h).
  std::string reuse_job_id;
  std::optional<PreviousRun> reuse;
};

// PACKED bytes of a mesh whose faces all have `degree` vertices (see the proto).
std::string packed_payload(const IndexedMesh& mesh);

struct JobEvent {
  std::string stage;  // "queued", "load", "segment", ..., "done", "failed", "cancelled"
  double fraction = 0;
  unsigned submeshes_done = 0, submeshes_total = 0;
  std::optional<unsigned> fallback_submesh;
  std::string fallback_reason;
  std::string error_kind, error_message;  // failed / cancelled
  bool terminal = false;
};

struct JobResult {
  std::string mesh;  // the output file's bytes (checked against the server's SHA-256)
  MeshFormat format = MeshFormat::kObj;
  std::string report_json;
};

struct JobSummary {
  std::string id, name, stage;
  double fraction = 0;
  std::string error_kind, error_message;
  std::uint64_t input_bytes = 0;
  std::int64_t submitted_unix_ms = 0, finished_unix_ms = 0;
};

class RemoteClient {
 public:
  explicit RemoteClient(const ConnectOptions& options);
  ~RemoteClient();
  RemoteClient(const RemoteClient&) = delete;
  RemoteClient& operator=(const RemoteClient&) = delete;

  // Uploads in chunks with its SHA-256; returns the job id once the server accepted it.
  std::string submit(const JobRequest& request);
  // Follows a job until a terminal event, calling on_event for every event; returns the last.
  JobEvent watch(const std::string& id, const std::function<void(const JobEvent&)>& on_event = {});
  JobResult fetch(const std::string& id);
  std::string cancel(const std::string& id);  // the job's stage afterwards
  std::vector<JobSummary> list();
  // grpc.health.v1 Check of the whole server: true if SERVING.
  bool healthy();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dcquad::remote
