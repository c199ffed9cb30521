#include "core/pipeline/submesh_hash.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "core/hash_mix.h"

namespace dcquad {
namespace {

using Quantised = std::array<std::int64_t, 3>;

Quantised quantise(const Vec3& p, double tolerance) {
  Quantised q{};
  for (int k = 0; k < 3; ++k) {
    const double v = std::round(p[k] / tolerance);
    if (!std::isfinite(v) || std::abs(v) > 9.0e18)
      throw Error(ErrorKind::kInvalidInput, "hash: coordinate out of range for the tolerance");
    q[k] = static_cast<std::int64_t>(v);
  }
  return q;
}

void check_tolerance(double tolerance) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw Error(ErrorKind::kInvalidInput, "hash: the tolerance must be positive");
}

void add_point(Hasher& h, const Quantised& q) {
  for (auto v : q) h.add(static_cast<std::uint64_t>(v));
}

}  // namespace

void Hasher::add(std::uint64_t word) {
  ++count_;
  a_ = splitmix64(a_ ^ splitmix64(word + 0x9e3779b97f4a7c15ull * count_));
  b_ = splitmix64((b_ + word) * 0xff51afd7ed558ccdull ^ (count_ << 1 | 1)) ^ (a_ >> 17);
}

void Hasher::add(double value) {
  if (value == 0) value = 0;  // -0 and +0 alike
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  add(bits);
}

void Hasher::add(const std::string& text) {
  add(static_cast<std::uint64_t>(text.size()));
  std::uint64_t word = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    word = (word << 8) | static_cast<unsigned char>(text[i]);
    if (i % 8 == 7) {
      add(word);
      word = 0;
    }
  }
  if (text.size() % 8 != 0) add(word);
}

std::string Hasher::hex() const {
  static const char* digits = "0123456789abcdef";
  std::string out(32, '0');
  const std::uint64_t a = splitmix64(a_ ^ count_), b = splitmix64(b_ + a);
  for (int i = 0; i < 16; ++i) {
    out[i] = digits[(a >> (60 - 4 * i)) & 15];
    out[16 + i] = digits[(b >> (60 - 4 * i)) & 15];
  }
  return out;
}

std::string hash_submesh_geometry(const IndexedMesh& surface, const std::vector<Vec3>& boundary_nodes,
                                  double tolerance) {
  check_tolerance(tolerance);
  // Each triangle as its three quantised corners, rotated to start at the smallest (orientation
  // kept), then the list of triangles sorted: independent of vertex and face order.
  std::vector<std::array<std::int64_t, 9>> triangles;
  triangles.reserve(surface.num_faces());
  for (std::size_t f = 0; f < surface.num_faces(); ++f) {
    if (surface.face_degree(f) != 3) throw Error(ErrorKind::kInvalidInput, "hash: the surface must be triangles");
    const auto* v = surface.face_begin(f);
    std::array<Quantised, 3> c{};
    for (int k = 0; k < 3; ++k) c[k] = quantise(surface.points.at(v[k]), tolerance);
    const int first = static_cast<int>(std::min_element(c.begin(), c.end()) - c.begin());
    std::array<std::int64_t, 9> t{};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) t[3 * k + d] = c[(first + k) % 3][d];
    triangles.push_back(t);
  }
  std::sort(triangles.begin(), triangles.end());
  std::vector<Quantised> nodes;
  for (const auto& p : boundary_nodes) nodes.push_back(quantise(p, tolerance));
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  Hasher h;
  h.add(std::string("submesh-geometry-v1"));
  h.add(static_cast<std::uint64_t>(triangles.size()));
  for (const auto& t : triangles)
    for (auto v : t) h.add(static_cast<std::uint64_t>(v));
  h.add(static_cast<std::uint64_t>(nodes.size()));
  for (const auto& n : nodes) add_point(h, n);
  return h.hex();
}

CurveIdentity hash_curve(const std::vector<Vec3>& polyline, double tolerance) {
  check_tolerance(tolerance);
  if (polyline.empty()) throw Error(ErrorKind::kInvalidInput, "hash: empty curve");
  std::vector<Quantised> q;
  q.reserve(polyline.size());
  for (const auto& p : polyline) q.push_back(quantise(p, tolerance));
  // The canonical direction reads the lexicographically smaller of the two sequences.
  CurveIdentity out;
  out.reversed = std::lexicographical_compare(q.rbegin(), q.rend(), q.begin(), q.end());
  if (out.reversed) std::reverse(q.begin(), q.end());
  Hasher h;
  h.add(std::string("curve-v1"));
  h.add(static_cast<std::uint64_t>(q.size()));
  for (const auto& p : q) add_point(h, p);
  out.id = h.hex();
  return out;
}

std::string hash_submesh_options(const SubmeshResultOptions& o) {
  Hasher h;
  // v2: smoothing untangles; v3: Blossom-Quad flips and re-matches, templates on chained sides,
  // repeated transfer (cached quads of older builds differ, so they must not be served); v5:
  // Blossom-Quad pairs first and splits beside the boundary, wave pattern layouts; v6: region
  // re-tiling of the triangles left (recombine_regions), spike / reflex padding of wave patterns;
  // v7: the global untangling of wave patterns, polygon re-tiling of coarse meshes without
  // interior vertex (retile_polygon), the developed map and chord seeds of the frontal placement.
  // v8: retry_coarse_sizes on by default, ten retry sizes.
  h.add(std::string("submesh-options-v8"));
  h.add(static_cast<std::uint64_t>(o.quad.remesh_iterations));
  h.add(static_cast<std::uint64_t>(o.quad.blossom.pair_weight));
  h.add(static_cast<std::uint64_t>(o.quad.blossom.quality_weight));
  h.add(o.quad.blossom.min_quality);
  h.add(o.quad.blossom.min_corner_split_deg);
  h.add(static_cast<std::uint64_t>(o.quad.placement));
  h.add(o.quad.linf_k);
  h.add(static_cast<std::uint64_t>(o.quad.quad_dominant));
  h.add(static_cast<std::uint64_t>(o.quad.unmatched));
  h.add(o.quad.wave.max_input_edge);
  h.add(static_cast<std::uint64_t>(o.quad.wave.max_faces));
  h.add(o.quad.wave.clean_residual);
  h.add(o.quad.wave.min_scaled_jacobian);
  h.add(static_cast<std::uint64_t>(o.quad.blossom.priority));
  h.add(static_cast<std::uint64_t>(o.quad.wave.singular));
  h.add(o.quad.wave.pattern.corner_angle_deg);
  h.add(static_cast<std::uint64_t>(o.quad.wave.pattern.max_star_corners));
  h.add(o.quad.wave.pattern.ring_inner_fraction);
  h.add(static_cast<std::uint64_t>(o.quad.wave.pattern.smoothing_iterations));
  h.add(static_cast<std::uint64_t>(o.quad.wave.pattern.repair_rounds));
  h.add(o.quad.wave.pattern.min_scaled_jacobian);
  h.add(static_cast<std::uint64_t>(o.quad.wave.pattern.corner_window));
  h.add(static_cast<std::uint64_t>(o.quad.wave.pattern.padding));
  h.add(static_cast<std::uint64_t>(o.quad.wave.pattern.retry_smoothing));
  h.add(static_cast<std::uint64_t>(o.quad.wave.pattern.untangle_sweeps));
  h.add(o.quad.wave.pattern.spike_angle_deg);
  h.add(o.quad.wave.pattern.reflex_angle_deg);
  h.add(o.quad.wave.pattern.only);
  h.add(static_cast<std::uint64_t>(o.quad.blossom.max_region_quads));
  h.add(o.quad.blossom.region_min_quality);
  h.add(static_cast<std::uint64_t>(o.quad.retry_coarse_sizes));
  h.add(o.path);
  h.add(o.edge_length);
  h.add(o.max_deviation);
  h.add(static_cast<std::uint64_t>(o.smooth.iterations));
  h.add(o.smooth.lambda);
  h.add(o.smooth.min_scaled_jacobian);
  h.add(o.smooth.max_deviation);
  h.add(static_cast<std::uint64_t>(o.smooth.untangle_rounds));
  h.add(o.smooth.max_curve_sag);
  h.add(o.fields);
  return h.hex();
}

std::string hash_segmentation_options(const FeatureSegmentationOptions& o, double corner_angle_deg,
                                      double key_tolerance) {
  Hasher h;
  h.add(std::string("segmentation-options-v1"));
  h.add(o.feature_angle_deg);
  h.add(o.min_region_area);
  h.add(static_cast<std::uint64_t>(o.max_submesh_faces));
  h.add(static_cast<std::uint64_t>(o.max_submesh_area.has_value()));
  h.add(o.max_submesh_area.value_or(0.0));
  h.add(o.max_gap_edges);
  h.add(static_cast<std::uint64_t>(o.keep_cylinders));
  h.add(static_cast<std::uint64_t>(o.merge_groups.size()));
  for (const auto& group : o.merge_groups) {
    h.add(static_cast<std::uint64_t>(group.size()));
    for (int id : group) h.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(id)));
  }
  h.add(corner_angle_deg);
  h.add(key_tolerance);
  return h.hex();
}

std::string combine_hashes(const std::string& a, const std::string& b) {
  Hasher h;
  h.add(std::string("combine-v1"));
  h.add(a);
  h.add(b);
  return h.hex();
}

}  // namespace dcquad
