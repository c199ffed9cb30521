#pragma once
// TaskDispatcher: the coordinator side of the submesh fan-out (`dcquad-server --role
// coordinator`). It gives each job a SubmeshExecutor (core/pipeline/remesh.h) that sends the
// job's submesh tasks (proto/dcquad/v1/task.proto) to the workers over ONE gRPC channel with
// gRPC's own round_robin load balancing over the target's addresses:
//   - a per-attempt deadline (`task_deadline`): a worker slower than that is given up on;
//   - up to `max_attempts` remote attempts per task; round_robin sends each new attempt to the
//     next ready worker, and a dead worker's connection leaves the rotation;
//   - then local execution (quadrangulate_submesh in the coordinator), so a job completes
//     when no worker answers.
// Tasks are pure and idempotent, so wherever an attempt ran, the result is byte-identical to a
// local run. A task that fails on a worker with a dcquad::Error (an answer, not a transport
// failure) is rethrown as that Error: the pipeline then takes its usual fallback.
// Thread-safety: executor() and its executors may be called from any thread concurrently.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/pipeline/remesh.h"
#include "core/run_context.h"
#include "server/metrics.h"

namespace dcquad::server {

struct DispatchOptions {
  // Where the workers are: a gRPC target such as "dns:///dcquad-workers:50051" (every address
  // the name resolves to, re-resolved when connections drop), or a comma list of numeric
  // "ip:port" addresses ("127.0.0.1:7001,127.0.0.1:7002"; IPv6 as "[::1]:7001").
  std::string workers;
  std::chrono::milliseconds task_deadline{60000};  // per remote attempt (> 0)
  int max_attempts = 3;                            // remote attempts per task before local (>= 1)
  std::optional<std::string> token;                // bearer token sent to the workers
  std::optional<std::string> tls_ca_pem;           // set: TLS to the workers, trusting this CA
  std::optional<std::string> tls_target_name;      // name to check the workers' certificate against
};

// The gRPC target of a `workers` value. \throw Error(kInvalidInput) for an empty or malformed list.
std::string worker_target(const std::string& workers);

class TaskDispatcher {
 public:
  // Creates the channel and starts connecting. \throw Error(kInvalidInput) for bad options.
  TaskDispatcher(DispatchOptions options, Metrics& metrics);
  ~TaskDispatcher();
  TaskDispatcher(const TaskDispatcher&) = delete;
  TaskDispatcher& operator=(const TaskDispatcher&) = delete;

  // The executor of one job: `seed` and `job_id` travel with every task; `context` is polled
  // for cancellation while waiting (a cancelled job's calls are cancelled within ~0.1 s) and
  // gets a warning for every retry. `context` must outlive the executor's calls.
  SubmeshExecutor executor(const std::string& job_id, std::uint64_t seed, const RunContext& context) const;

  // Distinct workers that answered a task in the last `window`.
  std::size_t live_workers(std::chrono::seconds window = std::chrono::seconds(60)) const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace dcquad::server
