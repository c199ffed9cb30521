#include "core/pipeline/mirror_remesh.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/fields/size_field.h"
#include "core/mesh/edge_key.h"

namespace dcquad {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

std::string plane_text(const MirrorPlane& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.6g,%.6g,%.6g,%.6g", p.normal.x(), p.normal.y(), p.normal.z(), p.offset);
  return buf;
}

std::string percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g%%", 100 * x);
  return buf;
}

}  // namespace

RemeshResult remesh_mirrored(const IndexedMesh& input, const RemeshOptions& options, const RunContext& context) {
  const auto t_total = Clock::now();
  if (options.symmetry.mode == SymmetryMode::kNone)
    throw Error(ErrorKind::kInvalidInput, "remesh_mirrored: symmetry mode is none");
  const RepairResult repaired = repair_mesh(input, options.repair);
  Vec3 lo = repaired.mesh.points.front(), hi = lo;
  for (const Vec3& p : repaired.mesh.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diagonal = (hi - lo).norm();

  auto t0 = Clock::now();
  SymmetryReport sym;
  MirrorPlane plane = options.symmetry.plane;
  ReflectionDistance distance;
  if (options.symmetry.mode == SymmetryMode::kAuto) {
    const std::vector<MirrorCandidate> candidates = detect_mirror_plane(repaired.mesh);
    const MirrorCandidate& best = candidates.front();
    if (!(best.distance.mean <= options.symmetry.max_mean_distance))
      throw Error(ErrorKind::kInvalidInput,
                  "--symmetry auto: no mirror symmetry plane; the best principal plane (" + plane_text(best.plane) +
                      ") leaves a mean distance of " + percent(best.distance.mean) +
                      " of the diagonal between the input and its reflection (at most " +
                      percent(options.symmetry.max_mean_distance) + " accepted); give a plane as a,b,c,d");
    plane = best.plane;
    distance = best.distance;
    sym.source = "auto";
  } else {
    if (!(std::abs(plane.normal.norm() - 1) < 1e-9) || !std::isfinite(plane.offset))
      throw Error(ErrorKind::kInvalidInput, "symmetry plane: the normal must be a unit vector and the offset finite");
    distance = reflection_distance(repaired.mesh, plane);
    sym.source = "plane";
    if (distance.mean > options.symmetry.max_mean_distance)
      context.message(LogLevel::kWarning, "symmetry plane " + plane_text(plane) + ": the input is " +
                                               percent(distance.mean) +
                                               " of the diagonal from its reflection on average; the output "
                                               "mirrors the positive side");
  }
  sym.plane = {plane.normal.x(), plane.normal.y(), plane.normal.z(), plane.offset};
  sym.input_mean_distance = distance.mean;
  sym.input_hausdorff = distance.hausdorff;

  // Vertices within 1 % of the mean edge length of the plane move onto it: no slivers at the cut.
  double edge_sum = 0;
  std::size_t edge_count = 0;
  for (std::size_t f = 0; f < repaired.mesh.num_faces(); ++f) {
    const std::uint32_t* v = repaired.mesh.face_begin(f);
    const std::uint32_t n = repaired.mesh.face_degree(f);
    for (std::uint32_t k = 0; k < n; ++k, ++edge_count)
      edge_sum += (repaired.mesh.points[v[(k + 1) % n]] - repaired.mesh.points[v[k]]).norm();
  }
  const double snap = 0.01 * edge_sum / static_cast<double>(std::max<std::size_t>(edge_count, 1));
  const IndexedMesh half = cut_at_plane(repaired.mesh, plane, snap);
  sym.half_faces = half.num_faces();
  sym.cut_ms = ms_since(t0);

  RemeshOptions half_options = options;
  half_options.symmetry.mode = SymmetryMode::kNone;
  // Half the quads of the whole (the default target follows the whole input's triangle count).
  half_options.target_quads = (options.target_quads.value_or(default_target_quads(repaired.mesh.num_faces())) + 1) / 2;
  half_options.compute_quality = false;  // on the whole, below
  RemeshResult result = remesh(half, half_options, context);

  t0 = Clock::now();
  // The half's quads end on the cut's polyline, which lies in the plane up to rounding.
  const double tolerance = 1e-9 * diagonal;
  const std::size_t cut_edges = open_edges_on_plane(result.mesh, plane, tolerance).size();
  MirroredMesh glued = mirror_and_glue(result.mesh, plane, tolerance);
  if (!open_edges_on_plane(glued.mesh, plane, tolerance).empty() || glued.seam_edges != cut_edges || cut_edges == 0)
    throw Error(ErrorKind::kInternal, "symmetry: the half's boundary on the plane did not close (" +
                                          std::to_string(cut_edges) + " open edges on the plane)");
  sym.seam_vertices = glued.seam_vertices;
  sym.seam_edges = glued.seam_edges;
  // Faces and curves of the reflection carry their source's submesh; curves are listed twice.
  std::vector<int> face_submesh;
  face_submesh.reserve(glued.face_source.size());
  for (const std::uint32_t f : glued.face_source) face_submesh.push_back(result.face_submesh[f]);
  std::vector<std::uint32_t> image(result.mesh.points.size());
  for (std::uint32_t i = 0; i < glued.source.size(); ++i) image[glued.source[i]] = i;  // the later (reflected) copy
  const std::size_t curves = result.curve_vertices.size();
  for (std::size_t c = 0; c < curves; ++c) {
    std::vector<std::uint32_t> mirrored = result.curve_vertices[c];
    for (std::uint32_t& w : mirrored) w = image[w];
    result.curve_vertices.push_back(std::move(mirrored));
  }
  result.mesh = std::move(glued.mesh);
  result.face_submesh = std::move(face_submesh);
  sym.glue_ms = ms_since(t0);

  RemeshReport& report = result.report;
  report.input_vertices = input.num_vertices();
  report.input_faces = input.num_faces();
  report.repairs = repaired.repairs;
  report.input_diagonal = diagonal;
  if (options.compute_quality) {
    const auto t_quality = Clock::now();
    QualityOptions quality_options = options.quality;
    quality_options.seed = options.seed;
    report.quality = compute_quality(result.mesh, &repaired.mesh, quality_options);
    report.timings_ms.quality = ms_since(t_quality);
  }
  sym.output_hausdorff = reflection_distance(result.mesh, plane).hausdorff;
  report.symmetry = sym;
  report.timings_ms.total = ms_since(t_total);
  return result;
}

}  // namespace dcquad
