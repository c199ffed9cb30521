#include "server/metrics_http.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

#include "core/error.h"

namespace dcquad::server {
namespace {

void send_all(int fd, const std::string& data) {
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;
    sent += static_cast<std::size_t>(n);
  }
}

std::string response(const std::string& status, const std::string& type, const std::string& body) {
  return "HTTP/1.0 " + status + "\r\nContent-Type: " + type + "\r\nContent-Length: " + std::to_string(body.size()) +
         "\r\nConnection: close\r\n\r\n" + body;
}

}  // namespace

std::unique_ptr<MetricsHttpServer> MetricsHttpServer::start(const std::string& host, int port,
                                                            std::function<std::string()> body) {
  std::unique_ptr<MetricsHttpServer> self(new MetricsHttpServer());
  self->body_ = std::move(body);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (getaddrinfo(host.empty() ? nullptr : host.c_str(), service.c_str(), &hints, &found) != 0 || !found)
    throw Error(ErrorKind::kIo, "metrics: cannot resolve " + host);
  int fd = -1;
  for (addrinfo* a = found; a && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    const int one = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) != 0 || ::listen(fd, 16) != 0) {
      ::close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(found);
  if (fd < 0) throw Error(ErrorKind::kIo, "metrics: cannot listen on " + host + ":" + service);
  sockaddr_storage bound{};
  socklen_t len = sizeof bound;
  getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len);
  self->port_ = ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port
                                                  : reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
  self->fd_ = fd;
  self->thread_ = std::thread([s = self.get()] { s->serve(); });
  return self;
}

MetricsHttpServer::~MetricsHttpServer() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (fd_ >= 0) ::close(fd_);
}

void MetricsHttpServer::serve() {
  using Clock = std::chrono::steady_clock;
  while (!stop_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 200) <= 0) continue;
    const int client = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) continue;
    std::string request;
    const auto deadline = Clock::now() + std::chrono::seconds(2);
    while (request.find("\r\n\r\n") == std::string::npos && request.find("\n\n") == std::string::npos &&
           request.size() < 8192 && Clock::now() < deadline && !stop_) {
      pollfd c{client, POLLIN, 0};
      if (::poll(&c, 1, 100) <= 0) continue;
      char buf[1024];
      const ssize_t n = ::recv(client, buf, sizeof buf, 0);
      if (n <= 0) break;
      request.append(buf, static_cast<std::size_t>(n));
    }
    const std::string line = request.substr(0, request.find_first_of("\r\n"));
    const bool get = line.rfind("GET ", 0) == 0;
    const std::string path = get ? line.substr(4, line.find(' ', 4) - 4) : "";
    if (path == "/metrics" || path.rfind("/metrics?", 0) == 0) {
      std::string body;
      try {
        body = body_();
        send_all(client, response("200 OK", "text/plain; version=0.0.4; charset=utf-8", body));
      } catch (const std::exception& e) {
        send_all(client, response("500 Internal Server Error", "text/plain", std::string(e.what()) + "\n"));
      }
    } else if (path == "/healthz") {
      send_all(client, response("200 OK", "text/plain", "ok\n"));
    } else {
      send_all(client, response("404 Not Found", "text/plain", "not found\n"));
    }
    ::close(client);
  }
}

}  // namespace dcquad::server
