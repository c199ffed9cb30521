#pragma once
// RunningServer: a started dcquad-server (service, health, reflection, keepalive, TLS, metrics) in
// one of its roles (ServerRole) — what server/main.cpp runs and the tests start in-process.
// Thread-safety: shutdown() and wait() may be called from any thread; shutdown() is idempotent.

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "server/job_store.h"
#include "server/metrics.h"
#include "server/service.h"
#include "server/task_dispatch.h"
#include "server/task_service.h"

namespace dcquad::server {

// What a dcquad-server process serves (all roles serve grpc.health.v1 and reflection).
enum class ServerRole {
  kStandalone,   // the Remesher service; every job runs in this process
  kCoordinator,  // the Remesher service; submesh tasks go to workers (`dispatch`), locally if none answers
  kWorker,       // the internal TaskService only (proto/dcquad/v1/task.proto); no jobs, no spool
};

struct ServerConfig {
  ServerRole role = ServerRole::kStandalone;
  std::string listen = "127.0.0.1:50051";   // host:port; port 0 picks a free one (see port())
  std::optional<std::string> tls_cert_pem;  // server certificate chain (PEM); with tls_key_pem
  std::optional<std::string> tls_key_pem;   // its private key (PEM)
  std::optional<std::string> tls_client_ca_pem;  // set: mutual TLS, clients need a cert from it
  JobStoreOptions store;                    // spool, concurrency, retention
  ServiceOptions service;                   // input limit, token
  std::chrono::milliseconds keepalive_time{30000};  // HTTP/2 ping period on idle connections
  DispatchOptions dispatch;                 // kCoordinator: the workers and the retry policy
  TaskServiceOptions task;                  // kWorker: slots, token (service.token is used)
  // Worker connections are closed after this age (with a grace period for running calls), so
  // that coordinators re-resolve DNS and spread load over workers added by scaling.
  std::chrono::milliseconds worker_max_connection_age{300000};
  // set: a second, plaintext listener (host:port) serving only grpc.health.v1, for probes that
  // speak no TLS (kubelet's native gRPC probes); it mirrors the main listener's serving status.
  std::optional<std::string> health_listen;
  std::optional<int> metrics_port;          // set: Prometheus text on http://metrics_host:PORT/metrics
  std::string metrics_host = "127.0.0.1";   // address the metrics listener binds
};

class RunningServer {
 public:
  // Builds and starts the server. \throw Error(kIo) if it cannot listen or open the spool.
  static std::unique_ptr<RunningServer> start(const ServerConfig& config);
  ~RunningServer();

  int port() const { return port_; }
  int metrics_port() const;  // 0 without a metrics listener
  int health_port() const { return health_port_; }  // 0 without a health listener
  Metrics& metrics();
  // Graceful stop: refuses new jobs, ends calls, lets running jobs finish for up to `grace`,
  // then cancels them (they stay in the spool and resume after a restart).
  void shutdown(std::chrono::milliseconds grace);
  void wait();  // until shutdown() has completed

 private:
  RunningServer() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
  int health_port_ = 0;
};

}  // namespace dcquad::server
