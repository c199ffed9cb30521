#pragma once
// JobStore: the jobs of one dcquad-server, their spool directory and the worker threads that run
// them.
//
// Spool layout, one directory per accepted job (every file written to a temporary name, fsync'ed
// and renamed into place, so a file that exists is complete):
//   <spool>/<id>/input.<ext>   the uploaded payload, as received
//   <spool>/<id>/spec.pb       the JobSpec (serialized dcquad.v1.JobSpec)
//   <spool>/<id>/info.pb       the job's JobInfo; written last at acceptance, rewritten when the
//                              job ends. A directory without info.pb is an unfinished upload.
//   <spool>/<id>/result.<ext>  the output mesh, and report.json, once DONE
//   <spool>/<id>/result.sha256 "<hex sha256> <bytes>" of the result, written before info.pb says
//                              DONE; checked at start-up and before every Fetch (a mismatch fails
//                              the job with the reason; a damaged result is never served)
//   <spool>/<id>/attempts      how many times a worker started the job and the server did not
//                              stop cleanly; a job the server died during 3 times is failed at
//                              the next start ("not retried")
//   <spool>/result-cache/      the result cache of incremental re-meshing, shared by all jobs
//                              (core/pipeline/result_cache.h), unless result_cache_dir puts it
//                              elsewhere; a job with JobSpec.reuse_job_id reuses that DONE job's
//                              unchanged submeshes, one with JobSpec.reuse_run those of a run the
//                              client names by value (its report, e.g. from before a restart)
// Incremental re-meshing: a job's spec.pb holds its reuse basis by value (submit() resolves
// reuse_job_id into reuse_run), so a re-queued job still reuses after a restart, and after the
// previous job expired. Two jobs may write the same cache entry at once: every write goes to a
// unique temporary file renamed into place, so readers see one whole entry; equal inputs and
// options give equal entries (remesh() is deterministic), so neither job's report is invalidated.
// The same submesh in two different parts may get different entries under one key (smoothing
// reaches across its curves): the later write wins and reusing the other job re-meshes that
// submesh ("cache entry is not the previous run's") — slower, never wrong.
// At start-up the store reloads the spool: terminal jobs are served again (within the retention
// time), accepted jobs that had not ended (queued, or running when the server stopped) are queued
// again; a job whose files cannot be read or resumed is kept as FAILED with the reason. So an
// accepted job is never silently lost: it ends DONE, FAILED or CANCELLED.
//
// Admission: reserve() hands out at most `max_queued` slots for jobs being uploaded or waiting;
// `max_concurrent` worker threads run jobs, each remesh() in its own task arena of
// `threads_per_job` threads (over TBB's shared pool).
// Thread-safety: every member function may be called from any thread.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/mesh/indexed_mesh.h"
#include "core/pipeline/remesh.h"
#include "core/pipeline/result_cache.h"
#include "core/run_context.h"
#include "proto/dcquad/v1/remesh.pb.h"

namespace dcquad::server {

struct JobStoreOptions {
  std::filesystem::path spool_dir;          // created if missing
  unsigned max_concurrent = 2;              // jobs running at once, >= 1
  std::size_t max_queued = 8;               // jobs uploading or waiting for a worker, >= 1
  unsigned threads_per_job = 1;             // threads of each job's remesh() (caps the request)
  std::chrono::seconds retention{3600};     // how long a terminal job and its files are kept
  bool run_jobs = true;                     // false: accept and queue only, run nothing (a
                                            // drain mode; tests of the upload path use it)
  // Coordinator (server/task_dispatch.h): the executor of a job's submesh tasks, made per job
  // from its id, seed and run context; unset: tasks run in the job's own pool.
  std::function<SubmeshExecutor(const std::string& job_id, std::uint64_t seed, const RunContext& context)>
      executor_for_job;
  // With executor_for_job: a job runs at least this many threads, so that this many tasks are
  // in flight at once (the extra threads wait on the network, not on the CPU).
  unsigned tasks_in_flight_per_job = 8;
  // Incremental re-meshing: every job's submesh results go to the result cache (bounded by
  // result_cache_bytes, least recently used first out, trimmed after every job); false: no cache,
  // reuse_job_id and reuse_run reuse nothing.
  bool result_cache = true;
  std::uint64_t result_cache_bytes = std::uint64_t{1} << 30;
  // The cache directory (created if missing); empty: <spool_dir>/result-cache. Several servers
  // (or a restarted one on another spool) may share it.
  std::filesystem::path result_cache_dir;
};

// What reuse_job_id names, for Submit (JobStore::reuse_basis).
enum class ReuseLookup {
  kFound,          // a DONE job whose report has submesh identities: `run` is set
  kUnknownJob,     // no such job (never submitted here, or expired after the retention time)
  kNotDone,        // the job is queued, running, FAILED or CANCELLED (`stage`)
  kNoIdentities,   // DONE, but its report has no submesh identities (written before issue 13)
};
struct ReuseBasis {
  ReuseLookup lookup = ReuseLookup::kUnknownJob;
  v1::PreviousRun run;                   // kFound
  v1::Stage stage = v1::STAGE_UNSPECIFIED;  // the job's stage, when it exists
  std::string message;                   // names the job id and the reason, for a refusal
};

// New events of a job since a sequence number (see JobStore::wait_events).
struct EventBatch {
  std::vector<v1::JobEvent> events;  // in order
  std::uint64_t last_seq = 0;        // pass back to get the next ones
  bool terminal = false;             // the last event is terminal (DONE, FAILED, CANCELLED)
  bool shutting_down = false;        // the store stops; no further events will come
};

// What Fetch needs of a job.
struct JobOutcome {
  v1::Stage stage = v1::STAGE_UNSPECIFIED;
  std::optional<ErrorKind> error_kind;  // FAILED
  std::string error_message;            // FAILED, CANCELLED
  std::filesystem::path result_path;    // DONE
  v1::MeshFormat result_format = v1::MESH_FORMAT_UNSPECIFIED;
  std::string result_sha256;            // raw 32 bytes
  std::uint64_t result_bytes = 0;
  std::string report_json;              // DONE
};

class JobStore {
 public:
  explicit JobStore(JobStoreOptions options);
  ~JobStore();  // shutdown(0) if not done
  JobStore(const JobStore&) = delete;
  JobStore& operator=(const JobStore&) = delete;

  // An admission slot, held while a job uploads; released on destruction unless submitted.
  class Slot {
   public:
    Slot(Slot&& other) noexcept;
    Slot& operator=(Slot&&) = delete;
    ~Slot();

   private:
    friend class JobStore;
    explicit Slot(JobStore* store) : store_(store) {}
    JobStore* store_;
  };
  // A slot, or std::nullopt when the queue is full or the store shuts down (see accepting()).
  std::optional<Slot> reserve();
  bool accepting() const;
  std::string load_summary() const;  // "N queued (M max), K running" for messages

  // Accepts a checked upload: writes the spool files, queues the job and returns its id. A
  // reuse_job_id without reuse_run is resolved here (reuse_basis()) and stored as reuse_run.
  // \throw Error(kIo) if the spool cannot be written (the job is then not accepted);
  //        Error(kInvalidInput) if spec.reuse_job_id is not kFound (the service checks it first,
  //        to answer NOT_FOUND / FAILED_PRECONDITION before the upload is read).
  std::string submit(Slot slot, const v1::JobSpec& spec, const std::string& payload, IndexedMesh input);

  // The previous run a job with reuse_job_id `id` would reuse (a copy, taken under the lock).
  ReuseBasis reuse_basis(const std::string& id) const;
  // The shared result cache's directory; empty when the cache is off.
  std::filesystem::path result_cache_dir() const;
  // Incremental re-meshing since the store started (server/metrics.h renders it).
  struct ReuseStats {
    std::optional<ResultCacheStats> cache;  // the shared cache's counters; unset: no cache
    std::uint64_t submeshes_reused = 0;     // over the DONE jobs that asked for reuse
    std::uint64_t submeshes_remeshed = 0;
  };
  ReuseStats reuse_stats() const;

  // Events after `after_seq` (0: all), waiting up to `timeout` for at least one.
  // std::nullopt for an unknown job.
  std::optional<EventBatch> wait_events(const std::string& id, std::uint64_t after_seq,
                                        std::chrono::milliseconds timeout) const;
  std::optional<JobOutcome> outcome(const std::string& id) const;
  // The stored result of a DONE job, verified against the checksum taken when it was written.
  // A damaged or unreadable result is never returned: the job becomes FAILED (kind "io", the
  // reason in its error) and Error(kIo) is thrown. \throw Error(kInvalidInput) for an unknown
  // or unfinished job.
  std::string read_result(const std::string& id);
  std::vector<v1::JobInfo> list() const;
  // Asks a job to stop; waits up to `wait` for it to end. Its stage then; nullopt: unknown job.
  std::optional<v1::Stage> cancel(const std::string& id, std::chrono::milliseconds wait);

  // Stops accepting, lets running jobs finish for up to `grace`, then cancels them (they stay
  // queued in the spool and run again after a restart), and joins the workers. Idempotent.
  void shutdown(std::chrono::milliseconds grace);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dcquad::server
