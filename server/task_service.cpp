#include "server/task_service.h"

#include <algorithm>
#include <thread>

#include <spdlog/spdlog.h>

#include "core/error.h"
#include "core/quad/quadrangulate_submesh.h"
#include "server/auth.h"
#include "server/status_mapping.h"
#include "server/task_convert.h"

namespace dcquad::server {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

TaskServiceImpl::TaskServiceImpl(TaskServiceOptions options, Metrics& metrics)
    : options_(std::move(options)), metrics_(metrics) {
  metrics_.describe("dcquad_worker_tasks_total", Metrics::Type::kCounter, "submesh tasks this worker ended, by state");
  metrics_.describe("dcquad_worker_tasks_running", Metrics::Type::kGauge, "submesh tasks computing now");
  metrics_.describe("dcquad_worker_tasks_waiting", Metrics::Type::kGauge, "submesh tasks waiting for a slot");
  for (const char* s : {"state=\"done\"", "state=\"failed\"", "state=\"cancelled\""})
    metrics_.add("dcquad_worker_tasks_total", s, 0);
  metrics_.set("dcquad_worker_tasks_running", "", 0);
  metrics_.set("dcquad_worker_tasks_waiting", "", 0);
}

grpc::Status TaskServiceImpl::RunTask(grpc::ServerContext* context, const v1::SubmeshTaskRequest* request,
                                      v1::SubmeshTaskResult* response) {
  if (grpc::Status s = check_bearer_token(*context, options_.token); !s.ok()) return s;
  WireTask task;
  try {
    task = from_wire(*request);
  } catch (const Error& e) {
    return to_status(e.kind(), e.what());
  }
  const auto cancelled = [&] {
    metrics_.add("dcquad_worker_tasks_total", "state=\"cancelled\"");
    return grpc::Status(grpc::StatusCode::CANCELLED, "the caller gave up on the task");
  };
  if (options_.debug_stall.count() > 0) {  // test only, see TaskServiceOptions
    const auto until = Clock::now() + options_.debug_stall;
    while (Clock::now() < until) {
      if (context->IsCancelled()) return cancelled();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  {
    std::unique_lock<std::mutex> lock(mutex_);
    ++waiting_;
    metrics_.set("dcquad_worker_tasks_waiting", "", waiting_);
    while (running_ >= std::max(1u, options_.max_running) && !context->IsCancelled())
      slot_freed_.wait_for(lock, std::chrono::milliseconds(50));
    --waiting_;
    metrics_.set("dcquad_worker_tasks_waiting", "", waiting_);
    if (context->IsCancelled()) return cancelled();
    ++running_;
    metrics_.set("dcquad_worker_tasks_running", "", running_);
  }
  const auto start = Clock::now();
  grpc::Status status = grpc::Status::OK;
  try {
    *response = to_wire(task.task.id, quadrangulate_submesh(task.task, task.options));
    metrics_.add("dcquad_worker_tasks_total", "state=\"done\"");
  } catch (const Error& e) {  // the task's own failure: an answer, the coordinator falls back
    *response = to_wire_error(task.task.id, e);
    metrics_.add("dcquad_worker_tasks_total", "state=\"failed\"");
  } catch (const std::exception& e) {
    status = internal_status(std::string("task ") + std::to_string(task.task.id) + ": " + e.what());
    metrics_.add("dcquad_worker_tasks_total", "state=\"failed\"");
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  metrics_.observe_latency(seconds);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    --running_;
    metrics_.set("dcquad_worker_tasks_running", "", running_);
  }
  slot_freed_.notify_one();
  spdlog::debug("event=task_done job={} submesh={} ms={:.1f}", task.job_id, task.task.id, seconds * 1000);
  return status;
}

}  // namespace dcquad::server
