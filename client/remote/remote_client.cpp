#include "client/remote/remote_client.h"

#include <algorithm>
#include <cctype>
#include <cstring>

#include <condition_variable>
#include <mutex>

#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>
#include <openssl/evp.h>

#include "client/remote/previous_run_wire.h"
#include "proto/dcquad/v1/remesh.grpc.pb.h"

namespace dcquad::remote {
namespace {

std::string status_code_name(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK: return "OK";
    case grpc::StatusCode::CANCELLED: return "CANCELLED";
    case grpc::StatusCode::UNKNOWN: return "UNKNOWN";
    case grpc::StatusCode::INVALID_ARGUMENT: return "INVALID_ARGUMENT";
    case grpc::StatusCode::DEADLINE_EXCEEDED: return "DEADLINE_EXCEEDED";
    case grpc::StatusCode::NOT_FOUND: return "NOT_FOUND";
    case grpc::StatusCode::ALREADY_EXISTS: return "ALREADY_EXISTS";
    case grpc::StatusCode::PERMISSION_DENIED: return "PERMISSION_DENIED";
    case grpc::StatusCode::UNAUTHENTICATED: return "UNAUTHENTICATED";
    case grpc::StatusCode::RESOURCE_EXHAUSTED: return "RESOURCE_EXHAUSTED";
    case grpc::StatusCode::FAILED_PRECONDITION: return "FAILED_PRECONDITION";
    case grpc::StatusCode::ABORTED: return "ABORTED";
    case grpc::StatusCode::OUT_OF_RANGE: return "OUT_OF_RANGE";
    case grpc::StatusCode::UNIMPLEMENTED: return "UNIMPLEMENTED";
    case grpc::StatusCode::INTERNAL: return "INTERNAL";
    case grpc::StatusCode::UNAVAILABLE: return "UNAVAILABLE";
    case grpc::StatusCode::DATA_LOSS: return "DATA_LOSS";
    default: return "UNKNOWN";
  }
}

void check(const grpc::Status& status) {
  if (!status.ok())
    throw RemoteError(static_cast<int>(status.error_code()), status_code_name(status.error_code()),
                      status.error_message());
}

v1::MeshFormat wire_format(MeshFormat f) {
  switch (f) {
    case MeshFormat::kObj: return v1::MESH_FORMAT_OBJ;
    case MeshFormat::kOff: return v1::MESH_FORMAT_OFF;
    case MeshFormat::kPly: return v1::MESH_FORMAT_PLY;
    case MeshFormat::kStl: return v1::MESH_FORMAT_STL;
    case MeshFormat::kMsh: return v1::MESH_FORMAT_MSH;
  }
  return v1::MESH_FORMAT_UNSPECIFIED;
}

MeshFormat core_format(v1::MeshFormat f) {
  switch (f) {
    case v1::MESH_FORMAT_OFF: return MeshFormat::kOff;
    case v1::MESH_FORMAT_PLY: return MeshFormat::kPly;
    case v1::MESH_FORMAT_MSH: return MeshFormat::kMsh;
    default: return MeshFormat::kObj;
  }
}

std::string stage_name(v1::Stage s) {
  std::string n = v1::Stage_Name(s);
  if (n.rfind("STAGE_", 0) == 0) n = n.substr(6);
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return n;
}

bool terminal(v1::Stage s) { return s == v1::STAGE_DONE || s == v1::STAGE_FAILED || s == v1::STAGE_CANCELLED; }

std::string sha256(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr);
  return std::string(reinterpret_cast<const char*>(md), len);
}

}  // namespace

std::string packed_payload(const IndexedMesh& mesh) {
  std::string out;
  out.resize(24 * mesh.num_vertices() + 4 * mesh.face_vertices.size());
  char* p = out.data();
  for (const Vec3& v : mesh.points) {
    const double xyz[3] = {v.x(), v.y(), v.z()};
    std::memcpy(p, xyz, 24);
    p += 24;
  }
  if (!mesh.face_vertices.empty()) std::memcpy(p, mesh.face_vertices.data(), 4 * mesh.face_vertices.size());
  return out;
}

struct RemoteClient::Impl {
  ConnectOptions options;
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<v1::Remesher::Stub> stub;

  void prepare(grpc::ClientContext& context) const {
    if (options.token) context.AddMetadata("authorization", "Bearer " + *options.token);
    if (options.deadline) context.set_deadline(std::chrono::system_clock::now() + *options.deadline);
  }
};

RemoteClient::RemoteClient(const ConnectOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(64 << 20);  // the report JSON of a huge job may exceed 4 MiB
  args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, 30000);
  args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 10000);
  std::shared_ptr<grpc::ChannelCredentials> credentials;
  if (options.tls_ca_pem) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = *options.tls_ca_pem;
    if (options.tls_cert_pem) ssl.pem_cert_chain = *options.tls_cert_pem;
    if (options.tls_key_pem) ssl.pem_private_key = *options.tls_key_pem;
    credentials = grpc::SslCredentials(ssl);
    if (options.tls_target_name) args.SetSslTargetNameOverride(*options.tls_target_name);
  } else {
    credentials = grpc::InsecureChannelCredentials();
  }
  impl_->channel = grpc::CreateCustomChannel(options.address, credentials, args);
  impl_->stub = v1::Remesher::NewStub(impl_->channel);
}

RemoteClient::~RemoteClient() = default;

std::string RemoteClient::submit(const JobRequest& request) {
  grpc::ClientContext context;
  impl_->prepare(context);
  v1::JobId id;
  auto writer = impl_->stub->Submit(&context, &id);
  v1::UploadRequest message;
  v1::JobSpec* spec = message.mutable_spec();
  v1::MeshHeader* header = spec->mutable_mesh();
  header->set_format(request.format ? wire_format(*request.format) : v1::MESH_FORMAT_PACKED);
  if (!request.format) {
    header->set_vertex_count(request.vertex_count);
    header->set_face_count(request.face_count);
    header->set_face_degree(request.face_degree);
  }
  header->set_byte_size(request.payload.size());
  header->set_sha256(sha256(request.payload));
  v1::RemeshOptions* o = spec->mutable_options();
  const RemeshOptions& ro = request.options;
  if (ro.target_quads) o->set_target_quads(*ro.target_quads);
  if (ro.threads) o->set_threads(*ro.threads);
  o->set_seed(ro.seed);
  o->set_feature_angle_deg(ro.feature_angle_deg);
  o->set_smooth_iterations(static_cast<std::uint32_t>(std::max(0, ro.smooth.iterations)));
  o->set_output_format(wire_format(request.output_format));
  o->set_placement(ro.quad.placement == Placement::kLinfFrontal ? v1::PLACEMENT_LINF : v1::PLACEMENT_ISOTROPIC);
  o->set_linf_k(ro.quad.linf_k);
  o->set_templates(ro.templates == TemplateMode::kOn ? v1::TEMPLATE_MODE_ON : v1::TEMPLATE_MODE_OFF);
  o->set_unmatched(ro.quad.unmatched == UnmatchedMethod::kWave ? v1::UNMATCHED_METHOD_WAVE : v1::UNMATCHED_METHOD_BLOSSOM);
  switch (ro.size.mode) {
    case SizeFieldMode::kUniform: o->set_size_field(v1::SIZE_FIELD_MODE_UNIFORM); break;
    case SizeFieldMode::kCurvature: o->set_size_field(v1::SIZE_FIELD_MODE_CURVATURE); break;
    case SizeFieldMode::kDensity: o->set_size_field(v1::SIZE_FIELD_MODE_DENSITY); break;  // the server refuses it
  }
  o->set_points_per_circle(ro.size.points_per_circle);
  o->set_size_ratio(ro.size.max_ratio);
  o->set_anisotropic(ro.anisotropic);
  o->set_quad_dominant(ro.quad.quad_dominant);
  if (ro.symmetry.mode != SymmetryMode::kNone) {
    v1::Symmetry* sym = o->mutable_symmetry();
    sym->set_mode(ro.symmetry.mode == SymmetryMode::kAuto ? v1::SYMMETRY_MODE_AUTO : v1::SYMMETRY_MODE_PLANE);
    sym->set_a(ro.symmetry.plane.normal.x());
    sym->set_b(ro.symmetry.plane.normal.y());
    sym->set_c(ro.symmetry.plane.normal.z());
    sym->set_d(ro.symmetry.plane.offset);
  }
  if (request.timeout_seconds) spec->set_timeout_seconds(*request.timeout_seconds);
  spec->set_name(request.name);
  spec->set_reuse_job_id(request.reuse_job_id);
  if (request.reuse) *spec->mutable_reuse_run() = previous_run_to_wire(*request.reuse);
  bool ok = writer->Write(message);
  const std::size_t chunk = std::max<std::size_t>(1, impl_->options.chunk_bytes);
  for (std::size_t off = 0; ok && off < request.payload.size(); off += chunk) {
    message.Clear();
    message.mutable_chunk()->set_offset(off);
    message.mutable_chunk()->set_data(request.payload.data() + off, std::min(chunk, request.payload.size() - off));
    ok = writer->Write(message);
  }
  if (ok) {
    message.Clear();
    message.mutable_end();
    writer->Write(message);
  }
  writer->WritesDone();
  check(writer->Finish());  // a refusal mid-upload ends the writes early; Finish has the reason
  return id.id();
}

JobEvent RemoteClient::watch(const std::string& id, const std::function<void(const JobEvent&)>& on_event) {
  grpc::ClientContext context;
  impl_->prepare(context);
  v1::JobId request;
  request.set_id(id);
  auto reader = impl_->stub->Watch(&context, request);
  v1::JobEvent e;
  JobEvent last;
  while (reader->Read(&e)) {
    JobEvent out;
    out.stage = stage_name(e.stage());
    out.fraction = e.fraction();
    out.submeshes_done = e.submeshes_done();
    out.submeshes_total = e.submeshes_total();
    if (e.has_fallback()) {
      out.fallback_submesh = e.fallback().submesh_id();
      out.fallback_reason = e.fallback().reason();
    }
    if (e.has_error()) {
      out.error_kind = e.error().kind();
      out.error_message = e.error().message();
    }
    out.terminal = terminal(e.stage());
    if (on_event) on_event(out);
    last = out;
  }
  check(reader->Finish());
  return last;
}

JobResult RemoteClient::fetch(const std::string& id) {
  grpc::ClientContext context;
  impl_->prepare(context);
  v1::JobId request;
  request.set_id(id);
  auto reader = impl_->stub->Fetch(&context, request);
  v1::DownloadResponse m;
  JobResult result;
  v1::MeshHeader header;
  bool ended = false;
  while (reader->Read(&m)) {
    if (m.has_header()) {
      header = m.header();
      result.format = core_format(header.format());
      result.mesh.reserve(header.byte_size());
    } else if (m.has_chunk()) {
      result.mesh += m.chunk().data();
    } else if (m.has_end()) {
      ended = true;
    } else if (m.part_case() == v1::DownloadResponse::kReportJson) {
      result.report_json = m.report_json();
    }
  }
  check(reader->Finish());
  if (!ended || result.mesh.size() != header.byte_size())
    throw RemoteError(static_cast<int>(grpc::StatusCode::DATA_LOSS), "DATA_LOSS", "result download truncated");
  if (sha256(result.mesh) != header.sha256())
    throw RemoteError(static_cast<int>(grpc::StatusCode::DATA_LOSS), "DATA_LOSS", "result checksum mismatch");
  return result;
}

std::string RemoteClient::cancel(const std::string& id) {
  grpc::ClientContext context;
  impl_->prepare(context);
  v1::JobId request;
  request.set_id(id);
  v1::CancelResponse response;
  check(impl_->stub->Cancel(&context, request, &response));
  return stage_name(response.stage());
}

std::vector<JobSummary> RemoteClient::list() {
  grpc::ClientContext context;
  impl_->prepare(context);
  v1::ListResponse response;
  check(impl_->stub->List(&context, v1::ListRequest{}, &response));
  std::vector<JobSummary> out;
  for (const v1::JobInfo& j : response.jobs()) {
    JobSummary s;
    s.id = j.id();
    s.name = j.name();
    s.stage = stage_name(j.stage());
    s.fraction = j.fraction();
    s.error_kind = j.error().kind();
    s.error_message = j.error().message();
    s.input_bytes = j.input_bytes();
    s.submitted_unix_ms = j.submitted_unix_ms();
    s.finished_unix_ms = j.finished_unix_ms();
    out.push_back(std::move(s));
  }
  return out;
}

bool RemoteClient::healthy() {
  // grpc.health.v1.HealthCheckRequest{service: ""} is empty on the wire; the response's field 1
  // is the status enum (1 = SERVING): bytes 08 01.
  grpc::GenericStub generic(impl_->channel);
  grpc::ClientContext context;
  if (impl_->options.deadline) context.set_deadline(std::chrono::system_clock::now() + *impl_->options.deadline);
  grpc::ByteBuffer request_buffer, response_buffer;
  grpc::Slice empty;
  request_buffer = grpc::ByteBuffer(&empty, 1);
  grpc::Status status;
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  generic.UnaryCall(&context, "/grpc.health.v1.Health/Check", grpc::StubOptions(), &request_buffer, &response_buffer,
                    [&](grpc::Status s) {
                      std::lock_guard<std::mutex> lock(m);
                      status = std::move(s);
                      done = true;
                      cv.notify_all();
                    });
  std::unique_lock<std::mutex> lock(m);
  cv.wait(lock, [&] { return done; });
  if (!status.ok()) return false;
  std::vector<grpc::Slice> slices;
  response_buffer.Dump(&slices);
  std::string bytes;
  for (const auto& s : slices) bytes.append(reinterpret_cast<const char*>(s.begin()), s.size());
  return bytes.size() >= 2 && bytes[0] == 0x08 && bytes[1] == 0x01;
}

}  // namespace dcquad::remote
