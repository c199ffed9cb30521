// dcquad-server — the gRPC remeshing service (proto/dcquad/v1/remesh.proto).
//   dcquad-server [--listen 127.0.0.1:50051] [--spool DIR] [--max-concurrent N] [--max-queued N]
//                 [--threads-per-job T] [--max-input-mb M] [--retention S] [--shutdown-grace S]
//                 [--tls-cert F --tls-key F [--tls-client-ca F]] [--token-file F] [--log-level L]
//                 [--cache-dir DIR] [--cache-size-mb M] [--no-cache]
//   dcquad-server --version
// Incremental re-meshing (issue 13): one result cache shared by all jobs, <spool>/result-cache
// unless --cache-dir says otherwise (keep it across restarts and spools to keep reusing),
// bounded by --cache-size-mb (least recently used entries go first).
// Roles (issue 10; deploy/README.md):
//   --role standalone    the default: jobs run in this process
//   --role coordinator   --workers dns:///dcquad-workers:50051 | ip:port,ip:port  [--task-deadline-ms MS]
//                        [--task-attempts N] [--tasks-per-job N] [--worker-token-file F]
//                        [--worker-tls-ca F [--worker-tls-name NAME]]: submesh tasks go to workers
//                        (round_robin, deadline, retries elsewhere, local when none answers)
//   --role worker        [--worker-slots N]: serves the internal TaskService only (no spool)
//   --metrics-port P [--metrics-host H]: Prometheus text at http://H:P/metrics (every role)
//   --health-listen H:P: plaintext grpc.health.v1 only (kubelet probes; TLS on the main port)
//   --health-check H:P: client mode for container health checks, exit 0 iff SERVING
//   --debug-stall-ms MS: TEST ONLY (worker) — each task sleeps MS first, to exercise deadlines
// stdout carries one line, "dcquad-server listening on port N[ metrics port M]"; logs go to stderr.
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
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "client/remote/remote_client.h"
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
  std::string cache_dir;
  double cache_size_mb = 1024;
  bool no_cache = false;
  auto* cache_dir_option = app.add_option(
      "--cache-dir", cache_dir, "result cache of incremental re-meshing, shared by all jobs (default: <spool>/result-cache)");
  app.add_option("--cache-size-mb", cache_size_mb, "the result cache's size bound, MiB")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_flag("--no-cache", no_cache, "no result cache: reuse_job_id and reuse_run reuse nothing")
      ->excludes(cache_dir_option);
  std::string role = "standalone";
  app.add_option("--role", role, "standalone, coordinator or worker")
      ->check(CLI::IsMember({"standalone", "coordinator", "worker"}))->capture_default_str();
  app.add_option("--workers", config.dispatch.workers,
                 "coordinator: dns:///name:port or a comma list of ip:port (round_robin over them)");
  long long task_deadline_ms = config.dispatch.task_deadline.count();
  app.add_option("--task-deadline-ms", task_deadline_ms, "coordinator: deadline of one remote task attempt, ms")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--task-attempts", config.dispatch.max_attempts,
                 "coordinator: remote attempts per task before running it locally")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--tasks-per-job", config.store.tasks_in_flight_per_job,
                 "coordinator: submesh tasks of one job in flight at once")
      ->check(CLI::PositiveNumber)->capture_default_str();
  std::optional<std::string> worker_token_file, worker_tls_ca;
  app.add_option("--worker-token-file", worker_token_file,
                 "coordinator: bearer token for the workers (default: the --token-file token)")
      ->check(CLI::ExistingFile);
  app.add_option("--worker-tls-ca", worker_tls_ca, "coordinator: TLS to the workers, trusting this CA (PEM)")
      ->check(CLI::ExistingFile);
  app.add_option("--worker-tls-name", config.dispatch.tls_target_name,
                 "coordinator: name to verify the workers' certificate against");
  config.task.max_running = hw;
  app.add_option("--worker-slots", config.task.max_running, "worker: tasks computed at once")
      ->check(CLI::PositiveNumber)->capture_default_str();
  long long stall_ms = 0;
  app.add_option("--debug-stall-ms", stall_ms, "TEST ONLY (worker): every task sleeps this long first")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--metrics-port", config.metrics_port, "serve Prometheus metrics on this port (0: any free one)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--metrics-host", config.metrics_host, "address the metrics listener binds")->capture_default_str();
  app.add_option("--health-listen", config.health_listen,
                 "host:port of a plaintext listener serving only grpc.health.v1 (for kubelet probes)");
  std::optional<std::string> health_check;
  app.add_option("--health-check", health_check,
                 "do not serve: ask host:port's grpc.health.v1 (plaintext) and exit 0 if SERVING, else 1");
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
  if (health_check) {  // the container HEALTHCHECK: no server, one bounded call
    dcquad::remote::ConnectOptions connect;
    connect.address = *health_check;
    connect.deadline = std::chrono::seconds(3);
    try {
      const bool serving = dcquad::remote::RemoteClient(connect).healthy();
      std::cout << (serving ? "SERVING" : "NOT_SERVING (or unreachable)") << std::endl;
      return serving ? 0 : 1;
    } catch (const std::exception& e) {
      std::cout << "UNREACHABLE: " << e.what() << std::endl;
      return 1;
    }
  }
  config.role = role == "coordinator" ? dcquad::server::ServerRole::kCoordinator
                : role == "worker"      ? dcquad::server::ServerRole::kWorker
                                        : dcquad::server::ServerRole::kStandalone;
  if ((config.role == dcquad::server::ServerRole::kCoordinator) != !config.dispatch.workers.empty()) {
    std::cerr << "dcquad-server: --workers goes with --role coordinator, and it needs them\n";
    return 1;
  }
  config.dispatch.task_deadline = std::chrono::milliseconds(task_deadline_ms);
  config.task.debug_stall = std::chrono::milliseconds(stall_ms);
  spdlog::set_default_logger(spdlog::stderr_color_mt("dcquad-server"));
  spdlog::set_level(spdlog::level::from_str(log_level));
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%e%z level=%l %v");
  try {
    config.store.spool_dir =
        spool.empty() ? std::filesystem::temp_directory_path() / "dcquad-spool" : std::filesystem::path(spool);
    config.store.threads_per_job = threads_per_job.value_or(std::max(1u, hw / config.store.max_concurrent));
    config.store.retention = std::chrono::seconds(static_cast<long long>(retention_s));
    config.store.result_cache = !no_cache;
    config.store.result_cache_dir = cache_dir;
    config.store.result_cache_bytes = static_cast<std::uint64_t>(cache_size_mb * 1024 * 1024);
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
    if (worker_token_file) {
      config.dispatch.token = trim(read_text(*worker_token_file));
    } else {
      config.dispatch.token = config.service.token;
    }
    if (worker_tls_ca) config.dispatch.tls_ca_pem = read_text(*worker_tls_ca);
    signal(SIGPIPE, SIG_IGN);  // a closed stdout (the parent read the port line) must not kill us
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
    std::cout << "dcquad-server listening on port " << server->port();
    if (server->metrics_port() > 0) std::cout << " metrics port " << server->metrics_port();
    std::cout << std::endl;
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
