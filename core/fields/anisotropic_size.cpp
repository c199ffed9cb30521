#include "core/fields/anisotropic_size.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/error.h"

namespace dcquad {
namespace {

// One row of the curl: r = scale * sum_k exp(u[unknown_k]) * c_k, u = (a_0, b_0, a_1, b_1, ...).
struct CurlRow {
  std::vector<std::pair<std::uint32_t, double>> terms;  // (unknown, c)
  double scale = 1;
};

std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

double residual(const CurlRow& row, const Eigen::VectorXd& u) {
  double r = 0;
  for (const auto& [i, c] : row.terms) r += std::exp(u[i]) * c;
  return row.scale * r;
}

}  // namespace

AnisotropicSizeField minimise_curl(const IndexedMesh& mesh, const CrossField& field, const std::vector<double>& face_h,
                                   const AnisotropicSizeOptions& options) {
  const std::size_t nf = mesh.num_faces(), nv = mesh.num_vertices();
  if (field.direction.size() != nf || face_h.size() != nf)
    throw Error(ErrorKind::kInvalidInput, "curl minimisation: the cross field and sizes must have one value per face");
  if (!(options.regularisation > 0) || !(options.max_ratio >= 1) || options.iterations < 1)
    throw Error(ErrorKind::kInvalidInput,
                "curl minimisation: regularisation must be > 0, max_ratio >= 1 and iterations >= 1");
  AnisotropicSizeField out;
  if (nf == 0) return out;

  std::vector<Vec3> normal(nf), x(nf), y(nf);
  std::vector<double> area(nf);
  std::map<std::uint64_t, std::uint32_t> halfedge_face;  // directed edge (u, v) -> face
  std::vector<std::int64_t> vertex_face(nv, -1);
  for (std::size_t f = 0; f < nf; ++f) {
    if (mesh.face_degree(f) != 3) throw Error(ErrorKind::kInvalidInput, "curl minimisation: triangles only");
    if (!(face_h[f] > 0) || !std::isfinite(face_h[f]))
      throw Error(ErrorKind::kInvalidInput, "curl minimisation: face " + std::to_string(f) + " has a size <= 0");
    const auto* v = mesh.face_begin(f);
    for (int k = 0; k < 3; ++k) {
      if (v[k] >= nv) throw Error(ErrorKind::kInvalidInput, "curl minimisation: unknown vertex");
      halfedge_face[key(v[k], v[(k + 1) % 3])] = static_cast<std::uint32_t>(f);
      if (vertex_face[v[k]] < 0) vertex_face[v[k]] = static_cast<std::int64_t>(f);
    }
    const Vec3 c = (mesh.points[v[1]] - mesh.points[v[0]]).cross(mesh.points[v[2]] - mesh.points[v[0]]);
    area[f] = 0.5 * c.norm();
    normal[f] = c.normalized();
    const Vec3 d = field.direction[f] - field.direction[f].dot(normal[f]) * normal[f];
    x[f] = d.normalized();
    y[f] = normal[f].cross(x[f]);
  }
  double area_sum = 0, h_mean = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    area_sum += area[f];
    h_mean += face_h[f];
  }
  const double mean_area = area_sum / static_cast<double>(nf);
  h_mean /= static_cast<double>(nf);

  // The two curl rows of every interior vertex whose combing closes.
  std::vector<CurlRow> rows;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (vertex_face[v] < 0) continue;
    const auto f0 = static_cast<std::uint32_t>(vertex_face[v]);
    CurlRow row_x, row_y;
    double loop_length = 0;
    Vec3 reference = x[f0];  // f0's X carried around v
    std::uint32_t f = f0;
    bool closed = false;
    for (std::size_t step = 0; step <= nf; ++step) {
      const auto* c = mesh.face_begin(f);
      const int k = c[0] == v ? 0 : c[1] == v ? 1 : 2;
      const std::uint32_t p = c[(k + 1) % 3], q = c[(k + 2) % 3];
      // Comb: the direction of f closest to the carried reference, and its family and sign.
      const Vec3 candidates[4] = {x[f], y[f], -x[f], -y[f]};
      int best = 0;
      for (int r = 1; r < 4; ++r)
        if (candidates[r].dot(reference) > candidates[best].dot(reference)) best = r;
      if (f == f0 && step > 0) {
        closed = best == 0;
        break;
      }
      const Vec3 dx = candidates[best], dy = normal[f].cross(dx);
      const std::uint32_t family = best % 2;  // 0: f's X plays f0's X, 1: f's Y does
      const Vec3 segment = 0.5 * (mesh.points[q] - mesh.points[p]);  // midpoint of vp to midpoint of vq
      row_x.terms.emplace_back(2 * f + family, dx.dot(segment));
      row_y.terms.emplace_back(2 * f + (1 - family), dy.dot(segment));
      loop_length += segment.norm();
      // The next face counter-clockwise around v has the edge v -> q.
      const auto next = halfedge_face.find(key(v, q));
      if (next == halfedge_face.end()) break;  // a boundary vertex
      const std::uint32_t g = next->second;
      const Eigen::Quaterniond unfold = Eigen::Quaterniond::FromTwoVectors(normal[f], normal[g]);
      reference = unfold * dx;
      f = g;
    }
    if (!closed || !(loop_length > 0)) continue;
    row_x.scale = row_y.scale = h_mean / loop_length;
    rows.push_back(std::move(row_x));
    rows.push_back(std::move(row_y));
    ++out.vertices_used;
  }

  // Gauss-Newton on sum_rows r^2 + sum_f w_f |u_f - u0_f|^2.
  const auto n = static_cast<Eigen::Index>(2 * nf);
  Eigen::VectorXd u0(n), weight(n);
  for (std::size_t f = 0; f < nf; ++f) {
    u0[2 * f] = u0[2 * f + 1] = -std::log(face_h[f]);
    weight[2 * f] = weight[2 * f + 1] = options.regularisation * area[f] / mean_area + 1e-12;
  }
  Eigen::VectorXd u = u0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  for (int it = 0; it < options.iterations && !rows.empty(); ++it) {
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd r(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      r[static_cast<Eigen::Index>(i)] = residual(rows[i], u);
      for (const auto& [j, c] : rows[i].terms)
        entries.emplace_back(static_cast<int>(i), static_cast<int>(j), rows[i].scale * std::exp(u[j]) * c);
    }
    Eigen::SparseMatrix<double> jacobian(static_cast<Eigen::Index>(rows.size()), n);
    jacobian.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseMatrix<double> system = jacobian.transpose() * jacobian;
    for (Eigen::Index i = 0; i < n; ++i) system.coeffRef(i, i) += weight[i];
    const Eigen::VectorXd gradient = jacobian.transpose() * r + weight.cwiseProduct(u - u0);
    if (it == 0) solver.analyzePattern(system);
    solver.factorize(system);
    if (solver.info() != Eigen::Success) throw Error(ErrorKind::kSolver, "curl minimisation: factorisation failed");
    const Eigen::VectorXd step = solver.solve(-gradient);
    if (solver.info() != Eigen::Success) throw Error(ErrorKind::kSolver, "curl minimisation: solve failed");
    u += step;
    if (step.lpNorm<Eigen::Infinity>() < 1e-10) break;
  }

  // Keep the quad count of the isotropic target, then clamp around it.
  double quads_target = 0, quads = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    quads_target += area[f] / (face_h[f] * face_h[f]);
    quads += area[f] * std::exp(u[2 * f] + u[2 * f + 1]);
  }
  const double shift = quads > 0 ? 0.5 * std::log(quads_target / quads) : 0.0;
  out.mu.resize(nf);
  out.eta.resize(nf);
  Eigen::VectorXd u_out(n);
  for (std::size_t f = 0; f < nf; ++f) {
    const double lo = face_h[f] / options.max_ratio, hi = face_h[f] * options.max_ratio;
    out.mu[f] = std::clamp(std::exp(-(u[2 * f] + shift)), lo, hi);
    out.eta[f] = std::clamp(std::exp(-(u[2 * f + 1] + shift)), lo, hi);
    u_out[2 * f] = -std::log(out.mu[f]);
    u_out[2 * f + 1] = -std::log(out.eta[f]);
  }
  for (const auto& row : rows) {
    out.curl_energy_before += std::pow(residual(row, u0), 2);
    out.curl_energy_after += std::pow(residual(row, u_out), 2);
  }
  return out;
}

}  // namespace dcquad
