#pragma once
// Starting build/bin/dcquad-server as a child process (for the reliability tests, the load test
// and the soak): fork + exec with the given arguments, then read the "listening on port N" line
// it prints on stdout, with a bounded wait. POSIX only; not thread-safe against other forks.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace dcquad::server {

struct ServerProcess {
  pid_t pid = -1;
  int port = 0;
  int metrics_port = 0;  // from "... metrics port M" on the same line; 0 if absent
};

struct SpawnOptions {
  std::chrono::seconds timeout{30};  // how long to wait for the port line
  bool quiet_stderr = false;         // send the child's stderr to /dev/null
};

// \throw std::runtime_error if the child cannot start or reports no port in time (it is killed).
ServerProcess spawn_server(const std::string& binary, const std::vector<std::string>& args,
                           const SpawnOptions& options = {});

// Sends `signal` and waits for the child; no-op when pid <= 0. Returns the wait status.
int stop_server(ServerProcess& server, int signal);

// A field of /proc/PID/status in KiB (e.g. "VmHWM:", "VmRSS:"), or -1.
long proc_status_kib(pid_t pid, const std::string& field);

}  // namespace dcquad::server
