#pragma once
// MetricsHttpServer: a tiny HTTP/1.0 listener for Prometheus scrapes (dcquad-server
// --metrics-port). GET /metrics answers 200 with `body()` as text/plain; version=0.0.4;
// GET /healthz answers 200 "ok"; anything else 404. One request per connection, served in
// order on one thread, each bounded to 2 s of reading; no TLS, no auth: bind it to a pod or
// loopback address, not to the internet.
// Thread-safety: the destructor stops the thread; `body` is called from that thread.

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace dcquad::server {

class MetricsHttpServer {
 public:
  // Listens on host:port (port 0 picks a free one). \throw Error(kIo) if it cannot.
  static std::unique_ptr<MetricsHttpServer> start(const std::string& host, int port,
                                                   std::function<std::string()> body);
  ~MetricsHttpServer();
  int port() const { return port_; }

 private:
  MetricsHttpServer() = default;
  void serve();

  int fd_ = -1;
  int port_ = 0;
  std::function<std::string()> body_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace dcquad::server
