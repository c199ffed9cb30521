#include "core/pipeline/fields_stage.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/error.h"
#include "core/pipeline/submesh_hash.h"
#include "core/mesh/edge_key.h"

namespace dcquad {
namespace {

Vec3 face_normal(const IndexedMesh& mesh, std::size_t f) {
  const std::uint32_t* v = mesh.face_begin(f);
  const Vec3 n = (mesh.points[v[1]] - mesh.points[v[0]]).cross(mesh.points[v[2]] - mesh.points[v[0]]);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

// The metric length of one output edge along tangent t in face f: |t| / |M t| with
// M t = (t.X / mu, t.Y / eta).
double directional_size(const IndexedMesh& mesh, const FieldStage& fields, std::size_t f, const Vec3& t) {
  const Vec3 x = fields.cross->direction[f];
  const Vec3 y = face_normal(mesh, f).cross(x);
  const auto& [mu, eta] = fields.face_size[f];
  const double len = t.norm();
  const double a = t.dot(x) / mu, b = t.dot(y) / eta;
  const double m = std::sqrt(a * a + b * b);
  return m > 0 ? len / m : std::sqrt(mu * eta);
}

}  // namespace

FieldStage compute_field_stage(const IndexedMesh& mesh, const Partition& partition, const SizeField& size,
                               double scale, const FieldStageOptions& options) {
  if (!(scale > 0) || size.vertex_h.size() != mesh.num_vertices())
    throw Error(ErrorKind::kInvalidInput, "fields: a per-vertex size field and a positive scale are expected");
  FieldStage out;
  out.vertex_size.resize(size.vertex_h.size());
  for (std::size_t v = 0; v < size.vertex_h.size(); ++v) {
    out.vertex_size[v] = scale * size.vertex_h[v];
    out.adaptive = out.adaptive || size.vertex_h[v] != size.edge_length;
  }
  if (!options.cross_field && !options.anisotropic) return out;
  std::vector<std::array<std::uint32_t, 2>> constrained;
  for (const Curve& c : partition.curves)
    for (std::size_t j = 0; j + 1 < c.vertices.size(); ++j) constrained.push_back({c.vertices[j], c.vertices[j + 1]});
  out.cross = compute_cross_field(mesh, constrained, options.cross);
  if (!options.anisotropic) return out;
  const std::size_t nf = mesh.num_faces();
  std::vector<double> face_h(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t* v = mesh.face_begin(f);
    face_h[f] = (size.vertex_h[v[0]] + size.vertex_h[v[1]] + size.vertex_h[v[2]]) / 3;
  }
  out.curl = minimise_curl(mesh, *out.cross, face_h, options.curl);
  for (const Curve& c : partition.curves)
    for (std::size_t j = 0; j + 1 < c.vertices.size(); ++j)
      out.curve_edge_faces.emplace(edge_key(c.vertices[j], c.vertices[j + 1]), std::array<std::int64_t, 2>{-1, -1});
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t* v = mesh.face_begin(f);
    for (int k = 0; k < 3; ++k) {
      const auto it = out.curve_edge_faces.find(edge_key(v[k], v[(k + 1) % 3]));
      if (it != out.curve_edge_faces.end()) it->second[it->second[0] < 0 ? 0 : 1] = static_cast<std::int64_t>(f);
    }
  }
  out.face_size.resize(nf);
  // The isotropic size the triangle-based stages use: sqrt(mu eta), area-weighted at the vertices.
  std::vector<double> weighted(mesh.num_vertices(), 0.0), weight(mesh.num_vertices(), 0.0);
  for (std::size_t f = 0; f < nf; ++f) {
    out.face_size[f] = {scale * out.curl->mu[f], scale * out.curl->eta[f]};
    const std::uint32_t* v = mesh.face_begin(f);
    const double area =
        0.5 * (mesh.points[v[1]] - mesh.points[v[0]]).cross(mesh.points[v[2]] - mesh.points[v[0]]).norm();
    const double iso = std::sqrt(out.face_size[f][0] * out.face_size[f][1]);
    for (int k = 0; k < 3; ++k) {
      weighted[v[k]] += area * iso;
      weight[v[k]] += area;
    }
  }
  for (std::size_t v = 0; v < weight.size(); ++v)
    if (weight[v] > 0) out.vertex_size[v] = weighted[v] / weight[v];
  out.adaptive = true;
  return out;
}

std::vector<double> curve_sizes(const IndexedMesh& mesh, const FieldStage& fields, const Curve& curve) {
  const auto& vs = curve.vertices;
  std::vector<double> sizes;
  sizes.reserve(vs.size());
  if (fields.face_size.empty()) {
    for (auto v : vs) sizes.push_back(fields.vertex_size[v]);
    return sizes;
  }
  std::vector<double> segment(vs.size() > 1 ? vs.size() - 1 : 0, 0.0);
  for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
    const Vec3 t = mesh.points[vs[j + 1]] - mesh.points[vs[j]];
    double sum = 0;
    int n = 0;
    const auto sides = fields.curve_edge_faces.find(edge_key(vs[j], vs[j + 1]));
    if (sides == fields.curve_edge_faces.end())
      throw Error(ErrorKind::kInvalidInput, "fields: a curve edge that the fields stage did not see");
    for (std::int64_t f : sides->second)
      if (f >= 0) {
        sum += directional_size(mesh, fields, static_cast<std::size_t>(f), t);
        ++n;
      }
    segment[j] = n > 0 ? sum / n : 0.5 * (fields.vertex_size[vs[j]] + fields.vertex_size[vs[j + 1]]);
  }
  for (std::size_t j = 0; j < vs.size(); ++j) {
    std::vector<double> around;
    if (j > 0) around.push_back(segment[j - 1]);
    if (j + 1 < vs.size()) around.push_back(segment[j]);
    if (curve.closed && segment.size() > 1 && j == 0) around.push_back(segment.back());  // the closing point
    if (curve.closed && segment.size() > 1 && j + 1 == vs.size()) around.push_back(segment.front());
    double sum = 0;
    for (double s : around) sum += s;
    sizes.push_back(around.empty() ? fields.vertex_size[vs[j]] : sum / static_cast<double>(around.size()));
  }
  return sizes;
}

void restrict_fields(const FieldStage& fields, const std::vector<std::uint32_t>& faces,
                     const std::vector<std::uint32_t>& local_vertex, SubmeshTask& task) {
  task.vertex_size.clear();
  task.face_size.clear();
  task.face_direction.clear();
  if (fields.adaptive) {
    task.vertex_size.reserve(local_vertex.size());
    for (auto v : local_vertex) task.vertex_size.push_back(fields.vertex_size[v]);
  }
  if (!fields.face_size.empty()) {
    task.face_size.reserve(faces.size());
    for (auto f : faces) task.face_size.push_back(fields.face_size[f]);
  }
  if (fields.cross) {
    task.face_direction.reserve(faces.size());
    for (auto f : faces) task.face_direction.push_back(fields.cross->direction[f]);
  }
}

std::string hash_task_fields(const SubmeshTask& task, double reference, const CrossFieldOptions& cross) {
  if (!(reference > 0)) throw Error(ErrorKind::kInvalidInput, "fields hash: the reference size must be positive");
  Hasher h;
  h.add(std::string("task-fields-v1"));
  const double step = 1e-6 * reference;
  auto add = [&](double x) { h.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(std::llround(x / step)))); };
  h.add(static_cast<std::uint64_t>(task.vertex_size.size()));
  for (double s : task.vertex_size) add(s);
  h.add(static_cast<std::uint64_t>(task.face_size.size()));
  for (const auto& s : task.face_size) {
    add(s[0]);
    add(s[1]);
  }
  h.add(static_cast<std::uint64_t>(!task.face_direction.empty()));
  if (!task.face_direction.empty()) {
    h.add(cross.feature_angle_deg.value_or(-1.0));
    h.add(cross.curvature_weight);
    h.add(cross.reliable_anisotropy);
  }
  return h.hex();
}

}  // namespace dcquad
