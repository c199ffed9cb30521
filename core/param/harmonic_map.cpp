#include "core/param/harmonic_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include "core/error.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require_triangles(const IndexedMesh& mesh) {
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    if (mesh.face_degree(f) != 3) {
      throw Error(ErrorKind::kInvalidInput,
                  "parameterize_disc: face " + std::to_string(f) + " is not a triangle");
    }
  }
}

double signed_area(const Vec2& a, const Vec2& b, const Vec2& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

// Angle at a of triangle (a, b, c), in [0, pi].
double corner_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

std::vector<std::uint32_t> disc_boundary_loop(const IndexedMesh& disc) {
  require_triangles(disc);
  // Directed edges of the faces; a boundary edge is one whose reverse is not there.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t f = 0; f < disc.num_faces(); ++f) {
    const std::uint32_t* v = disc.face_begin(f);
    for (int k = 0; k < 3; ++k) ++directed[{v[k], v[(k + 1) % 3]}];
  }
  std::map<std::uint32_t, std::uint32_t> next;  // boundary edge a -> b (the face on the left)
  for (const auto& [edge, count] : directed) {
    if (directed.count({edge.second, edge.first}) != 0) continue;
    if (!next.emplace(edge.first, edge.second).second) {
      throw Error(ErrorKind::kTopology,
                  "parameterize_disc: boundary vertex " + std::to_string(edge.first) +
                      " has two outgoing boundary edges (not a disc)");
    }
  }
  if (next.empty()) throw Error(ErrorKind::kTopology, "parameterize_disc: the mesh has no boundary");
  std::vector<std::uint32_t> loop;
  const std::uint32_t start = next.begin()->first;  // lowest boundary vertex id
  std::uint32_t v = start;
  do {
    loop.push_back(v);
    auto it = next.find(v);
    if (it == next.end() || loop.size() > next.size()) {
      throw Error(ErrorKind::kTopology, "parameterize_disc: the boundary does not close into a loop");
    }
    v = it->second;
  } while (v != start);
  if (loop.size() != next.size()) {
    throw Error(ErrorKind::kTopology, "parameterize_disc: " + std::to_string(next.size() - loop.size()) +
                                          " boundary edges lie on another loop (not a disc)");
  }
  return loop;
}

DiscParameterization parameterize_disc(const IndexedMesh& disc, const DiscParamOptions& options) {
  DiscParameterization result;
  result.boundary_loop = disc_boundary_loop(disc);
  const auto& loop = result.boundary_loop;
  const std::size_t n = disc.num_vertices();
  result.uv.assign(n, Vec2::Zero());

  // Boundary positions.
  std::vector<bool> fixed(n, false);
  if (options.boundary_uv) {
    const auto& given = *options.boundary_uv;
    if (given.size() != loop.size()) {
      throw Error(ErrorKind::kInvalidInput, "parameterize_disc: boundary_uv has " + std::to_string(given.size()) +
                                                " positions for a loop of " + std::to_string(loop.size()));
    }
    for (std::size_t i = 0; i < loop.size(); ++i) {
      if (!given[i].allFinite()) {
        throw Error(ErrorKind::kInvalidInput, "parameterize_disc: boundary_uv[" + std::to_string(i) + "] is not finite");
      }
      result.uv[loop[i]] = given[i];
    }
  } else {
    std::vector<double> arc(loop.size() + 1, 0.0);
    for (std::size_t i = 0; i < loop.size(); ++i) {
      arc[i + 1] = arc[i] + (disc.points[loop[(i + 1) % loop.size()]] - disc.points[loop[i]]).norm();
    }
    const double total = arc.back() > 0 ? arc.back() : 1.0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const double a = 2 * kPi * arc[i] / total;
      result.uv[loop[i]] = Vec2(std::cos(a), std::sin(a));
    }
  }
  for (std::uint32_t v : loop) fixed[v] = true;

  // Interior unknowns.
  std::vector<int> unknown(n, -1);
  int m = 0;
  for (std::size_t v = 0; v < n; ++v) {
    if (!fixed[v]) unknown[v] = m++;
  }
  if (m == 0) {
    result.flipped_triangles = 0;
  } else {
    // Weights per directed pair (i, j): w_ij; the row of i is sum_j w_ij (u_i - u_j) = 0.
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
    std::vector<double> diagonal(m, 0.0);
    auto add = [&](std::uint32_t i, std::uint32_t j, double w) {
      if (unknown[i] < 0) return;
      diagonal[unknown[i]] += w;
      if (unknown[j] >= 0) {
        triplets.emplace_back(unknown[i], unknown[j], -w);
      } else {
        rhs.row(unknown[i]) += w * result.uv[j].transpose();
      }
    };
    for (std::size_t f = 0; f < disc.num_faces(); ++f) {
      const std::uint32_t* t = disc.face_begin(f);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = t[k], j = t[(k + 1) % 3], l = t[(k + 2) % 3];
        const Vec3 &pi = disc.points[i], &pj = disc.points[j], &pl = disc.points[l];
        if (options.weights == HarmonicWeights::kMeanValue) {
          // At vertex i, angle theta between edges ij and il: tan(theta/2) / |x_i - x_j| to w_ij, same to w_il.
          const double theta = corner_angle(pi, pj, pl);
          const double t2 = std::tan(0.5 * theta);
          const double lij = std::max((pj - pi).norm(), 1e-300), lil = std::max((pl - pi).norm(), 1e-300);
          add(i, j, t2 / lij);
          add(i, l, t2 / lil);
        } else {
          // The angle at l is opposite edge ij: 0.5 cot to both w_ij and w_ji.
          const Vec3 u = pi - pl, v = pj - pl;
          const double cross = std::max(u.cross(v).norm(), 1e-300);
          const double cot = u.dot(v) / cross;
          add(i, j, 0.5 * cot);
          add(j, i, 0.5 * cot);
        }
      }
    }
    for (int r = 0; r < m; ++r) triplets.emplace_back(r, r, diagonal[r]);
    Eigen::SparseMatrix<double> a(m, m);
    a.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(a);
    if (lu.info() != Eigen::Success) {
      throw Error(ErrorKind::kSolver, "parameterize_disc: the harmonic system is singular (is the mesh connected?)");
    }
    const Eigen::MatrixXd x = lu.solve(rhs);
    if (lu.info() != Eigen::Success || !x.allFinite()) {
      throw Error(ErrorKind::kSolver, "parameterize_disc: the harmonic solve failed");
    }
    for (std::size_t v = 0; v < n; ++v) {
      if (unknown[v] >= 0) result.uv[v] = x.row(unknown[v]).transpose();
    }
  }
  for (std::size_t f = 0; f < disc.num_faces(); ++f) {
    const std::uint32_t* t = disc.face_begin(f);
    if (signed_area(result.uv[t[0]], result.uv[t[1]], result.uv[t[2]]) <= 0) ++result.flipped_triangles;
  }
  return result;
}

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

[[noreturn]] void spd_fail(ErrorKind kind, const std::string& what) { throw Error(kind, "solve_spd: " + what); }

// Sparse Cholesky of a full-storage SPD matrix: Eigen's AMD on the pattern (the routine behind
// AMDOrdering, which would first rebuild A + A^T at a cost above the factorisation's), then
// SimplicialLLT of the permuted upper triangle, which it takes without a further copy.
class Cholesky {
 public:
  explicit Cholesky(SparseMatrix full) {
    const int m = static_cast<int>(full.rows());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;  // perm[k]: the k-th eliminated
    {
      // The pattern alone (1-byte values, never read), with the elbow room the routine would
      // otherwise reallocate to: fresh memory is expensive here (page faults).
      const Eigen::Index nnz = full.nonZeros();
      Eigen::SparseMatrix<char> pattern(m, m);
      pattern.reserve(nnz + nnz / 5 + 2 * static_cast<Eigen::Index>(m) + 1);
      pattern.resizeNonZeros(nnz);
      std::copy(full.outerIndexPtr(), full.outerIndexPtr() + m + 1, pattern.outerIndexPtr());
      std::copy(full.innerIndexPtr(), full.innerIndexPtr() + nnz, pattern.innerIndexPtr());
      Eigen::internal::minimum_degree_ordering(pattern, perm);  // destroys the pattern
    }
    at_.assign(static_cast<std::size_t>(m), 0);
    for (int k = 0; k < m; ++k) at_[static_cast<std::size_t>(perm.indices()[k])] = k;
    // The upper triangle of the permuted matrix: a counting sort by column, then each short
    // column sorted by row.
    SparseMatrix upper(m, m);
    int* outer = upper.outerIndexPtr();
    std::fill(outer, outer + m + 1, 0);
    for (int c = 0; c < m; ++c)
      for (SparseMatrix::InnerIterator it(full, c); it; ++it) {
        const int r = at_[static_cast<std::size_t>(it.row())], k = at_[static_cast<std::size_t>(c)];
        if (r <= k) ++outer[k + 1];
      }
    for (int k = 0; k < m; ++k) outer[k + 1] += outer[k];
    upper.resizeNonZeros(outer[m]);
    int* inner = upper.innerIndexPtr();
    double* values = upper.valuePtr();
    std::vector<int> fill(outer, outer + m);
    for (int c = 0; c < m; ++c)
      for (SparseMatrix::InnerIterator it(full, c); it; ++it) {
        const int r = at_[static_cast<std::size_t>(it.row())], k = at_[static_cast<std::size_t>(c)];
        if (r > k) continue;
        const int slot = fill[static_cast<std::size_t>(k)]++;
        inner[slot] = r;
        values[slot] = it.value();
      }
    for (int k = 0; k < m; ++k)
      for (int i = outer[k] + 1; i < outer[k + 1]; ++i) {
        const int r = inner[i];
        const double value = values[i];
        int j = i;
        for (; j > outer[k] && inner[j - 1] > r; --j) {
          inner[j] = inner[j - 1];
          values[j] = values[j - 1];
        }
        inner[j] = r;
        values[j] = value;
      }
    SparseMatrix().swap(full);  // released before the factor is allocated
    llt_.analyzePattern(upper);
    llt_.factorize(upper);
    if (llt_.info() != Eigen::Success) spd_fail(ErrorKind::kSolver, "the matrix is not positive definite");
  }

  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const {
    const Eigen::Index m = b.rows();
    Eigen::MatrixXd permuted(m, b.cols());
    for (Eigen::Index c = 0; c < m; ++c) permuted.row(at_[static_cast<std::size_t>(c)]) = b.row(c);
    const Eigen::MatrixXd y = llt_.solve(permuted);
    if (llt_.info() != Eigen::Success) spd_fail(ErrorKind::kSolver, "the Cholesky solve failed");
    Eigen::MatrixXd x(m, b.cols());
    for (Eigen::Index c = 0; c < m; ++c) x.row(c) = y.row(at_[static_cast<std::size_t>(c)]);
    return x;
  }

 private:
  std::vector<int> at_;  // at_[c]: the position of unknown c in the elimination order
  Eigen::SimplicialLLT<SparseMatrix, Eigen::Upper, Eigen::NaturalOrdering<int>> llt_;
};

}  // namespace

Eigen::MatrixXd solve_spd(Eigen::SparseMatrix<double> a, const Eigen::MatrixXd& b) {
  if (a.rows() != a.cols() || a.rows() != b.rows())
    spd_fail(ErrorKind::kInvalidInput, "a " + std::to_string(a.rows()) + " x " + std::to_string(a.cols()) +
                                           " matrix with " + std::to_string(b.rows()) + " right-hand side rows");
  if (!a.isCompressed()) spd_fail(ErrorKind::kInvalidInput, "the matrix is not compressed");
  if (a.rows() == 0) return Eigen::MatrixXd(0, b.cols());
  const Eigen::MatrixXd x = Cholesky(std::move(a)).solve(b);
  if (!x.allFinite()) spd_fail(ErrorKind::kSolver, "the solution is not finite");
  return x;
}

UvLocator::UvLocator(const IndexedMesh& mesh, const std::vector<Vec2>& uv) : mesh_(mesh), uv_(uv) {
  require_triangles(mesh);
  if (uv.size() != mesh.num_vertices()) {
    throw Error(ErrorKind::kInvalidInput, "UvLocator: " + std::to_string(uv.size()) + " uv positions for " +
                                              std::to_string(mesh.num_vertices()) + " vertices");
  }
  const std::size_t nf = mesh.num_faces();
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const Vec2& p : uv) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (nf == 0) {
    lo_ = Vec2::Zero();
    cell_ = Vec2::Ones();
    cell_start_.assign(2, 0);
    return;
  }
  const Vec2 extent = (hi - lo).cwiseMax(Vec2::Constant(1e-12));
  // About two faces per cell on average.
  const double cells = std::max(1.0, static_cast<double>(nf) / 2);
  const double side = std::sqrt(extent.x() * extent.y() / cells);
  nx_ = std::clamp(static_cast<int>(std::ceil(extent.x() / side)), 1, 4096);
  ny_ = std::clamp(static_cast<int>(std::ceil(extent.y() / side)), 1, 4096);
  lo_ = lo;
  cell_ = Vec2(extent.x() / nx_, extent.y() / ny_);
  auto cell_range = [&](std::size_t f, int& x0, int& x1, int& y0, int& y1) {
    const std::uint32_t* t = mesh.face_begin(f);
    Vec2 a = uv[t[0]].cwiseMin(uv[t[1]]).cwiseMin(uv[t[2]]);
    Vec2 b = uv[t[0]].cwiseMax(uv[t[1]]).cwiseMax(uv[t[2]]);
    x0 = std::clamp(static_cast<int>(std::floor((a.x() - lo_.x()) / cell_.x())), 0, nx_ - 1);
    x1 = std::clamp(static_cast<int>(std::floor((b.x() - lo_.x()) / cell_.x())), 0, nx_ - 1);
    y0 = std::clamp(static_cast<int>(std::floor((a.y() - lo_.y()) / cell_.y())), 0, ny_ - 1);
    y1 = std::clamp(static_cast<int>(std::floor((b.y() - lo_.y()) / cell_.y())), 0, ny_ - 1);
  };
  std::vector<std::uint32_t> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    int x0, x1, y0, y1;
    cell_range(f, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++count[static_cast<std::size_t>(y) * nx_ + x + 1];
  }
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  cell_start_ = count;
  cell_faces_.resize(count.back());
  for (std::size_t f = 0; f < nf; ++f) {
    int x0, x1, y0, y1;
    cell_range(f, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cell_faces_[count[static_cast<std::size_t>(y) * nx_ + x]++] = static_cast<std::uint32_t>(f);
  }
}

namespace {

// Barycentric coordinates of p in (a, b, c); nullopt for a degenerate triangle.
std::optional<Eigen::Vector3d> barycentric(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double area = signed_area(a, b, c);
  if (std::abs(area) < 1e-300) return std::nullopt;
  const double l0 = signed_area(p, b, c) / area, l1 = signed_area(a, p, c) / area;
  return Eigen::Vector3d(l0, l1, 1 - l0 - l1);
}

// Closest point of segment ab to p, as the parameter in [0, 1].
double segment_parameter(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  return len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
}

}  // namespace

std::optional<UvLocation> UvLocator::locate(const Vec2& p) const {
  if (cell_faces_.empty() || !p.allFinite()) return std::nullopt;
  const int x = static_cast<int>(std::floor((p.x() - lo_.x()) / cell_.x()));
  const int y = static_cast<int>(std::floor((p.y() - lo_.y()) / cell_.y()));
  constexpr double kTolerance = 1e-10;
  auto search = [&](int cx, int cy) -> std::optional<UvLocation> {
    if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) return std::nullopt;
    const std::size_t c = static_cast<std::size_t>(cy) * nx_ + cx;
    std::optional<UvLocation> best;
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      const std::uint32_t f = cell_faces_[k];
      const std::uint32_t* t = mesh_.face_begin(f);
      const auto bc = barycentric(p, uv_[t[0]], uv_[t[1]], uv_[t[2]]);
      if (!bc || bc->minCoeff() < -kTolerance) continue;
      if (!best || f < best->face) {
        Eigen::Vector3d clamped = bc->cwiseMax(0.0);
        clamped /= clamped.sum();
        best = UvLocation{f, clamped};
      }
    }
    return best;
  };
  // p inside a face lies inside the face's box, so in a cell the face is registered in; only the
  // tolerance can push it into a neighbouring cell: those are searched next.
  const int cx = std::clamp(x, 0, nx_ - 1), cy = std::clamp(y, 0, ny_ - 1);
  if (auto hit = search(cx, cy)) return hit;
  std::optional<UvLocation> best;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      auto hit = search(cx + dx, cy + dy);
      if (hit && (!best || hit->face < best->face)) best = hit;
    }
  }
  return best;
}

UvLocation UvLocator::locate_nearest(const Vec2& p) const {
  if (auto inside = locate(p)) return *inside;
  if (mesh_.num_faces() == 0) throw Error(ErrorKind::kInvalidInput, "UvLocator: the mesh has no face");
  // Outside: the nearest point over all triangle edges (rare: used for points pushed out by rounding).
  double best_d2 = std::numeric_limits<double>::max();
  UvLocation best;
  for (std::size_t f = 0; f < mesh_.num_faces(); ++f) {
    const std::uint32_t* t = mesh_.face_begin(f);
    for (int k = 0; k < 3; ++k) {
      const Vec2 &a = uv_[t[k]], &b = uv_[t[(k + 1) % 3]];
      const double s = segment_parameter(p, a, b);
      const double d2 = (a + s * (b - a) - p).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best.face = static_cast<std::uint32_t>(f);
        best.barycentric = Eigen::Vector3d::Zero();
        best.barycentric[k] = 1 - s;
        best.barycentric[(k + 1) % 3] = s;
      }
    }
  }
  return best;
}

Vec3 UvLocator::point(const UvLocation& location) const {
  const std::uint32_t* t = mesh_.face_begin(location.face);
  return location.barycentric[0] * mesh_.points[t[0]] + location.barycentric[1] * mesh_.points[t[1]] +
         location.barycentric[2] * mesh_.points[t[2]];
}

}  // namespace dcquad
