#pragma once
// The remote mode of build/bin/dcquad (client/main.cpp), over RemoteClient:
//   dcquad remesh IN OUT --server ADDR [local options] [--report R] [--json] [--timeout S]
//                 [--reuse PREVIOUS_REPORT.json | --reuse-job ID]
//     (incremental re-meshing on the server: --reuse sends the previous run read from a report,
//     e.g. one `remesh --server --report` wrote; --reuse-job names a DONE job of that server. The
//     server keeps its own result cache: --cache-dir, --no-cache, --cache-size-mb are local only.)
//   dcquad jobs   [--server ADDR] [--json]
//   dcquad attach ID [OUT] [--server ADDR] [--report R] [--html R.html] [--json]
//   dcquad cancel ID [--server ADDR]
// Every remote command takes --token-file F, --tls-ca F (PEM; turns TLS on), --tls-name N and
// --deadline S (seconds per call). Progress goes to stderr as a bar when it is a terminal (quiet
// otherwise); --json prints one JSON object per event on stdout instead.
// Exit codes (as the local mode): 2 invalid input / unknown job, 3 topology, 4 resource limit or
// full server, 5 internal, 6 cancelled or deadline, 7 I/O, 8 server unreachable or auth refused.

#include <memory>
#include <optional>
#include <string>

#include "core/pipeline/remesh.h"

namespace CLI {
class App;
}

namespace dcquad::remote {

class RemoteCommands {
 public:
  // Adds --server and the remote flags to `remesh`, and the jobs, attach, cancel subcommands.
  RemoteCommands(CLI::App& app, CLI::App& remesh);
  ~RemoteCommands();

  // After parsing: if the command line asked for a remote command, runs it and returns its exit
  // code; std::nullopt for the local mode. `in`, `out`, `options`, `report_path`, `quiet` and
  // `reuse_report_path` (--reuse) are what the local `remesh` parsed.
  // \throw Error(kIo / kInvalidInput) if the --reuse report cannot be read or is not a job report.
  std::optional<int> run(const std::string& in, const std::string& out, const RemeshOptions& options,
                         const std::optional<std::string>& report_path, bool quiet,
                         const std::optional<std::string>& reuse_report_path = std::nullopt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dcquad::remote
