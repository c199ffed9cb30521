#include "server/task_dispatch.h"

#include <atomic>
#include <map>
#include <mutex>
#include <sstream>

#include <grpcpp/channel.h>
#include <grpcpp/client_context.h>
#include <grpcpp/completion_queue.h>
#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <grpcpp/support/channel_arguments.h>

#include "core/error.h"
#include "core/quad/quadrangulate_submesh.h"
#include "proto/dcquad/v1/task.grpc.pb.h"
#include "server/task_convert.h"

namespace dcquad::server {
namespace {

using Clock = std::chrono::steady_clock;

Error invalid(const std::string& message) { return Error(ErrorKind::kInvalidInput, message); }

bool is_numeric_ipv4_endpoint(const std::string& s) {
  const std::size_t colon = s.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == s.size()) return false;
  for (std::size_t i = colon + 1; i < s.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  int dots = 0;
  for (std::size_t i = 0; i < colon; ++i) {
    if (s[i] == '.') ++dots;
    else if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  }
  return dots == 3;
}

bool is_bracketed_ipv6_endpoint(const std::string& s) {
  const std::size_t close = s.find("]:");
  return !s.empty() && s.front() == '[' && close != std::string::npos && close + 2 < s.size();
}

const char* outcome_of(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::DEADLINE_EXCEEDED: return "deadline_exceeded";
    case grpc::StatusCode::UNAVAILABLE: return "unavailable";
    default: return "other";
  }
}

}  // namespace

std::string worker_target(const std::string& workers) {
  if (workers.empty()) throw invalid("--workers is empty");
  if (workers.find("://") != std::string::npos || workers.rfind("dns:", 0) == 0 || workers.rfind("ipv4:", 0) == 0 ||
      workers.rfind("ipv6:", 0) == 0 || workers.rfind("unix:", 0) == 0)
    return workers;
  std::vector<std::string> items;
  std::stringstream in(workers);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  if (items.empty()) throw invalid("--workers holds no address");
  bool v4 = true, v6 = true;
  for (const auto& item : items) {
    v4 = v4 && is_numeric_ipv4_endpoint(item);
    v6 = v6 && is_bracketed_ipv6_endpoint(item);
  }
  if (items.size() == 1 && !v4 && !v6) return "dns:///" + items.front();  // one host name
  if (!v4 && !v6)
    throw invalid("--workers: a list must hold numeric ip:port addresses (for host names use one dns:/// target): " +
                  workers);
  std::string target = v4 ? "ipv4:" : "ipv6:";
  for (std::size_t i = 0; i < items.size(); ++i) target += (i ? "," : "") + items[i];
  return target;
}

struct TaskDispatcher::Impl {
  DispatchOptions options;
  Metrics& metrics;
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<v1::TaskService::Stub> stub;
  std::atomic<long> in_flight{0};
  mutable std::mutex mutex;
  std::map<std::string, Clock::time_point> last_answer;  // peer -> time

  Impl(DispatchOptions o, Metrics& m) : options(std::move(o)), metrics(m) {}

  SubmeshQuads run(const SubmeshTask& task, const SubmeshQuadOptions& quad, const std::string& job_id,
                   std::uint64_t seed, const RunContext& context) {
    const v1::SubmeshTaskRequest request = to_wire(task, quad, seed, job_id);
    for (int attempt = 1; attempt <= options.max_attempts; ++attempt) {
      context.throw_if_cancelled();
      grpc::ClientContext call;
      call.set_deadline(std::chrono::system_clock::now() + options.task_deadline);
      if (options.token) call.AddMetadata("authorization", "Bearer " + *options.token);
      grpc::CompletionQueue queue;
      v1::SubmeshTaskResult response;
      grpc::Status status;
      const auto start = Clock::now();
      metrics.set("dcquad_tasks_in_flight", "", static_cast<double>(++in_flight));
      auto rpc = stub->AsyncRunTask(&call, request, &queue);
      rpc->Finish(&response, &status, this);
      bool cancelled = false;
      void* tag = nullptr;
      bool ok = false;
      for (;;) {  // wait, polling the job's cancellation
        const auto r = queue.AsyncNext(&tag, &ok, std::chrono::system_clock::now() + std::chrono::milliseconds(100));
        if (r != grpc::CompletionQueue::TIMEOUT) break;
        if (!cancelled && context.cancelled()) {
          call.TryCancel();
          cancelled = true;
        }
      }
      queue.Shutdown();
      while (queue.Next(&tag, &ok)) {
      }
      metrics.set("dcquad_tasks_in_flight", "", static_cast<double>(--in_flight));
      if (cancelled) throw Error(ErrorKind::kCancelled, "remesh cancelled");
      const std::string peer = call.peer();
      if (status.ok()) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          last_answer[peer] = Clock::now();
        }
        if (response.has_error()) {  // the task itself failed: same on any worker, no retry
          metrics.add("dcquad_task_attempts_total", "outcome=\"task_error\"");
          metrics.add("dcquad_tasks_total", "state=\"failed\"");
          (void)from_wire(response);  // throws the worker's Error
        }
        try {
          SubmeshQuads quads = from_wire(response);
          metrics.observe_latency(std::chrono::duration<double>(Clock::now() - start).count());
          metrics.add("dcquad_task_attempts_total", "outcome=\"ok\"");
          metrics.add("dcquad_tasks_total", "state=\"remote\"");
          metrics.add("dcquad_tasks_by_worker_total", "worker=\"" + peer + "\"");
          return quads;
        } catch (const Error& e) {  // a malformed answer: treat the worker as failed
          status = grpc::Status(grpc::StatusCode::INTERNAL, e.what());
        }
      }
      metrics.add("dcquad_task_attempts_total", std::string("outcome=\"") + outcome_of(status.error_code()) + "\"");
      context.message(LogLevel::kWarning, "submesh " + std::to_string(task.id) + ": attempt " +
                                              std::to_string(attempt) + " on worker " +
                                              (peer.empty() ? std::string("(none)") : peer) + " failed (code " +
                                              std::to_string(static_cast<int>(status.error_code())) + ": " +
                                              status.error_message() + ")" +
                                              (attempt < options.max_attempts ? "; retrying" : "; running it locally"));
    }
    context.throw_if_cancelled();
    SubmeshQuads quads = [&] {
      try {
        return quadrangulate_submesh(task, quad);
      } catch (const Error&) {
        metrics.add("dcquad_tasks_total", "state=\"failed\"");
        throw;
      }
    }();
    metrics.add("dcquad_tasks_total", "state=\"local\"");
    return quads;
  }
};

TaskDispatcher::TaskDispatcher(DispatchOptions options, Metrics& metrics)
    : impl_(std::make_shared<Impl>(std::move(options), metrics)) {
  Impl& impl = *impl_;
  if (impl.options.task_deadline.count() <= 0) throw invalid("--task-deadline-ms must be > 0");
  if (impl.options.max_attempts < 1) throw invalid("--task-attempts must be >= 1");
  const std::string target = worker_target(impl.options.workers);
  grpc::ChannelArguments args;
  args.SetLoadBalancingPolicyName("round_robin");
  args.SetMaxReceiveMessageSize(64 << 20);
  args.SetMaxSendMessageSize(64 << 20);
  args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, 30000);
  args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 10000);
  // Reconnect quickly to a worker that came back (default backoff grows to 120 s).
  args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, 5000);
  if (impl.options.tls_target_name) args.SetSslTargetNameOverride(*impl.options.tls_target_name);
  std::shared_ptr<grpc::ChannelCredentials> credentials;
  if (impl.options.tls_ca_pem) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = *impl.options.tls_ca_pem;
    credentials = grpc::SslCredentials(ssl);
  } else {
    credentials = grpc::InsecureChannelCredentials();
  }
  impl.channel = grpc::CreateCustomChannel(target, credentials, args);
  impl.stub = v1::TaskService::NewStub(impl.channel);
  (void)impl.channel->GetState(true);  // connect now, so the first job finds the workers ready
  metrics.describe("dcquad_tasks_total", Metrics::Type::kCounter,
                   "submesh tasks the coordinator finished, by where they ran (remote, local) or failed");
  metrics.describe("dcquad_task_attempts_total", Metrics::Type::kCounter, "remote task attempts by outcome");
  metrics.describe("dcquad_tasks_by_worker_total", Metrics::Type::kCounter, "tasks answered, by worker address");
  metrics.describe("dcquad_tasks_in_flight", Metrics::Type::kGauge, "submesh tasks waiting on a worker now");
  metrics.describe("dcquad_workers", Metrics::Type::kGauge, "distinct workers that answered in the last 60 s");
  for (const char* s : {"state=\"remote\"", "state=\"local\"", "state=\"failed\""}) metrics.add("dcquad_tasks_total", s, 0);
  for (const char* o : {"outcome=\"ok\"", "outcome=\"task_error\"", "outcome=\"deadline_exceeded\"",
                        "outcome=\"unavailable\"", "outcome=\"other\""})
    metrics.add("dcquad_task_attempts_total", o, 0);
  metrics.set("dcquad_tasks_in_flight", "", 0);
  std::weak_ptr<Impl> weak = impl_;
  metrics.add_collector([weak](Metrics& m) {
    if (auto self = weak.lock()) {
      std::lock_guard<std::mutex> lock(self->mutex);
      const auto since = Clock::now() - std::chrono::seconds(60);
      std::size_t n = 0;
      for (const auto& [peer, t] : self->last_answer) n += t >= since;
      m.set("dcquad_workers", "", static_cast<double>(n));
    }
  });
}

TaskDispatcher::~TaskDispatcher() = default;

SubmeshExecutor TaskDispatcher::executor(const std::string& job_id, std::uint64_t seed,
                                         const RunContext& context) const {
  std::shared_ptr<Impl> impl = impl_;
  return [impl, job_id, seed, &context](const SubmeshTask& task, const SubmeshQuadOptions& quad) {
    return impl->run(task, quad, job_id, seed, context);
  };
}

std::size_t TaskDispatcher::live_workers(std::chrono::seconds window) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const auto since = Clock::now() - window;
  std::size_t n = 0;
  for (const auto& [peer, t] : impl_->last_answer) n += t >= since;
  return n;
}

}  // namespace dcquad::server
