#pragma once
// TaskServiceImpl: what `dcquad-server --role worker` serves (proto/dcquad/v1/task.proto). Each
// RunTask decodes the task (server/task_convert.h), waits for one of `max_running` slots, runs
// quadrangulate_submesh — the very function the coordinator's own pool runs — and answers the
// quads, or the dcquad::Error inside an OK answer. A call the coordinator abandoned (deadline,
// cancellation) is dropped while it waits for a slot.
// Thread-safety: gRPC calls RunTask concurrently; the slot count and metrics are synchronised.

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>

#include "proto/dcquad/v1/task.grpc.pb.h"
#include "server/metrics.h"

namespace dcquad::server {

struct TaskServiceOptions {
  std::optional<std::string> token;  // bearer token every call must carry (the coordinator's)
  unsigned max_running = 1;          // tasks computed at once (>= 1); more wait for a slot
  // TEST ONLY (--debug-stall-ms): every task first sleeps this long (stopping early if the caller
  // gives up), so tests can exercise the coordinator's per-task deadline. 0 in production.
  std::chrono::milliseconds debug_stall{0};
};

class TaskServiceImpl final : public v1::TaskService::Service {
 public:
  TaskServiceImpl(TaskServiceOptions options, Metrics& metrics);

  grpc::Status RunTask(grpc::ServerContext* context, const v1::SubmeshTaskRequest* request,
                       v1::SubmeshTaskResult* response) override;

 private:
  const TaskServiceOptions options_;
  Metrics& metrics_;
  std::mutex mutex_;
  std::condition_variable slot_freed_;
  unsigned running_ = 0;
  unsigned waiting_ = 0;
};

}  // namespace dcquad::server
