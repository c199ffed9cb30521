#include "server/server.h"

#include <mutex>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server.h>
#include <grpcpp/server_builder.h>
#include <spdlog/spdlog.h>

#include "core/error.h"

namespace dcquad::server {

struct RunningServer::Impl {
  std::unique_ptr<JobStore> store;
  std::unique_ptr<RemesherService> service;
  std::unique_ptr<grpc::Server> server;
  std::mutex mutex;
  bool stopped = false;
};

std::unique_ptr<RunningServer> RunningServer::start(const ServerConfig& config) {
  std::unique_ptr<RunningServer> self(new RunningServer());
  self->impl_ = std::make_unique<Impl>();
  Impl& impl = *self->impl_;
  impl.store = std::make_unique<JobStore>(config.store);
  impl.service = std::make_unique<RemesherService>(*impl.store, config.service);

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  std::shared_ptr<grpc::ServerCredentials> credentials;
  if (config.tls_cert_pem && config.tls_key_pem) {
    grpc::SslServerCredentialsOptions ssl(config.tls_client_ca_pem
                                              ? GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY
                                              : GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE);
    ssl.pem_key_cert_pairs.push_back({*config.tls_key_pem, *config.tls_cert_pem});
    if (config.tls_client_ca_pem) ssl.pem_root_certs = *config.tls_client_ca_pem;
    credentials = grpc::SslServerCredentials(ssl);
  } else {
    credentials = grpc::InsecureServerCredentials();
  }
  builder.AddListeningPort(config.listen, credentials, &self->port_);
  builder.RegisterService(impl.service.get());
  builder.SetMaxReceiveMessageSize(4 << 20);  // chunks are <= 1 MiB; the default, stated
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, static_cast<int>(config.keepalive_time.count()));
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 10000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10000);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MAX_PING_STRIKES, 0);
  impl.server = builder.BuildAndStart();
  if (!impl.server || self->port_ == 0) {
    impl.store->shutdown(std::chrono::milliseconds(0));
    throw Error(ErrorKind::kIo, "cannot listen on " + config.listen);
  }
  spdlog::info("event=listening address={} port={} tls={} auth={} spool={}", config.listen, self->port_,
               config.tls_cert_pem.has_value(), config.service.token.has_value(), config.store.spool_dir.string());
  return self;
}

RunningServer::~RunningServer() {
  if (impl_) shutdown(std::chrono::milliseconds(0));
}

void RunningServer::shutdown(std::chrono::milliseconds grace) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->stopped) return;
  impl_->stopped = true;
  spdlog::info("event=shutting_down grace_ms={}", grace.count());
  if (auto* health = impl_->server->GetHealthCheckService()) health->SetServingStatus(false);
  // Jobs first: running ones get `grace`; watchers then see the end and return.
  impl_->store->shutdown(grace);
  impl_->server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
  impl_->server->Wait();
  spdlog::info("event=stopped");
}

void RunningServer::wait() { impl_->server->Wait(); }

}  // namespace dcquad::server
