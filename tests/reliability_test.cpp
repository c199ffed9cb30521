// Reliability (issue 14): resource limits in the readers and on the wire, the upload decoder on
// its own, crash safety of the spool (SIGKILL of a real dcquad-server child mid-job, then a
// restart on the same spool; damaged results never served; unreadable or crash-looping jobs
// failed with a reason), and one regression test per crash the fuzzers found (named after it).
// Loopback only, port 0, every wait bounded.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <openssl/evp.h>
#include <spdlog/spdlog.h>

#include "client/remote/remote_client.h"
#include "core/error.h"
#include "core/mesh/io.h"
#include "core/mesh/limits.h"
#include "core/mesh/repair.h"
#include "server/server.h"
#include "server/status_mapping.h"
#include "server/upload.h"
#include "server/server_process.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using remote::RemoteClient;
using remote::RemoteError;

fs::path make_temp_dir(const std::string& tag) { return testing::make_temp_dir("dcquad-rel", tag); }
using testing::read_bytes;

ErrorKind read_kind(const std::string& text, MeshFormat format, const MeshLimits& limits, std::string* message) {
  try {
    std::istringstream in(text, std::ios::binary);
    (void)read_mesh(in, format, "limits", limits);
  } catch (const Error& e) {
    *message = e.what();
    return e.kind();
  }
  return ErrorKind::kInternal;  // "no error" for these tests
}

// ---- limits -----------------------------------------------------------------------------------

TEST(Limits, EveryReaderRefusesTooManyVerticesNamingTheLimit) {
  MeshLimits limits;
  limits.max_vertices = 3;
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n";
  const std::string off = "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n";
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n";
  for (const auto& [text, format] : std::vector<std::pair<std::string, MeshFormat>>{
           {obj, MeshFormat::kObj}, {off, MeshFormat::kOff}, {ply, MeshFormat::kPly}}) {
    std::string message;
    EXPECT_EQ(read_kind(text, format, limits, &message), ErrorKind::kResourceExhausted) << message;
    EXPECT_NE(message.find("MeshLimits::max_vertices = 3"), std::string::npos) << message;
  }
}

TEST(Limits, FacesDegreeBytesAndMemoryAreEnforced) {
  const std::string off = "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n4 0 1 2 3\n3 0 1 4\n";
  std::string message;
  MeshLimits faces;
  faces.max_faces = 1;
  EXPECT_EQ(read_kind(off, MeshFormat::kOff, faces, &message), ErrorKind::kResourceExhausted);
  EXPECT_NE(message.find("MeshLimits::max_faces"), std::string::npos) << message;
  MeshLimits degree;
  degree.max_face_degree = 3;
  EXPECT_EQ(read_kind(off, MeshFormat::kOff, degree, &message), ErrorKind::kResourceExhausted);
  EXPECT_NE(message.find("MeshLimits::max_face_degree"), std::string::npos) << message;
  MeshLimits bytes;
  bytes.max_input_bytes = 16;
  EXPECT_EQ(read_kind(off, MeshFormat::kOff, bytes, &message), ErrorKind::kResourceExhausted);
  EXPECT_NE(message.find("MeshLimits::max_input_bytes"), std::string::npos) << message;
  MeshLimits memory;
  memory.max_memory_bytes = 64;  // 5 vertices alone take 120 bytes
  EXPECT_EQ(read_kind(off, MeshFormat::kOff, memory, &message), ErrorKind::kResourceExhausted);
  EXPECT_NE(message.find("MeshLimits::max_memory_bytes"), std::string::npos) << message;
  EXPECT_EQ(read_kind(off, MeshFormat::kOff, MeshLimits{}, &message), ErrorKind::kInternal);  // defaults: fine
}

TEST(Limits, BinaryHeadersAreCheckedBeforeAllocating) {
  // Binary STL claiming 2 triangles with max_faces 1: refused from the header count alone.
  std::string stl(80, ' ');
  const std::uint32_t n = 2;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  stl.append(100, '\0');
  MeshLimits limits;
  limits.max_faces = 1;
  std::string message;
  EXPECT_EQ(read_kind(stl, MeshFormat::kStl, limits, &message), ErrorKind::kResourceExhausted) << message;
  EXPECT_NE(message.find("MeshLimits::max_faces = 1"), std::string::npos) << message;
}

TEST(Limits, ResourceExhaustedMapsToTheWireCode) {
  EXPECT_EQ(server::status_code(ErrorKind::kResourceExhausted), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_EQ(estimate_mesh_bytes(~std::uint64_t{0}, 1, 1), std::numeric_limits<std::size_t>::max());  // saturates
}

// ---- regression tests for what the fuzzers found ----------------------------------------------

// fuzz_repair (artifact crash-1e94b332...): two non-manifold vertices split in the same face, a
// face that orientation then reversed. The copies were numbered in corner order before the flip,
// so repairing the repaired mesh renumbered them: repair was not a fixed point (repair.h promises
// "repairing a repaired mesh reports nothing and returns the same mesh").
TEST(RepairFixedPoint, SplitCopiesInAFlippedFaceKeepTheirNumbering) {
  IndexedMesh soup;
  for (const auto& p : std::vector<Vec3>{{4, 0, 0}, {4, 11, 0}, {0, 1, 1}, {0, 0, 1},
                                         {0, 0, 0}, {4, 0, 0}, {5, 0, 0}, {3, 2, 3}})
    soup.points.push_back(p);
  for (const auto& f : std::vector<std::vector<std::uint32_t>>{{3, 3, 3, 6}, {3, 0, 7}, {0, 4, 7, 1, 2},
                                                               {4, 3, 1, 0}, {3, 1, 2, 5}, {1, 3, 1},
                                                               {5, 5, 0, 0}, {2, 3, 7}, {0, 4, 3, 1, 4}})
    soup.add_face(f.begin(), f.end());
  RepairOptions options;
  options.require_triangles = false;
  const RepairResult once = repair_mesh(soup, options);
  const RepairResult twice = repair_mesh(once.mesh, options);
  EXPECT_TRUE(twice.repairs.empty());
  EXPECT_EQ(twice.mesh.points, once.mesh.points);
  EXPECT_EQ(twice.mesh.face_vertices, once.mesh.face_vertices);
  EXPECT_EQ(twice.mesh.face_offsets, once.mesh.face_offsets);
}

// ---- the upload decoder without gRPC ------------------------------------------------------------

std::string sha256(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr);
  return std::string(reinterpret_cast<const char*>(md), len);
}

v1::UploadRequest chunk(std::uint64_t offset, const std::string& data) {
  v1::UploadRequest m;
  m.mutable_chunk()->set_offset(offset);
  m.mutable_chunk()->set_data(data);
  return m;
}

TEST(UploadDecoder, ChecksOffsetsSizeEndMarkerAndChecksum) {
  const std::string payload = "0123456789";
  v1::MeshHeader header;
  header.set_format(v1::MESH_FORMAT_OFF);
  header.set_byte_size(payload.size());
  header.set_sha256(sha256(payload));
  v1::UploadRequest end;
  end.mutable_end();
  {
    server::UploadAssembler ok(header);
    EXPECT_TRUE(ok.add(chunk(0, "01234")).ok());
    EXPECT_TRUE(ok.add(chunk(5, "56789")).ok());
    EXPECT_TRUE(ok.add(end).ok());
    EXPECT_TRUE(ok.finish().ok());
    EXPECT_EQ(ok.payload(), payload);
  }
  {
    server::UploadAssembler gap(header);
    EXPECT_TRUE(gap.add(chunk(0, "01234")).ok());
    EXPECT_EQ(gap.add(chunk(6, "6789")).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  }
  {
    server::UploadAssembler too_long(header);
    EXPECT_EQ(too_long.add(chunk(0, payload + "x")).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  }
  {
    server::UploadAssembler no_end(header);
    EXPECT_TRUE(no_end.add(chunk(0, payload)).ok());
    EXPECT_EQ(no_end.finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  }
  {
    v1::MeshHeader bad = header;
    bad.set_sha256(std::string(32, '\0'));
    server::UploadAssembler wrong_sha(bad);
    EXPECT_TRUE(wrong_sha.add(chunk(0, payload)).ok());
    EXPECT_TRUE(wrong_sha.add(end).ok());
    const grpc::Status s = wrong_sha.finish();
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_NE(s.error_message().find("checksum"), std::string::npos);
  }
  v1::JobSpec spec;
  *spec.mutable_mesh() = header;
  EXPECT_TRUE(server::check_upload_spec(spec, 100).ok());
  EXPECT_EQ(server::check_upload_spec(spec, 5).error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
}

// ---- in-process server: damaged results, recovery -----------------------------------------------

server::ServerConfig test_config(const fs::path& spool) {
  server::ServerConfig config;
  config.listen = "127.0.0.1:0";
  config.store.spool_dir = spool;
  config.store.max_concurrent = 1;
  config.store.max_queued = 4;
  config.store.threads_per_job = 1;
  config.store.retention = std::chrono::seconds(600);
  config.service.max_input_bytes = std::size_t{16} << 20;
  return config;
}

remote::ConnectOptions connect_to(int port) {
  remote::ConnectOptions c;
  c.address = "127.0.0.1:" + std::to_string(port);
  c.deadline = testing::scaled_time(std::chrono::seconds(120));  // bounds every call of a broken test
  return c;
}

remote::JobRequest small_job() {
  remote::JobRequest r;
  IndexedMesh cube = testing::make_cube(4, true);
  std::ostringstream out(std::ios::binary);
  write_mesh(out, MeshFormat::kOff, cube);
  r.payload = out.str();
  r.format = MeshFormat::kOff;
  r.name = "cube";
  r.options.target_quads = 200;
  return r;
}

class ReliabilityTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { spdlog::set_level(spdlog::level::off); }
  void SetUp() override { spool_ = make_temp_dir("spool"); }
  void TearDown() override {
    server_.reset();
    std::error_code ec;
    fs::remove_all(spool_, ec);
  }
  void start() {
    server_ = server::RunningServer::start(test_config(spool_));
    client_ = std::make_unique<RemoteClient>(connect_to(server_->port()));
  }
  void stop() {
    client_.reset();
    server_->shutdown(std::chrono::milliseconds(0));
    server_.reset();
  }
  remote::JobSummary summary(const std::string& id) {
    for (const remote::JobSummary& s : client_->list())
      if (s.id == id) return s;
    ADD_FAILURE() << "job " << id << " not listed";
    return {};
  }
  fs::path spool_;
  std::unique_ptr<server::RunningServer> server_;
  std::unique_ptr<RemoteClient> client_;
};

TEST_F(ReliabilityTest, TruncatedStoredResultIsNeverServedAndFailsTheJob) {
  start();
  const std::string id = client_->submit(small_job());
  EXPECT_EQ(client_->watch(id).stage, "done");
  const std::string good = client_->fetch(id).mesh;
  ASSERT_FALSE(good.empty());
  fs::resize_file(spool_ / id / "result.obj", good.size() / 2);  // damage it behind the server's back
  try {
    (void)client_->fetch(id);
    ADD_FAILURE() << "a truncated result was served";
  } catch (const RemoteError& e) {
    EXPECT_NE(e.code(), 0) << e.what();
  }
  const remote::JobSummary s = summary(id);
  EXPECT_EQ(s.stage, "failed");
  EXPECT_EQ(s.error_kind, "io");
  EXPECT_NE(s.error_message.find("stored result damaged"), std::string::npos) << s.error_message;
  // And it stays failed, with its reason, across a restart.
  stop();
  start();
  EXPECT_EQ(summary(id).stage, "failed");
  EXPECT_THROW((void)client_->fetch(id), RemoteError);
}

TEST_F(ReliabilityTest, ResultDamagedWhileServerWasDownIsDetectedAtStartup) {
  start();
  const std::string id = client_->submit(small_job());
  EXPECT_EQ(client_->watch(id).stage, "done");
  stop();
  {
    std::fstream f(spool_ / id / "result.obj", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(10);
    f.put('#');  // one flipped byte, same size
  }
  start();
  const remote::JobSummary s = summary(id);
  EXPECT_EQ(s.stage, "failed");
  EXPECT_NE(s.error_message.find("does not match its checksum"), std::string::npos) << s.error_message;
  EXPECT_THROW((void)client_->fetch(id), RemoteError);
}

TEST_F(ReliabilityTest, UnreadableSpoolFilesFailTheJobWithAReasonInsteadOfDroppingIt) {
  start();
  const std::string id = client_->submit(small_job());
  EXPECT_EQ(client_->watch(id).stage, "done");
  stop();
  std::ofstream(spool_ / id / "spec.pb", std::ios::binary | std::ios::trunc) << "\xff\xff\xff garbage";
  start();
  const remote::JobSummary s = summary(id);
  EXPECT_EQ(s.stage, "failed");
  EXPECT_NE(s.error_message.find("unreadable"), std::string::npos) << s.error_message;
}

TEST_F(ReliabilityTest, JobTheServerDiedDuringThreeTimesIsNotRetried) {
  server::ServerConfig config = test_config(spool_);
  config.store.run_jobs = false;  // accept and queue only
  server_ = server::RunningServer::start(config);
  client_ = std::make_unique<RemoteClient>(connect_to(server_->port()));
  const std::string id = client_->submit(small_job());
  stop();
  std::ofstream(spool_ / id / "attempts") << 3;  // as if three starts had crashed
  start();
  const remote::JobSummary s = summary(id);
  EXPECT_EQ(s.stage, "failed");
  EXPECT_NE(s.error_message.find("not retried"), std::string::npos) << s.error_message;
}

TEST_F(ReliabilityTest, PolygonOverTheDegreeLimitGetsResourceExhaustedOnTheWire) {
  start();
  std::string obj;
  const int n = 1100;  // > MeshLimits::max_face_degree (1024)
  for (int i = 0; i < n; ++i)
    obj += "v " + std::to_string(std::cos(i * 6.283185307 / n)) + " " + std::to_string(std::sin(i * 6.283185307 / n)) + " 0\n";
  obj += "f";
  for (int i = 1; i <= n; ++i) obj += " " + std::to_string(i);
  obj += "\n";
  remote::JobRequest r;
  r.payload = obj;
  r.format = MeshFormat::kObj;
  try {
    (void)client_->submit(r);
    ADD_FAILURE() << "accepted";
  } catch (const RemoteError& e) {
    EXPECT_EQ(e.code(), static_cast<int>(grpc::StatusCode::RESOURCE_EXHAUSTED)) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_face_degree"), std::string::npos) << e.what();
  }
}

// ---- a real dcquad-server child process, SIGKILLed mid-job --------------------------------------

using Child = server::ServerProcess;

// Starts build/bin/dcquad-server on port 0 (bounded wait for its port).
Child start_server_process(const fs::path& spool) {
  server::SpawnOptions options;
  options.quiet_stderr = true;
  options.timeout = testing::scaled_time(std::chrono::seconds(30));
  return server::spawn_server(std::string(DCQUAD_BIN_DIR) + "/dcquad-server",
                              {"--listen", "127.0.0.1:0", "--spool", spool.string(), "--max-concurrent", "1",
                               "--threads-per-job", "1", "--log-level", "warn"},
                              options);
}

void stop_process(Child& c, int sig) { server::stop_server(c, sig); }

TEST(ServerProcess, SigkillMidJobThenRestartTheJobEndsDoneOrFailedWithAReason) {
  const fs::path spool = make_temp_dir("kill");
  Child server = start_server_process(spool);
  std::string id;
  bool killed = false;
  {
    RemoteClient client(connect_to(server.port));
    remote::JobRequest r;
    r.payload = read_bytes(testing::mesh_path("fandisk.off"));
    r.format = MeshFormat::kOff;
    r.name = "fandisk";
    r.options.target_quads = 1500;
    id = client.submit(r);
    try {
      client.watch(id, [&](const remote::JobEvent& e) {
        if (!killed && e.stage != "queued") {  // the job is running: kill the server now
          stop_process(server, SIGKILL);
          killed = true;
        }
      });
    } catch (const RemoteError&) {  // the watch breaks when the server dies
    }
  }
  ASSERT_TRUE(killed) << "the job ended before it was seen running";
  // The spool holds the accepted job; a new server on the same spool resumes it.
  ASSERT_TRUE(fs::exists(spool / id / "info.pb"));
  server = start_server_process(spool);
  {
    RemoteClient client(connect_to(server.port));
    const remote::JobEvent last = client.watch(id);
    EXPECT_TRUE(last.stage == "done" || (last.stage == "failed" && !last.error_message.empty()))
        << last.stage << ": " << last.error_message;
    if (last.stage == "done") {
      const remote::JobResult result = client.fetch(id);
      EXPECT_FALSE(result.mesh.empty());
    }
    EXPECT_EQ(read_bytes(spool / id / "attempts"), "2");  // started once before the kill, once after
  }
  stop_process(server, SIGTERM);
  std::error_code ec;
  fs::remove_all(spool, ec);
}

}  // namespace
}  // namespace dcquad
