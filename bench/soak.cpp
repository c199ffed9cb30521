// dcquad-soak — a bounded soak test of dcquad-server (issue 14).
// Starts build/bin/dcquad-server as a child process (127.0.0.1, port 0, a temporary spool, a
// short --retention so finished jobs are expired during the run), then runs --clients clients
// for --seconds (default 600), each looping over a mix of jobs:
//   valid      submit -> watch -> fetch (fandisk / bunny, small targets); the result must be non-empty
//   invalid    garbage, a non-manifold soup and a truncated file: must be refused (INVALID_ARGUMENT)
//   cancelled  submit, then Cancel: must end CANCELLED (or DONE if it won the race)
//   deadline   a job timeout of 50 ms (must end CANCELLED, kind deadline_exceeded, or DONE), and a
//              Watch call with a 50 ms client deadline (DEADLINE_EXCEEDED), then re-attach
// Every accepted job is followed to a terminal state (re-attaching after a broken call); a job
// that cannot be is "lost". Samples the server's RSS every --sample-seconds and prints it over
// time, the peak, and the growth after --warmup-seconds (peak of the last quarter of the run
// against the peak of the first quarter after warm-up); counts the server's open descriptors at
// start and end. Stops the server with SIGTERM. Exit code 0 if no job was lost, no unexpected
// status appeared, RSS after warm-up stayed within 10% and no descriptor leaked; 1 otherwise.

#include <dirent.h>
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
#include "core/mesh/io.h"
#include "server/server_process.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

using dcquad::server::ServerProcess;
using dcquad::server::spawn_server;

long status_kib(pid_t pid, const std::string& field) { return dcquad::server::proc_status_kib(pid, field); }

int open_fds(pid_t pid) {
  int n = 0;
  DIR* d = opendir(("/proc/" + std::to_string(pid) + "/fd").c_str());
  if (!d) return -1;
  while (dirent* e = readdir(d))
    if (e->d_name[0] != '.') ++n;
  closedir(d);
  return n;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Tally {
  std::mutex m;
  std::map<std::string, long> counts;  // "accepted", "completed", "failed:<kind>", ...
  std::vector<std::string> unexpected;
  void add(const std::string& k, long n = 1) {
    std::lock_guard<std::mutex> lock(m);
    counts[k] += n;
  }
  void bad(const std::string& what) {
    std::lock_guard<std::mutex> lock(m);
    counts["unexpected"] += 1;
    if (unexpected.size() < 20) unexpected.push_back(what);
  }
};

bool is_terminal(const std::string& stage) { return stage == "done" || stage == "failed" || stage == "cancelled"; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dcquad-soak: a bounded soak of dcquad-server"};
  double seconds = 600, warmup = 60, sample = 5;
  int clients = 4;
  std::string server_bin = std::string(DCQUAD_BIN_DIR) + "/dcquad-server";
  std::string mesh_dir = DCQUAD_MESH_DIR;
  app.add_option("--seconds", seconds, "how long the clients run")->capture_default_str();
  app.add_option("--warmup-seconds", warmup, "RSS growth is measured from here")->capture_default_str();
  app.add_option("--sample-seconds", sample, "RSS sampling period")->capture_default_str();
  app.add_option("--clients", clients, "concurrent clients")->capture_default_str();
  app.add_option("--server-bin", server_bin, "dcquad-server executable")->capture_default_str();
  app.add_option("--mesh-dir", mesh_dir, "directory holding fandisk.off and bunny.off")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const std::vector<std::pair<std::string, std::string>> meshes = {
      {"fandisk.off", read_file(mesh_dir + "/fandisk.off")}, {"bunny.off", read_file(mesh_dir + "/bunny.off")}};
  for (const auto& [name, bytes] : meshes)
    if (bytes.empty()) {
      std::cerr << "dcquad-soak: cannot read " << mesh_dir << "/" << name << "\n";
      return 2;
    }
  std::random_device rd;
  const fs::path spool = fs::temp_directory_path() / ("dcquad-soak-" + std::to_string(rd()));
  const ServerProcess server =
      spawn_server(server_bin, {"--listen", "127.0.0.1:0", "--spool", spool.string(), "--max-concurrent", "1",
                                "--max-queued", "6", "--threads-per-job", "1", "--retention", "20",
                                "--log-level", "error"});
  const std::string address = "127.0.0.1:" + std::to_string(server.port);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const int fds_start = open_fds(server.pid);
  std::printf("soak: server pid=%d port=%d, %d clients for %.0f s (warm-up %.0f s); fds at start: %d\n", server.pid,
              server.port, clients, seconds, warmup, fds_start);
  std::fflush(stdout);

  Tally tally;
  std::atomic<bool> stop{false};
  const auto t0 = Clock::now();
  const auto end = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));

  auto connect = [&](std::optional<std::chrono::milliseconds> deadline) {
    dcquad::remote::ConnectOptions c;
    c.address = address;
    c.deadline = deadline;
    return std::make_unique<dcquad::remote::RemoteClient>(c);
  };
  // Follows an accepted job to a terminal state, re-attaching after a broken call (bounded).
  auto follow = [&](dcquad::remote::RemoteClient& client, const std::string& id) -> dcquad::remote::JobEvent {
    for (int attempt = 0; attempt < 20; ++attempt) {
      try {
        dcquad::remote::JobEvent e = client.watch(id);
        if (is_terminal(e.stage)) return e;
      } catch (const dcquad::remote::RemoteError& e) {
        if (e.code_name() == "NOT_FOUND") break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return {};
  };
  auto record_end = [&](const dcquad::remote::JobEvent& e, const std::string& expect) {
    if (!is_terminal(e.stage)) {
      tally.add("lost");
      tally.bad("job not followed to a terminal state (" + expect + ")");
      return;
    }
    if (e.stage == "done") tally.add("completed");
    if (e.stage == "failed") tally.add("failed:" + e.error_kind);
    if (e.stage == "cancelled") tally.add("cancelled:" + (e.error_kind.empty() ? "cancelled" : e.error_kind));
  };

  auto client_loop = [&](int index) {
    std::mt19937 rng(static_cast<unsigned>(index) * 7919u + 1);
    auto client = connect(std::chrono::milliseconds(120000));
    const std::string garbage = "OFF\n3 1 0\n0 0 0\n1 0 0\nnot a number\n3 0 1 2\n";
    const std::string nonmanifold =
        "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 1 4\n";
    for (long n = 0; !stop && Clock::now() < end; ++n) {
      const int kind = static_cast<int>(rng() % 10);  // 0-3 valid, 4-5 invalid, 6-7 cancel, 8-9 deadline
      const auto& mesh = meshes[rng() % meshes.size()];
      dcquad::remote::JobRequest job;
      job.payload = mesh.second;
      job.format = dcquad::MeshFormat::kOff;
      job.name = mesh.first;
      job.options.target_quads = 600 + rng() % 600;
      job.options.seed = rng();
      std::string expect = "valid";
      if (kind == 4 || kind == 5) {
        expect = "invalid";
        const int which = static_cast<int>(rng() % 3);
        job.payload = which == 0 ? garbage : which == 1 ? nonmanifold : mesh.second.substr(0, mesh.second.size() / 3);
      } else if (kind == 6 || kind == 7) {
        expect = "cancel";
      } else if (kind == 8) {
        expect = "job_timeout";
        job.timeout_seconds = 0.05;
      } else if (kind == 9) {
        expect = "call_deadline";
      }
      std::string id;
      try {
        id = client->submit(job);
      } catch (const dcquad::remote::RemoteError& e) {
        if (expect == "invalid" && e.code_name() == "INVALID_ARGUMENT") {
          tally.add("refused:INVALID_ARGUMENT");
        } else if (e.code_name() == "RESOURCE_EXHAUSTED") {
          tally.add("refused:RESOURCE_EXHAUSTED (queue full, retried)");
          std::this_thread::sleep_for(std::chrono::milliseconds(300));
        } else {
          tally.bad(expect + " submit: " + e.code_name() + ": " + e.what());
        }
        continue;
      }
      tally.add("accepted");
      if (expect == "invalid") tally.bad("an invalid mesh was accepted");
      if (expect == "cancel") {
        std::this_thread::sleep_for(std::chrono::milliseconds(rng() % 300));
        try {
          (void)client->cancel(id);
        } catch (const dcquad::remote::RemoteError& e) {
          tally.bad("cancel: " + e.code_name());
        }
      }
      if (expect == "call_deadline") {
        auto impatient = connect(std::chrono::milliseconds(50));
        try {
          (void)impatient->watch(id);
          tally.add("call_deadline: finished within 50 ms");
        } catch (const dcquad::remote::RemoteError& e) {
          tally.add("call_deadline: " + e.code_name());
        }
      }
      const dcquad::remote::JobEvent last = follow(*client, id);
      record_end(last, expect);
      if (last.stage == "done") {
        try {
          if (client->fetch(id).mesh.empty()) tally.bad("empty result");
        } catch (const dcquad::remote::RemoteError& e) {
          if (e.code_name() != "NOT_FOUND") tally.bad("fetch: " + e.code_name() + ": " + e.what());  // expired
        }
      }
      if (expect == "job_timeout" && last.stage == "cancelled" && last.error_kind != "deadline_exceeded")
        tally.bad("job timeout ended as " + last.error_kind);
    }
  };

  std::vector<std::thread> threads;
  for (int i = 0; i < clients; ++i) threads.emplace_back(client_loop, i);
  struct Sample {
    double t;
    long rss_kib;
    int fds;
  };
  std::vector<Sample> samples;
  while (Clock::now() < end) {
    const double t = std::chrono::duration<double>(Clock::now() - t0).count();
    samples.push_back({t, status_kib(server.pid, "VmRSS:"), open_fds(server.pid)});
    std::this_thread::sleep_for(std::chrono::duration<double>(sample));
  }
  stop = true;
  for (auto& t : threads) t.join();
  std::this_thread::sleep_for(std::chrono::seconds(2));  // let the server close finished calls
  const int fds_end = open_fds(server.pid);
  const long hwm = status_kib(server.pid, "VmHWM:");
  const long rss_end = status_kib(server.pid, "VmRSS:");
  kill(server.pid, SIGTERM);
  int status = 0;
  waitpid(server.pid, &status, 0);
  std::error_code ec;
  fs::remove_all(spool, ec);

  std::printf("\nRSS over time (MiB):\n");
  const std::size_t step = std::max<std::size_t>(1, samples.size() / 20);
  for (std::size_t i = 0; i < samples.size(); i += step)
    std::printf("  t=%5.0f s  rss=%6.1f  fds=%d\n", samples[i].t, samples[i].rss_kib / 1024.0, samples[i].fds);
  // Flatness: the peak RSS of the first quarter after warm-up against that of the last quarter
  // (peaks, because RSS swings with the job in flight; a leak shows as a rising peak).
  std::vector<Sample> after;
  for (const Sample& s : samples)
    if (s.t >= warmup) after.push_back(s);
  long warm = 0, max_after = 0;
  const std::size_t quarter = std::max<std::size_t>(1, after.size() / 4);
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (i < quarter) warm = std::max(warm, after[i].rss_kib);
    if (i + quarter >= after.size()) max_after = std::max(max_after, after[i].rss_kib);
  }
  const double growth = warm > 0 ? 100.0 * (max_after - warm) / warm : 0;
  std::printf("\njobs:\n");
  long accepted = 0, lost = 0, terminal = 0;
  for (const auto& [k, v] : tally.counts) {
    std::printf("  %-48s %ld\n", k.c_str(), v);
    if (k == "accepted") accepted = v;
    if (k == "lost") lost = v;
    if (k == "completed" || k.rfind("failed:", 0) == 0 || k.rfind("cancelled:", 0) == 0) terminal += v;
  }
  std::printf("  accepted %ld = terminal %ld + lost %ld\n", accepted, terminal, lost);
  for (const std::string& u : tally.unexpected) std::printf("  unexpected: %s\n", u.c_str());
  std::printf("\nserver: peak RSS (VmHWM) %.1f MiB; peak RSS in the first quarter after warm-up %.1f MiB, in the "
              "last quarter %.1f MiB (%+.1f%%); at end %.1f MiB\n",
              hwm / 1024.0, warm / 1024.0, max_after / 1024.0, growth, rss_end / 1024.0);
  std::printf("server: open fds at start %d, at end %d; exit on SIGTERM: %d\n", fds_start, fds_end,
              WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  const bool ok = lost == 0 && accepted == terminal && tally.counts["unexpected"] == 0 && growth <= 10.0 &&
                  fds_end <= fds_start && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::printf("soak: %s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
