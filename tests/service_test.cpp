// dcquad-server over loopback (127.0.0.1, port 0): byte identity with the local pipeline, chunked
// large uploads, bad inputs and their status codes, admission, cancel and deadlines, re-attach
// (also across a restart on the same spool), bearer tokens and TLS; incremental re-meshing
// (reuse_job_id, reuse_run, the shared result cache, its size cap, restarts, the CLI's --reuse).

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <thread>

#include <sys/wait.h>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "client/remote/remote_client.h"
#include "core/mesh/io.h"
#include "core/pipeline/remesh.h"
#include "core/pipeline/reuse.h"
#include "proto/dcquad/v1/remesh.grpc.pb.h"
#include "server/convert.h"
#include "server/server.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using remote::RemoteClient;
using remote::RemoteError;

fs::path make_temp_dir(const std::string& tag) { return testing::make_temp_dir("dcquad-svc", tag); }
using testing::read_bytes;

server::ServerConfig test_config(const fs::path& spool) {
  server::ServerConfig config;
  config.listen = "127.0.0.1:0";
  config.store.spool_dir = spool;
  config.store.max_concurrent = 1;
  config.store.max_queued = 4;
  config.store.threads_per_job = 2;
  config.store.retention = std::chrono::seconds(600);
  config.service.max_input_bytes = std::size_t{16} << 20;
  return config;
}

remote::ConnectOptions connect_to(const server::RunningServer& s) {
  remote::ConnectOptions c;
  c.address = "127.0.0.1:" + std::to_string(s.port());
  c.deadline = testing::scaled_time(std::chrono::seconds(60));  // bounds every call of a broken test
  return c;
}

remote::JobRequest file_job(const std::string& file) {
  remote::JobRequest r;
  r.payload = read_bytes(testing::mesh_path(file));
  r.format = format_from_path(file);
  r.name = file;
  return r;
}

remote::JobRequest packed_job(const IndexedMesh& mesh) {
  remote::JobRequest r;
  r.payload = remote::packed_payload(mesh);
  r.vertex_count = mesh.num_vertices();
  r.face_count = mesh.num_faces();
  r.face_degree = 3;
  return r;
}

// Expects `f` to throw RemoteError with `code`; returns its message.
template <class F>
std::string expect_code(F&& f, grpc::StatusCode code) {
  try {
    f();
  } catch (const RemoteError& e) {
    EXPECT_EQ(e.code(), static_cast<int>(code)) << e.code_name() << ": " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error, expected code " << static_cast<int>(code);
  return {};
}

class ServiceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { spdlog::set_level(spdlog::level::warn); }
  void SetUp() override { spool_ = make_temp_dir("spool"); }
  void TearDown() override {
    server_.reset();
    std::error_code ec;
    fs::remove_all(spool_, ec);
  }
  void start(server::ServerConfig config) {
    server_ = server::RunningServer::start(config);
    client_ = std::make_unique<RemoteClient>(connect_to(*server_));
  }
  void start() { start(test_config(spool_)); }
  // The server still answers after a refused call.
  void expect_serving() {
    EXPECT_TRUE(client_->healthy());
    EXPECT_NO_THROW(client_->list());
  }

  fs::path spool_;
  std::unique_ptr<server::RunningServer> server_;
  std::unique_ptr<RemoteClient> client_;
};

TEST_F(ServiceTest, FandiskThroughTheServerIsByteIdenticalToLocalRemesh) {
  start();
  RemeshOptions options;
  options.target_quads = 3000;
  options.seed = 7;
  remote::JobRequest request = file_job("fandisk.off");
  request.options = options;
  request.output_format = MeshFormat::kObj;
  const std::string id = client_->submit(request);
  std::vector<remote::JobEvent> events;
  const remote::JobEvent last = client_->watch(id, [&](const remote::JobEvent& e) { events.push_back(e); });
  ASSERT_EQ(last.stage, "done") << last.error_kind << ": " << last.error_message;
  ASSERT_GE(events.size(), 3u);
  EXPECT_EQ(events.front().stage, "queued");
  const remote::JobResult result = client_->fetch(id);

  RemeshOptions local = options;
  local.threads = 1;  // the result does not depend on the thread count
  const RemeshResult expected = remesh(read_mesh(testing::mesh_path("fandisk.off")), local);
  std::ostringstream out(std::ios::binary);
  write_mesh(out, MeshFormat::kObj, expected.mesh);
  EXPECT_EQ(result.mesh.size(), out.str().size());
  EXPECT_TRUE(result.mesh == out.str()) << "server output differs from the local remesh()";
  EXPECT_NE(result.report_json.find("\"submeshes\""), std::string::npos);
  EXPECT_TRUE(fs::exists(spool_ / id / "result.obj"));
  EXPECT_TRUE(fs::exists(spool_ / id / "report.json"));
}

TEST_F(ServiceTest, LargeUploadOf1_4MVerticesArrivesInChunks) {
  server::ServerConfig config = test_config(spool_);
  config.store.run_jobs = false;  // the upload path only: no 2.8M-triangle remesh in CI
  config.service.max_input_bytes = std::size_t{128} << 20;
  start(config);
  const IndexedMesh grid = testing::make_grid(1183, 1183, true);  // 1,401,856 vertices
  ASSERT_GE(grid.num_vertices(), 1400000u);
  remote::JobRequest request = packed_job(grid);
  ASSERT_GT(request.payload.size(), std::size_t{60} << 20);  // ~67 MB in 1 MiB chunks
  const std::string id = client_->submit(request);
  const auto jobs = client_->list();
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].id, id);
  EXPECT_EQ(jobs[0].stage, "queued");
  EXPECT_EQ(jobs[0].input_bytes, request.payload.size());
  EXPECT_EQ(fs::file_size(spool_ / id / "input.bin"), request.payload.size());
  EXPECT_EQ(client_->cancel(id), "cancelled");
  EXPECT_EQ(client_->cancel(id), "cancelled");  // idempotent
}

TEST_F(ServiceTest, BadInputsGetTheRightStatusAndTheServerKeepsServing) {
  start();
  auto stub = v1::Remesher::NewStub(
      grpc::CreateChannel("127.0.0.1:" + std::to_string(server_->port()), grpc::InsecureChannelCredentials()));
  const std::string fandisk = read_bytes(testing::mesh_path("fandisk.off"));

  // A raw upload: spec, `chunks` bytes of the payload, optionally the end marker.
  auto raw_upload = [&](const std::string& sha, std::size_t bytes_sent, bool send_end) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + testing::scaled_time(std::chrono::seconds(30)));
    v1::JobId id;
    auto writer = stub->Submit(&context, &id);
    v1::UploadRequest m;
    m.mutable_spec()->mutable_mesh()->set_format(v1::MESH_FORMAT_OFF);
    m.mutable_spec()->mutable_mesh()->set_byte_size(fandisk.size());
    m.mutable_spec()->mutable_mesh()->set_sha256(sha);
    writer->Write(m);
    for (std::size_t off = 0; off < bytes_sent; off += 65536) {
      m.Clear();
      m.mutable_chunk()->set_offset(off);
      m.mutable_chunk()->set_data(fandisk.substr(off, std::min<std::size_t>(65536, bytes_sent - off)));
      if (!writer->Write(m)) break;
    }
    if (send_end) {
      m.Clear();
      m.mutable_end();
      writer->Write(m);
    }
    writer->WritesDone();
    return writer->Finish();
  };

  // Truncated stream: half the bytes, no end marker.
  grpc::Status s = raw_upload(std::string(32, '\0'), fandisk.size() / 2, false);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("truncated"), std::string::npos) << s.error_message();
  expect_serving();

  // Wrong checksum.
  s = raw_upload(std::string(32, '\x5a'), fandisk.size(), true);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("checksum"), std::string::npos) << s.error_message();
  expect_serving();

  // Garbage bytes in a file format.
  remote::JobRequest garbage;
  std::mt19937 rng(3);
  for (int i = 0; i < 5000; ++i) garbage.payload.push_back(static_cast<char>(rng()));
  garbage.format = MeshFormat::kOff;
  expect_code([&] { client_->submit(garbage); }, grpc::StatusCode::INVALID_ARGUMENT);
  expect_serving();

  // NaN coordinates.
  IndexedMesh nan_mesh = testing::make_icosphere(2);
  nan_mesh.points[5].x() = std::numeric_limits<double>::quiet_NaN();
  const std::string nan_message =
      expect_code([&] { client_->submit(packed_job(nan_mesh)); }, grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(nan_message.find("NaN"), std::string::npos) << nan_message;
  expect_serving();

  // PACKED counts that do not match the payload; an index out of range.
  remote::JobRequest wrong_counts = packed_job(testing::make_icosphere(1));
  wrong_counts.face_count += 1;
  expect_code([&] { client_->submit(wrong_counts); }, grpc::StatusCode::INVALID_ARGUMENT);
  IndexedMesh bad_index = testing::make_icosphere(1);
  bad_index.face_vertices[7] = 1000000;
  expect_code([&] { client_->submit(packed_job(bad_index)); }, grpc::StatusCode::INVALID_ARGUMENT);

  // Over the input limit (16 MiB here): refused from the header, before the upload.
  remote::JobRequest big = packed_job(testing::make_grid(600, 600, true));  // ~17 MB
  ASSERT_GT(big.payload.size(), std::size_t{16} << 20);
  expect_code([&] { client_->submit(big); }, grpc::StatusCode::RESOURCE_EXHAUSTED);
  expect_serving();

  // Options out of range; unknown jobs.
  remote::JobRequest bad_options = file_job("fandisk.off");
  bad_options.options.feature_angle_deg = 270;
  expect_code([&] { client_->submit(bad_options); }, grpc::StatusCode::INVALID_ARGUMENT);
  expect_code([&] { client_->watch("nope"); }, grpc::StatusCode::NOT_FOUND);
  expect_code([&] { client_->fetch("nope"); }, grpc::StatusCode::NOT_FOUND);
  expect_code([&] { client_->cancel("nope"); }, grpc::StatusCode::NOT_FOUND);

  // After all that, a good job still runs.
  remote::JobRequest good = packed_job(testing::make_icosphere(3));
  good.options.target_quads = 300;
  const std::string id = client_->submit(good);
  EXPECT_EQ(client_->watch(id).stage, "done");
  EXPECT_FALSE(client_->fetch(id).mesh.empty());
  EXPECT_TRUE(client_->list().size() == 1u);
}

TEST_F(ServiceTest, FullQueueAnswersResourceExhausted) {
  server::ServerConfig config = test_config(spool_);
  config.store.run_jobs = false;
  config.store.max_queued = 2;
  start(config);
  const remote::JobRequest job = packed_job(testing::make_icosphere(2));
  const std::string a = client_->submit(job);
  const std::string b = client_->submit(job);
  const std::string message = expect_code([&] { client_->submit(job); }, grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_NE(message.find("queue is full"), std::string::npos) << message;
  client_->cancel(a);  // frees a slot
  EXPECT_NO_THROW(client_->submit(job));
  expect_code([&] { client_->fetch(b); }, grpc::StatusCode::FAILED_PRECONDITION);
  expect_code([&] { client_->fetch(a); }, grpc::StatusCode::CANCELLED);
}

// A job long enough to cancel while it quadrangulates (~5.6 s on one thread).
remote::JobRequest long_job() {
  remote::JobRequest r = file_job("amo.off");
  r.options.target_quads = 60000;
  r.options.threads = 1;
  return r;
}

// Waits (bounded) until the job reports one of the given stages.
void wait_for_stage(RemoteClient& client, const std::string& id, const std::vector<std::string>& stages) {
  const auto until = Clock::now() + testing::scaled_time(std::chrono::seconds(30));
  while (Clock::now() < until) {
    for (const auto& j : client.list())
      if (j.id == id && std::find(stages.begin(), stages.end(), j.stage) != stages.end()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  FAIL() << "job never reached the wanted stage";
}

TEST_F(ServiceTest, CancelStopsARunningJobPromptly) {
  if (!testing::mesh_exists("amo.off")) GTEST_SKIP() << "amo.off not available (the long job)";
  start();
  const std::string id = client_->submit(long_job());
  wait_for_stage(*client_, id, {"quadrangulate"});
  const auto t0 = Clock::now();
  EXPECT_EQ(client_->cancel(id), "cancelled");
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_LT(seconds, testing::scaled_seconds(2.0));
  const remote::JobEvent last = client_->watch(id);
  EXPECT_EQ(last.stage, "cancelled");
  EXPECT_EQ(last.error_kind, "cancelled");
  expect_code([&] { client_->fetch(id); }, grpc::StatusCode::CANCELLED);
}

TEST_F(ServiceTest, JobTimeoutStopsItPromptly) {
  if (!testing::mesh_exists("amo.off")) GTEST_SKIP() << "amo.off not available (the long job)";
  start();
  remote::JobRequest job = long_job();
  job.timeout_seconds = 0.5;  // amo at 60K quads runs several seconds on one thread (not scaled: slower
                              // builds exceed it sooner)
  // The job's clock starts when the server accepts it, i.e. after the upload began and before
  // submit() returns; the upload is not part of what this test bounds (under TSan it alone takes
  // minutes), so: never stopped before `before_submit` + timeout, and stopped within a scaled 2 s
  // of its deadline, which passed at most `timeout` after `accepted`.
  const auto before_submit = Clock::now();
  const std::string id = client_->submit(job);
  const auto accepted = Clock::now();
  std::string timeline;  // each stage the job reported, seconds after `accepted`: says which one overran
  const remote::JobEvent last = client_->watch(id, [&](const remote::JobEvent& e) {
    timeline += " " + e.stage + "@" + std::to_string(std::chrono::duration<double>(Clock::now() - accepted).count());
  });
  const auto ended = Clock::now();
  EXPECT_EQ(last.stage, "cancelled") << timeline;
  EXPECT_EQ(last.error_kind, "deadline_exceeded") << timeline;
  EXPECT_GE(std::chrono::duration<double>(ended - before_submit).count(), 0.5);
  EXPECT_LT(std::chrono::duration<double>(ended - accepted).count(), 0.5 + testing::scaled_seconds(2.0)) << timeline;
}

TEST_F(ServiceTest, CallDeadlineEndsTheCallNotTheJob) {
  if (!testing::mesh_exists("amo.off")) GTEST_SKIP() << "amo.off not available (the long job)";
  start();
  const std::string id = client_->submit(long_job());
  remote::ConnectOptions impatient = connect_to(*server_);
  impatient.deadline = std::chrono::milliseconds(300);  // must be exceeded: not scaled
  RemoteClient watcher(impatient);
  const auto t0 = Clock::now();
  expect_code([&] { watcher.watch(id); }, grpc::StatusCode::DEADLINE_EXCEEDED);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), testing::scaled_seconds(2.0));
  const auto jobs = client_->list();
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_NE(jobs[0].stage, "cancelled");
  client_->cancel(id);
}

TEST_F(ServiceTest, DroppedClientReattachesAndGetsItsResult) {
  start();
  remote::JobRequest job = packed_job(testing::make_icosphere(3));
  job.options.target_quads = 400;
  std::string id;
  {
    RemoteClient first(connect_to(*server_));
    id = first.submit(job);
  }  // the connection is gone
  RemoteClient second(connect_to(*server_));
  EXPECT_EQ(second.watch(id).stage, "done");
  EXPECT_FALSE(second.fetch(id).mesh.empty());
  EXPECT_FALSE(second.fetch(id).report_json.empty());  // fetch is repeatable
}

TEST_F(ServiceTest, AttachWritesTheJobsHtmlReport) {
  start();
  remote::JobRequest job = packed_job(testing::make_icosphere(3));
  job.options.target_quads = 400;
  const std::string id = client_->submit(job);
  ASSERT_EQ(client_->watch(id).stage, "done");
  const fs::path page = spool_.parent_path() / ("dcquad_attach_" + id + ".html");
  const std::string cmd = std::string(DCQUAD_BIN_DIR) + "/dcquad attach " + id + " --server 127.0.0.1:" +
                          std::to_string(server_->port()) + " --html " + page.string() + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(page);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("<title>dcquad job " + id + "</title>"), std::string::npos);
  EXPECT_NE(html.find("dcquadViewer"), std::string::npos);
  EXPECT_NE(html.find("\"submeshes\""), std::string::npos);  // the job report is embedded
  fs::remove(page);
}

TEST_F(ServiceTest, AcceptedJobSurvivesARestartOnTheSameSpool) {
  server::ServerConfig config = test_config(spool_);
  config.store.run_jobs = false;
  start(config);
  remote::JobRequest job = packed_job(testing::make_icosphere(3));
  job.options.target_quads = 400;
  const std::string id = client_->submit(job);
  server_->shutdown(std::chrono::milliseconds(0));
  client_.reset();
  server_.reset();

  start(test_config(spool_));  // runs jobs
  EXPECT_EQ(client_->watch(id).stage, "done");
  const remote::JobResult result = client_->fetch(id);
  server_.reset();
  start(test_config(spool_));  // a finished job is served again after a restart
  EXPECT_EQ(client_->fetch(id).mesh, result.mesh);
}

TEST_F(ServiceTest, MissingOrWrongTokenIsRefused) {
  server::ServerConfig config = test_config(spool_);
  config.service.token = "s3cret-token";
  start(config);
  expect_code([&] { client_->list(); }, grpc::StatusCode::UNAUTHENTICATED);
  expect_code([&] { client_->submit(packed_job(testing::make_icosphere(1))); }, grpc::StatusCode::UNAUTHENTICATED);
  remote::ConnectOptions wrong = connect_to(*server_);
  wrong.token = "s3cret-tokem";
  expect_code([&] { RemoteClient(wrong).list(); }, grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_TRUE(client_->healthy());  // health needs no token
  remote::ConnectOptions right = connect_to(*server_);
  right.token = "s3cret-token";
  RemoteClient good(right);
  EXPECT_NO_THROW(good.list());
  EXPECT_EQ(good.cancel(good.submit(packed_job(testing::make_icosphere(1)))).empty(), false);
}

TEST_F(ServiceTest, TlsWithATestCertificate) {
  const fs::path dir = make_temp_dir("tls");
  const std::string cmd = "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=localhost "
                          "-addext subjectAltName=DNS:localhost,IP:127.0.0.1 -keyout '" +
                          (dir / "key.pem").string() + "' -out '" + (dir / "cert.pem").string() +
                          "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "openssl failed: " << cmd;
  server::ServerConfig config = test_config(spool_);
  config.tls_cert_pem = read_bytes((dir / "cert.pem").string());
  config.tls_key_pem = read_bytes((dir / "key.pem").string());
  config.service.token = "tls-token";
  start(config);
  remote::ConnectOptions tls = connect_to(*server_);
  tls.tls_ca_pem = config.tls_cert_pem;
  tls.tls_target_name = "localhost";
  tls.token = "tls-token";
  RemoteClient secure(tls);
  EXPECT_TRUE(secure.healthy());
  remote::JobRequest job = packed_job(testing::make_icosphere(2));
  job.options.target_quads = 200;
  const std::string id = secure.submit(job);
  EXPECT_EQ(secure.watch(id).stage, "done");
  EXPECT_FALSE(secure.fetch(id).mesh.empty());
  // A plaintext client cannot talk to the TLS port.
  remote::ConnectOptions plain = connect_to(*server_);
  plain.token = "tls-token";
  plain.deadline = testing::scaled_time(std::chrono::seconds(3));
  RemoteClient insecure(plain);
  EXPECT_THROW(insecure.list(), RemoteError);
  std::error_code ec;
  fs::remove_all(dir, ec);
}

// ---- incremental re-meshing through the service (issue 13) ------------------------------------

// A job run to its end and fetched.
struct FinishedJob {
  std::string id;
  remote::JobResult result;
  nlohmann::json report;
};

FinishedJob run_to_done(RemoteClient& client, const remote::JobRequest& request) {
  FinishedJob job;
  job.id = client.submit(request);
  const remote::JobEvent last = client.watch(job.id);
  EXPECT_EQ(last.stage, "done") << last.error_kind << ": " << last.error_message;
  if (last.stage != "done") return job;
  job.result = client.fetch(job.id);
  job.report = nlohmann::json::parse(job.result.report_json);
  return job;
}

// Every submesh of `report` was reused ("hash match"), none re-meshed.
void expect_all_reused(const nlohmann::json& report) {
  ASSERT_TRUE(report.contains("reuse"));
  EXPECT_TRUE(report["reuse"]["requested"].get<bool>());
  ASSERT_FALSE(report["submeshes"].empty());
  EXPECT_EQ(report["reuse"]["reused"].get<std::size_t>(), report["submeshes"].size());
  EXPECT_EQ(report["reuse"]["remeshed"].get<std::size_t>(), 0u);
  for (const auto& s : report["submeshes"])
    EXPECT_TRUE(s["reused"].get<bool>()) << "submesh " << s["id"] << ": " << s["reuse_reason"];
}

// The cache entries (and leftover temporary files) in a result cache directory.
std::pair<std::size_t, std::size_t> cache_files(const fs::path& dir) {
  std::size_t entries = 0, temporaries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp.") != std::string::npos) ++temporaries;
    else if (e.path().extension() == ".entry") ++entries;
  }
  return {entries, temporaries};
}

remote::JobRequest cube_job(int n = 6) {
  remote::JobRequest r = packed_job(testing::make_cube(n, true));
  r.options.target_quads = 800;
  r.name = "cube";
  return r;
}

// Every option of `dcquad remesh` that decides the quads travels in the job spec: the server's
// output with them equals the local remesh() with the same options (and differs from the defaults').
TEST_F(ServiceTest, PlacementTemplatesAndSizeFieldOptionsReachTheJob) {
  start();
  RemeshOptions options;
  options.target_quads = 2000;
  options.quad.placement = Placement::kLinfFrontal;
  options.quad.linf_k = 0.6;
  options.templates = TemplateMode::kOff;
  options.size.mode = SizeFieldMode::kCurvature;
  options.size.points_per_circle = 12;
  options.size.max_ratio = 3;
  remote::JobRequest request = file_job("fandisk.off");
  request.options = options;
  request.output_format = MeshFormat::kObj;
  const FinishedJob job = run_to_done(*client_, request);
  ASSERT_FALSE(job.result.mesh.empty());
  EXPECT_EQ(job.report["fields"]["size_mode"], "curvature");
  for (const auto& s : job.report["submeshes"]) {
    EXPECT_EQ(s["method"].get<std::string>().rfind("template", 0), std::string::npos) << "templates are off";
    if (s["fallback"].is_null()) {
      EXPECT_EQ(s["placement"], "linf") << "submesh " << s["id"];
    }
  }
  RemeshOptions local = options;
  local.threads = 1;
  const RemeshResult expected = remesh(read_mesh(testing::mesh_path("fandisk.off")), local);
  std::ostringstream out(std::ios::binary);
  write_mesh(out, MeshFormat::kObj, expected.mesh);
  EXPECT_TRUE(job.result.mesh == out.str()) << "server output differs from the local remesh() with the same options";
  RemeshOptions defaults;
  defaults.target_quads = options.target_quads;
  defaults.threads = 1;
  std::ostringstream plain(std::ios::binary);
  write_mesh(plain, MeshFormat::kObj, remesh(read_mesh(testing::mesh_path("fandisk.off")), defaults).mesh);
  EXPECT_FALSE(job.result.mesh == plain.str()) << "the options changed nothing: the test proves nothing";
}

// --symmetry travels in the job spec: the job's output is mirror-symmetric about the given plane.
TEST_F(ServiceTest, SymmetryReachesTheJob) {
  start();
  const IndexedMesh input = read_mesh(testing::mesh_path("fandisk.off"));
  Vec3 lo = input.points.front(), hi = lo;
  for (const Vec3& p : input.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  remote::JobRequest request = file_job("fandisk.off");
  request.options.target_quads = 1500;
  request.options.symmetry.mode = SymmetryMode::kPlane;
  request.options.symmetry.plane = mirror_plane_from_coefficients(1, 0, 0, (lo.x() + hi.x()) / 2);
  const FinishedJob job = run_to_done(*client_, request);
  ASSERT_FALSE(job.result.mesh.empty());
  ASSERT_TRUE(job.report.contains("symmetry")) << job.report.dump();
  EXPECT_EQ(job.report["symmetry"]["source"], "plane");
  EXPECT_LE(job.report["symmetry"]["output_hausdorff"].get<double>(), 1e-9);
  EXPECT_EQ(job.report["quality"]["quad_fraction"].get<double>(), 1.0);
}

TEST(JobSpecOptions, OutOfRangeUnknownOrUncarriableOptionsAreRefusedByName) {
  const auto refusal = [](const v1::RemeshOptions& o) -> std::string {
    try {
      (void)server::to_core_options(o, 2);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
      return e.what();
    }
    return "accepted";
  };
  v1::RemeshOptions o;
  o.set_size_field(v1::SIZE_FIELD_MODE_DENSITY);
  EXPECT_NE(refusal(o).find("size_field DENSITY"), std::string::npos) << refusal(o);
  o.Clear();
  o.set_linf_k(0.1);
  EXPECT_NE(refusal(o).find("linf_k"), std::string::npos) << refusal(o);
  o.Clear();
  o.set_placement(static_cast<v1::Placement>(7));
  EXPECT_NE(refusal(o).find("placement is unknown"), std::string::npos) << refusal(o);
  o.Clear();
  o.set_templates(static_cast<v1::TemplateMode>(9));
  EXPECT_NE(refusal(o).find("templates is unknown"), std::string::npos) << refusal(o);
  o.Clear();
  o.set_size_ratio(0.5);
  EXPECT_NE(refusal(o).find("size_ratio"), std::string::npos) << refusal(o);
  o.Clear();
  o.set_points_per_circle(std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(refusal(o).find("points_per_circle"), std::string::npos) << refusal(o);
  o.Clear();
  o.mutable_symmetry()->set_mode(v1::SYMMETRY_MODE_PLANE);  // a, b, c all zero
  EXPECT_NE(refusal(o).find("options.symmetry"), std::string::npos) << refusal(o);
  o.Clear();
  o.mutable_symmetry()->set_mode(static_cast<v1::SymmetryMode>(8));
  EXPECT_NE(refusal(o).find("symmetry.mode is unknown"), std::string::npos) << refusal(o);
  o.Clear();
  o.mutable_symmetry()->set_mode(v1::SYMMETRY_MODE_PLANE);
  o.mutable_symmetry()->set_b(2);
  o.mutable_symmetry()->set_d(1);
  const RemeshOptions plane = server::to_core_options(o, 2);
  EXPECT_EQ(plane.symmetry.mode, SymmetryMode::kPlane);
  EXPECT_NEAR(plane.symmetry.plane.normal.y(), 1, 1e-15);
  EXPECT_NEAR(plane.symmetry.plane.offset, 0.5, 1e-15);
  // Unset fields keep the library's defaults.
  o.Clear();
  const RemeshOptions d = server::to_core_options(o, 2);
  const RemeshOptions lib;
  EXPECT_EQ(d.quad.placement, lib.quad.placement);
  EXPECT_EQ(d.templates, lib.templates);
  EXPECT_EQ(d.quad.unmatched, lib.quad.unmatched);
  EXPECT_EQ(d.size.mode, lib.size.mode);
  EXPECT_EQ(d.anisotropic, lib.anisotropic);
  EXPECT_EQ(d.quad.linf_k, lib.quad.linf_k);
  EXPECT_EQ(d.symmetry.mode, lib.symmetry.mode);
  EXPECT_EQ(d.quad.quad_dominant, lib.quad.quad_dominant);
  o.set_quad_dominant(true);
  EXPECT_TRUE(server::to_core_options(o, 2).quad.quad_dominant);
}

TEST_F(ServiceTest, ReuseJobIdOfTheSameInputReusesEverySubmeshAndGivesTheSameBytes) {
  start();
  remote::JobRequest request = file_job("fandisk.off");
  request.options.target_quads = 3000;
  const FinishedJob first = run_to_done(*client_, request);
  ASSERT_FALSE(first.result.mesh.empty());
  EXPECT_EQ(first.report["reuse"]["cached"].get<std::size_t>(), first.report["submeshes"].size());
  request.reuse_job_id = first.id;
  const FinishedJob second = run_to_done(*client_, request);
  expect_all_reused(second.report);
  ASSERT_EQ(second.report["submeshes"].size(), first.report["submeshes"].size());
  for (std::size_t i = 0; i < first.report["submeshes"].size(); ++i)
    EXPECT_EQ(second.report["submeshes"][i]["hash"], first.report["submeshes"][i]["hash"]) << "submesh " << i;
  EXPECT_EQ(second.result.mesh.size(), first.result.mesh.size());
  EXPECT_TRUE(second.result.mesh == first.result.mesh) << "a fully reused job's output differs from the first";
  // The operator sees it (Prometheus text; the collectors run at render()).
  server::Metrics& metrics = server_->metrics();
  const std::string text = metrics.render();
  const double n = static_cast<double>(first.report["submeshes"].size());
  EXPECT_EQ(metrics.value("dcquad_submeshes_reuse_total", "outcome=\"reused\""), n) << text;
  EXPECT_EQ(metrics.value("dcquad_submeshes_reuse_total", "outcome=\"remeshed\""), 0.0) << text;
  EXPECT_GE(metrics.value("dcquad_result_cache_events_total", "event=\"hit\""), n) << text;
  EXPECT_GE(metrics.value("dcquad_result_cache_events_total", "event=\"write\""), n) << text;
  // The job's spool keeps what it reused by value (so a restart or the first job's expiry does
  // not lose it).
  v1::JobSpec stored;
  ASSERT_TRUE(stored.ParseFromString(read_bytes(spool_ / second.id / "spec.pb")));
  EXPECT_EQ(stored.reuse_job_id(), first.id);
  EXPECT_EQ(stored.reuse_run().submeshes_size(), static_cast<int>(first.report["submeshes"].size()));
}

TEST_F(ServiceTest, ReuseAfterAnEditReMeshesOnlyTheChangedSubmeshes) {
  start();
  IndexedMesh cube = testing::make_cube(6, true);
  const FinishedJob first = run_to_done(*client_, [&] {
    remote::JobRequest r = packed_job(cube);
    r.options.target_quads = 800;
    return r;
  }());
  ASSERT_FALSE(first.result.mesh.empty());
  // The edit: a bump in the middle of the top face (its boundary, hence every curve, stays).
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, top = -lo;  // an axis-aligned cube
  for (const Vec3& p : cube.points) {
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
    top = std::max(top, p.z());
  }
  const double eps = 1e-9 * (hi - lo);
  std::size_t moved = 0;
  for (Vec3& p : cube.points) {
    const bool inside = p.x() > lo + eps && p.x() < hi - eps && p.y() > lo + eps && p.y() < hi - eps;
    if (std::abs(p.z() - top) < eps && inside) {
      p = Vec3(p.x(), p.y(), p.z() + 0.02 * (hi - lo));
      ++moved;
    }
  }
  ASSERT_GT(moved, 0u);
  remote::JobRequest edited = packed_job(cube);
  edited.options.target_quads = 800;
  edited.reuse_job_id = first.id;
  const FinishedJob second = run_to_done(*client_, edited);
  ASSERT_FALSE(second.result.mesh.empty());
  const nlohmann::json& reuse = second.report["reuse"];
  const std::size_t n = second.report["submeshes"].size();
  EXPECT_GE(reuse["remeshed"].get<std::size_t>(), 1u);
  EXPECT_GE(reuse["reused"].get<std::size_t>(), 1u);
  EXPECT_EQ(reuse["reused"].get<std::size_t>() + reuse["remeshed"].get<std::size_t>(), n);
  // The bumped face is the one re-meshed submesh; the rest come back from the cache.
  std::size_t changed = 0;
  for (const auto& s : second.report["submeshes"]) {
    if (s["reuse_reason"] == "changed") ++changed;
    EXPECT_EQ(s["reused"].get<bool>(), s["reuse_reason"] == "hash match") << s.dump();
  }
  EXPECT_EQ(changed, 1u) << reuse.dump();
  // The previous job's face partition (kept in the server's result cache) seeded the segmentation.
  EXPECT_EQ(reuse["segmentation"], "incremental") << reuse.dump();
  const nlohmann::json& q = second.report["quality"];
  EXPECT_EQ(q["quads"], q["faces"]);
  EXPECT_EQ(q["boundary_edges"].get<std::size_t>(), 0u);
  EXPECT_EQ(q["non_manifold_edges"].get<std::size_t>(), 0u);
}

TEST_F(ServiceTest, ReuseOfAnUnknownOrUnfinishedJobIsRefusedBeforeTheUploadWithTheId) {
  server::ServerConfig config = test_config(spool_);
  config.store.run_jobs = false;  // submitted jobs stay queued
  start(config);
  remote::JobRequest request = cube_job(3);
  request.reuse_job_id = "0123456789abcdef-no-such-job";
  std::string message = expect_code([&] { client_->submit(request); }, grpc::StatusCode::NOT_FOUND);
  EXPECT_NE(message.find("0123456789abcdef-no-such-job"), std::string::npos) << message;
  EXPECT_NE(message.find("reuse_job_id"), std::string::npos) << message;
  EXPECT_TRUE(client_->list().empty()) << "a refused job was accepted";

  request.reuse_job_id.clear();
  const std::string queued = client_->submit(request);
  request.reuse_job_id = queued;
  message = expect_code([&] { client_->submit(request); }, grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(message.find(queued), std::string::npos) << message;
  EXPECT_NE(message.find("STAGE_QUEUED"), std::string::npos) << message;

  // Both ways at once, or a malformed previous run: INVALID_ARGUMENT naming the field.
  PreviousRun previous;
  previous.edge_length = 0.1;
  previous.submeshes.push_back({"0123456789abcdef0123456789abcdef", "0123456789abcdef0123456789abcdef", std::nullopt});
  request.reuse = previous;
  message = expect_code([&] { client_->submit(request); }, grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(message.find("exclusive"), std::string::npos) << message;
  request.reuse_job_id.clear();
  request.reuse->submeshes[0].hash = "not-a-hash";
  message = expect_code([&] { client_->submit(request); }, grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(message.find("reuse_run.submeshes[0].hash"), std::string::npos) << message;
  request.reuse->submeshes[0].hash = previous.submeshes[0].hash;
  request.reuse->edge_length = std::numeric_limits<double>::quiet_NaN();
  message = expect_code([&] { client_->submit(request); }, grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(message.find("reuse_run.edge_length"), std::string::npos) << message;
  EXPECT_EQ(client_->list().size(), 1u);
  expect_serving();
}

TEST_F(ServiceTest, TwoConcurrentJobsWritingTheSameCacheEntriesStayReusable) {
  server::ServerConfig config = test_config(spool_);
  config.store.max_concurrent = 2;  // both jobs run at once and write the same submesh hashes
  config.store.threads_per_job = 1;
  start(config);
  const remote::JobRequest request = cube_job();
  const std::string a = client_->submit(request);
  const std::string b = client_->submit(request);
  ASSERT_EQ(client_->watch(a).stage, "done");
  ASSERT_EQ(client_->watch(b).stage, "done");
  const remote::JobResult ra = client_->fetch(a), rb = client_->fetch(b);
  EXPECT_TRUE(ra.mesh == rb.mesh);
  const nlohmann::json report_a = nlohmann::json::parse(ra.report_json);
  const nlohmann::json report_b = nlohmann::json::parse(rb.report_json);
  const std::size_t n = report_a["submeshes"].size();
  for (std::size_t i = 0; i < n; ++i)  // equal entries: neither job's digests were invalidated
    EXPECT_EQ(report_a["submeshes"][i]["result"], report_b["submeshes"][i]["result"]) << "submesh " << i;
  const auto [entries, temporaries] = cache_files(spool_ / "result-cache");
  EXPECT_EQ(entries, n) << "one entry per submesh hash, shared by both jobs";
  EXPECT_EQ(temporaries, 0u);
  for (const std::string& previous : {a, b}) {
    remote::JobRequest again = request;
    again.reuse_job_id = previous;
    const FinishedJob reused = run_to_done(*client_, again);
    expect_all_reused(reused.report);
    EXPECT_TRUE(reused.result.mesh == ra.mesh);
  }
}

TEST_F(ServiceTest, ReuseSurvivesARestartAndANewSpoolWithTheSameCacheDir) {
  const fs::path cache = make_temp_dir("cache");
  server::ServerConfig config = test_config(spool_);
  config.store.result_cache_dir = cache;
  start(config);
  const remote::JobRequest request = cube_job();
  const FinishedJob first = run_to_done(*client_, request);
  ASSERT_FALSE(first.result.mesh.empty());
  EXPECT_FALSE(fs::exists(spool_ / "result-cache")) << "--cache-dir moves the cache out of the spool";
  EXPECT_EQ(cache_files(cache).first, first.report["submeshes"].size());

  // Same spool, jobs held: a job reusing the first is accepted and spooled with what it reuses...
  server_.reset();
  server::ServerConfig held = config;
  held.store.run_jobs = false;
  start(held);
  remote::JobRequest again = request;
  again.reuse_job_id = first.id;
  const std::string second = client_->submit(again);
  server_.reset();
  // ...so it still reuses after a restart in which the first job is gone (expired, say).
  fs::remove_all(spool_ / first.id);
  start(config);
  ASSERT_EQ(client_->watch(second).stage, "done");
  const remote::JobResult second_result = client_->fetch(second);
  expect_all_reused(nlohmann::json::parse(second_result.report_json));
  EXPECT_TRUE(second_result.mesh == first.result.mesh);
  expect_code([&] { client_->submit(again); }, grpc::StatusCode::NOT_FOUND);

  // A new spool over the same cache: the job ids are gone, the previous report still works.
  server_.reset();
  const fs::path other_spool = make_temp_dir("spool2");
  config.store.spool_dir = other_spool;
  start(config);
  again.reuse_job_id.clear();
  again.reuse = previous_run_from_json(first.report);
  const FinishedJob third = run_to_done(*client_, again);
  expect_all_reused(third.report);
  EXPECT_TRUE(third.result.mesh == first.result.mesh);
  server_.reset();
  std::error_code ec;
  fs::remove_all(other_spool, ec);
  fs::remove_all(cache, ec);
}

TEST_F(ServiceTest, ACacheDirInsideTheSpoolIsNotTakenForAJobAfterARestart) {
  server::ServerConfig config = test_config(spool_);
  config.store.result_cache_dir = spool_ / "my-cache";  // a directory without info.pb, like an aborted upload
  start(config);
  const FinishedJob first = run_to_done(*client_, cube_job());
  ASSERT_FALSE(first.result.mesh.empty());
  const std::size_t entries = cache_files(spool_ / "my-cache").first;
  EXPECT_EQ(entries, first.report["submeshes"].size());
  server_.reset();
  start(config);
  EXPECT_EQ(client_->list().size(), 1u);
  EXPECT_EQ(cache_files(spool_ / "my-cache").first, entries) << "the restart removed the cache";
  remote::JobRequest again = cube_job();
  again.reuse_job_id = first.id;
  expect_all_reused(run_to_done(*client_, again).report);
}

TEST_F(ServiceTest, ACacheSizeCapEvictsEntriesAndReuseThenReMeshes) {
  server::ServerConfig config = test_config(spool_);
  config.store.result_cache_bytes = 1;  // every entry is evicted after its job
  start(config);
  remote::JobRequest request = cube_job();
  const FinishedJob first = run_to_done(*client_, request);
  ASSERT_FALSE(first.result.mesh.empty());
  EXPECT_EQ(cache_files(spool_ / "result-cache").first, 0u);
  request.reuse_job_id = first.id;
  const FinishedJob second = run_to_done(*client_, request);
  ASSERT_FALSE(second.result.mesh.empty());
  EXPECT_EQ(second.report["reuse"]["reused"].get<std::size_t>(), 0u);
  EXPECT_EQ(second.report["reuse"]["remeshed"].get<std::size_t>(), second.report["submeshes"].size());
  for (const auto& s : second.report["submeshes"]) {
    EXPECT_FALSE(s["reused"].get<bool>());
    EXPECT_EQ(s["reuse_reason"], "cache entry missing or damaged");
  }
  EXPECT_EQ(second.report["quality"]["quads"], second.report["quality"]["faces"]);
}

TEST_F(ServiceTest, CliRemeshOnTheServerWithReuseOfAReport) {
  start();
  const fs::path dir = make_temp_dir("cli-reuse");
  write_mesh((dir / "cube.obj").string(), testing::make_cube(6, true));
  const std::string remesh = std::string(DCQUAD_BIN_DIR) + "/dcquad remesh " + (dir / "cube.obj").string() + " ";
  const std::string server = " --server 127.0.0.1:" + std::to_string(server_->port()) + " --target-quads 800 --quiet";
  const std::string first = remesh + (dir / "a.obj").string() + server + " --report " + (dir / "a.json").string();
  ASSERT_EQ(std::system(first.c_str()), 0) << first;
  const std::string second = remesh + (dir / "b.obj").string() + server + " --reuse " + (dir / "a.json").string() +
                             " --report " + (dir / "b.json").string();
  ASSERT_EQ(std::system(second.c_str()), 0) << second;
  EXPECT_EQ(read_bytes(dir / "a.obj"), read_bytes(dir / "b.obj"));
  expect_all_reused(nlohmann::json::parse(read_bytes(dir / "b.json")));
  // --reuse-job with an unknown id: exit 2 (not found), the id in the message.
  const std::string unknown = remesh + (dir / "c.obj").string() + server + " --reuse-job feedfacefeedface 2> " +
                              (dir / "err.txt").string();
  const int status = std::system(unknown.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = read_bytes(dir / "err.txt");
  EXPECT_NE(err.find("NOT_FOUND"), std::string::npos) << err;
  EXPECT_NE(err.find("feedfacefeedface"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "c.obj"));
  // The local cache flags are refused with --server (usage error).
  const std::string local_flag = remesh + (dir / "c.obj").string() + server + " --no-cache 2> /dev/null";
  const int usage = std::system(local_flag.c_str());
  ASSERT_TRUE(WIFEXITED(usage));
  EXPECT_EQ(WEXITSTATUS(usage), 1);
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace dcquad
