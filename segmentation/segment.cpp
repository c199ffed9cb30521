#include "segmentation/segment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

void validate(const TriMesh& mesh, const SegmentOptions& o) {
  auto bad = [](const std::string& what) { throw Error(ErrorKind::kInvalidInput, "segment_mesh: " + what); };
  if (mesh.n_faces() == 0) bad("the mesh has no face");
  if (o.max_submesh_faces < 1) bad("max_submesh_faces must be >= 1");
  if (o.max_submesh_area && !(*o.max_submesh_area > 0)) bad("max_submesh_area must be > 0");
  if (!(o.features.feature_angle_deg >= 0 && o.features.feature_angle_deg <= 180))
    bad("feature_angle_deg must be in [0, 180]");
  const auto& r = o.auto_rule;
  if (!(r.min_region_fraction >= 0 && r.min_region_fraction < 1)) bad("auto_rule.min_region_fraction must be in [0, 1)");
  if (!(r.cad_min_bounded_fraction > 0 && r.cad_min_bounded_fraction <= 1))
    bad("auto_rule.cad_min_bounded_fraction must be in (0, 1]");
  if (!(r.right_angle_tolerance_deg > 0 && r.right_angle_tolerance_deg < 90))
    bad("auto_rule.right_angle_tolerance_deg must be in (0, 90)");
  if (!(r.cad_min_right_angle_fraction > 0 && r.cad_min_right_angle_fraction <= 1))
    bad("auto_rule.cad_min_right_angle_fraction must be in (0, 1]");
  if (!(r.cad_min_sharp_length >= 0)) bad("auto_rule.cad_min_sharp_length must be >= 0");
  if (o.proxy_faces_features < 100 || o.proxy_faces_sdf < 100) bad("proxy sizes must be >= 100");
  if (o.proxy_smoothing_passes < 0) bad("proxy_smoothing_passes must be >= 0");
  if (!(o.proxy_cap_margin > 0 && o.proxy_cap_margin <= 1)) bad("proxy_cap_margin must be in (0, 1]");
}

std::string format(const char* pattern, double a, double b, double c) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

bool keeps_cylinders(const SegmentOptions& o) {
  return o.keep_cylinders || o.features.keep_cylinders || o.sdf.keep_cylinders;
}

// Runs the chosen method with discs but no size cap (the balance pass applies the caps).
SegmentationResult run_method(const TriMesh& mesh, SegmentationMethod method, const SegmentOptions& options,
                              const RunContext& context) {
  if (method == SegmentationMethod::kSdf) {
    SdfSegmentationOptions sdf = options.sdf;
    sdf.max_submesh_faces = std::max<std::size_t>(mesh.n_faces(), 1);
    sdf.max_submesh_area.reset();
    sdf.keep_cylinders = keeps_cylinders(options);
    return segment_by_sdf(mesh, sdf, context);
  }
  FeatureSegmentationOptions features = options.features;
  features.max_submesh_faces = std::max<std::size_t>(mesh.n_faces(), 1);
  features.max_submesh_area.reset();
  features.keep_cylinders = keeps_cylinders(options);
  SegmentationResult result = segment_by_features(mesh, features, context);
  result.method = SegmentationMethod::kFeatures;
  return result;
}

}  // namespace

const char* segmentation_method_name(SegmentationMethod method) {
  switch (method) {
    case SegmentationMethod::kAuto:
      return "auto";
    case SegmentationMethod::kFeatures:
      return "features";
    case SegmentationMethod::kSdf:
      return "sdf";
  }
  return "unknown";
}

MethodChoice choose_segmentation_method(const TriMesh& mesh, const SegmentOptions& options) {
  validate(mesh, options);
  MethodChoice choice;
  if (options.method != SegmentationMethod::kAuto) {
    choice.method = options.method;
    choice.reason = "requested";
    return choice;
  }
  const auto& rule = options.auto_rule;
  std::vector<OpenMesh::Vec3d> normal(mesh.n_faces());
  std::vector<double> area(mesh.n_faces());
  double total_area = 0;
  for (auto f : mesh.faces()) {
    normal[f.idx()] = mesh.calc_face_normal(f);
    area[f.idx()] = mesh.calc_face_area(f);
    total_area += area[f.idx()];
  }
  // Sharp edges, their length and how much of it is near a right angle.
  const double cos_sharp = std::cos(options.features.feature_angle_deg * kPi / 180.0);
  std::vector<char> sharp(mesh.n_edges(), 0);
  double sharp_length = 0, right_length = 0;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const double c = OpenMesh::dot(normal[mesh.face_handle(mesh.halfedge_handle(e, 0)).idx()],
                                   normal[mesh.face_handle(mesh.halfedge_handle(e, 1)).idx()]);
    if (!(c < cos_sharp)) continue;
    sharp[e.idx()] = 1;
    const double len = mesh.calc_edge_length(e);
    sharp_length += len;
    const double dihedral = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
    if (std::abs(dihedral - 90.0) <= rule.right_angle_tolerance_deg) right_length += len;
  }
  // Feature regions and their areas.
  std::vector<int> region(mesh.n_faces(), -1);
  std::vector<double> region_area;
  std::vector<OpenMesh::FaceHandle> stack;
  for (auto seed : mesh.faces()) {
    if (region[seed.idx()] >= 0) continue;
    const int id = static_cast<int>(region_area.size());
    region_area.push_back(0);
    region[seed.idx()] = id;
    stack.push_back(seed);
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      region_area[id] += area[f.idx()];
      for (auto h : mesh.fh_range(f)) {
        if (sharp[mesh.edge_handle(h).idx()]) continue;
        const auto g = mesh.opposite_face_handle(h);
        if (g.is_valid() && region[g.idx()] < 0) {
          region[g.idx()] = id;
          stack.push_back(g);
        }
      }
    }
  }
  double significant = 0, largest = 0;
  for (double a : region_area) {
    if (total_area > 0 && a >= rule.min_region_fraction * total_area) significant += a;
    largest = std::max(largest, a);
  }
  if (total_area > 0 && largest >= rule.min_region_fraction * total_area) significant -= largest;
  choice.sharp_bounded_fraction = total_area > 0 ? std::max(0.0, significant) / total_area : 0;
  choice.right_angle_fraction = sharp_length > 0 ? right_length / sharp_length : 0;
  choice.sharp_length_ratio = total_area > 0 ? sharp_length / std::sqrt(total_area) : 0;
  const bool bounded = choice.sharp_bounded_fraction >= rule.cad_min_bounded_fraction;
  const bool right_angles = choice.right_angle_fraction >= rule.cad_min_right_angle_fraction &&
                            choice.sharp_length_ratio >= rule.cad_min_sharp_length;
  choice.method = bounded || right_angles ? SegmentationMethod::kFeatures : SegmentationMethod::kSdf;
  const std::string figures = format(
      "%.3g of the area in sharp-bounded regions besides the largest, %.3g of the sharp length near 90 deg, "
      "sharp length / sqrt(area) %.3g",
      choice.sharp_bounded_fraction, choice.right_angle_fraction, choice.sharp_length_ratio);
  if (bounded)
    choice.reason = "auto: CAD-like (" + figures + "; rule (a))";
  else if (right_angles)
    choice.reason = "auto: CAD-like (" + figures + "; rule (b))";
  else
    choice.reason = "auto: organic (" + figures + ")";
  return choice;
}

SegmentationResult segment_mesh(const TriMesh& mesh, const SegmentOptions& options, const RunContext& context) {
  const MethodChoice choice = choose_segmentation_method(mesh, options);
  context.throw_if_cancelled();
  const bool sdf = choice.method == SegmentationMethod::kSdf;
  const std::optional<std::size_t> proxy_above = sdf ? options.proxy_above_faces_sdf : options.proxy_above_faces_features;

  BalanceOptions balance;
  balance.max_faces = options.max_submesh_faces;
  balance.max_area = options.max_submesh_area;
  balance.splitter = options.balance_splitter;
  balance.imbalance = options.balance_imbalance;
  balance.seed = options.seed;
  balance.keep_cylinders = keeps_cylinders(options);

  SegmentationResult result;
  if (proxy_above && mesh.n_faces() > *proxy_above) {
    ProxyOptions proxy;
    proxy.target_faces = sdf ? options.proxy_faces_sdf : options.proxy_faces_features;
    proxy.boundary_smoothing_passes = options.proxy_smoothing_passes;
    proxy.max_submesh_faces = options.max_submesh_faces;
    proxy.max_submesh_area = options.max_submesh_area;
    proxy.keep_cylinders = keeps_cylinders(options);
    std::size_t proxy_splits = 0;
    const ProxySegmenter segmenter = [&](const TriMesh& proxy_mesh, std::size_t proxy_cap) {
      SegmentationResult on_proxy = run_method(proxy_mesh, choice.method, options, context);
      BalanceOptions scaled = balance;
      scaled.max_faces = std::max<std::size_t>(
          1, static_cast<std::size_t>(static_cast<double>(proxy_cap) * options.proxy_cap_margin));
      if (scaled.max_area) *scaled.max_area *= options.proxy_cap_margin;
      BalanceResult balanced = balance_submeshes(proxy_mesh, on_proxy.face_label, scaled, context);
      proxy_splits = balanced.added_parts + balanced.disc_bisections;
      on_proxy.face_label = std::move(balanced.face_label);
      on_proxy.submesh_count = balanced.submesh_count;
      return on_proxy;
    };
    // The full-mesh disc cuts of the proxy's last step are counted in result.bisections.
    result = segment_with_proxy(mesh, segmenter, proxy, context).segmentation;
    result.balanced_splits = proxy_splits;
  } else {
    result = run_method(mesh, choice.method, options, context);
    context.throw_if_cancelled();
    BalanceResult balanced = balance_submeshes(mesh, result.face_label, balance, context);
    result.face_label = std::move(balanced.face_label);
    result.submesh_count = balanced.submesh_count;
    result.balanced_splits = balanced.added_parts + balanced.disc_bisections;
  }
  result.method = choice.method;
  result.method_reason = choice.reason;
  return result;
}

}  // namespace dcquad
