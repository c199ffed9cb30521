#pragma once
// RemesherService: the gRPC service of proto/dcquad/v1/remesh.proto over a JobStore. Thin: it
// checks the bearer token, reads and checks uploads (size, offsets, SHA-256, then the mesh
// itself with repair_mesh's validation), and streams events and results; the jobs themselves
// live in JobStore. Errors are mapped by server/status_mapping.h only.
// Thread-safety: gRPC calls the methods concurrently; the service holds no mutable state.

#include <cstddef>
#include <optional>
#include <string>

#include "proto/dcquad/v1/remesh.grpc.pb.h"
#include "server/job_store.h"

namespace dcquad::server {

struct ServiceOptions {
  std::size_t max_input_bytes = std::size_t{512} << 20;  // largest accepted payload (bytes)
  std::optional<std::string> token;                      // bearer token every call must carry
  std::size_t chunk_bytes = std::size_t{1} << 20;        // Fetch's chunk size (bytes)
};

class RemesherService final : public v1::Remesher::Service {
 public:
  RemesherService(JobStore& store, ServiceOptions options) : store_(store), options_(std::move(options)) {}

  grpc::Status Submit(grpc::ServerContext* context, grpc::ServerReader<v1::UploadRequest>* reader,
                      v1::JobId* response) override;
  grpc::Status Watch(grpc::ServerContext* context, const v1::JobId* request,
                     grpc::ServerWriter<v1::JobEvent>* writer) override;
  grpc::Status Fetch(grpc::ServerContext* context, const v1::JobId* request,
                     grpc::ServerWriter<v1::DownloadResponse>* writer) override;
  grpc::Status Cancel(grpc::ServerContext* context, const v1::JobId* request, v1::CancelResponse* response) override;
  grpc::Status List(grpc::ServerContext* context, const v1::ListRequest* request, v1::ListResponse* response) override;

 private:
  grpc::Status authorize(const grpc::ServerContext& context) const;

  JobStore& store_;
  const ServiceOptions options_;
};

}  // namespace dcquad::server
