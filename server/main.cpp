// dcquad-server — the gRPC remeshing service (proto/dcquad/v1/remesh.proto).
//   dcquad-server [--listen 127.0.0.1:50051] [--spool DIR] [--max-concurrent N] [--max-queued N]
//                 [--threads-per-job T] [--max-input-mb M] [--retention S] [--shutdown-grace S]
//                 [--tls-cert F --tls-key F [--tls-client-ca F]] [--token-file F] [--log-level L]
//   dcquad-server --version
// Serves grpc.health.v1.Health and reflection (v1alpha). SIGTERM or SIGINT stop it gracefully:
// new jobs are refused, running ones get --shutdown-grace seconds, then are cancelled and stay
// queued in the spool for the next start. Exit codes: 0 clean stop, 1 usage error, 7 I/O error.

#include <malloc.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "core/error.h"
#include "server/server.h"

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw dcquad::Error(dcquad::ErrorKind::kIo, "cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  return s.substr(b);
}

int run(int argc, char** argv) {
  CLI::App app{"dcquad-server: the dcquad gRPC remeshing service"};
  app.set_version_flag("--version", std::string("dcquad-server ") + DCQUAD_VERSION);
  dcquad::server::ServerConfig config;
  std::string spool, log_level = "info";
  std::optional<std::string> tls_cert, tls_key, tls_client_ca, token_file;
  double max_input_mb = 512, retention_s = 3600, grace_s = 10;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  config.store.max_concurrent = std::max(1u, hw / 2);
  app.add_option("--listen", config.listen, "host:port to listen on")->capture_default_str();
  app.add_option("--spool", spool, "spool directory (default: a directory under the system temp dir)");
  app.add_option("--max-concurrent", config.store.max_concurrent, "jobs running at once")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-queued", config.store.max_queued, "jobs uploading or waiting; more get RESOURCE_EXHAUSTED")
      ->check(CLI::PositiveNumber)->capture_default_str();
  std::optional<unsigned> threads_per_job;
  app.add_option("--threads-per-job", threads_per_job, "threads of each job (default: cores / max-concurrent)")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-input-mb", max_input_mb, "largest accepted mesh payload, MiB")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--retention", retention_s, "seconds a finished job's result is kept")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--shutdown-grace", grace_s, "seconds running jobs get to finish on SIGTERM")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--tls-cert", tls_cert, "server certificate chain (PEM)")->check(CLI::ExistingFile);
  app.add_option("--tls-key", tls_key, "server private key (PEM)")->check(CLI::ExistingFile);
  app.add_option("--tls-client-ca", tls_client_ca, "CA of client certificates (mutual TLS)")->check(CLI::ExistingFile);
  app.add_option("--token-file", token_file, "file holding the bearer token clients must send")
      ->check(CLI::ExistingFile);
  app.add_option("--log-level", log_level, "debug, info, warn or error")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if (tls_cert.has_value() != tls_key.has_value()) {
    std::cerr << "dcquad-server: --tls-cert and --tls-key go together\n";
    return 1;
  }
  if (tls_client_ca && !tls_cert) {
    std::cerr << "dcquad-server: --tls-client-ca needs --tls-cert and --tls-key\n";
    return 1;
  }
  spdlog::set_level(spdlog::level::from_str(log_level));
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%e%z level=%l %v");
  try {
    config.store.spool_dir =
        spool.empty() ? std::filesystem::temp_directory_path() / "dcquad-spool" : std::filesystem::path(spool);
    config.store.threads_per_job = threads_per_job.value_or(std::max(1u, hw / config.store.max_concurrent));
    config.store.retention = std::chrono::seconds(static_cast<long long>(retention_s));
    config.service.max_input_bytes = static_cast<std::size_t>(max_input_mb * 1024 * 1024);
    if (tls_cert) config.tls_cert_pem = read_text(*tls_cert);
    if (tls_key) config.tls_key_pem = read_text(*tls_key);
    if (tls_client_ca) config.tls_client_ca_pem = read_text(*tls_client_ca);
    if (token_file) {
      config.service.token = trim(read_text(*token_file));
      if (config.service.token->empty()) {
        std::cerr << "dcquad-server: " << *token_file << " holds no token\n";
        return 1;
      }
    }
    // Block the stop signals in every thread; this one waits for them.
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGTERM);
    sigaddset(&stop, SIGINT);
    pthread_sigmask(SIG_BLOCK, &stop, nullptr);
    // reliability (soak): glibc's default dynamic mmap threshold and per-thread arenas keep the
    // multi-MiB buffers of finished jobs in the heap, so RSS crept up ~36% over a 10-minute soak
    // without a leak; a fixed threshold and two arenas keep it flat (README "Reliability").
    mallopt(M_MMAP_THRESHOLD, 256 * 1024);
    mallopt(M_ARENA_MAX, 2);
    auto server = dcquad::server::RunningServer::start(config);
    std::cout << "dcquad-server listening on port " << server->port() << std::endl;
    int sig = 0;
    sigwait(&stop, &sig);
    spdlog::info("event=signal signal={}", sig == SIGTERM ? "SIGTERM" : "SIGINT");
    server->shutdown(std::chrono::milliseconds(static_cast<long long>(grace_s * 1000)));
    return 0;
  } catch (const dcquad::Error& e) {
    std::cerr << "dcquad-server: error (" << dcquad::error_kind_name(e.kind()) << "): " << e.what() << '\n';
    return 7;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "dcquad-server: internal error: " << e.what() << '\n';
    return 5;
  }
}
