#include "core/fields/size_field.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Largest absolute principal curvature per vertex. A vertex on the open boundary or on a crease
// (an edge whose dihedral angle exceeds the feature angle) has no smooth estimate of its own: the
// cotangent Laplacian there measures the crease. It takes the mean of its smooth neighbours'
// values (two rounds, for vertices whose neighbours are all on creases), or 0.
std::vector<double> max_curvature(const IndexedMesh& mesh, std::optional<double> feature_angle_deg,
                                  std::vector<double>& vertex_area) {
  const std::size_t nv = mesh.num_vertices();
  std::vector<Vec3> laplace(nv, Vec3::Zero());
  std::vector<double> angle(nv, 0.0);
  std::vector<int> boundary_count(nv, 0);
  vertex_area.assign(nv, 0.0);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edges;  // (edge, face)
  std::vector<Vec3> normal(mesh.num_faces());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto* v = mesh.face_begin(f);
    const Vec3 &a = mesh.points[v[0]], &b = mesh.points[v[1]], &c = mesh.points[v[2]];
    const Vec3 n = (b - a).cross(c - a);
    const double area = 0.5 * n.norm();
    normal[f] = area > 0 ? Vec3(n.normalized()) : Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      const auto i = v[k], j = v[(k + 1) % 3], o = v[(k + 2) % 3];
      const Vec3 e1 = mesh.points[i] - mesh.points[o], e2 = mesh.points[j] - mesh.points[o];
      const double cot = e1.dot(e2) / std::max(1e-300, e1.cross(e2).norm());
      laplace[i] += 0.5 * cot * (mesh.points[j] - mesh.points[i]);
      laplace[j] += 0.5 * cot * (mesh.points[i] - mesh.points[j]);
      const Vec3 da = mesh.points[j] - mesh.points[i], db = mesh.points[o] - mesh.points[i];
      angle[i] += std::atan2(da.cross(db).norm(), da.dot(db));
      vertex_area[i] += area / 3;
      edges.push_back({(static_cast<std::uint64_t>(std::min(i, j)) << 32) | std::max(i, j), static_cast<std::uint32_t>(f)});
    }
  }
  std::sort(edges.begin(), edges.end());
  const double cos_feature = feature_angle_deg ? std::cos(*feature_angle_deg * kPi / 180) : -2.0;
  std::vector<std::vector<std::uint32_t>> neighbours(nv);
  for (std::size_t k = 0; k < edges.size();) {
    std::size_t e = k;
    while (e < edges.size() && edges[e].first == edges[k].first) ++e;
    const auto a = static_cast<std::uint32_t>(edges[k].first >> 32);
    const auto b = static_cast<std::uint32_t>(edges[k].first & 0xffffffffu);
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
    const bool crease = e - k == 2 && normal[edges[k].second].dot(normal[edges[k + 1].second]) < cos_feature;
    if (e - k == 1 || crease) {
      ++boundary_count[a];
      ++boundary_count[b];
    }
    k = e;
  }
  std::vector<double> kbar(nv, 0.0);
  std::vector<bool> known(nv, false);
  for (std::size_t i = 0; i < nv; ++i) {
    if (boundary_count[i] > 0 || vertex_area[i] <= 0) continue;
    const double h = 0.5 * laplace[i].norm() / vertex_area[i];
    const double k = (2 * kPi - angle[i]) / vertex_area[i];
    kbar[i] = h + std::sqrt(std::max(0.0, h * h - k));
    known[i] = true;
  }
  for (int round = 0; round < 2; ++round) {
    std::vector<double> next = kbar;
    std::vector<bool> next_known = known;
    for (std::size_t i = 0; i < nv; ++i) {
      if (known[i]) continue;
      double sum = 0;
      int n = 0;
      for (auto j : neighbours[i])
        if (known[j]) {
          sum += kbar[j];
          ++n;
        }
      if (n > 0) {
        next[i] = sum / n;
        next_known[i] = true;
      }
    }
    kbar = std::move(next);
    known = std::move(next_known);
  }
  return kbar;
}

// The vertex areas alone (a third of each incident triangle's area), accumulated exactly as
// max_curvature() does: the uniform mode needs nothing else.
std::vector<double> vertex_areas(const IndexedMesh& mesh) {
  std::vector<double> vertex_area(mesh.num_vertices(), 0.0);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto* v = mesh.face_begin(f);
    const Vec3 &a = mesh.points[v[0]], &b = mesh.points[v[1]], &c = mesh.points[v[2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    for (int k = 0; k < 3; ++k) vertex_area[v[k]] += area / 3;
  }
  return vertex_area;
}

}  // namespace

std::size_t default_target_quads(std::size_t input_faces) {
  return std::clamp<std::size_t>(input_faces / 2, 2000, 20000);
}

SizeField compute_uniform_size_field(double surface_area, std::size_t input_faces, const SizeFieldOptions& options) {
  const std::size_t quads = options.target_quads.value_or(default_target_quads(input_faces));
  if (quads == 0) throw Error(ErrorKind::kInvalidInput, "target quad count must be positive");
  if (!(surface_area > 0) || !std::isfinite(surface_area))
    throw Error(ErrorKind::kInvalidInput, "surface area must be positive and finite");
  return {std::sqrt(surface_area / static_cast<double>(quads)), quads, {}, static_cast<double>(quads)};
}

SizeField compute_size_field(const IndexedMesh& mesh, const SizeFieldOptions& options) {
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    if (mesh.face_degree(f) != 3) throw Error(ErrorKind::kInvalidInput, "size field: triangles only");
  if (!(options.points_per_circle > 0) || !(options.max_ratio >= 1))
    throw Error(ErrorKind::kInvalidInput, "size field: points_per_circle > 0 and max_ratio >= 1 expected");
  // Curvature only where it sets the sizes: the uniform mode's cost is the area sum (O(faces)).
  std::vector<double> vertex_area;
  const std::vector<double> kbar = options.mode == SizeFieldMode::kCurvature
                                       ? max_curvature(mesh, options.feature_angle_deg, vertex_area)
                                       : std::vector<double>{};
  if (options.mode != SizeFieldMode::kCurvature) vertex_area = vertex_areas(mesh);
  double area = 0;
  for (double a : vertex_area) area += a;
  SizeField field = compute_uniform_size_field(area, mesh.num_faces(), options);
  const std::size_t nv = mesh.num_vertices();
  const double h = field.edge_length;
  std::vector<double> raw(nv, h);
  if (options.mode == SizeFieldMode::kCurvature) {
    for (std::size_t i = 0; i < nv; ++i)
      // Radii beyond 1e6 h are flat (round-off of the discrete curvature on planes).
      raw[i] = kbar[i] * h > 1e-6 ? 2 * kPi / (kbar[i] * options.points_per_circle) : h * options.max_ratio;
  } else if (options.mode == SizeFieldMode::kDensity) {
    if (options.density.size() != nv) throw Error(ErrorKind::kInvalidInput, "size field: one density per vertex expected");
    for (std::size_t i = 0; i < nv; ++i) {
      if (!(options.density[i] > 0) || !std::isfinite(options.density[i]))
        throw Error(ErrorKind::kInvalidInput, "size field: densities must be positive");
      raw[i] = h / std::sqrt(options.density[i]);
    }
  }
  if (options.mode != SizeFieldMode::kUniform) {
    // Rescale to the quad budget, clamp around the uniform h, and repeat (a few fixed rounds).
    for (int round = 0; round < 8; ++round) {
      double quads = 0;
      for (std::size_t i = 0; i < nv; ++i) quads += vertex_area[i] / (raw[i] * raw[i]);
      const double s = std::sqrt(quads / static_cast<double>(field.target_quads));
      for (auto& r : raw) r = std::clamp(r * s, h / options.max_ratio, h * options.max_ratio);
    }
  }
  field.expected_quads = 0;
  for (std::size_t i = 0; i < nv; ++i) field.expected_quads += vertex_area[i] / (raw[i] * raw[i]);
  field.vertex_h = std::move(raw);
  return field;
}

CurveTarget stitching_target(const std::vector<Vec3>& polyline, const std::vector<double>& sizes) {
  if (polyline.size() < 2 || sizes.size() != polyline.size())
    throw Error(ErrorKind::kInvalidInput, "stitching target: one size per polyline point, >= 2 points");
  CurveTarget t;
  for (std::size_t j = 0; j + 1 < polyline.size(); ++j) {
    const double mu = 0.5 * (sizes[j] + sizes[j + 1]);
    if (!(mu > 0)) throw Error(ErrorKind::kInvalidInput, "stitching target: sizes must be positive");
    t.kappa0 += (polyline[j + 1] - polyline[j]).norm() / mu;
  }
  t.weight = 2 / std::max(t.kappa0, 1.0);
  return t;
}

}  // namespace dcquad
