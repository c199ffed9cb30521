#include "core/fields/cross_field.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>

#include "core/error.h"

namespace dcquad {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;

double wrap(double a) {  // to (-pi, pi]
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

struct Frames {
  std::vector<Vec3> e1, e2, normal;
  double angle(std::size_t f, const Vec3& d) const { return std::atan2(d.dot(e2[f]), d.dot(e1[f])); }
};

}  // namespace

CrossField compute_cross_field(const IndexedMesh& mesh, const std::vector<std::array<std::uint32_t, 2>>& constrained_edges,
                               const CrossFieldOptions& options) {
  const std::size_t nf = mesh.num_faces(), nv = mesh.num_vertices();
  Frames fr;
  fr.e1.resize(nf);
  fr.e2.resize(nf);
  fr.normal.resize(nf);
  std::map<std::uint64_t, std::uint32_t> halfedge_face;  // directed edge (u, v) -> face
  for (std::size_t f = 0; f < nf; ++f) {
    if (mesh.face_degree(f) != 3) throw Error(ErrorKind::kInvalidInput, "cross field: triangles only");
    const auto* v = mesh.face_begin(f);
    for (int k = 0; k < 3; ++k) {
      if (v[k] >= nv) throw Error(ErrorKind::kInvalidInput, "cross field: unknown vertex");
      halfedge_face[key(v[k], v[(k + 1) % 3])] = static_cast<std::uint32_t>(f);
    }
    const Vec3 a = mesh.points[v[1]] - mesh.points[v[0]], b = mesh.points[v[2]] - mesh.points[v[0]];
    fr.normal[f] = a.cross(b).normalized();
    fr.e1[f] = a.normalized();
    fr.e2[f] = fr.normal[f].cross(fr.e1[f]);
  }
  std::map<std::uint64_t, bool> forced;
  for (const auto& e : constrained_edges) {
    if (e[0] >= nv || e[1] >= nv) throw Error(ErrorKind::kInvalidInput, "cross field: unknown vertex");
    forced[key(std::min(e[0], e[1]), std::max(e[0], e[1]))] = true;
  }
  const double cos_feature = options.feature_angle_deg ? std::cos(*options.feature_angle_deg * kPi / 180) : -2.0;

  // Constraints and curvature crosses per face; interior edges once (u < v).
  std::vector<Complex> fixed_sum(nf, 0.0), curvature(nf, 0.0);
  std::vector<double> curvature_abs(nf, 0.0);
  struct Dual {
    std::uint32_t f, g;
    Complex r;  // u in g's frame = r * u in f's frame
  };
  std::vector<Dual> duals;
  for (const auto& [k, f] : halfedge_face) {
    const auto u = static_cast<std::uint32_t>(k >> 32), v = static_cast<std::uint32_t>(k & 0xffffffffu);
    const Vec3 d = mesh.points[v] - mesh.points[u];
    const double af = fr.angle(f, d);
    const auto twin = halfedge_face.find(key(v, u));
    const bool boundary = twin == halfedge_face.end();
    if (!boundary && u > v) continue;  // the pair is handled once, from the smaller end
    bool constrained = boundary || forced.count(key(std::min(u, v), std::max(u, v))) > 0;
    if (!boundary) {
      const std::uint32_t g = twin->second;
      const double c = std::clamp(fr.normal[f].dot(fr.normal[g]), -1.0, 1.0);
      constrained = constrained || c < cos_feature;
      const double ag = fr.angle(g, d);
      duals.push_back({f, g, std::polar(1.0, 4 * (ag - af))});
      // Signed dihedral angle times length: the discrete shape operator along this edge.
      // atan2 of the cross and dot products: exact near 0, where acos(1 - eps) would turn round-off
      // on a flat (not axis-aligned) region into a spurious, 'reliable' curvature direction.
      const Vec3 nxn = fr.normal[f].cross(fr.normal[g]);
      const double sign = nxn.dot(d) >= 0 ? 1.0 : -1.0;
      const double angle = std::atan2(nxn.norm(), fr.normal[f].dot(fr.normal[g]));
      const double beta = angle < 1e-9 ? 0.0 : sign * angle * d.norm();
      curvature[f] += beta * std::polar(1.0, 2 * af);
      curvature[g] += beta * std::polar(1.0, 2 * ag);
      curvature_abs[f] += std::abs(beta);
      curvature_abs[g] += std::abs(beta);
    }
    if (constrained) {
      fixed_sum[f] += std::polar(1.0, 4 * af);
      if (!boundary) fixed_sum[twin->second] += std::polar(1.0, 4 * fr.angle(twin->second, d));
    }
  }
  CrossField out;
  out.constrained.assign(nf, false);
  std::vector<Complex> value(nf, 0.0);
  for (std::size_t f = 0; f < nf; ++f)
    if (std::abs(fixed_sum[f]) > 1e-9) {
      out.constrained[f] = true;
      value[f] = fixed_sum[f] / std::abs(fixed_sum[f]);
    }
  // Anchor one face of every component with neither constraint nor reliable curvature.
  std::vector<std::vector<std::uint32_t>> adjacent(nf);
  for (const auto& d : duals) {
    adjacent[d.f].push_back(d.g);
    adjacent[d.g].push_back(d.f);
  }
  std::vector<double> align(nf, 0.0);
  for (std::size_t f = 0; f < nf; ++f) {
    const double aniso = curvature_abs[f] > 0 ? std::abs(curvature[f]) / curvature_abs[f] : 0.0;
    if (options.curvature_weight > 0 && aniso >= options.reliable_anisotropy) align[f] = options.curvature_weight * aniso;
  }
  std::vector<int> component(nf, -1);
  for (std::size_t s = 0; s < nf; ++s) {
    if (component[s] >= 0) continue;
    std::vector<std::uint32_t> stack{static_cast<std::uint32_t>(s)}, members;
    component[s] = static_cast<int>(s);
    bool anchored = false;
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      members.push_back(f);
      anchored = anchored || out.constrained[f] || align[f] > 0;
      for (auto g : adjacent[f])
        if (component[g] < 0) {
          component[g] = static_cast<int>(s);
          stack.push_back(g);
        }
    }
    if (!anchored) {
      out.constrained[s] = true;
      value[s] = 1.0;
    }
  }
  // The free faces' unknowns: (re, im) at 2 i, 2 i + 1.
  std::vector<int> index(nf, -1);
  int n_free = 0;
  for (std::size_t f = 0; f < nf; ++f)
    if (!out.constrained[f]) index[f] = n_free++;
  if (n_free > 0) {
    std::vector<Eigen::Triplet<double>> t;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * n_free);
    auto add_block = [&](int i, int j, const Complex& r) {  // block (i, j) += [[re, -im], [im, re]]
      t.emplace_back(2 * i, 2 * j, r.real());
      t.emplace_back(2 * i, 2 * j + 1, -r.imag());
      t.emplace_back(2 * i + 1, 2 * j, r.imag());
      t.emplace_back(2 * i + 1, 2 * j + 1, r.real());
    };
    auto add_rhs = [&](int i, const Complex& z) {
      b[2 * i] += z.real();
      b[2 * i + 1] += z.imag();
    };
    for (const auto& d : duals) {
      const int i = index[d.f], j = index[d.g];
      if (i >= 0) add_block(i, i, 1.0);
      if (j >= 0) add_block(j, j, 1.0);
      if (i >= 0 && j >= 0) {
        add_block(j, i, -d.r);
        add_block(i, j, -std::conj(d.r));
      } else if (i >= 0 && j < 0) {
        add_rhs(i, std::conj(d.r) * value[d.g]);
      } else if (j >= 0 && i < 0) {
        add_rhs(j, d.r * value[d.f]);
      }
    }
    for (std::size_t f = 0; f < nf; ++f) {
      if (index[f] < 0 || align[f] <= 0) continue;
      const Complex c2 = curvature[f] / std::abs(curvature[f]);
      add_block(index[f], index[f], align[f]);
      add_rhs(index[f], align[f] * c2 * c2);
    }
    Eigen::SparseMatrix<double> m(2 * n_free, 2 * n_free);
    m.setFromTriplets(t.begin(), t.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(m);
    if (ldlt.info() != Eigen::Success) throw Error(ErrorKind::kSolver, "cross field: factorisation failed");
    const Eigen::VectorXd x = ldlt.solve(b);
    for (std::size_t f = 0; f < nf; ++f)
      if (index[f] >= 0) {
        const Complex z(x[2 * index[f]], x[2 * index[f] + 1]);
        value[f] = std::abs(z) > 1e-300 ? z / std::abs(z) : Complex(1.0);
      }
  }
  out.direction.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const double theta = std::arg(value[f]) / 4;
    out.direction[f] = std::cos(theta) * fr.e1[f] + std::sin(theta) * fr.e2[f];
  }
  // Indices: walk the faces around every interior vertex counter-clockwise.
  std::vector<std::uint32_t> start(nv, UINT32_MAX);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) start[mesh.face_begin(f)[k]] = static_cast<std::uint32_t>(f);
  int total = 0;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (start[v] == UINT32_MAX) continue;
    double jumps = 0, angle_sum = 0;
    std::uint32_t f = start[v];
    bool interior = true;
    for (std::size_t guard = 0; guard <= nf; ++guard) {
      const auto* p = mesh.face_begin(f);
      int k = 0;
      while (p[k] != v) ++k;
      const std::uint32_t a = p[(k + 1) % 3], b = p[(k + 2) % 3];
      const Vec3 da = mesh.points[a] - mesh.points[v], db = mesh.points[b] - mesh.points[v];
      angle_sum += std::atan2(da.cross(db).norm(), da.dot(db));
      const auto next = halfedge_face.find(key(v, b));
      if (next == halfedge_face.end()) {
        interior = false;
        break;
      }
      const std::uint32_t g = next->second;
      jumps += wrap(std::arg(value[g]) - std::arg(value[f]) - 4 * (fr.angle(g, db) - fr.angle(f, db)));
      f = g;
      if (f == start[v]) break;
    }
    if (!interior) continue;
    const double defect = 2 * kPi - angle_sum;
    const int k = static_cast<int>(std::lround((jumps + 4 * defect) / (2 * kPi)));
    total += k;
    if (k != 0) out.singularities.push_back({v, k});
  }
  out.total_index = total / 4.0;
  return out;
}

}  // namespace dcquad
