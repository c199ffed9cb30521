// dcquad-distributed-bench — throughput of the coordinator/worker fan-out (issue 10) on loopback.
// For every worker count W of --workers (0 = a standalone server, the baseline), starts W
// `dcquad-server --role worker` children (--worker-slots 1 each: one task at a time, as one
// worker core) and one coordinator (or the standalone server) with the same job settings, runs
// --jobs jobs of the given meshes from --clients concurrent clients (submit -> watch -> fetch),
// and prints per W: wall time, jobs/s, p50 job latency, tasks run remotely / locally (from the
// coordinator's /metrics), and the mean per-stage times of the jobs' reports (quadrangulate is
// the part workers take over; the rest runs on the coordinator). Bounded: every call has a
// deadline; children are killed at the end. Loopback only.
//   dcquad-distributed-bench [--workers 0,1,2,4] [--jobs 6] [--clients 2] [--target-quads 3000]
//                            [--mesh fandisk.off ...] [--server build/bin/dcquad-server]

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "client/remote/remote_client.h"
#include "core/mesh/io.h"
#include "server/server_process.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using dcquad::server::ServerProcess;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string http_get(int port, const std::string& path) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "";
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string reply;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
    const std::string request = "GET " + path + " HTTP/1.0\r\n\r\n";
    (void)::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    while (Clock::now() < deadline) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      char buf[4096];
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      reply.append(buf, static_cast<std::size_t>(n));
    }
  }
  ::close(fd);
  return reply;
}

double metric(const std::string& text, const std::string& series) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(series + " ", 0) == 0) return std::stod(line.substr(series.size() + 1));
  return 0;
}

struct Row {
  int workers = 0;
  std::size_t ok = 0, failed = 0;
  double wall_s = 0, p50_s = 0;
  double remote = 0, local = 0;
  double total_ms = 0, quadrangulate_ms = 0;  // means over the jobs' reports
};

Row run(int workers, const std::string& binary, const std::vector<std::pair<std::string, std::string>>& meshes,
        std::size_t jobs, unsigned clients, std::size_t target_quads) {
  dcquad::server::SpawnOptions spawn;
  spawn.quiet_stderr = true;
  std::vector<ServerProcess> pool;
  std::string list;
  for (int w = 0; w < workers; ++w) {
    pool.push_back(dcquad::server::spawn_server(
        binary, {"--role", "worker", "--listen", "127.0.0.1:0", "--worker-slots", "1", "--log-level", "warn"}, spawn));
    list += (w ? "," : "") + std::string("127.0.0.1:") + std::to_string(pool.back().port);
  }
  std::random_device rd;
  const fs::path spool = fs::temp_directory_path() / ("dcquad-dbench-" + std::to_string(rd()));
  std::vector<std::string> args = {"--listen", "127.0.0.1:0", "--spool", spool.string(), "--max-concurrent",
                                   std::to_string(clients), "--max-queued", std::to_string(clients + 2),
                                   "--threads-per-job", "1", "--metrics-port", "0", "--log-level", "warn"};
  if (workers > 0) {
    for (const char* a : {"--role", "coordinator", "--tasks-per-job", "8", "--workers"}) args.emplace_back(a);
    args.push_back(list);
  }
  ServerProcess server = dcquad::server::spawn_server(binary, args, spawn);
  dcquad::remote::ConnectOptions connect;
  connect.address = "127.0.0.1:" + std::to_string(server.port);
  connect.deadline = std::chrono::seconds(600);

  Row row;
  row.workers = workers;
  std::mutex mutex;
  std::vector<double> latencies;
  std::atomic<std::size_t> next{0};
  const auto start = Clock::now();
  std::vector<std::thread> threads;
  for (unsigned c = 0; c < clients; ++c)
    threads.emplace_back([&] {
      dcquad::remote::RemoteClient client(connect);
      for (std::size_t j = next++; j < jobs; j = next++) {
        const auto& [name, bytes] = meshes[j % meshes.size()];
        dcquad::remote::JobRequest request;
        request.payload = bytes;
        request.format = dcquad::format_from_path(name);
        request.options.target_quads = target_quads;
        request.name = name;
        const auto t0 = Clock::now();
        try {
          const std::string id = client.submit(request);
          const auto last = client.watch(id);
          if (last.stage != "done") throw std::runtime_error(last.error_message);
          const auto result = client.fetch(id);
          const auto report = nlohmann::json::parse(result.report_json);
          std::lock_guard<std::mutex> lock(mutex);
          latencies.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
          row.total_ms += report["timings_ms"]["total"].get<double>();
          row.quadrangulate_ms += report["timings_ms"]["quadrangulate"].get<double>();
          ++row.ok;
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(mutex);
          std::cerr << "job " << j << " (" << name << ") failed: " << e.what() << '\n';
          ++row.failed;
        }
      }
    });
  for (auto& t : threads) t.join();
  row.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::sort(latencies.begin(), latencies.end());
  if (!latencies.empty()) row.p50_s = latencies[latencies.size() / 2];
  if (row.ok > 0) {
    row.total_ms /= static_cast<double>(row.ok);
    row.quadrangulate_ms /= static_cast<double>(row.ok);
  }
  const std::string m = http_get(server.metrics_port, "/metrics");
  row.remote = metric(m, "dcquad_tasks_total{state=\"remote\"}");
  row.local = metric(m, "dcquad_tasks_total{state=\"local\"}");
  dcquad::server::stop_server(server, SIGTERM);
  for (auto& w : pool) dcquad::server::stop_server(w, SIGTERM);
  std::error_code ec;
  fs::remove_all(spool, ec);
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dcquad-distributed-bench: coordinator + worker throughput on loopback"};
  std::vector<int> worker_counts = {0, 1, 2, 4};
  std::size_t jobs = 6, target_quads = 3000;
  unsigned clients = 2;
  std::vector<std::string> mesh_names = {"fandisk.off", "rocker-arm.obj"};
  std::string binary = std::string(DCQUAD_BIN_DIR) + "/dcquad-server";
  app.add_option("--workers", worker_counts, "worker counts to measure (0: standalone baseline)")->delimiter(',');
  app.add_option("--jobs", jobs, "jobs per worker count")->check(CLI::PositiveNumber);
  app.add_option("--clients", clients, "concurrent clients (= the server's --max-concurrent)")->check(CLI::PositiveNumber);
  app.add_option("--target-quads", target_quads, "target quads per job")->check(CLI::PositiveNumber);
  app.add_option("--mesh", mesh_names, "meshes (file names in the shared mesh folder, or paths), used in turn");
  app.add_option("--server", binary, "the dcquad-server binary");
  CLI11_PARSE(app, argc, argv);
  std::vector<std::pair<std::string, std::string>> meshes;
  for (const auto& name : mesh_names) {
    const fs::path path = fs::exists(name) ? fs::path(name) : fs::path(DCQUAD_MESH_DIR) / name;
    if (!fs::exists(path)) {
      std::cerr << "no mesh " << path << '\n';
      return 1;
    }
    meshes.emplace_back(path.filename().string(), read_bytes(path));
  }
  std::printf("%u cores; %zu jobs of", std::max(1u, std::thread::hardware_concurrency()), jobs);
  for (const auto& m : meshes) std::printf(" %s", m.first.c_str());
  std::printf(" (target %zu quads), %u clients, workers with 1 slot each\n", target_quads, clients);
  std::printf("%-8s %6s %7s %8s %7s %7s %7s %9s %9s\n", "workers", "ok", "wall_s", "jobs/s", "p50_s", "remote",
              "local", "total_ms", "quad_ms");
  int status = 0;
  for (int w : worker_counts) {
    const Row r = run(w, binary, meshes, jobs, clients, target_quads);
    std::printf("%-8s %6zu %7.2f %8.3f %7.2f %7.0f %7.0f %9.0f %9.0f\n",
                w == 0 ? "0 (std)" : std::to_string(w).c_str(), r.ok, r.wall_s,
                static_cast<double>(r.ok) / r.wall_s, r.p50_s, r.remote, r.local, r.total_ms, r.quadrangulate_ms);
    std::fflush(stdout);
    if (r.failed > 0) status = 1;
  }
  return status;
}
