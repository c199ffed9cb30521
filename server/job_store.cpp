#include "server/job_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>
#include <openssl/evp.h>
#include <spdlog/spdlog.h>

#include "client/remote/previous_run_wire.h"
#include "core/mesh/io.h"
#include "core/pipeline/remesh.h"
#include "core/pipeline/remesh_report.h"
#include "core/pipeline/result_cache.h"
#include "core/pipeline/reuse.h"
#include "server/convert.h"
#include "server/status_mapping.h"

namespace dcquad::server {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::int64_t unix_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

bool is_terminal(v1::Stage s) {
  return s == v1::STAGE_DONE || s == v1::STAGE_FAILED || s == v1::STAGE_CANCELLED;
}

std::string new_job_id() {
  static std::mutex m;
  static std::mt19937_64 rng{std::random_device{}()};
  std::lock_guard<std::mutex> lock(m);
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(rng()),
                static_cast<unsigned long long>(rng()));
  return buf;
}

// Writes `bytes` to `path` atomically: a temporary file in the same directory, fsync, rename.
void write_atomically(const fs::path& path, const std::string& bytes) {
  const fs::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(ErrorKind::kIo, "cannot create " + tmp.string());
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) {
      ::close(fd);
      throw Error(ErrorKind::kIo, "cannot write " + tmp.string());
    }
    done += static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  if (::close(fd) != 0 || !synced) throw Error(ErrorKind::kIo, "cannot write " + tmp.string());
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw Error(ErrorKind::kIo, "cannot rename " + tmp.string() + ": " + ec.message());
  // Make the rename itself durable (the directory entry), so a crash cannot undo it.
  const int dir = ::open(path.parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    (void)::fsync(dir);
    ::close(dir);
  }
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::kIo, "cannot open " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string sha256(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr);
  return std::string(reinterpret_cast<const char*>(md), len);
}

std::string to_hex(const std::string& raw) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char c : raw) {
    out += digits[c >> 4];
    out += digits[c & 15];
  }
  return out;
}

// reliability: the checksum of a stored result, "<sha256 hex> <bytes>\n" in result.sha256, written
// (atomically) after the result and before info.pb says DONE; verified before a result is served.
constexpr const char* kChecksumFile = "result.sha256";
constexpr const char* kCacheDir = "result-cache";  // under the spool; not a job
std::string checksum_line(const std::string& raw_sha, std::uint64_t bytes) {
  return to_hex(raw_sha) + " " + std::to_string(bytes) + "\n";
}

// reliability: how many times a worker started the job (the file "attempts"); a job the server
// died during kMaxAttempts times is failed at the next start instead of being run again.
constexpr int kMaxAttempts = 3;
int read_attempts(const fs::path& dir) {
  std::ifstream in(dir / "attempts");
  int n = 0;
  return (in >> n) ? n : 0;
}

// The ErrorKind whose error_kind_name() is `name`; kInternal if none is.
ErrorKind kind_from_name(const std::string& name) {
  for (ErrorKind k : {ErrorKind::kInvalidInput, ErrorKind::kTopology, ErrorKind::kResourceExhausted,
                      ErrorKind::kSolver, ErrorKind::kCancelled, ErrorKind::kIo, ErrorKind::kInternal})
    if (name == error_kind_name(k)) return k;
  return ErrorKind::kInternal;
}

struct Job {
  std::string id;
  fs::path dir;
  v1::JobSpec spec;  // without payload
  std::shared_ptr<const IndexedMesh> input;  // released once the job has run
  std::optional<Clock::time_point> deadline;
  std::atomic<bool> cancel_requested{false};

  // Guarded by Impl::mutex.
  v1::JobInfo info;
  std::vector<std::pair<std::uint64_t, v1::JobEvent>> events;
  std::optional<ErrorKind> error_kind;
  JobOutcome outcome;
};

}  // namespace

struct JobStore::Impl {
  JobStoreOptions options;
  std::shared_ptr<ResultCache> cache;  // shared by all jobs; null when off or not creatable
  mutable std::mutex mutex;
  mutable std::condition_variable changed;  // any job event, queue change or shutdown
  std::map<std::string, std::shared_ptr<Job>> jobs;
  std::deque<std::shared_ptr<Job>> queue;
  std::size_t reserved = 0;  // slots held by uploads
  std::size_t running = 0;
  std::uint64_t seq = 0;
  std::uint64_t submeshes_reused = 0, submeshes_remeshed = 0;  // jobs that asked for reuse
  bool accepting = true;
  bool stopping = false;                 // workers take no new jobs
  std::atomic<bool> hard_stop{false};    // running jobs are cancelled
  bool shut_down = false;
  std::vector<std::thread> workers;
  std::thread janitor;

  // --- events (mutex held) ---
  void push_event(Job& job, v1::JobEvent event, bool coalesce) {
    job.info.set_stage(event.stage());
    job.info.set_fraction(event.fraction());
    if (event.has_error()) *job.info.mutable_error() = event.error();
    if (coalesce && !job.events.empty()) {
      const v1::JobEvent& last = job.events.back().second;
      if (last.stage() == event.stage() && !last.has_fallback() && !last.has_error()) job.events.pop_back();
    }
    job.events.emplace_back(++seq, std::move(event));
    changed.notify_all();
  }

  void persist_info(const Job& job) {  // mutex held; small file
    write_atomically(job.dir / "info.pb", job.info.SerializeAsString());
  }

  void finish(Job& job, v1::Stage stage, std::optional<ErrorKind> kind, const std::string& kind_name,
              const std::string& message, bool persist) {
    std::lock_guard<std::mutex> lock(mutex);
    v1::JobEvent event;
    event.set_stage(stage);
    event.set_fraction(1);
    if (!kind_name.empty()) {
      event.mutable_error()->set_kind(kind_name);
      event.mutable_error()->set_message(message);
    }
    job.error_kind = kind;
    job.outcome.stage = stage;
    job.outcome.error_kind = kind;
    job.outcome.error_message = message;
    job.info.set_finished_unix_ms(unix_ms());
    push_event(job, std::move(event), false);
    if (persist) {
      try {
        persist_info(job);
      } catch (const Error& e) {
        spdlog::error("event=persist_failed job={} error=\"{}\"", job.id, e.what());
      }
    }
  }

  // --- reuse_job_id (takes the lock; parses outside it) ---
  ReuseBasis reuse_basis(const std::string& id) const {
    ReuseBasis basis;
    const std::string shown = "'" + id.substr(0, 64) + (id.size() > 64 ? "...'" : "'");
    std::string report;
    {
      std::lock_guard<std::mutex> lock(mutex);
      const auto it = jobs.find(id);
      if (it == jobs.end()) {
        basis.lookup = ReuseLookup::kUnknownJob;
        basis.message = "reuse_job_id: no job " + shown +
                        " on this server (never submitted here, or expired after the retention time); "
                        "send the previous job's report instead (reuse_run: dcquad remesh --server ... --reuse R.json)";
        return basis;
      }
      basis.stage = it->second->info.stage();
      report = it->second->outcome.report_json;
    }
    if (basis.stage != v1::STAGE_DONE || report.empty()) {
      basis.lookup = ReuseLookup::kNotDone;
      basis.message = "reuse_job_id: job " + shown + " is " + v1::Stage_Name(basis.stage) + ", not STAGE_DONE";
      return basis;
    }
    try {
      basis.run = previous_run_to_wire(previous_run_from_json(nlohmann::json::parse(report)));
      basis.lookup = ReuseLookup::kFound;
    } catch (const std::exception& e) {  // Error(kInvalidInput) or a JSON parse error
      basis.lookup = ReuseLookup::kNoIdentities;
      basis.message = "reuse_job_id: job " + shown + " cannot be reused: " + e.what();
    }
    return basis;
  }

  // --- running a job (no lock held) ---
  void run(const std::shared_ptr<Job>& job) {
    if (job->cancel_requested) {
      finish(*job, v1::STAGE_CANCELLED, ErrorKind::kCancelled, "cancelled", "cancelled before it started", true);
      return;
    }
    const auto start = Clock::now();
    try {  // reliability: count the start before any work, so a crash loop is bounded
      write_atomically(job->dir / "attempts", std::to_string(read_attempts(job->dir) + 1));
    } catch (const Error& e) {
      spdlog::warn("event=attempts_not_written job={} error=\"{}\"", job->id, e.what());
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      v1::JobEvent e;
      e.set_stage(v1::STAGE_LOAD);
      push_event(*job, std::move(e), false);
    }
    spdlog::info("event=job_started job={} threads={}", job->id, options.threads_per_job);
    RunContext context;
    std::atomic<bool> deadline_hit{false};  // written from the job's worker threads
    context.is_cancelled = [this, &job, &deadline_hit] {
      if (job->cancel_requested || hard_stop) return true;
      if (job->deadline && Clock::now() > *job->deadline) {
        deadline_hit = true;
        return true;
      }
      return false;
    };
    context.progress = [this, &job](const std::string& label, double fraction) {
      const v1::Stage stage = stage_from_label(label);
      if (stage == v1::STAGE_UNSPECIFIED) return;
      std::lock_guard<std::mutex> lock(mutex);
      v1::JobEvent e;
      e.set_stage(stage);
      e.set_fraction(std::clamp(fraction, 0.0, 1.0));
      push_event(*job, std::move(e), true);
    };
    context.log = [&job](LogLevel level, const std::string& text) {
      const auto lvl = level == LogLevel::kWarning ? spdlog::level::warn
                       : level == LogLevel::kInfo  ? spdlog::level::info
                                                   : spdlog::level::debug;
      spdlog::log(lvl, "event=job_log job={} msg=\"{}\"", job->id, text);
    };
    try {
      RemeshOptions ro = to_core_options(job->spec.options(), options.threads_per_job);
      ro.cache = cache;
      if (job->spec.has_reuse_run()) {  // checked at Submit (a spool file could still be damaged)
        ro.reuse = to_core_previous_run(job->spec.reuse_run());
      } else if (!job->spec.reuse_job_id().empty()) {
        // A spec spooled before submit() stored reuse_run: resolve the id now, if it still exists.
        ReuseBasis basis = reuse_basis(job->spec.reuse_job_id());
        if (basis.lookup == ReuseLookup::kFound)
          ro.reuse = to_core_previous_run(basis.run);
        else
          spdlog::warn("event=reuse_unavailable job={} error=\"{}\"", job->id, basis.message);
      }
      if (options.executor_for_job) {  // coordinator: tasks go to the workers
        ro.submesh_executor = options.executor_for_job(job->id, ro.seed, context);
        ro.threads = std::max(ro.threads.value_or(1), options.tasks_in_flight_per_job);
      }
      const MeshFormat out_format = output_format(job->spec.options().output_format());
      RemeshResult result = remesh(*job->input, ro, context);
      {
        std::lock_guard<std::mutex> lock(mutex);
        job->input.reset();  // free the input early
        v1::JobEvent e;
        e.set_stage(v1::STAGE_WRITE);
        push_event(*job, std::move(e), false);
      }
      std::ostringstream out(std::ios::binary);
      write_mesh(out, out_format, result.mesh);
      const std::string bytes = out.str();
      const fs::path result_path = job->dir / ("result." + file_extension(to_wire_format(out_format)));
      write_atomically(result_path, bytes);
      const std::string report = report_to_json(result.report).dump(2);
      write_atomically(job->dir / "report.json", report);
      const std::string digest = sha256(bytes);
      write_atomically(job->dir / kChecksumFile, checksum_line(digest, bytes.size()));
      {
        std::lock_guard<std::mutex> lock(mutex);
        job->outcome.result_path = result_path;
        job->outcome.result_format = to_wire_format(out_format);
        job->outcome.result_sha256 = digest;
        job->outcome.result_bytes = bytes.size();
        job->outcome.report_json = report;
        if (result.report.reuse.requested) {
          submeshes_reused += result.report.reuse.reused;
          submeshes_remeshed += result.report.reuse.remeshed;
        }
        const auto n = static_cast<std::uint32_t>(result.report.submeshes.size());
        for (const auto& s : result.report.submeshes) {
          if (!s.fallback) continue;
          v1::JobEvent e;
          e.set_stage(v1::STAGE_QUADRANGULATE);
          e.set_fraction(1);
          e.set_submeshes_done(n);
          e.set_submeshes_total(n);
          e.mutable_fallback()->set_submesh_id(static_cast<std::uint32_t>(s.id));
          e.mutable_fallback()->set_reason(*s.fallback);
          push_event(*job, std::move(e), false);
        }
      }
      finish(*job, v1::STAGE_DONE, std::nullopt, "", "", true);
      spdlog::info("event=job_done job={} ms={:.0f} quads={} reuse={} reused={} remeshed={}", job->id,
                   std::chrono::duration<double, std::milli>(Clock::now() - start).count(), result.mesh.num_faces(),
                   result.report.reuse.requested, result.report.reuse.reused, result.report.reuse.remeshed);
    } catch (const Error& e) {
      if (e.kind() == ErrorKind::kCancelled) {
        if (deadline_hit) {
          finish(*job, v1::STAGE_CANCELLED, ErrorKind::kCancelled, "deadline_exceeded",
                 "job timeout of " + std::to_string(job->spec.timeout_seconds()) + " s exceeded", true);
        } else if (job->cancel_requested) {
          finish(*job, v1::STAGE_CANCELLED, ErrorKind::kCancelled, "cancelled", "cancelled by request", true);
        } else {  // server shutdown: not persisted, the job runs again after a restart
          try {     // reliability: a graceful stop is not a crash; do not count this start
            write_atomically(job->dir / "attempts", std::to_string(std::max(0, read_attempts(job->dir) - 1)));
          } catch (const Error&) {
          }
          finish(*job, v1::STAGE_CANCELLED, ErrorKind::kCancelled, "shutdown",
                 "server shut down; the job runs again when it restarts", false);
        }
        spdlog::info("event=job_cancelled job={}", job->id);
        return;
      }
      std::string message = e.what();
      if (status_code(e.kind()) == grpc::StatusCode::INTERNAL) {
        const std::string cid = make_correlation_id();
        spdlog::error("event=job_failed job={} kind={} correlation_id={} error=\"{}\"", job->id,
                      error_kind_name(e.kind()), cid, message);
        message += " (correlation id " + cid + ")";
      } else {
        spdlog::info("event=job_failed job={} kind={} error=\"{}\"", job->id, error_kind_name(e.kind()), message);
      }
      finish(*job, v1::STAGE_FAILED, e.kind(), error_kind_name(e.kind()), message, true);
    } catch (const std::exception& e) {
      const std::string cid = make_correlation_id();
      spdlog::error("event=job_failed job={} kind=internal correlation_id={} error=\"{}\"", job->id, cid, e.what());
      finish(*job, v1::STAGE_FAILED, ErrorKind::kInternal, "internal", "internal error (correlation id " + cid + ")",
             true);
    }
    std::lock_guard<std::mutex> lock(mutex);
    job->input.reset();
  }

  void worker_loop() {
    for (;;) {
      std::shared_ptr<Job> job;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [this] { return stopping || !queue.empty(); });
        if (stopping) return;
        job = queue.front();
        queue.pop_front();
        ++running;
      }
      run(job);
      {
        std::lock_guard<std::mutex> lock(mutex);
        --running;
        changed.notify_all();
      }
    }
  }

  void janitor_loop() {
    std::unique_lock<std::mutex> lock(mutex);
    const auto period = std::clamp<std::chrono::milliseconds>(options.retention / 4, std::chrono::milliseconds(100),
                                                               std::chrono::milliseconds(30000));
    while (!stopping) {
      changed.wait_for(lock, period, [this] { return stopping; });
      const std::int64_t cutoff =
          unix_ms() - std::chrono::duration_cast<std::chrono::milliseconds>(options.retention).count();
      for (auto it = jobs.begin(); it != jobs.end();) {
        const Job& job = *it->second;
        if (is_terminal(job.info.stage()) && job.info.finished_unix_ms() > 0 && job.info.finished_unix_ms() < cutoff) {
          std::error_code ec;
          fs::remove_all(job.dir, ec);
          spdlog::info("event=job_expired job={}", job.id);
          it = jobs.erase(it);
        } else {
          ++it;
        }
      }
    }
  }

  // reliability: a job recovered from the spool that cannot be served or resumed (constructor
  // only, no lock needed): FAILED, kind "io", with the reason, persisted.
  void mark_failed_on_recovery(Job& job, const std::string& reason) {
    spdlog::error("event=job_failed_on_recovery job={} error=\"{}\"", job.id, reason);
    job.info.set_stage(v1::STAGE_FAILED);
    job.info.set_fraction(1);
    job.info.mutable_error()->set_kind(error_kind_name(ErrorKind::kIo));
    job.info.mutable_error()->set_message(reason);
    if (job.info.finished_unix_ms() == 0) job.info.set_finished_unix_ms(unix_ms());
    job.outcome = JobOutcome{};
    job.outcome.stage = v1::STAGE_FAILED;
    job.outcome.error_kind = ErrorKind::kIo;
    job.outcome.error_message = reason;
    job.error_kind = ErrorKind::kIo;
    try {
      persist_info(job);
    } catch (const Error& e) {
      spdlog::error("event=persist_failed job={} error=\"{}\"", job.id, e.what());
    }
  }

  // Reloads the spool directory (constructor only).
  void recover() {
    std::vector<std::shared_ptr<Job>> requeue;
    for (const auto& entry : fs::directory_iterator(options.spool_dir)) {
      if (!entry.is_directory() || entry.path().filename() == kCacheDir) continue;
      if (cache) {  // a cache directory placed inside the spool is not a job either
        std::error_code same_ec;
        if (fs::equivalent(entry.path(), cache->directory(), same_ec)) continue;
      }
      auto job = std::make_shared<Job>();
      job->id = entry.path().filename().string();
      job->dir = entry.path();
      std::error_code ec;
      if (!fs::exists(job->dir / "info.pb")) {  // an upload that never completed
        fs::remove_all(job->dir, ec);
        continue;
      }
      try {
        if (!job->info.ParseFromString(read_file(job->dir / "info.pb")) ||
            !job->spec.ParseFromString(read_file(job->dir / "spec.pb")))
          throw Error(ErrorKind::kIo, "unreadable job files");
        job->outcome.stage = job->info.stage();
        std::string damage;  // reliability: why a stored job cannot be served or resumed
        if (job->info.stage() == v1::STAGE_DONE) {
          const MeshFormat f = output_format(job->spec.options().output_format());
          job->outcome.result_format = to_wire_format(f);
          job->outcome.result_path = job->dir / ("result." + file_extension(job->outcome.result_format));
          try {
            const std::string bytes = read_file(job->outcome.result_path);
            const std::string stored = read_file(job->dir / kChecksumFile);
            job->outcome.result_sha256 = sha256(bytes);
            job->outcome.result_bytes = bytes.size();
            if (stored != checksum_line(job->outcome.result_sha256, bytes.size()))
              damage = "stored result damaged: " + job->outcome.result_path.filename().string() + " (" +
                       std::to_string(bytes.size()) + " bytes) does not match its checksum in " + kChecksumFile;
            job->outcome.report_json = read_file(job->dir / "report.json");
          } catch (const Error& e) {
            damage = std::string("stored result unreadable: ") + e.what();
          }
        } else if (is_terminal(job->info.stage())) {
          job->outcome.error_message = job->info.error().message();
          if (job->info.stage() == v1::STAGE_FAILED) job->outcome.error_kind = kind_from_name(job->info.error().kind());
        } else if (const int attempts = read_attempts(job->dir); attempts >= kMaxAttempts) {
          damage = "the server stopped during this job " + std::to_string(attempts) + " times; not retried";
        } else {
          try {
            const std::string payload =
                read_file(job->dir / ("input." + file_extension(job->spec.mesh().format())));
            job->input = std::make_shared<IndexedMesh>(decode_mesh(job->spec.mesh(), payload, job->id));
            job->info.set_stage(v1::STAGE_QUEUED);
            job->info.set_fraction(0);
            requeue.push_back(job);
          } catch (const Error& e) {
            damage = std::string("stored input cannot be resumed: ") + e.what();
          }
        }
        if (!damage.empty()) mark_failed_on_recovery(*job, damage);
        v1::JobEvent e;
        e.set_stage(job->info.stage());
        e.set_fraction(job->info.fraction());
        if (job->info.has_error()) *e.mutable_error() = job->info.error();
        job->events.emplace_back(++seq, std::move(e));
        jobs[job->id] = job;
      } catch (const std::exception& ex) {
        // reliability: the job stays listed, FAILED with the reason, instead of vanishing.
        spdlog::error("event=spool_recovery_failed dir={} error=\"{}\"", job->dir.string(), ex.what());
        job->info.set_id(job->id);
        mark_failed_on_recovery(*job, std::string("spool files unreadable after restart: ") + ex.what());
        v1::JobEvent e;
        e.set_stage(job->info.stage());
        e.set_fraction(1);
        *e.mutable_error() = job->info.error();
        job->events.emplace_back(++seq, std::move(e));
        jobs[job->id] = job;
      }
    }
    std::sort(requeue.begin(), requeue.end(), [](const auto& a, const auto& b) {
      return a->info.submitted_unix_ms() < b->info.submitted_unix_ms();
    });
    for (auto& job : requeue) queue.push_back(job);
    if (!jobs.empty())
      spdlog::info("event=spool_recovered jobs={} requeued={}", jobs.size(), requeue.size());
  }
};

JobStore::Slot::Slot(Slot&& other) noexcept : store_(other.store_) { other.store_ = nullptr; }

JobStore::Slot::~Slot() {
  if (store_ == nullptr) return;
  std::lock_guard<std::mutex> lock(store_->impl_->mutex);
  --store_->impl_->reserved;
}

JobStore::JobStore(JobStoreOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->options.max_concurrent = std::max(1u, impl_->options.max_concurrent);
  impl_->options.max_queued = std::max<std::size_t>(1, impl_->options.max_queued);
  impl_->options.threads_per_job = std::max(1u, impl_->options.threads_per_job);
  std::error_code ec;
  fs::create_directories(impl_->options.spool_dir, ec);
  if (ec) throw Error(ErrorKind::kIo, "cannot create spool directory " + impl_->options.spool_dir.string());
  if (impl_->options.result_cache) {
    try {
      const fs::path dir = impl_->options.result_cache_dir.empty() ? impl_->options.spool_dir / kCacheDir
                                                                   : impl_->options.result_cache_dir;
      impl_->cache = std::make_shared<ResultCache>(ResultCacheOptions{dir, impl_->options.result_cache_bytes});
      spdlog::info("event=result_cache dir={} max_bytes={}", dir.string(), impl_->options.result_cache_bytes);
    } catch (const Error& e) {
      spdlog::warn("event=result_cache_off error=\"{}\"", e.what());
    }
  }
  impl_->recover();
  if (impl_->options.run_jobs)
    for (unsigned i = 0; i < impl_->options.max_concurrent; ++i) impl_->workers.emplace_back([this] { impl_->worker_loop(); });
  impl_->janitor = std::thread([this] { impl_->janitor_loop(); });
}

JobStore::~JobStore() { shutdown(std::chrono::milliseconds(0)); }

std::optional<JobStore::Slot> JobStore::reserve() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->accepting) return std::nullopt;
  if (impl_->reserved + impl_->queue.size() >= impl_->options.max_queued) return std::nullopt;
  ++impl_->reserved;
  return Slot(this);
}

bool JobStore::accepting() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->accepting;
}

std::string JobStore::load_summary() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return std::to_string(impl_->queue.size() + impl_->reserved) + " queued or uploading (" +
         std::to_string(impl_->options.max_queued) + " max), " + std::to_string(impl_->running) + " running (" +
         std::to_string(impl_->options.max_concurrent) + " max)";
}

std::string JobStore::submit(Slot slot, const v1::JobSpec& spec, const std::string& payload, IndexedMesh input) {
  auto job = std::make_shared<Job>();
  job->spec = spec;
  if (!spec.reuse_job_id().empty() && !spec.has_reuse_run()) {  // stored by value (see the header)
    ReuseBasis basis = impl_->reuse_basis(spec.reuse_job_id());
    if (basis.lookup != ReuseLookup::kFound) throw Error(ErrorKind::kInvalidInput, basis.message);
    *job->spec.mutable_reuse_run() = std::move(basis.run);
  }
  job->id = new_job_id();
  job->dir = impl_->options.spool_dir / job->id;
  job->input = std::make_shared<IndexedMesh>(std::move(input));
  if (spec.has_timeout_seconds() && spec.timeout_seconds() > 0)
    job->deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(std::min(spec.timeout_seconds(), 1e7)));
  job->info.set_id(job->id);
  job->info.set_name(spec.name().substr(0, 256));
  job->info.set_stage(v1::STAGE_QUEUED);
  job->info.set_input_bytes(payload.size());
  job->info.set_submitted_unix_ms(unix_ms());
  std::error_code ec;
  fs::create_directories(job->dir, ec);
  if (ec) throw Error(ErrorKind::kIo, "cannot create " + job->dir.string());
  try {
    write_atomically(job->dir / ("input." + file_extension(spec.mesh().format())), payload);
    write_atomically(job->dir / "spec.pb", job->spec.SerializeAsString());
    write_atomically(job->dir / "info.pb", job->info.SerializeAsString());  // accepted from here on
  } catch (...) {
    fs::remove_all(job->dir, ec);
    throw;
  }
  std::lock_guard<std::mutex> lock(impl_->mutex);
  --impl_->reserved;
  slot.store_ = nullptr;
  v1::JobEvent e;
  e.set_stage(v1::STAGE_QUEUED);
  job->events.emplace_back(++impl_->seq, e);
  impl_->jobs[job->id] = job;
  impl_->queue.push_back(job);
  impl_->changed.notify_all();
  return job->id;
}

ReuseBasis JobStore::reuse_basis(const std::string& id) const { return impl_->reuse_basis(id); }

fs::path JobStore::result_cache_dir() const { return impl_->cache ? impl_->cache->directory() : fs::path(); }

JobStore::ReuseStats JobStore::reuse_stats() const {
  ReuseStats stats;
  if (impl_->cache) stats.cache = impl_->cache->stats();
  std::lock_guard<std::mutex> lock(impl_->mutex);
  stats.submeshes_reused = impl_->submeshes_reused;
  stats.submeshes_remeshed = impl_->submeshes_remeshed;
  return stats;
}

std::optional<EventBatch> JobStore::wait_events(const std::string& id, std::uint64_t after_seq,
                                                std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  auto it = impl_->jobs.find(id);
  if (it == impl_->jobs.end()) return std::nullopt;
  const std::shared_ptr<Job> job = it->second;
  auto has_new = [&] { return impl_->shut_down || (!job->events.empty() && job->events.back().first > after_seq); };
  impl_->changed.wait_for(lock, timeout, has_new);
  EventBatch batch;
  batch.last_seq = after_seq;
  for (const auto& [s, e] : job->events) {
    if (s <= after_seq) continue;
    batch.events.push_back(e);
    batch.last_seq = s;
  }
  batch.terminal = is_terminal(job->info.stage()) && !job->events.empty() && job->events.back().first <= batch.last_seq;
  batch.shutting_down = impl_->shut_down;
  return batch;
}

std::optional<JobOutcome> JobStore::outcome(const std::string& id) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto it = impl_->jobs.find(id);
  if (it == impl_->jobs.end()) return std::nullopt;
  JobOutcome o = it->second->outcome;
  o.stage = it->second->info.stage();
  return o;
}

std::string JobStore::read_result(const std::string& id) {
  std::shared_ptr<Job> job;
  JobOutcome o;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    auto it = impl_->jobs.find(id);
    if (it == impl_->jobs.end()) throw Error(ErrorKind::kInvalidInput, "no job " + id);
    job = it->second;
    o = job->outcome;
    if (job->info.stage() != v1::STAGE_DONE) throw Error(ErrorKind::kInvalidInput, "job " + id + " is not done");
  }
  std::string reason;
  std::string bytes;
  try {
    bytes = read_file(o.result_path);
    if (bytes.size() != o.result_bytes || sha256(bytes) != o.result_sha256)
      reason = "stored result damaged: " + o.result_path.filename().string() + " has " + std::to_string(bytes.size()) +
               " bytes and does not match its checksum (" + std::to_string(o.result_bytes) + " bytes, sha256 " +
               to_hex(o.result_sha256) + ")";
  } catch (const Error& e) {
    reason = std::string("stored result unreadable: ") + e.what();
  }
  if (reason.empty()) return bytes;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (job->info.stage() != v1::STAGE_DONE) throw Error(ErrorKind::kIo, job->outcome.error_message);
  }
  spdlog::error("event=result_damaged job={} error=\"{}\"", id, reason);
  impl_->finish(*job, v1::STAGE_FAILED, ErrorKind::kIo, error_kind_name(ErrorKind::kIo), reason, true);
  throw Error(ErrorKind::kIo, reason);
}

std::vector<v1::JobInfo> JobStore::list() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<v1::JobInfo> out;
  for (const auto& [id, job] : impl_->jobs) out.push_back(job->info);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.submitted_unix_ms() != b.submitted_unix_ms() ? a.submitted_unix_ms() < b.submitted_unix_ms()
                                                           : a.id() < b.id();
  });
  return out;
}

std::optional<v1::Stage> JobStore::cancel(const std::string& id, std::chrono::milliseconds wait) {
  std::shared_ptr<Job> job;
  bool was_queued = false;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    auto it = impl_->jobs.find(id);
    if (it == impl_->jobs.end()) return std::nullopt;
    job = it->second;
    if (is_terminal(job->info.stage())) return job->info.stage();
    job->cancel_requested = true;
    auto q = std::find(impl_->queue.begin(), impl_->queue.end(), job);
    if (q != impl_->queue.end()) {
      impl_->queue.erase(q);
      was_queued = true;
    }
  }
  if (was_queued) {
    impl_->finish(*job, v1::STAGE_CANCELLED, ErrorKind::kCancelled, "cancelled", "cancelled before it started", true);
    std::lock_guard<std::mutex> lock(impl_->mutex);
    job->input.reset();
  }
  std::unique_lock<std::mutex> lock(impl_->mutex);
  impl_->changed.wait_for(lock, wait, [&] { return is_terminal(job->info.stage()); });
  return job->info.stage();
}

void JobStore::shutdown(std::chrono::milliseconds grace) {
  {
    std::unique_lock<std::mutex> lock(impl_->mutex);
    if (impl_->shut_down) return;
    impl_->accepting = false;
    impl_->stopping = true;  // queued jobs stay in the spool
    impl_->changed.notify_all();
    if (!impl_->changed.wait_for(lock, grace, [this] { return impl_->running == 0; }))
      spdlog::warn("event=shutdown_cancelling running={}", impl_->running);
    impl_->hard_stop = true;
  }
  for (auto& w : impl_->workers) w.join();
  impl_->janitor.join();
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->shut_down = true;
  impl_->changed.notify_all();
}

}  // namespace dcquad::server
