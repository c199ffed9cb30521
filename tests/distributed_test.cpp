// Distributed fan-out (issue 10): a submesh task on the wire round-trips exactly; on loopback, a
// coordinator and two worker processes (real build/bin/dcquad-server children) remesh fandisk
// byte-identically to a single-process remesh(); a worker SIGKILLed mid-job, a worker that stalls
// past the task deadline, and no worker at all each still complete the job with the same bytes;
// the Prometheus endpoint answers. Loopback only, port 0 everywhere, every wait bounded.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "client/remote/remote_client.h"
#include "core/error.h"
#include "core/mesh/io.h"
#include "core/pipeline/remesh.h"
#include "proto/dcquad/v1/task.pb.h"
#include "server/server_process.h"
#include "server/task_convert.h"
#include "server/task_dispatch.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using server::ServerProcess;

fs::path make_temp_dir(const std::string& tag) { return testing::make_temp_dir("dcquad-dist", tag); }
using testing::read_bytes;

RemeshOptions job_options() {
  RemeshOptions options;
  options.target_quads = 3000;
  options.seed = 7;
  return options;
}

// The single-process result for job_options(), computed once: the reference every test compares to.
const std::string& local_reference() {
  static const std::string bytes = [] {
    RemeshOptions options = job_options();
    options.threads = 1;
    const RemeshResult r = remesh(read_mesh(testing::mesh_path("fandisk.off")), options);
    std::ostringstream out(std::ios::binary);
    write_mesh(out, MeshFormat::kObj, r.mesh);
    return out.str();
  }();
  return bytes;
}

// GET http://127.0.0.1:port/path; returns "<status line>\n<body>" or "" when nothing answers.
std::string http_get(int port, const std::string& path) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "";
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string reply;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
    const std::string request = "GET " + path + " HTTP/1.0\r\nHost: localhost\r\n\r\n";
    (void)::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    const auto deadline = Clock::now() + testing::scaled_time(std::chrono::seconds(10));
    while (Clock::now() < deadline) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      char buf[4096];
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      reply.append(buf, static_cast<std::size_t>(n));
    }
  }
  ::close(fd);
  const std::size_t head_end = reply.find("\r\n\r\n");
  if (head_end == std::string::npos) return "";
  return reply.substr(0, reply.find("\r\n")) + "\n" + reply.substr(head_end + 4);
}

// The value of one series ("name" or "name{labels}") in Prometheus text; -1 if absent.
double metric(const std::string& text, const std::string& series) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(series + " ", 0) == 0) return std::stod(line.substr(series.size() + 1));
  return -1;
}

// How many series of a family have a value > 0 (e.g. distinct workers that answered).
int positive_series(const std::string& text, const std::string& family) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);)
    if (line.rfind(family + "{", 0) == 0 && std::stod(line.substr(line.rfind(' ') + 1)) > 0) ++n;
  return n;
}

// ---- the task on the wire -----------------------------------------------------------------------

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

void expect_same_task(const SubmeshTask& a, const SubmeshTask& b) {
  ASSERT_EQ(a.id, b.id);
  ASSERT_EQ(a.surface.points.size(), b.surface.points.size());
  for (std::size_t i = 0; i < a.surface.points.size(); ++i) ASSERT_TRUE(same_bits(a.surface.points[i], b.surface.points[i]));
  EXPECT_EQ(a.surface.face_offsets, b.surface.face_offsets);
  EXPECT_EQ(a.surface.face_vertices, b.surface.face_vertices);
  ASSERT_EQ(a.loops.size(), b.loops.size());
  ASSERT_EQ(a.midpoints.size(), b.midpoints.size());
  for (std::size_t l = 0; l < a.loops.size(); ++l) {
    ASSERT_EQ(a.loops[l].size(), b.loops[l].size());
    for (std::size_t k = 0; k < a.loops[l].size(); ++k) {
      const BoundarySample &x = a.loops[l][k], &y = b.loops[l][k];
      EXPECT_TRUE(same_bits(x.point.position, y.point.position));
      EXPECT_EQ(x.point.global_id, y.point.global_id);
      EXPECT_EQ(x.from, y.from);
      EXPECT_EQ(x.to, y.to);
      EXPECT_TRUE(same_bits(x.t, y.t));
    }
    ASSERT_EQ(a.midpoints[l].size(), b.midpoints[l].size());
    for (std::size_t k = 0; k < a.midpoints[l].size(); ++k) {
      EXPECT_TRUE(same_bits(a.midpoints[l][k].position, b.midpoints[l][k].position));
      EXPECT_EQ(a.midpoints[l][k].global_id, b.midpoints[l][k].global_id);
    }
  }
  EXPECT_TRUE(same_bits(a.edge_length, b.edge_length));
  EXPECT_TRUE(same_bits(a.max_deviation, b.max_deviation));
  ASSERT_EQ(a.vertex_size.size(), b.vertex_size.size());
  for (std::size_t i = 0; i < a.vertex_size.size(); ++i) EXPECT_TRUE(same_bits(a.vertex_size[i], b.vertex_size[i]));
  ASSERT_EQ(a.face_size.size(), b.face_size.size());
  for (std::size_t i = 0; i < a.face_size.size(); ++i)
    EXPECT_TRUE(same_bits(a.face_size[i][0], b.face_size[i][0]) && same_bits(a.face_size[i][1], b.face_size[i][1]));
  ASSERT_EQ(a.face_direction.size(), b.face_direction.size());
  for (std::size_t i = 0; i < a.face_direction.size(); ++i) EXPECT_TRUE(same_bits(a.face_direction[i], b.face_direction[i]));
}

void expect_same_quads(const SubmeshQuads& a, const SubmeshQuads& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) ASSERT_TRUE(same_bits(a.points[i], b.points[i]));
  EXPECT_EQ(a.global_id, b.global_id);
  EXPECT_EQ(a.quads, b.quads);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.placement, b.placement);
  EXPECT_EQ(a.placement_fallback, b.placement_fallback);
  EXPECT_EQ(a.method_fallback, b.method_fallback);
  EXPECT_EQ(a.coarse_triangles, b.coarse_triangles);
  EXPECT_EQ(a.matched_pairs, b.matched_pairs);
  EXPECT_EQ(a.unmatched_triangles, b.unmatched_triangles);
  EXPECT_EQ(a.inserted_for_deviation, b.inserted_for_deviation);
  EXPECT_EQ(a.forced_collapses, b.forced_collapses);
}

template <class Message>
Message through_bytes(const Message& m) {
  Message parsed;
  EXPECT_TRUE(parsed.ParseFromString(m.SerializeAsString()));
  return parsed;
}

TEST(TaskOnTheWire, EveryFandiskTaskAndResultRoundTripsExactlyAndTheMeshIsByteIdentical) {
  RemeshOptions options = job_options();
  options.threads = 2;
  std::mutex mutex;
  std::size_t tasks = 0;
  options.submesh_executor = [&](const SubmeshTask& task, const SubmeshQuadOptions& quad) {
    const server::WireTask decoded = server::from_wire(through_bytes(server::to_wire(task, quad, 7, "job")));
    expect_same_task(task, decoded.task);
    EXPECT_EQ(decoded.seed, 7u);
    EXPECT_EQ(decoded.job_id, "job");
    EXPECT_EQ(decoded.options.remesh_iterations, quad.remesh_iterations);
    EXPECT_EQ(decoded.options.blossom.pair_weight, quad.blossom.pair_weight);
    EXPECT_EQ(decoded.options.blossom.quality_weight, quad.blossom.quality_weight);
    EXPECT_TRUE(same_bits(decoded.options.blossom.min_quality, quad.blossom.min_quality));
    EXPECT_TRUE(same_bits(decoded.options.blossom.min_corner_split_deg, quad.blossom.min_corner_split_deg));
    EXPECT_EQ(decoded.options.placement, quad.placement);
    EXPECT_TRUE(same_bits(decoded.options.linf_k, quad.linf_k));
    EXPECT_EQ(decoded.options.quad_dominant, quad.quad_dominant);
    const SubmeshQuads direct = quadrangulate_submesh(task, quad);
    const SubmeshQuads remote = quadrangulate_submesh(decoded.task, decoded.options);
    expect_same_quads(direct, remote);
    const SubmeshQuads back = server::from_wire(through_bytes(server::to_wire(task.id, remote)));
    expect_same_quads(direct, back);
    std::lock_guard<std::mutex> lock(mutex);
    ++tasks;
    return back;
  };
  const RemeshResult r = remesh(read_mesh(testing::mesh_path("fandisk.off")), options);
  // Matched submeshes take the template path in the pipeline itself, and repeated instances get
  // their representative's quads by transfer; the others are tasks.
  std::size_t general = 0;
  for (const auto& s : r.report.submeshes) general += s.method.rfind("template-", 0) != 0 && s.method != "transfer";
  EXPECT_EQ(tasks, general);
  EXPECT_GE(tasks, 2u);
  std::ostringstream out(std::ios::binary);
  write_mesh(out, MeshFormat::kObj, r.mesh);
  EXPECT_TRUE(out.str() == local_reference()) << "the executor hook changed the result";
}

TEST(TaskOnTheWire, MalformedRequestsAndResultsAreRefusedNamingTheField) {
  SubmeshTask task;
  task.id = 3;
  task.surface.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  task.surface.add_face({0, 1, 2});
  task.loops = {{{{Vec3(0, 0, 0), 0}, 0, 1, 0.0}}};
  task.midpoints = {{{Vec3(0.5, 0, 0), 1}}};
  const v1::SubmeshTaskRequest good = server::to_wire(task, {}, 1, "j");
  EXPECT_NO_THROW(server::from_wire(good));
  auto kind_of = [](const v1::SubmeshTaskRequest& r, std::string* message) {
    try {
      (void)server::from_wire(r);
    } catch (const Error& e) {
      *message = e.what();
      return e.kind();
    }
    return ErrorKind::kCancelled;  // "accepted" for this test
  };
  std::string message;
  v1::SubmeshTaskRequest bad = good;
  bad.set_format(v1::TASK_FORMAT_UNSPECIFIED);
  EXPECT_EQ(kind_of(bad, &message), ErrorKind::kInvalidInput);
  EXPECT_NE(message.find("format"), std::string::npos) << message;
  bad = good;
  bad.add_points(1.0);
  EXPECT_EQ(kind_of(bad, &message), ErrorKind::kInvalidInput);
  EXPECT_NE(message.find("points"), std::string::npos) << message;
  bad = good;
  bad.set_triangles(2, 3);
  EXPECT_EQ(kind_of(bad, &message), ErrorKind::kInvalidInput);
  EXPECT_NE(message.find("triangles[2]"), std::string::npos) << message;
  bad = good;
  bad.mutable_loops(0)->mutable_samples(0)->set_to(9);
  EXPECT_EQ(kind_of(bad, &message), ErrorKind::kInvalidInput);
  bad = good;
  bad.mutable_loops(0)->clear_midpoints();
  EXPECT_EQ(kind_of(bad, &message), ErrorKind::kInvalidInput);
  // The fields: one value per vertex / face, positive sizes, unit directions.
  SubmeshTask fielded = task;
  fielded.vertex_size = {0.5, 0.25, 0.125};
  fielded.face_size = {{0.5, 0.25}};
  fielded.face_direction = {Vec3(0, 1, 0)};
  const v1::SubmeshTaskRequest with_fields = server::to_wire(fielded, {}, 1, "j");
  expect_same_task(fielded, server::from_wire(through_bytes(with_fields)).task);
  bad = with_fields;
  bad.add_vertex_size(1.0);
  EXPECT_EQ(kind_of(bad, &message), ErrorKind::kInvalidInput);
  EXPECT_NE(message.find("vertex_size"), std::string::npos) << message;
  bad = with_fields;
  bad.set_face_size(1, -1.0);
  EXPECT_EQ(kind_of(bad, &message), ErrorKind::kInvalidInput);
  EXPECT_NE(message.find("face_size"), std::string::npos) << message;
  bad = with_fields;
  bad.set_face_direction(1, 2.0);
  EXPECT_EQ(kind_of(bad, &message), ErrorKind::kInvalidInput);
  EXPECT_NE(message.find("face_direction"), std::string::npos) << message;

  SubmeshQuads quads;
  quads.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  quads.global_id = {0, -1, -1, 5};
  quads.quads = {{0, 1, 2, 3}};
  quads.triangles = {{0, 1, 2}};
  quads.placement = "linf";
  quads.placement_fallback = "fell back";
  quads.method_fallback = "wave refused: a reason";
  v1::SubmeshTaskResult result = server::to_wire(3, quads);
  expect_same_quads(quads, server::from_wire(result));
  SubmeshQuadOptions odd;  // every option away from its default survives the trip
  odd.remesh_iterations = 17;
  odd.blossom.pair_weight = 11;
  odd.blossom.quality_weight = 13;
  odd.blossom.min_quality = 0.125;
  odd.blossom.min_corner_split_deg = 123.5;
  odd.placement = Placement::kLinfFrontal;
  odd.linf_k = 0.55;
  odd.quad_dominant = true;
  odd.unmatched = UnmatchedMethod::kWave;
  odd.wave.max_input_edge = 0.3125;
  odd.wave.max_faces = 1234;
  odd.wave.clean_residual = 0.375;
  odd.wave.min_scaled_jacobian = 0.0625;
  odd.blossom.priority = PairingPriority::kWeighted;
  odd.wave.singular = WaveSingular::kRefuse;
  odd.wave.pattern.corner_angle_deg = 33.5;
  odd.wave.pattern.max_star_corners = 6;
  odd.wave.pattern.ring_inner_fraction = 0.4375;
  odd.wave.pattern.smoothing_iterations = 3;
  odd.wave.pattern.repair_rounds = 7;
  odd.wave.pattern.min_scaled_jacobian = 0.09375;
  odd.wave.pattern.corner_window = 3;
  odd.wave.pattern.padding = PatternPadding::kOff;
  odd.wave.pattern.retry_smoothing = 0;
  odd.wave.pattern.untangle_sweeps = 7;
  odd.wave.pattern.spike_angle_deg = 12.5;
  odd.wave.pattern.reflex_angle_deg = 321.5;
  odd.wave.pattern.only = "pattern:ring";
  odd.blossom.max_region_quads = 0;
  odd.blossom.region_min_quality = 0.4375;
  odd.retry_coarse_sizes = true;
  const SubmeshQuadOptions back = server::from_wire(through_bytes(server::to_wire(task, odd, 9, "j"))).options;
  EXPECT_EQ(back.remesh_iterations, 17);
  EXPECT_EQ(back.blossom.pair_weight, 11);
  EXPECT_EQ(back.blossom.quality_weight, 13);
  EXPECT_EQ(back.blossom.min_quality, 0.125);
  EXPECT_EQ(back.blossom.min_corner_split_deg, 123.5);
  EXPECT_EQ(back.placement, Placement::kLinfFrontal);
  EXPECT_EQ(back.linf_k, 0.55);
  EXPECT_TRUE(back.quad_dominant);
  EXPECT_EQ(back.unmatched, UnmatchedMethod::kWave);
  EXPECT_EQ(back.wave.max_input_edge, 0.3125);
  EXPECT_EQ(back.wave.max_faces, 1234u);
  EXPECT_EQ(back.wave.clean_residual, 0.375);
  EXPECT_EQ(back.wave.min_scaled_jacobian, 0.0625);
  EXPECT_EQ(back.blossom.priority, PairingPriority::kWeighted);
  EXPECT_EQ(back.wave.singular, WaveSingular::kRefuse);
  EXPECT_EQ(back.wave.pattern.corner_angle_deg, 33.5);
  EXPECT_EQ(back.wave.pattern.max_star_corners, 6);
  EXPECT_EQ(back.wave.pattern.ring_inner_fraction, 0.4375);
  EXPECT_EQ(back.wave.pattern.smoothing_iterations, 3);
  EXPECT_EQ(back.wave.pattern.corner_window, 3);
  EXPECT_EQ(back.wave.pattern.padding, PatternPadding::kOff);
  EXPECT_EQ(back.wave.pattern.repair_rounds, 7);
  EXPECT_EQ(back.wave.pattern.min_scaled_jacobian, 0.09375);
  EXPECT_EQ(back.wave.pattern.retry_smoothing, 0);
  EXPECT_EQ(back.wave.pattern.untangle_sweeps, 7);
  EXPECT_EQ(back.wave.pattern.spike_angle_deg, 12.5);
  EXPECT_EQ(back.wave.pattern.reflex_angle_deg, 321.5);
  EXPECT_EQ(back.wave.pattern.only, "pattern:ring");
  EXPECT_EQ(back.blossom.max_region_quads, 0);
  EXPECT_EQ(back.blossom.region_min_quality, 0.4375);
  EXPECT_TRUE(back.retry_coarse_sizes);
  bad = good;
  bad.mutable_options()->set_placement(v1::TASK_PLACEMENT_UNSPECIFIED);
  EXPECT_EQ(kind_of(bad, &message), ErrorKind::kInvalidInput);
  result.set_quads(3, 4);
  EXPECT_THROW(server::from_wire(result), Error);
  // A task's own failure travels as its Error and comes back as the same kind.
  const v1::SubmeshTaskResult failed = server::to_wire_error(3, Error(ErrorKind::kSolver, "no matching"));
  try {
    (void)server::from_wire(failed);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kSolver);
    EXPECT_STREQ(e.what(), "no matching");
  }
}

// Mirrors of the core types, member for member, as server/task_convert.cpp carries them. When a
// member is added to a core type its size changes and this test fails: the wire format (task.proto
// and task_convert) must then carry the new member, or remote results would silently differ.
struct MirrorBlossom {
  int a, b;
  PairingPriority priority;
  double c, d;
  int max_region_quads;
  double region_min_quality;
};
struct MirrorPattern {
  double a;
  int w, b;
  double c;
  int d, retry, untangle, e;
  double f;
  PatternPadding p;
  double spike, reflex;
  std::string only;
};
struct MirrorWave {
  double a;
  std::size_t b;
  double c, d;
  WaveSingular singular;
  MirrorPattern pattern;
};
struct MirrorQuadOptions {
  int remesh_iterations;
  MirrorBlossom blossom;
  Placement placement;
  double linf_k;
  bool quad_dominant;
  UnmatchedMethod unmatched;
  MirrorWave wave;
  bool retry_coarse_sizes;
};
struct MirrorTask {
  std::uint32_t id;
  IndexedMesh surface;
  std::vector<std::vector<BoundarySample>> loops;
  std::vector<std::vector<SharedPoint>> midpoints;
  double edge_length, max_deviation;
  std::vector<double> vertex_size;
  std::vector<std::array<double, 2>> face_size;
  std::vector<Vec3> face_direction;
};
struct MirrorQuads {
  std::vector<Vec3> points;
  std::vector<std::int64_t> global_id;
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::string method, placement;
  std::optional<std::string> placement_fallback, method_fallback;
  std::size_t a, b, c, d, e;
};

TEST(TaskOnTheWire, TheWireFormatCarriesEveryMemberOfTheCoreTypes) {
  EXPECT_EQ(sizeof(BlossomQuadOptions), sizeof(MirrorBlossom)) << "BlossomQuadOptions changed: update task.proto";
  EXPECT_EQ(sizeof(WaveOptions), sizeof(MirrorWave)) << "WaveOptions changed: update task.proto";
  EXPECT_EQ(sizeof(SubmeshQuadOptions), sizeof(MirrorQuadOptions)) << "SubmeshQuadOptions changed: update task.proto";
  EXPECT_EQ(sizeof(SubmeshTask), sizeof(MirrorTask)) << "SubmeshTask changed: update task.proto";
  EXPECT_EQ(sizeof(SubmeshQuads), sizeof(MirrorQuads)) << "SubmeshQuads changed: update task.proto";
  EXPECT_EQ(sizeof(BoundarySample), sizeof(SharedPoint) + 2 * sizeof(std::uint32_t) + sizeof(double));
}

TEST(TaskOnTheWire, WorkerTargetsAreRoundRobinableGrpcTargets) {
  EXPECT_EQ(server::worker_target("dns:///dcquad-workers:50051"), "dns:///dcquad-workers:50051");
  EXPECT_EQ(server::worker_target("127.0.0.1:1,127.0.0.1:2"), "ipv4:127.0.0.1:1,127.0.0.1:2");
  EXPECT_EQ(server::worker_target("[::1]:7001,[::1]:7002"), "ipv6:[::1]:7001,[::1]:7002");
  EXPECT_EQ(server::worker_target("workers:50051"), "dns:///workers:50051");
  EXPECT_THROW(server::worker_target(""), Error);
  EXPECT_THROW(server::worker_target("a:1,b:2"), Error);  // names in a list: use dns:///
}

// ---- processes on loopback ------------------------------------------------------------------

class Cluster : public ::testing::Test {
 protected:
  void TearDown() override {
    for (ServerProcess* p : {&coordinator_, &workers_[0], &workers_[1]}) server::stop_server(*p, SIGKILL);
    std::error_code ec;
    if (!spool_.empty()) fs::remove_all(spool_, ec);
  }

  static ServerProcess spawn(const std::vector<std::string>& args) {
    server::SpawnOptions options;
    options.quiet_stderr = true;
    options.timeout = testing::scaled_time(std::chrono::seconds(30));
    return server::spawn_server(std::string(DCQUAD_BIN_DIR) + "/dcquad-server", args, options);
  }
  // Worker k (0 or 1), one task at a time; `stall_ms` > 0 uses the test-only stall (callers scale
  // it with the task deadline, so a sanitizer build keeps their ratio).
  void start_worker(int k, long stall_ms = 0) {
    std::vector<std::string> args = {"--role", "worker", "--listen", "127.0.0.1:0", "--worker-slots", "1",
                                     "--metrics-port", "0", "--log-level", "warn"};
    if (stall_ms > 0) {
      args.push_back("--debug-stall-ms");
      args.push_back(std::to_string(stall_ms));
    }
    workers_[k] = spawn(args);
  }
  // `task_deadline_ms` is a budget a healthy worker's task must meet: scaled here.
  void start_coordinator(const std::string& workers, long task_deadline_ms = 60000) {
    task_deadline_ms *= testing::kSanitizerSlowdown;
    spool_ = make_temp_dir("spool");
    coordinator_ = spawn({"--role", "coordinator", "--workers", workers, "--listen", "127.0.0.1:0", "--spool",
                          spool_.string(), "--max-concurrent", "1", "--threads-per-job", "1", "--tasks-per-job",
                          "4", "--task-deadline-ms", std::to_string(task_deadline_ms), "--task-attempts", "3",
                          "--metrics-port", "0", "--log-level", "warn"});
  }
  std::string worker_list() const {
    return "127.0.0.1:" + std::to_string(workers_[0].port) + ",127.0.0.1:" + std::to_string(workers_[1].port);
  }
  static remote::ConnectOptions connect_to(int port) {
    remote::ConnectOptions c;
    c.address = "127.0.0.1:" + std::to_string(port);
    c.deadline = testing::scaled_time(std::chrono::seconds(180));  // bounds every call of a broken test
    return c;
  }
  // Runs fandisk through the coordinator; `on_event` sees every event. Returns the result bytes.
  std::string run_job(const std::function<void(const remote::JobEvent&)>& on_event = {}) {
    remote::RemoteClient client(connect_to(coordinator_.port));
    remote::JobRequest request;
    request.payload = read_bytes(testing::mesh_path("fandisk.off"));
    request.format = MeshFormat::kOff;
    request.options = job_options();
    request.output_format = MeshFormat::kObj;
    request.name = "fandisk";
    const std::string id = client.submit(request);
    const remote::JobEvent last = client.watch(id, on_event);
    EXPECT_EQ(last.stage, "done") << last.error_kind << ": " << last.error_message;
    if (last.stage != "done") return "";
    return client.fetch(id).mesh;
  }
  std::string coordinator_metrics() const { return http_get(coordinator_.metrics_port, "/metrics"); }

  fs::path spool_;
  ServerProcess coordinator_;
  ServerProcess workers_[2];
};

TEST_F(Cluster, FandiskThroughACoordinatorAndTwoWorkersIsByteIdenticalToOneProcess) {
  start_worker(0);
  start_worker(1);
  start_coordinator(worker_list());
  for (const ServerProcess& w : workers_) {  // grpc.health.v1 on the worker role too
    remote::RemoteClient health(connect_to(w.port));
    EXPECT_TRUE(health.healthy());
  }
  const std::string bytes = run_job();
  EXPECT_TRUE(bytes == local_reference()) << "distributed output differs from the single-process remesh()";
  const std::string m = coordinator_metrics();
  ASSERT_NE(m.find("200 OK"), std::string::npos) << m;
  const double remote_tasks = metric(m, "dcquad_tasks_total{state=\"remote\"}");
  EXPECT_GE(remote_tasks, 2);
  EXPECT_EQ(metric(m, "dcquad_tasks_total{state=\"local\"}"), 0);
  EXPECT_EQ(positive_series(m, "dcquad_tasks_by_worker_total"), 2) << "round_robin used one worker only:\n" << m;
  EXPECT_EQ(metric(m, "dcquad_workers"), 2);
  EXPECT_EQ(metric(m, "dcquad_jobs{state=\"done\"}"), 1);
  EXPECT_EQ(metric(m, "dcquad_job_queue_depth"), 0);
  EXPECT_EQ(metric(m, "dcquad_task_latency_seconds_count"), remote_tasks);
  // Every task a worker computed is one the coordinator counted.
  double computed = 0;
  for (const ServerProcess& w : workers_) {
    const std::string wm = http_get(w.metrics_port, "/metrics");
    computed += metric(wm, "dcquad_worker_tasks_total{state=\"done\"}");
    EXPECT_EQ(metric(wm, "dcquad_worker_tasks_running"), 0);
  }
  EXPECT_EQ(computed, remote_tasks);
  EXPECT_NE(http_get(coordinator_.metrics_port, "/healthz").find("200 OK"), std::string::npos);
  EXPECT_NE(http_get(coordinator_.metrics_port, "/nope").find("404"), std::string::npos);
}

TEST_F(Cluster, KillingOneWorkerMidJobStillCompletesTheJobWithTheSameBytes) {
  start_worker(0);
  start_worker(1, 1500 * testing::kSanitizerSlowdown);  // slow, so it surely holds tasks when it is killed
  start_coordinator(worker_list());
  bool killed = false;
  const std::string bytes = run_job([&](const remote::JobEvent& e) {
    if (!killed && e.stage == "quadrangulate") {
      std::this_thread::sleep_for(testing::scaled_time(std::chrono::milliseconds(400)));  // its tasks are in flight now
      server::stop_server(workers_[1], SIGKILL);
      killed = true;
    }
  });
  ASSERT_TRUE(killed) << "the job never reached the quadrangulation stage";
  EXPECT_TRUE(bytes == local_reference()) << "output after a worker died differs from the single-process remesh()";
  const std::string m = coordinator_metrics();
  EXPECT_GE(metric(m, "dcquad_task_attempts_total{outcome=\"unavailable\"}") +
                metric(m, "dcquad_task_attempts_total{outcome=\"other\"}"),
            1)
      << m;
  EXPECT_GE(metric(m, "dcquad_tasks_total{state=\"remote\"}"), 1) << m;
}

TEST_F(Cluster, AWorkerStallingPastTheTaskDeadlineHasItsTasksRunElsewhere) {
  start_worker(0);
  start_worker(1, 120000 * testing::kSanitizerSlowdown);  // never answers within the (scaled) deadline
  start_coordinator(worker_list(), 1500);
  const auto start = Clock::now();
  const std::string bytes = run_job();
  EXPECT_TRUE(bytes == local_reference()) << "output with a stalled worker differs from the single-process remesh()";
  const std::string m = coordinator_metrics();
  EXPECT_GE(metric(m, "dcquad_task_attempts_total{outcome=\"deadline_exceeded\"}"), 1) << m;
  const std::string stalled = http_get(workers_[1].metrics_port, "/metrics");
  EXPECT_EQ(metric(stalled, "dcquad_worker_tasks_total{state=\"done\"}"), 0) << stalled;
  const std::string healthy = http_get(workers_[0].metrics_port, "/metrics");
  EXPECT_GE(metric(healthy, "dcquad_worker_tasks_total{state=\"done\"}"), 1) << healthy;
  // Every task ended on the healthy worker or locally, none was lost.
  const double n = metric(m, "dcquad_tasks_total{state=\"remote\"}") + metric(m, "dcquad_tasks_total{state=\"local\"}");
  EXPECT_GE(n, 2);
  EXPECT_EQ(metric(m, "dcquad_tasks_total{state=\"failed\"}"), 0);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), testing::scaled_seconds(120));
}

TEST_F(Cluster, WorkersBehindTlsAndATokenServeACoordinatorThatHasThemAndRefuseOneThatDoesNot) {
  const fs::path dir = make_temp_dir("tls");
  const std::string cmd = "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=localhost "
                          "-addext subjectAltName=DNS:localhost,IP:127.0.0.1 -keyout '" +
                          (dir / "key.pem").string() + "' -out '" + (dir / "cert.pem").string() +
                          "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "openssl failed: " << cmd;
  std::ofstream(dir / "token") << "worker-token\n";
  std::ofstream(dir / "wrong") << "not-the-token\n";
  for (int k = 0; k < 2; ++k)
    workers_[k] = spawn({"--role", "worker", "--listen", "127.0.0.1:0", "--worker-slots", "1", "--tls-cert",
                         (dir / "cert.pem").string(), "--tls-key", (dir / "key.pem").string(), "--token-file",
                         (dir / "token").string(), "--log-level", "warn"});
  const auto coordinator_with = [&](const std::string& token_file) {
    spool_ = make_temp_dir("spool");
    coordinator_ = spawn({"--role", "coordinator", "--workers", worker_list(), "--listen", "127.0.0.1:0", "--spool",
                          spool_.string(), "--max-concurrent", "1", "--threads-per-job", "1", "--worker-tls-ca",
                          (dir / "cert.pem").string(), "--worker-tls-name", "localhost", "--worker-token-file",
                          (dir / token_file).string(), "--metrics-port", "0", "--log-level", "warn"});
  };
  coordinator_with("token");
  EXPECT_TRUE(run_job() == local_reference());
  std::string m = coordinator_metrics();
  EXPECT_GE(metric(m, "dcquad_tasks_total{state=\"remote\"}"), 2) << m;
  EXPECT_EQ(metric(m, "dcquad_tasks_total{state=\"local\"}"), 0) << m;
  server::stop_server(coordinator_, SIGKILL);
  std::error_code ec;
  fs::remove_all(spool_, ec);

  coordinator_with("wrong");  // UNAUTHENTICATED on every attempt: the coordinator computes them
  EXPECT_TRUE(run_job() == local_reference());
  m = coordinator_metrics();
  EXPECT_EQ(metric(m, "dcquad_tasks_total{state=\"remote\"}"), 0) << m;
  EXPECT_GE(metric(m, "dcquad_tasks_total{state=\"local\"}"), 2) << m;
  EXPECT_GE(metric(m, "dcquad_task_attempts_total{outcome=\"other\"}"), 2) << m;
  fs::remove_all(dir, ec);
}

TEST_F(Cluster, WhenNoWorkerAnswersTheCoordinatorRunsTheTasksItself) {
  start_coordinator("127.0.0.1:1");  // nothing listens there
  const std::string bytes = run_job();
  EXPECT_TRUE(bytes == local_reference());
  const std::string m = coordinator_metrics();
  EXPECT_GE(metric(m, "dcquad_tasks_total{state=\"local\"}"), 2) << m;
  EXPECT_EQ(metric(m, "dcquad_tasks_total{state=\"remote\"}"), 0) << m;
  EXPECT_EQ(metric(m, "dcquad_workers"), 0);
}

}  // namespace
}  // namespace dcquad
