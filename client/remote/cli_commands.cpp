#include "client/remote/cli_commands.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "client/html_report.h"
#include "client/remote/remote_client.h"
#include "core/error.h"
#include "core/mesh/io.h"
#include "core/pipeline/reuse.h"

namespace dcquad::remote {
namespace {

struct Flags {
  std::optional<std::string> server, token_file, tls_ca, tls_name;
  std::optional<double> deadline_s;
  bool json = false;
};

void add_flags(CLI::App& cmd, Flags& f, bool on_remesh) {
  cmd.add_option("--server", f.server,
                 on_remesh ? "remesh on this dcquad-server (host:port) instead of locally"
                           : "dcquad-server address host:port (default 127.0.0.1:50051)");
  cmd.add_option("--token-file", f.token_file, "file holding the server's bearer token")->check(CLI::ExistingFile);
  cmd.add_option("--tls-ca", f.tls_ca, "CA certificate (PEM) of the server; turns TLS on")->check(CLI::ExistingFile);
  cmd.add_option("--tls-name", f.tls_name, "name to check the server certificate against");
  cmd.add_option("--deadline", f.deadline_s, "seconds each call may take")->check(CLI::PositiveNumber);
  cmd.add_flag("--json", f.json, "machine-readable events on stdout (one JSON object a line)");
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::kIo, "cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(ErrorKind::kIo, "cannot open " + path + " for writing");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(ErrorKind::kIo, "cannot write " + path);
}

ConnectOptions connect_options(const Flags& f) {
  ConnectOptions c;
  c.address = f.server.value_or("127.0.0.1:50051");
  if (f.token_file) {
    std::string t = read_text(*f.token_file);
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
    c.token = t;
  }
  if (f.tls_ca) c.tls_ca_pem = read_text(*f.tls_ca);
  if (f.tls_name) c.tls_target_name = *f.tls_name;
  if (f.deadline_s) c.deadline = std::chrono::milliseconds(static_cast<long long>(*f.deadline_s * 1000));
  return c;
}

int exit_code_of_status(const std::string& name) {
  if (name == "INVALID_ARGUMENT" || name == "NOT_FOUND" || name == "FAILED_PRECONDITION") return 2;
  if (name == "RESOURCE_EXHAUSTED") return 4;
  if (name == "CANCELLED" || name == "DEADLINE_EXCEEDED") return 6;
  if (name == "UNAVAILABLE" || name == "UNAUTHENTICATED" || name == "PERMISSION_DENIED") return 8;
  return 5;
}

int exit_code_of_kind(const std::string& kind) {
  if (kind == "invalid_input") return 2;
  if (kind == "topology") return 3;
  if (kind == "resource_exhausted") return 4;
  if (kind == "cancelled" || kind == "deadline_exceeded" || kind == "shutdown") return 6;
  if (kind == "io") return 7;
  return 5;
}

nlohmann::json event_json(const std::string& id, const JobEvent& e) {
  nlohmann::json j{{"job", id}, {"stage", e.stage}, {"fraction", e.fraction}};
  if (e.submeshes_total > 0) {
    j["submeshes_done"] = e.submeshes_done;
    j["submeshes_total"] = e.submeshes_total;
  }
  if (e.fallback_submesh) j["fallback"] = {{"submesh", *e.fallback_submesh}, {"reason", e.fallback_reason}};
  if (!e.error_kind.empty()) j["error"] = {{"kind", e.error_kind}, {"message", e.error_message}};
  return j;
}

// Prints progress: JSON lines, a bar on a terminal's stderr, or nothing.
class Progress {
 public:
  Progress(std::string id, bool json, bool quiet)
      : id_(std::move(id)), json_(json), bar_(!json && !quiet && ::isatty(STDERR_FILENO) == 1) {}
  ~Progress() { finish(); }
  void operator()(const JobEvent& e) {
    if (json_) {
      std::cout << event_json(id_, e).dump() << std::endl;
      return;
    }
    if (e.fallback_submesh && !bar_) return;
    if (e.fallback_submesh)
      std::cerr << "\r\033[K[warning] submesh " << *e.fallback_submesh << ": " << e.fallback_reason << '\n';
    if (!bar_) return;
    const int width = 30;
    const int filled = static_cast<int>(e.fraction * width + 0.5);
    std::cerr << "\r\033[K" << e.stage << " [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '-') << "] "
              << static_cast<int>(e.fraction * 100 + 0.5) << '%' << std::flush;
    drawn_ = true;
  }
  void finish() {
    if (drawn_) std::cerr << '\n';
    drawn_ = false;
  }

 private:
  std::string id_;
  bool json_, bar_, drawn_ = false;
};

// Watches a job to its end, then writes its result. Returns the exit code.
int follow_and_fetch(RemoteClient& client, const std::string& id, const std::optional<std::string>& out,
                     const std::optional<std::string>& report_path, bool json, bool quiet,
                     const std::optional<std::string>& html_path = std::nullopt) {
  JobEvent last;
  {
    Progress progress(id, json, quiet);
    last = client.watch(id, [&](const JobEvent& e) { progress(e); });
  }
  if (last.stage != "done") {
    std::cerr << "dcquad: job " << id << " " << last.stage;
    if (!last.error_kind.empty()) std::cerr << " (" << last.error_kind << "): " << last.error_message;
    std::cerr << '\n';
    return exit_code_of_kind(last.error_kind.empty() ? "cancelled" : last.error_kind);
  }
  if (!out && !report_path && !html_path) return 0;
  const JobResult result = client.fetch(id);
  if (out) write_bytes(*out, result.mesh);
  if (report_path) write_bytes(*report_path, nlohmann::json::parse(result.report_json).dump(2) + "\n");
  if (html_path) {  // the server keeps the job's report: the page is built from it and the result
    std::istringstream bytes(result.mesh);
    const IndexedMesh mesh = read_mesh(bytes, result.format, "job " + id + " result");
    const nlohmann::json report = nlohmann::json::parse(result.report_json);
    client::HtmlReportInput page;
    page.output = &mesh;
    page.report = &report;
    page.title = "dcquad job " + id;
    client::write_html_report(*html_path, page);
  }
  if (json) {
    std::cout << nlohmann::json{{"job", id}, {"stage", "fetched"}, {"output", out.value_or("")}, {"bytes", result.mesh.size()}}.dump()
              << std::endl;
  } else if (!quiet) {
    std::cout << "job:     " << id << "\n";
    if (out) std::cout << "output:  " << *out << " (" << result.mesh.size() << " bytes)\n";
    const nlohmann::json report = nlohmann::json::parse(result.report_json, nullptr, false);
    if (report.is_object() && report.contains("reuse") && report["reuse"].value("requested", false))
      std::cout << "reuse:   " << report["reuse"].value("reused", 0) << " of " << report["submeshes"].size()
                << " submeshes reused, " << report["reuse"].value("remeshed", 0) << " re-meshed ("
                << report["reuse"].value("released", 0) << " released)\n";
  }
  return 0;
}

}  // namespace

struct RemoteCommands::Impl {
  CLI::App* remesh = nullptr;
  CLI::App *jobs = nullptr, *attach = nullptr, *cancel = nullptr;
  Flags remesh_flags, jobs_flags, attach_flags, cancel_flags;
  std::optional<double> timeout_s;
  std::optional<std::string> reuse_job;
  std::string job_id;
  std::optional<std::string> attach_out, attach_report, attach_html;
};

RemoteCommands::RemoteCommands(CLI::App& app, CLI::App& remesh) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.remesh = &remesh;
  add_flags(remesh, m.remesh_flags, true);
  remesh.add_option("--timeout", m.timeout_s, "remote: the job's time budget on the server, seconds")
      ->check(CLI::PositiveNumber);
  auto* reuse_job = remesh.add_option(
      "--reuse-job", m.reuse_job,
      "remote: reuse the unchanged submeshes of this DONE job of the server (--reuse R.json sends a report instead)");
  if (CLI::Option* reuse = remesh.get_option_no_throw("--reuse")) reuse_job->excludes(reuse);
  m.jobs = app.add_subcommand("jobs", "list the jobs of a dcquad-server");
  add_flags(*m.jobs, m.jobs_flags, false);
  m.attach = app.add_subcommand("attach", "follow a server job by id, then download its result");
  m.attach->add_option("id", m.job_id, "job id (from remesh --server or jobs)")->required();
  m.attach->add_option("output", m.attach_out, "write the result mesh here");
  m.attach->add_option("--report", m.attach_report, "write the job report (JSON) here");
  m.attach->add_option("--html", m.attach_html, "write the job's self-contained HTML report here");
  add_flags(*m.attach, m.attach_flags, false);
  m.cancel = app.add_subcommand("cancel", "cancel a server job by id");
  m.cancel->add_option("id", m.job_id, "job id")->required();
  add_flags(*m.cancel, m.cancel_flags, false);
}

RemoteCommands::~RemoteCommands() = default;

std::optional<int> RemoteCommands::run(const std::string& in, const std::string& out, const RemeshOptions& options,
                                       const std::optional<std::string>& report_path, bool quiet,
                                       const std::optional<std::string>& reuse_report_path) {
  Impl& m = *impl_;
  const bool remote_remesh = *m.remesh && m.remesh_flags.server.has_value();
  if (*m.remesh && m.reuse_job && !remote_remesh) {
    std::cerr << "dcquad: --reuse-job names a server job; it needs --server (locally: --reuse R.json)\n";
    return 1;
  }
  if (!remote_remesh && !*m.jobs && !*m.attach && !*m.cancel) return std::nullopt;
  const Flags& flags = remote_remesh ? m.remesh_flags
                       : *m.jobs     ? m.jobs_flags
                       : *m.attach   ? m.attach_flags
                                     : m.cancel_flags;
  try {
    RemoteClient client(connect_options(flags));
    if (remote_remesh) {
      JobRequest request;
      request.payload = read_text(in);
      request.format = format_from_path(in);
      request.options = options;
      request.output_format = format_from_path(out);
      request.timeout_seconds = m.timeout_s;
      request.name = in;
      if (m.reuse_job) request.reuse_job_id = *m.reuse_job;
      if (reuse_report_path) {  // the previous job's report, e.g. from `remesh --server ... --report`
        const std::string text = read_text(*reuse_report_path);
        nlohmann::json report = nlohmann::json::parse(text, nullptr, false);
        if (report.is_discarded()) throw Error(ErrorKind::kInvalidInput, *reuse_report_path + ": not JSON");
        request.reuse = previous_run_from_json(report);
      }
      const std::string id = client.submit(request);
      if (!flags.json && !quiet) std::cerr << "dcquad: job " << id << " accepted by " << *flags.server << '\n';
      return follow_and_fetch(client, id, out, report_path, flags.json, quiet);
    }
    if (*m.attach)
      return follow_and_fetch(client, m.job_id, m.attach_out, m.attach_report, flags.json, false, m.attach_html);
    if (*m.cancel) {
      const std::string stage = client.cancel(m.job_id);
      if (flags.json)
        std::cout << nlohmann::json{{"job", m.job_id}, {"stage", stage}}.dump() << std::endl;
      else
        std::cout << m.job_id << ' ' << stage << '\n';
      return 0;
    }
    const std::vector<JobSummary> jobs = client.list();
    if (flags.json) {
      nlohmann::json all = nlohmann::json::array();
      for (const auto& j : jobs)
        all.push_back({{"id", j.id}, {"name", j.name}, {"stage", j.stage}, {"fraction", j.fraction},
                       {"error_kind", j.error_kind}, {"error_message", j.error_message},
                       {"input_bytes", j.input_bytes}, {"submitted_unix_ms", j.submitted_unix_ms},
                       {"finished_unix_ms", j.finished_unix_ms}});
      std::cout << all.dump(2) << '\n';
    } else {
      for (const auto& j : jobs) {
        std::cout << j.id << "  " << j.stage;
        if (j.stage != "done" && j.stage != "failed" && j.stage != "cancelled")
          std::cout << ' ' << static_cast<int>(j.fraction * 100 + 0.5) << '%';
        std::cout << "  " << j.name;
        if (!j.error_kind.empty()) std::cout << "  (" << j.error_kind << ": " << j.error_message << ')';
        std::cout << '\n';
      }
    }
    return 0;
  } catch (const RemoteError& e) {
    std::cerr << "dcquad: server error (" << e.code_name() << "): " << e.what() << '\n';
    return exit_code_of_status(e.code_name());
  }
}

}  // namespace dcquad::remote
