#include "server/metrics.h"

#include <cmath>
#include <cstdint>
#include <sstream>

namespace dcquad::server {
namespace {

// Upper bounds (seconds) of the latency buckets: a submesh task takes tens of ms to seconds.
constexpr double kLatencyBuckets[] = {0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30, 60};
constexpr std::size_t kBucketCount = sizeof(kLatencyBuckets) / sizeof(kLatencyBuckets[0]);

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

}  // namespace

void Metrics::describe(const std::string& name, Type type, const std::string& help) {
  std::lock_guard<std::mutex> lock(mutex_);
  Family& f = families_[name];
  f.type = type;
  f.help = help;
}

void Metrics::add(const std::string& name, const std::string& labels, double delta) {
  std::lock_guard<std::mutex> lock(mutex_);
  families_[name].series[labels] += delta;
}

void Metrics::set(const std::string& name, const std::string& labels, double value) {
  std::lock_guard<std::mutex> lock(mutex_);
  families_[name].series[labels] = value;
}

double Metrics::value(const std::string& name, const std::string& labels) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto f = families_.find(name);
  if (f == families_.end()) return 0;
  const auto s = f->second.series.find(labels);
  return s == f->second.series.end() ? 0 : s->second;
}

void Metrics::observe_latency(double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (latency_counts_.empty()) latency_counts_.assign(kBucketCount, 0);
  for (std::size_t b = 0; b < kBucketCount; ++b)
    if (seconds <= kLatencyBuckets[b]) {
      latency_counts_[b] += 1;
      break;
    }
  latency_sum_ += seconds;
  ++latency_count_;
}

void Metrics::add_collector(std::function<void(Metrics&)> collector) {
  std::lock_guard<std::mutex> lock(mutex_);
  collectors_.push_back(std::move(collector));
}

std::string Metrics::render() {
  std::vector<std::function<void(Metrics&)>> collectors;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    collectors = collectors_;
  }
  for (const auto& c : collectors) c(*this);
  std::lock_guard<std::mutex> lock(mutex_);
  std::ostringstream out;
  for (const auto& [name, f] : families_) {
    if (!f.help.empty()) out << "# HELP " << name << ' ' << f.help << '\n';
    out << "# TYPE " << name << ' ' << (f.type == Type::kCounter ? "counter" : "gauge") << '\n';
    for (const auto& [labels, v] : f.series)
      out << name << (labels.empty() ? "" : "{" + labels + "}") << ' ' << number(v) << '\n';
  }
  const char* h = "dcquad_task_latency_seconds";
  out << "# HELP " << h << " submesh task latency (coordinator: successful remote attempts; worker: runs)\n";
  out << "# TYPE " << h << " histogram\n";
  double cumulative = 0;
  for (std::size_t b = 0; b < kBucketCount; ++b) {
    cumulative += latency_counts_.empty() ? 0 : latency_counts_[b];
    out << h << "_bucket{le=\"" << number(kLatencyBuckets[b]) << "\"} " << number(cumulative) << '\n';
  }
  out << h << "_bucket{le=\"+Inf\"} " << latency_count_ << '\n';
  out << h << "_sum " << number(latency_sum_) << '\n';
  out << h << "_count " << latency_count_ << '\n';
  return out.str();
}

}  // namespace dcquad::server
