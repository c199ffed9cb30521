// dcquad-load-test — a bounded load test of dcquad-server on loopback.
// Starts build/bin/dcquad-server as a child process (127.0.0.1, port 0, a temporary spool), then
// runs two phases of concurrent clients, each client doing submit -> watch -> fetch in a loop:
//   below: --clients-below clients (<= --max-queued, so admission never refuses): 0 errors wanted
//   above: --clients-above clients (over the admission limit): only RESOURCE_EXHAUSTED wanted
// Prints throughput, p50/p99 latency (submit to fetched result), errors by status code and the
// server's peak RSS (VmHWM), then stops the server with SIGTERM. Exit code 0 if both phases met
// their expectation, 1 otherwise.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "client/remote/remote_client.h"
#include "server/server_process.h"
#include "core/mesh/io.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

using dcquad::server::ServerProcess;
using dcquad::server::spawn_server;

long peak_rss_kib(pid_t pid) { return dcquad::server::proc_status_kib(pid, "VmHWM:"); }

struct Job {
  std::string name;
  dcquad::remote::JobRequest request;
};

struct PhaseResult {
  std::size_t ok = 0;
  std::map<std::string, std::size_t> errors;  // status code name -> count
  std::vector<double> latency_s;
  double wall_s = 0;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

PhaseResult run_phase(const std::string& address, const std::vector<Job>& jobs, int clients, int jobs_per_client,
                      double time_limit_s) {
  PhaseResult result;
  std::mutex m;
  const auto start = Clock::now();
  const auto stop_at = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_limit_s));
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      dcquad::remote::ConnectOptions options;
      options.address = address;
      options.deadline = std::chrono::seconds(300);
      dcquad::remote::RemoteClient client(options);
      for (int k = 0; k < jobs_per_client && Clock::now() < stop_at; ++k) {
        const Job& job = jobs[static_cast<std::size_t>(c + k) % jobs.size()];
        const auto t0 = Clock::now();
        try {
          const std::string id = client.submit(job.request);
          const auto last = client.watch(id);
          if (last.stage != "done") throw dcquad::remote::RemoteError(2, "JOB_" + last.stage, last.error_message);
          const auto r = client.fetch(id);
          if (r.mesh.empty()) throw dcquad::remote::RemoteError(2, "EMPTY_RESULT", "empty");
          std::lock_guard<std::mutex> lock(m);
          ++result.ok;
          result.latency_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
        } catch (const dcquad::remote::RemoteError& e) {
          std::lock_guard<std::mutex> lock(m);
          ++result.errors[e.code_name()];
        }
      }
    });
  }
  for (auto& t : threads) t.join();
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

void print_phase(const std::string& label, int clients, const PhaseResult& r) {
  std::size_t errors = 0;
  for (const auto& [code, n] : r.errors) errors += n;
  std::printf("%-6s clients=%-3d ok=%-4zu errors=%-4zu throughput=%.2f jobs/s  p50=%.2f s  p99=%.2f s  wall=%.1f s",
              label.c_str(), clients, r.ok, errors, static_cast<double>(r.ok) / std::max(1e-9, r.wall_s),
              percentile(r.latency_s, 0.5), percentile(r.latency_s, 0.99), r.wall_s);
  for (const auto& [code, n] : r.errors) std::printf("  %s=%zu", code.c_str(), n);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dcquad-load-test: concurrent clients against dcquad-server on loopback"};
  std::string server_bin = (fs::path(argv[0]).parent_path() / "dcquad-server").string();
  std::string mesh_dir = DCQUAD_MESH_DIR;
  std::vector<std::string> meshes = {"fandisk.off", "bunny.off", "rocker-arm.obj", "teapot.obj"};
  int max_concurrent = 2, max_queued = 4, threads_per_job = 1, clients_below = 4, clients_above = 16,
      jobs_per_client = 3;
  std::size_t target_quads = 2000;
  double time_limit_s = 120;
  app.add_option("--server-bin", server_bin, "dcquad-server executable")->capture_default_str();
  app.add_option("--mesh-dir", mesh_dir, "directory of the meshes")->capture_default_str();
  app.add_option("--meshes", meshes, "mesh files (mixed round-robin over the clients)");
  app.add_option("--max-concurrent", max_concurrent, "server --max-concurrent")->capture_default_str();
  app.add_option("--max-queued", max_queued, "server --max-queued (the admission limit)")->capture_default_str();
  app.add_option("--threads-per-job", threads_per_job, "server --threads-per-job")->capture_default_str();
  app.add_option("--clients-below", clients_below, "clients of the phase below the limit (<= max-queued)")
      ->capture_default_str();
  app.add_option("--clients-above", clients_above, "clients of the phase above the limit")->capture_default_str();
  app.add_option("--jobs-per-client", jobs_per_client, "jobs each client runs, one after another")
      ->capture_default_str();
  app.add_option("--target-quads", target_quads, "target quads of every job")->capture_default_str();
  app.add_option("--time-limit", time_limit_s, "seconds per phase after which clients start no new job")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::vector<Job> jobs;
  for (const auto& name : meshes) {
    Job job;
    job.name = name;
    std::ifstream in(fs::path(mesh_dir) / name, std::ios::binary);
    if (!in) {
      std::cerr << "dcquad-load-test: cannot read " << (fs::path(mesh_dir) / name).string() << '\n';
      return 1;
    }
    std::ostringstream s;
    s << in.rdbuf();
    job.request.payload = s.str();
    job.request.format = dcquad::format_from_path(name);
    job.request.options.target_quads = target_quads;
    job.request.name = name;
    jobs.push_back(std::move(job));
  }

  const fs::path spool = fs::temp_directory_path() / ("dcquad-load-" + std::to_string(getpid()));
  ServerProcess server;
  try {
    server = spawn_server(server_bin, {"--listen", "127.0.0.1:0", "--spool", spool.string(), "--max-concurrent",
                                       std::to_string(max_concurrent), "--max-queued", std::to_string(max_queued),
                                       "--threads-per-job", std::to_string(threads_per_job), "--log-level", "warn",
                                       "--shutdown-grace", "5"});
  } catch (const std::exception& e) {
    std::cerr << "dcquad-load-test: " << e.what() << '\n';
    return 1;
  }
  const std::string address = "127.0.0.1:" + std::to_string(server.port);
  std::printf("server pid=%d port=%d max_concurrent=%d max_queued=%d threads_per_job=%d; meshes:", server.pid,
              server.port, max_concurrent, max_queued, threads_per_job);
  for (const auto& j : jobs) std::printf(" %s (%zu KiB)", j.name.c_str(), j.request.payload.size() / 1024);
  std::printf("; target_quads=%zu\n", target_quads);

  const PhaseResult below = run_phase(address, jobs, clients_below, jobs_per_client, time_limit_s);
  print_phase("below", clients_below, below);
  const PhaseResult above = run_phase(address, jobs, clients_above, jobs_per_client, time_limit_s);
  print_phase("above", clients_above, above);
  const long rss = peak_rss_kib(server.pid);
  std::printf("server peak RSS (VmHWM): %.1f MiB\n", static_cast<double>(rss) / 1024.0);

  const auto t0 = Clock::now();
  kill(server.pid, SIGTERM);
  int status = 0;
  waitpid(server.pid, &status, 0);
  std::printf("server stopped on SIGTERM in %.2f s, exit code %d\n",
              std::chrono::duration<double>(Clock::now() - t0).count(), WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  std::error_code ec;
  fs::remove_all(spool, ec);

  bool pass = below.errors.empty() && below.ok > 0;
  for (const auto& [code, n] : above.errors) pass = pass && code == "RESOURCE_EXHAUSTED";
  std::printf("%s: below the limit %s; above it %s\n", pass ? "PASS" : "FAIL",
              below.errors.empty() ? "0 errors" : "had errors",
              above.errors.size() <= 1 && (above.errors.empty() || above.errors.count("RESOURCE_EXHAUSTED"))
                  ? "only RESOURCE_EXHAUSTED"
                  : "other errors");
  return pass ? 0 : 1;
}
