#include "server/convert.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/error.h"

namespace dcquad::server {
namespace {

Error invalid(const std::string& message) { return Error(ErrorKind::kInvalidInput, message); }

bool host_is_little_endian() {
  const std::uint32_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

}  // namespace

RemeshOptions to_core_options(const v1::RemeshOptions& in, unsigned max_threads) {
  RemeshOptions out;
  if (in.has_target_quads()) {
    if (in.target_quads() == 0) throw invalid("options.target_quads must be > 0");
    out.target_quads = static_cast<std::size_t>(in.target_quads());
  }
  unsigned threads = max_threads;
  if (in.has_threads()) {
    if (in.threads() == 0) throw invalid("options.threads must be > 0");
    threads = std::min(in.threads(), max_threads);
  }
  out.threads = std::max(1u, threads);
  if (in.has_seed()) out.seed = in.seed();
  if (in.has_feature_angle_deg()) {
    const double a = in.feature_angle_deg();
    if (!(a >= 0 && a <= 180)) throw invalid("options.feature_angle_deg must be in [0, 180]");
    out.feature_angle_deg = a;
  }
  if (in.has_smooth_iterations()) {
    if (in.smooth_iterations() > 10000) throw invalid("options.smooth_iterations must be <= 10000");
    out.smooth.iterations = static_cast<int>(in.smooth_iterations());
  }
  (void)output_format(in.output_format());  // validates
  switch (in.placement()) {
    case v1::PLACEMENT_UNSPECIFIED: break;
    case v1::PLACEMENT_ISOTROPIC: out.quad.placement = Placement::kIsotropic; break;
    case v1::PLACEMENT_LINF: out.quad.placement = Placement::kLinfFrontal; break;
    default: throw invalid("options.placement is unknown (" + std::to_string(static_cast<int>(in.placement())) + ")");
  }
  if (in.has_linf_k()) {
    if (!(in.linf_k() >= 0.3 && in.linf_k() <= 1.0)) throw invalid("options.linf_k must be in [0.3, 1]");
    out.quad.linf_k = in.linf_k();
  }
  switch (in.templates()) {
    case v1::TEMPLATE_MODE_UNSPECIFIED: break;
    case v1::TEMPLATE_MODE_ON: out.templates = TemplateMode::kOn; break;
    case v1::TEMPLATE_MODE_OFF: out.templates = TemplateMode::kOff; break;
    default: throw invalid("options.templates is unknown (" + std::to_string(static_cast<int>(in.templates())) + ")");
  }
  switch (in.unmatched()) {
    case v1::UNMATCHED_METHOD_UNSPECIFIED: break;
    case v1::UNMATCHED_METHOD_BLOSSOM: out.quad.unmatched = UnmatchedMethod::kBlossom; break;
    case v1::UNMATCHED_METHOD_WAVE: out.quad.unmatched = UnmatchedMethod::kWave; break;
    default: throw invalid("options.unmatched is unknown (" + std::to_string(static_cast<int>(in.unmatched())) + ")");
  }
  switch (in.size_field()) {
    case v1::SIZE_FIELD_MODE_UNSPECIFIED: break;
    case v1::SIZE_FIELD_MODE_UNIFORM: out.size.mode = SizeFieldMode::kUniform; break;
    case v1::SIZE_FIELD_MODE_CURVATURE: out.size.mode = SizeFieldMode::kCurvature; break;
    case v1::SIZE_FIELD_MODE_DENSITY:
      throw invalid("options.size_field DENSITY needs a per-vertex density, which a job spec does not carry; "
                    "run it locally (dcquad remesh --size-field density --density FILE)");
    default: throw invalid("options.size_field is unknown (" + std::to_string(static_cast<int>(in.size_field())) + ")");
  }
  if (in.has_points_per_circle()) {
    if (!(in.points_per_circle() > 0 && std::isfinite(in.points_per_circle())))
      throw invalid("options.points_per_circle must be a finite number > 0");
    out.size.points_per_circle = in.points_per_circle();
  }
  if (in.has_size_ratio()) {
    if (!(in.size_ratio() >= 1 && in.size_ratio() <= 100)) throw invalid("options.size_ratio must be in [1, 100]");
    out.size.max_ratio = in.size_ratio();
  }
  out.anisotropic = in.anisotropic();
  out.quad.quad_dominant = in.quad_dominant();
  if (in.has_symmetry()) {
    const v1::Symmetry& sym = in.symmetry();
    switch (sym.mode()) {
      case v1::SYMMETRY_MODE_UNSPECIFIED:
      case v1::SYMMETRY_MODE_NONE: break;
      case v1::SYMMETRY_MODE_AUTO: out.symmetry.mode = SymmetryMode::kAuto; break;
      case v1::SYMMETRY_MODE_PLANE:
        out.symmetry.mode = SymmetryMode::kPlane;
        try {
          out.symmetry.plane = mirror_plane_from_coefficients(sym.a(), sym.b(), sym.c(), sym.d());
        } catch (const Error& e) {
          throw invalid(std::string("options.symmetry: ") + e.what());
        }
        break;
      default:
        throw invalid("options.symmetry.mode is unknown (" + std::to_string(static_cast<int>(sym.mode())) + ")");
    }
  }
  return out;
}

std::optional<MeshFormat> to_core_format(v1::MeshFormat format) {
  switch (format) {
    case v1::MESH_FORMAT_PACKED: return std::nullopt;
    case v1::MESH_FORMAT_OBJ: return MeshFormat::kObj;
    case v1::MESH_FORMAT_OFF: return MeshFormat::kOff;
    case v1::MESH_FORMAT_PLY: return MeshFormat::kPly;
    case v1::MESH_FORMAT_STL: return MeshFormat::kStl;
    case v1::MESH_FORMAT_MSH: return MeshFormat::kMsh;
    default: throw invalid("mesh.format is unspecified or unknown (" + std::to_string(static_cast<int>(format)) + ")");
  }
}

MeshFormat output_format(v1::MeshFormat format) {
  if (format == v1::MESH_FORMAT_UNSPECIFIED) return MeshFormat::kObj;
  if (format == v1::MESH_FORMAT_PACKED || format == v1::MESH_FORMAT_STL)
    throw invalid("options.output_format must be OBJ, OFF, PLY or MSH");
  return *to_core_format(format);
}

v1::MeshFormat to_wire_format(MeshFormat format) {
  switch (format) {
    case MeshFormat::kObj: return v1::MESH_FORMAT_OBJ;
    case MeshFormat::kOff: return v1::MESH_FORMAT_OFF;
    case MeshFormat::kPly: return v1::MESH_FORMAT_PLY;
    case MeshFormat::kStl: return v1::MESH_FORMAT_STL;
    case MeshFormat::kMsh: return v1::MESH_FORMAT_MSH;
  }
  return v1::MESH_FORMAT_UNSPECIFIED;
}

std::string file_extension(v1::MeshFormat format) {
  switch (format) {
    case v1::MESH_FORMAT_OBJ: return "obj";
    case v1::MESH_FORMAT_OFF: return "off";
    case v1::MESH_FORMAT_PLY: return "ply";
    case v1::MESH_FORMAT_STL: return "stl";
    case v1::MESH_FORMAT_MSH: return "msh";
    default: return "bin";
  }
}

IndexedMesh decode_mesh(const v1::MeshHeader& header, const std::string& payload, const std::string& name) {
  const std::optional<MeshFormat> format = to_core_format(header.format());
  if (format) {
    std::istringstream in(payload, std::ios::binary);
    return read_mesh(in, *format, name);
  }
  if (!host_is_little_endian()) throw Error(ErrorKind::kInternal, "PACKED decoding needs a little-endian host");
  const std::uint64_t nv = header.vertex_count(), nf = header.face_count(), deg = header.face_degree();
  if (deg < 3 || deg > 64) throw invalid(name + ": mesh.face_degree must be in [3, 64], got " + std::to_string(deg));
  if (nv > (std::uint64_t{1} << 32) - 2 || nf > (std::uint64_t{1} << 32) / deg)
    throw Error(ErrorKind::kResourceExhausted, name + ": too many vertices or faces for 32-bit indices");
  const std::uint64_t expected = 24 * nv + 4 * deg * nf;
  if (payload.size() != expected)
    throw invalid(name + ": PACKED payload is " + std::to_string(payload.size()) + " bytes, but " +
                  std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces of degree " +
                  std::to_string(deg) + " need " + std::to_string(expected));
  IndexedMesh mesh;
  mesh.points.resize(nv);
  const char* p = payload.data();
  for (std::uint64_t v = 0; v < nv; ++v) {
    double xyz[3];
    std::memcpy(xyz, p + 24 * v, 24);
    mesh.points[v] = Vec3(xyz[0], xyz[1], xyz[2]);
  }
  mesh.face_vertices.resize(deg * nf);
  if (nf > 0) std::memcpy(mesh.face_vertices.data(), p + 24 * nv, 4 * deg * nf);
  mesh.face_offsets.resize(nf + 1);
  for (std::uint64_t f = 0; f <= nf; ++f) mesh.face_offsets[f] = static_cast<std::uint32_t>(f * deg);
  return mesh;
}

namespace {

// A 128-bit identity or digest as the core writes it: 32 lower-case hex digits.
bool is_identity(const std::string& s) {
  return s.size() == 32 &&
         std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

std::string checked_identity(const std::string& s, const std::string& field) {
  if (!is_identity(s))
    throw invalid(field + " must be 32 lower-case hex digits, got " + std::to_string(s.size()) + " characters");
  return s;
}

}  // namespace

PreviousRun to_core_previous_run(const v1::PreviousRun& in) {
  PreviousRun out;
  if (!(in.edge_length() > 0) || !std::isfinite(in.edge_length()))
    throw invalid("reuse_run.edge_length must be positive and finite");
  if (!(in.diagonal() >= 0) || !std::isfinite(in.diagonal())) throw invalid("reuse_run.diagonal must be >= 0 and finite");
  out.edge_length = in.edge_length();
  out.target_quads = static_cast<std::size_t>(in.target_quads());
  out.diagonal = in.diagonal();
  out.submeshes.reserve(static_cast<std::size_t>(in.submeshes_size()));
  for (int i = 0; i < in.submeshes_size(); ++i) {
    const v1::PreviousRun::Submesh& s = in.submeshes(i);
    const std::string field = "reuse_run.submeshes[" + std::to_string(i) + "]";
    PreviousSubmesh p;
    p.hash = checked_identity(s.hash(), field + ".hash");
    p.geometry_hash = checked_identity(s.geometry_hash(), field + ".geometry_hash");
    if (s.has_result()) p.result = checked_identity(s.result(), field + ".result");
    out.submeshes.push_back(std::move(p));
  }
  out.curves.reserve(static_cast<std::size_t>(in.curves_size()));
  for (int i = 0; i < in.curves_size(); ++i) {
    const v1::PreviousRun::Curve& c = in.curves(i);
    const std::string field = "reuse_run.curves[" + std::to_string(i) + "]";
    if (c.kappa() < 0 || c.kappa() > (1 << 24)) throw invalid(field + ".kappa must be in [0, 2^24]");
    out.curves.push_back({checked_identity(c.identity(), field + ".identity"), c.kappa()});
  }
  auto distance = [](bool has, double value, const char* field) -> std::optional<double> {
    if (!has) return std::nullopt;
    if (!(value >= 0) || !std::isfinite(value)) throw invalid(std::string(field) + " must be >= 0 and finite");
    return value;
  };
  out.hausdorff = distance(in.has_hausdorff(), in.hausdorff(), "reuse_run.hausdorff");
  out.mean_distance = distance(in.has_mean_distance(), in.mean_distance(), "reuse_run.mean_distance");
  if (in.has_partition()) out.partition = checked_identity(in.partition(), "reuse_run.partition");
  return out;
}

v1::Stage stage_from_label(const std::string& label) {
  if (label == "load") return v1::STAGE_LOAD;
  if (label == "segment" || label == "fields") return v1::STAGE_SEGMENT;
  if (label == "stitch") return v1::STAGE_STITCH;
  if (label == "quadrangulate") return v1::STAGE_QUADRANGULATE;
  if (label == "merge") return v1::STAGE_MERGE;
  if (label == "smooth") return v1::STAGE_SMOOTH;
  if (label == "quality") return v1::STAGE_QUALITY;
  if (label == "write" || label == "done") return v1::STAGE_WRITE;
  return v1::STAGE_UNSPECIFIED;
}

}  // namespace dcquad::server
