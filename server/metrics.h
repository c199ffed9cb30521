#pragma once
// Metrics: the counters, gauges and one latency histogram an operator scrapes from dcquad-server,
// rendered in the Prometheus text exposition format (version 0.0.4). Names and meaning:
//   dcquad_jobs{state}                      gauge: jobs the server holds, by stage (coordinator, standalone)
//   dcquad_job_queue_depth                  gauge: jobs accepted and waiting to run
//   dcquad_tasks_total{state}               counter: submesh tasks finished by the coordinator, by where
//                                           they ran ("remote", "local") or "failed"
//   dcquad_task_attempts_total{outcome}     counter: remote attempts ("ok", "task_error",
//                                           "deadline_exceeded", "unavailable", "other")
//   dcquad_tasks_in_flight                  gauge: tasks waiting on a worker now
//   dcquad_workers                          gauge: distinct workers that answered in the last 60 s
//   dcquad_worker_tasks_total{state}        counter (worker): tasks "done", "failed" (task error),
//                                           "cancelled" (the coordinator gave up)
//   dcquad_worker_tasks_running / _waiting  gauges (worker): tasks running, tasks queued for a slot
//   dcquad_task_latency_seconds             histogram: coordinator, per successful remote attempt;
//                                           worker, per task run
//   dcquad_result_cache_events_total{event} counter: the shared result cache's "hit", "miss",
//                                           "damaged" reads, "write"s and "evicted" entries
//   dcquad_submeshes_reuse_total{outcome}   counter: submeshes of DONE jobs that asked for reuse,
//                                           "reused" or "remeshed"
// Thread-safety: every member function may be called from any thread.

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace dcquad::server {

class Metrics {
 public:
  enum class Type { kCounter, kGauge };
  // Declares a family (its # HELP and # TYPE lines); undeclared names render as untyped.
  void describe(const std::string& name, Type type, const std::string& help);
  // `labels` is the inside of the braces, e.g. state="done" (empty: none).
  void add(const std::string& name, const std::string& labels = {}, double delta = 1);
  void set(const std::string& name, const std::string& labels, double value);
  double value(const std::string& name, const std::string& labels = {}) const;
  // One observation of dcquad_task_latency_seconds, in seconds.
  void observe_latency(double seconds);
  // Called at every render() before the text is made (e.g. to set gauges from a job list).
  void add_collector(std::function<void(Metrics&)> collector);
  std::string render();

 private:
  struct Family {
    Type type = Type::kGauge;
    std::string help;
    std::map<std::string, double> series;  // labels -> value
  };
  mutable std::mutex mutex_;
  std::map<std::string, Family> families_;
  std::vector<double> latency_counts_;  // per bucket of kLatencyBuckets (not cumulative)
  double latency_sum_ = 0;
  std::uint64_t latency_count_ = 0;
  std::vector<std::function<void(Metrics&)>> collectors_;
};

}  // namespace dcquad::server
