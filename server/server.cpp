#include "server/server.h"

#include <algorithm>
#include <mutex>
#include <thread>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server.h>
#include <grpcpp/server_builder.h>
#include <spdlog/spdlog.h>
#include <tbb/global_control.h>

#include "core/error.h"
#include "server/metrics_http.h"

namespace dcquad::server {
namespace {

const char* role_name(ServerRole role) {
  switch (role) {
    case ServerRole::kStandalone: return "standalone";
    case ServerRole::kCoordinator: return "coordinator";
    case ServerRole::kWorker: return "worker";
  }
  return "?";
}

// Jobs by stage and the queue depth, from the store's job list, at every scrape.
void collect_jobs(const JobStore& store, Metrics& metrics) {
  static const std::pair<v1::Stage, const char*> kStates[] = {
      {v1::STAGE_QUEUED, "queued"}, {v1::STAGE_DONE, "done"}, {v1::STAGE_FAILED, "failed"},
      {v1::STAGE_CANCELLED, "cancelled"}};
  std::map<std::string, double> count = {{"queued", 0}, {"running", 0}, {"done", 0}, {"failed", 0}, {"cancelled", 0}};
  for (const v1::JobInfo& job : store.list()) {
    const char* state = "running";
    for (const auto& [stage, name] : kStates)
      if (job.stage() == stage) state = name;
    count[state] += 1;
  }
  for (const auto& [state, n] : count) metrics.set("dcquad_jobs", "state=\"" + state + "\"", n);
  metrics.set("dcquad_job_queue_depth", "", count["queued"]);
}

// Incremental re-meshing: the shared result cache's counters and the submeshes reused, at every scrape.
void collect_reuse(const JobStore& store, Metrics& metrics) {
  const JobStore::ReuseStats stats = store.reuse_stats();
  metrics.set("dcquad_submeshes_reuse_total", "outcome=\"reused\"", static_cast<double>(stats.submeshes_reused));
  metrics.set("dcquad_submeshes_reuse_total", "outcome=\"remeshed\"", static_cast<double>(stats.submeshes_remeshed));
  if (!stats.cache) return;
  const ResultCacheStats& c = *stats.cache;
  const std::pair<const char*, std::size_t> events[] = {
      {"hit", c.hits}, {"miss", c.misses}, {"damaged", c.damaged}, {"write", c.writes}, {"evicted", c.evicted}};
  for (const auto& [event, n] : events)
    metrics.set("dcquad_result_cache_events_total", std::string("event=\"") + event + "\"", static_cast<double>(n));
}

}  // namespace

struct RunningServer::Impl {
  Metrics metrics;  // first: outlives everything that reports into it
  std::unique_ptr<tbb::global_control> parallelism;
  std::unique_ptr<TaskDispatcher> dispatcher;
  std::unique_ptr<JobStore> store;  // not for workers
  std::unique_ptr<RemesherService> service;
  std::unique_ptr<TaskServiceImpl> task_service;
  std::unique_ptr<grpc::Server> server;
  std::unique_ptr<grpc::Server> health_server;  // plaintext, health only
  std::unique_ptr<MetricsHttpServer> metrics_http;
  std::mutex mutex;
  bool stopped = false;
};

std::unique_ptr<RunningServer> RunningServer::start(const ServerConfig& config) {
  std::unique_ptr<RunningServer> self(new RunningServer());
  self->impl_ = std::make_unique<Impl>();
  Impl& impl = *self->impl_;
  impl.metrics.describe("dcquad_server_info", Metrics::Type::kGauge, "the server's role");
  impl.metrics.set("dcquad_server_info", std::string("role=\"") + role_name(config.role) + "\"", 1);
  if (config.role != ServerRole::kWorker) {
    JobStoreOptions store_options = config.store;
    if (config.role == ServerRole::kCoordinator) {
      impl.dispatcher = std::make_unique<TaskDispatcher>(config.dispatch, impl.metrics);
      TaskDispatcher* dispatcher = impl.dispatcher.get();
      store_options.executor_for_job = [dispatcher](const std::string& id, std::uint64_t seed,
                                                    const RunContext& context) {
        return dispatcher->executor(id, seed, context);
      };
      // Threads waiting on workers are not CPU work: let every running job keep its tasks in
      // flight even on a machine with fewer cores (TBB caps arenas at the core count otherwise).
      const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
      const std::size_t wanted = std::max<std::size_t>(
          hw, std::size_t{store_options.max_concurrent} *
                      std::max(store_options.tasks_in_flight_per_job, store_options.threads_per_job) + 1);
      impl.parallelism =
          std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, wanted);
    }
    impl.store = std::make_unique<JobStore>(store_options);
    impl.service = std::make_unique<RemesherService>(*impl.store, config.service);
    impl.metrics.describe("dcquad_jobs", Metrics::Type::kGauge, "jobs the server holds, by state");
    impl.metrics.describe("dcquad_job_queue_depth", Metrics::Type::kGauge, "jobs accepted and waiting to run");
    JobStore* store = impl.store.get();
    impl.metrics.add_collector([store](Metrics& m) { collect_jobs(*store, m); });
    impl.metrics.describe("dcquad_result_cache_events_total", Metrics::Type::kCounter,
                          "result cache reads (hit, miss, damaged), writes and evictions");
    impl.metrics.describe("dcquad_submeshes_reuse_total", Metrics::Type::kCounter,
                          "submeshes of jobs that asked for reuse, reused or re-meshed");
    impl.metrics.add_collector([store](Metrics& m) { collect_reuse(*store, m); });
  } else {
    TaskServiceOptions task_options = config.task;
    if (!task_options.token) task_options.token = config.service.token;
    impl.task_service = std::make_unique<TaskServiceImpl>(task_options, impl.metrics);
  }

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  std::shared_ptr<grpc::ServerCredentials> credentials;
  if (config.tls_cert_pem && config.tls_key_pem) {
    grpc::SslServerCredentialsOptions ssl(config.tls_client_ca_pem
                                              ? GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY
                                              : GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE);
    ssl.pem_key_cert_pairs.push_back({*config.tls_key_pem, *config.tls_cert_pem});
    if (config.tls_client_ca_pem) ssl.pem_root_certs = *config.tls_client_ca_pem;
    credentials = grpc::SslServerCredentials(ssl);
  } else {
    credentials = grpc::InsecureServerCredentials();
  }
  builder.AddListeningPort(config.listen, credentials, &self->port_);
  if (impl.service) {
    builder.RegisterService(impl.service.get());
    builder.SetMaxReceiveMessageSize(4 << 20);  // chunks are <= 1 MiB; the default, stated
  }
  if (impl.task_service) {
    builder.RegisterService(impl.task_service.get());
    builder.SetMaxReceiveMessageSize(64 << 20);  // one submesh task (20K triangles ~ 1 MiB)
    builder.SetMaxSendMessageSize(64 << 20);
    builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_MS,
                               static_cast<int>(config.worker_max_connection_age.count()));
    builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_GRACE_MS, 60000);
  }
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, static_cast<int>(config.keepalive_time.count()));
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 10000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10000);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MAX_PING_STRIKES, 0);
  impl.server = builder.BuildAndStart();
  if (!impl.server || self->port_ == 0) {
    if (impl.store) impl.store->shutdown(std::chrono::milliseconds(0));
    throw Error(ErrorKind::kIo, "cannot listen on " + config.listen);
  }
  if (config.health_listen) {
    grpc::ServerBuilder health_builder;
    health_builder.AddListeningPort(*config.health_listen, grpc::InsecureServerCredentials(), &self->health_port_);
    impl.health_server = health_builder.BuildAndStart();
    if (!impl.health_server || self->health_port_ == 0) {
      impl.server->Shutdown();
      if (impl.store) impl.store->shutdown(std::chrono::milliseconds(0));
      throw Error(ErrorKind::kIo, "cannot listen on " + *config.health_listen + " (health)");
    }
  }
  if (config.metrics_port) {
    Metrics* metrics = &impl.metrics;
    try {
      impl.metrics_http = MetricsHttpServer::start(config.metrics_host, *config.metrics_port,
                                                   [metrics] { return metrics->render(); });
    } catch (const Error&) {
      impl.server->Shutdown();
      if (impl.health_server) impl.health_server->Shutdown();
      if (impl.store) impl.store->shutdown(std::chrono::milliseconds(0));
      throw;
    }
  }
  spdlog::info("event=listening role={} address={} port={} health_port={} metrics_port={} tls={} auth={} spool={}",
               role_name(config.role), config.listen, self->port_, self->health_port_, self->metrics_port(),
               config.tls_cert_pem.has_value(), config.service.token.has_value(),
               impl.store ? config.store.spool_dir.string() : std::string("-"));
  return self;
}

RunningServer::~RunningServer() {
  if (impl_) shutdown(std::chrono::milliseconds(0));
}

int RunningServer::metrics_port() const { return impl_->metrics_http ? impl_->metrics_http->port() : 0; }

Metrics& RunningServer::metrics() { return impl_->metrics; }

void RunningServer::shutdown(std::chrono::milliseconds grace) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->stopped) return;
  impl_->stopped = true;
  spdlog::info("event=shutting_down grace_ms={}", grace.count());
  if (auto* health = impl_->server->GetHealthCheckService()) health->SetServingStatus(false);
  if (impl_->health_server)
    if (auto* health = impl_->health_server->GetHealthCheckService()) health->SetServingStatus(false);
  // Jobs first: running ones get `grace`; watchers then see the end and return.
  if (impl_->store) impl_->store->shutdown(grace);
  impl_->server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
  impl_->server->Wait();
  if (impl_->health_server) {
    impl_->health_server->Shutdown(std::chrono::system_clock::now());
    impl_->health_server->Wait();
  }
  impl_->metrics_http.reset();
  spdlog::info("event=stopped");
}

void RunningServer::wait() { impl_->server->Wait(); }

}  // namespace dcquad::server
