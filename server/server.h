#pragma once
// RunningServer: a started dcquad-server (service, health, reflection, keepalive, TLS) — what
// server/main.cpp runs and the tests start in-process.
// Thread-safety: shutdown() and wait() may be called from any thread; shutdown() is idempotent.

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "server/job_store.h"
#include "server/service.h"

namespace dcquad::server {

struct ServerConfig {
  std::string listen = "127.0.0.1:50051";   // host:port; port 0 picks a free one (see port())
  std::optional<std::string> tls_cert_pem;  // server certificate chain (PEM); with tls_key_pem
  std::optional<std::string> tls_key_pem;   // its private key (PEM)
  std::optional<std::string> tls_client_ca_pem;  // set: mutual TLS, clients need a cert from it
  JobStoreOptions store;                    // spool, concurrency, retention
  ServiceOptions service;                   // input limit, token
  std::chrono::milliseconds keepalive_time{30000};  // HTTP/2 ping period on idle connections
};

class RunningServer {
 public:
  // Builds and starts the server. \throw Error(kIo) if it cannot listen or open the spool.
  static std::unique_ptr<RunningServer> start(const ServerConfig& config);
  ~RunningServer();

  int port() const { return port_; }
  // Graceful stop: refuses new jobs, ends calls, lets running jobs finish for up to `grace`,
  // then cancels them (they stay in the spool and resume after a restart).
  void shutdown(std::chrono::milliseconds grace);
  void wait();  // until shutdown() has completed

 private:
  RunningServer() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
};

}  // namespace dcquad::server
