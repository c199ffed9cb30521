#include "server/task_convert.h"

#include <array>
#include <cmath>

namespace dcquad::server {
namespace {

Error invalid(const std::string& message) { return Error(ErrorKind::kInvalidInput, "task: " + message); }

void put(v1::TaskSharedPoint* out, const SharedPoint& p) {
  out->set_x(p.position.x());
  out->set_y(p.position.y());
  out->set_z(p.position.z());
  out->set_global_id(p.global_id);
}

SharedPoint get(const v1::TaskSharedPoint& p) { return {Vec3(p.x(), p.y(), p.z()), p.global_id()}; }

template <class Repeated>
std::vector<Vec3> get_points(const Repeated& xyz, const char* field) {
  if (xyz.size() % 3 != 0) throw invalid(std::string(field) + " is not a multiple of 3 long");
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(xyz.size() / 3));
  for (int i = 0; i < xyz.size(); i += 3) points.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
  return points;
}

}  // namespace

ErrorKind error_kind_from_name(const std::string& name) {
  for (ErrorKind kind : {ErrorKind::kInvalidInput, ErrorKind::kTopology, ErrorKind::kResourceExhausted,
                         ErrorKind::kSolver, ErrorKind::kCancelled, ErrorKind::kIo, ErrorKind::kInternal})
    if (name == error_kind_name(kind)) return kind;
  return ErrorKind::kInternal;
}

v1::SubmeshTaskRequest to_wire(const SubmeshTask& task, const SubmeshQuadOptions& options, std::uint64_t seed,
                               const std::string& job_id) {
  v1::SubmeshTaskRequest out;
  out.set_format(v1::TASK_FORMAT_V1);
  out.set_job_id(job_id);
  out.set_submesh_id(task.id);
  out.mutable_points()->Reserve(static_cast<int>(3 * task.surface.points.size()));
  for (const Vec3& p : task.surface.points) {
    out.add_points(p.x());
    out.add_points(p.y());
    out.add_points(p.z());
  }
  for (std::size_t f = 0; f < task.surface.num_faces(); ++f) {
    if (task.surface.face_degree(f) != 3) throw Error(ErrorKind::kInternal, "task: submesh face is not a triangle");
    const std::uint32_t* v = task.surface.face_begin(f);
    for (int k = 0; k < 3; ++k) out.add_triangles(v[k]);
  }
  for (std::size_t l = 0; l < task.loops.size(); ++l) {
    v1::TaskLoop* loop = out.add_loops();
    for (const BoundarySample& s : task.loops[l]) {
      v1::TaskBoundarySample* w = loop->add_samples();
      put(w->mutable_point(), s.point);
      w->set_from(s.from);
      w->set_to(s.to);
      w->set_t(s.t);
    }
    if (l < task.midpoints.size())
      for (const SharedPoint& m : task.midpoints[l]) put(loop->add_midpoints(), m);
  }
  out.set_edge_length(task.edge_length);
  out.set_max_deviation(task.max_deviation);
  for (double v : task.vertex_size) out.add_vertex_size(v);
  for (const auto& s : task.face_size) {
    out.add_face_size(s[0]);
    out.add_face_size(s[1]);
  }
  for (const Vec3& d : task.face_direction) {
    out.add_face_direction(d.x());
    out.add_face_direction(d.y());
    out.add_face_direction(d.z());
  }
  v1::TaskQuadOptions* o = out.mutable_options();
  o->set_remesh_iterations(options.remesh_iterations);
  o->set_pair_weight(options.blossom.pair_weight);
  o->set_quality_weight(options.blossom.quality_weight);
  o->set_min_quality(options.blossom.min_quality);
  o->set_min_corner_split_deg(options.blossom.min_corner_split_deg);
  o->set_placement(options.placement == Placement::kLinfFrontal ? v1::TASK_PLACEMENT_LINF_FRONTAL
                                                                : v1::TASK_PLACEMENT_ISOTROPIC);
  o->set_linf_k(options.linf_k);
  o->set_quad_dominant(options.quad_dominant);
  o->set_unmatched(options.unmatched == UnmatchedMethod::kWave ? v1::TASK_UNMATCHED_WAVE : v1::TASK_UNMATCHED_BLOSSOM);
  v1::TaskWaveOptions* wave = o->mutable_wave();
  wave->set_max_input_edge(options.wave.max_input_edge);
  wave->set_max_faces(options.wave.max_faces);
  wave->set_clean_residual(options.wave.clean_residual);
  wave->set_min_scaled_jacobian(options.wave.min_scaled_jacobian);
  wave->set_singular(options.wave.singular == WaveSingular::kRefuse ? v1::TASK_WAVE_SINGULAR_REFUSE
                                                                     : v1::TASK_WAVE_SINGULAR_PATTERN);
  v1::TaskWavePatternOptions* pattern = wave->mutable_pattern();
  pattern->set_corner_angle_deg(options.wave.pattern.corner_angle_deg);
  pattern->set_max_star_corners(options.wave.pattern.max_star_corners);
  pattern->set_ring_inner_fraction(options.wave.pattern.ring_inner_fraction);
  pattern->set_smoothing_iterations(options.wave.pattern.smoothing_iterations);
  pattern->set_repair_rounds(options.wave.pattern.repair_rounds);
  pattern->set_min_scaled_jacobian(options.wave.pattern.min_scaled_jacobian);
  pattern->set_corner_window(options.wave.pattern.corner_window);
  pattern->set_padding(options.wave.pattern.padding == PatternPadding::kTry ? v1::TASK_PATTERN_PADDING_TRY
                                                                             : v1::TASK_PATTERN_PADDING_OFF);
  pattern->set_retry_smoothing(options.wave.pattern.retry_smoothing);
  pattern->set_untangle_sweeps(options.wave.pattern.untangle_sweeps);
  pattern->set_spike_angle_deg(options.wave.pattern.spike_angle_deg);
  pattern->set_reflex_angle_deg(options.wave.pattern.reflex_angle_deg);
  pattern->set_only(options.wave.pattern.only);
  o->set_max_region_quads(options.blossom.max_region_quads);
  o->set_region_min_quality(options.blossom.region_min_quality);
  o->set_retry_coarse_sizes(options.retry_coarse_sizes);
  o->set_priority(options.blossom.priority == PairingPriority::kWeighted ? v1::TASK_PAIRING_WEIGHTED
                                                                         : v1::TASK_PAIRING_PAIRS_FIRST);
  out.set_seed(seed);
  return out;
}

WireTask from_wire(const v1::SubmeshTaskRequest& in) {
  if (in.format() != v1::TASK_FORMAT_V1)
    throw invalid("format " + std::to_string(static_cast<int>(in.format())) + " is not TASK_FORMAT_V1");
  WireTask out;
  out.job_id = in.job_id();
  out.seed = in.seed();
  SubmeshTask& task = out.task;
  task.id = in.submesh_id();
  task.surface.points = get_points(in.points(), "points");
  const auto n = static_cast<std::uint32_t>(task.surface.points.size());
  if (in.triangles_size() % 3 != 0) throw invalid("triangles is not a multiple of 3 long");
  for (int i = 0; i < in.triangles_size(); i += 3) {
    for (int k = 0; k < 3; ++k)
      if (in.triangles(i + k) >= n) throw invalid("triangles[" + std::to_string(i + k) + "] is out of range");
    task.surface.add_face({in.triangles(i), in.triangles(i + 1), in.triangles(i + 2)});
  }
  for (const v1::TaskLoop& loop : in.loops()) {
    if (loop.midpoints_size() != loop.samples_size()) throw invalid("a loop has not one midpoint per sample");
    std::vector<BoundarySample> samples;
    std::vector<SharedPoint> mids;
    for (const v1::TaskBoundarySample& s : loop.samples()) {
      if (s.from() >= n || s.to() >= n) throw invalid("a boundary sample's edge is out of range");
      samples.push_back({get(s.point()), s.from(), s.to(), s.t()});
    }
    for (const v1::TaskSharedPoint& m : loop.midpoints()) mids.push_back(get(m));
    task.loops.push_back(std::move(samples));
    task.midpoints.push_back(std::move(mids));
  }
  task.edge_length = in.edge_length();
  task.max_deviation = in.max_deviation();
  const std::size_t nv = task.surface.points.size(), nf = task.surface.num_faces();
  if (in.vertex_size_size() != 0 && static_cast<std::size_t>(in.vertex_size_size()) != nv)
    throw invalid("vertex_size has not one value per vertex");
  if (in.face_size_size() != 0 && static_cast<std::size_t>(in.face_size_size()) != 2 * nf)
    throw invalid("face_size has not two values per face");
  if (in.face_direction_size() != 0 && static_cast<std::size_t>(in.face_direction_size()) != 3 * nf)
    throw invalid("face_direction has not three values per face");
  auto positive = [](double x) { return std::isfinite(x) && x > 0; };
  for (double v : in.vertex_size()) {
    if (!positive(v)) throw invalid("a vertex_size is not positive and finite");
    task.vertex_size.push_back(v);
  }
  for (int i = 0; i < in.face_size_size(); i += 2) {
    if (!positive(in.face_size(i)) || !positive(in.face_size(i + 1))) throw invalid("a face_size is not positive and finite");
    task.face_size.push_back({in.face_size(i), in.face_size(i + 1)});
  }
  for (int i = 0; i < in.face_direction_size(); i += 3) {
    const Vec3 d(in.face_direction(i), in.face_direction(i + 1), in.face_direction(i + 2));
    if (!d.allFinite() || std::abs(d.norm() - 1) > 1e-6) throw invalid("a face_direction is not a unit vector");
    task.face_direction.push_back(d);
  }
  const v1::TaskQuadOptions& o = in.options();
  out.options.remesh_iterations = o.remesh_iterations();
  out.options.blossom.pair_weight = o.pair_weight();
  out.options.blossom.quality_weight = o.quality_weight();
  out.options.blossom.min_quality = o.min_quality();
  out.options.blossom.min_corner_split_deg = o.min_corner_split_deg();
  switch (o.placement()) {
    case v1::TASK_PLACEMENT_LINF_FRONTAL: out.options.placement = Placement::kLinfFrontal; break;
    case v1::TASK_PLACEMENT_ISOTROPIC: out.options.placement = Placement::kIsotropic; break;
    default: throw invalid("options.placement is unspecified or unknown");
  }
  out.options.linf_k = o.linf_k();
  out.options.quad_dominant = o.quad_dominant();
  switch (o.unmatched()) {
    case v1::TASK_UNMATCHED_UNSPECIFIED:
    case v1::TASK_UNMATCHED_BLOSSOM: out.options.unmatched = UnmatchedMethod::kBlossom; break;
    case v1::TASK_UNMATCHED_WAVE: out.options.unmatched = UnmatchedMethod::kWave; break;
    default: throw invalid("options.unmatched is unknown");
  }
  if (o.has_wave()) {
    out.options.wave.max_input_edge = o.wave().max_input_edge();
    out.options.wave.max_faces = static_cast<std::size_t>(o.wave().max_faces());
    out.options.wave.clean_residual = o.wave().clean_residual();
    out.options.wave.min_scaled_jacobian = o.wave().min_scaled_jacobian();
    switch (o.wave().singular()) {
      case v1::TASK_WAVE_SINGULAR_UNSPECIFIED:
      case v1::TASK_WAVE_SINGULAR_PATTERN: out.options.wave.singular = WaveSingular::kPattern; break;
      case v1::TASK_WAVE_SINGULAR_REFUSE: out.options.wave.singular = WaveSingular::kRefuse; break;
      default: throw invalid("options.wave.singular is unknown");
    }
    if (o.wave().has_pattern()) {
      const v1::TaskWavePatternOptions& p = o.wave().pattern();
      out.options.wave.pattern.corner_angle_deg = p.corner_angle_deg();
      out.options.wave.pattern.max_star_corners = p.max_star_corners();
      out.options.wave.pattern.ring_inner_fraction = p.ring_inner_fraction();
      out.options.wave.pattern.smoothing_iterations = p.smoothing_iterations();
      out.options.wave.pattern.repair_rounds = p.repair_rounds();
      out.options.wave.pattern.min_scaled_jacobian = p.min_scaled_jacobian();
      out.options.wave.pattern.corner_window = p.corner_window() == 0 ? 1 : p.corner_window();
      switch (p.padding()) {
        case v1::TASK_PATTERN_PADDING_UNSPECIFIED:
        case v1::TASK_PATTERN_PADDING_OFF: out.options.wave.pattern.padding = PatternPadding::kOff; break;
        case v1::TASK_PATTERN_PADDING_TRY: out.options.wave.pattern.padding = PatternPadding::kTry; break;
        default: throw invalid("options.wave.pattern.padding is unknown");
      }
      if (p.has_retry_smoothing()) out.options.wave.pattern.retry_smoothing = p.retry_smoothing();
      if (p.has_untangle_sweeps()) out.options.wave.pattern.untangle_sweeps = p.untangle_sweeps();
      if (p.has_spike_angle_deg()) out.options.wave.pattern.spike_angle_deg = p.spike_angle_deg();
      if (p.has_reflex_angle_deg()) out.options.wave.pattern.reflex_angle_deg = p.reflex_angle_deg();
      out.options.wave.pattern.only = p.only();
    }
  }
  switch (o.priority()) {
    case v1::TASK_PAIRING_UNSPECIFIED:
    case v1::TASK_PAIRING_PAIRS_FIRST: out.options.blossom.priority = PairingPriority::kPairsFirst; break;
    case v1::TASK_PAIRING_WEIGHTED: out.options.blossom.priority = PairingPriority::kWeighted; break;
    default: throw invalid("options.priority is unknown");
  }
  if (o.has_max_region_quads()) out.options.blossom.max_region_quads = o.max_region_quads();
  if (o.has_region_min_quality()) out.options.blossom.region_min_quality = o.region_min_quality();
  out.options.retry_coarse_sizes = o.retry_coarse_sizes();
  return out;
}

v1::SubmeshTaskResult to_wire(std::uint32_t submesh_id, const SubmeshQuads& quads) {
  v1::SubmeshTaskResult out;
  out.set_submesh_id(submesh_id);
  out.mutable_points()->Reserve(static_cast<int>(3 * quads.points.size()));
  for (const Vec3& p : quads.points) {
    out.add_points(p.x());
    out.add_points(p.y());
    out.add_points(p.z());
  }
  for (std::int64_t id : quads.global_id) out.add_global_id(id);
  for (const auto& q : quads.quads)
    for (std::uint32_t v : q) out.add_quads(v);
  for (const auto& t : quads.triangles)
    for (std::uint32_t v : t) out.add_triangles(v);
  out.set_method(quads.method);
  if (quads.method_fallback) out.set_method_fallback(*quads.method_fallback);
  out.set_placement(quads.placement);
  if (quads.placement_fallback) out.set_placement_fallback(*quads.placement_fallback);
  out.set_coarse_triangles(quads.coarse_triangles);
  out.set_matched_pairs(quads.matched_pairs);
  out.set_unmatched_triangles(quads.unmatched_triangles);
  out.set_inserted_for_deviation(quads.inserted_for_deviation);
  out.set_forced_collapses(quads.forced_collapses);
  return out;
}

v1::SubmeshTaskResult to_wire_error(std::uint32_t submesh_id, const Error& error) {
  v1::SubmeshTaskResult out;
  out.set_submesh_id(submesh_id);
  out.mutable_error()->set_kind(error_kind_name(error.kind()));
  out.mutable_error()->set_message(error.what());
  return out;
}

SubmeshQuads from_wire(const v1::SubmeshTaskResult& in) {
  if (in.has_error()) throw Error(error_kind_from_name(in.error().kind()), in.error().message());
  SubmeshQuads out;
  out.points = get_points(in.points(), "result points");
  if (static_cast<std::size_t>(in.global_id_size()) != out.points.size())
    throw invalid("result global_id has not one entry per point");
  out.global_id.assign(in.global_id().begin(), in.global_id().end());
  if (in.quads_size() % 4 != 0) throw invalid("result quads is not a multiple of 4 long");
  for (int i = 0; i < in.quads_size(); i += 4) {
    std::array<std::uint32_t, 4> q{};
    for (int k = 0; k < 4; ++k) {
      q[static_cast<std::size_t>(k)] = in.quads(i + k);
      if (q[static_cast<std::size_t>(k)] >= out.points.size()) throw invalid("result quad index out of range");
    }
    out.quads.push_back(q);
  }
  if (in.triangles_size() % 3 != 0) throw invalid("result triangles is not a multiple of 3 long");
  for (int i = 0; i < in.triangles_size(); i += 3) {
    std::array<std::uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      t[static_cast<std::size_t>(k)] = in.triangles(i + k);
      if (t[static_cast<std::size_t>(k)] >= out.points.size()) throw invalid("result triangle index out of range");
    }
    out.triangles.push_back(t);
  }
  out.method = in.method();
  if (in.has_method_fallback()) out.method_fallback = in.method_fallback();
  out.placement = in.placement();
  if (in.has_placement_fallback()) out.placement_fallback = in.placement_fallback();
  out.coarse_triangles = in.coarse_triangles();
  out.matched_pairs = in.matched_pairs();
  out.unmatched_triangles = in.unmatched_triangles();
  out.inserted_for_deviation = in.inserted_for_deviation();
  out.forced_collapses = in.forced_collapses();
  return out;
}

}  // namespace dcquad::server
