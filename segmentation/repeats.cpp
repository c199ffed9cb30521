#include "segmentation/repeats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <tbb/parallel_for.h>

#include "core/error.h"
#include "core/geometry/triangle_bvh.h"

namespace dcquad {
namespace {

// One submesh's geometry in local ids, its signature, and lazily its spectrum and BVH.
struct Shape {
  std::vector<std::uint32_t> vertices;  // input ids, ascending
  std::vector<Vec3> points;             // local
  std::vector<std::uint32_t> triangles; // local, 3 per face
  std::vector<double> vertex_area;      // lumped mass
  std::size_t loops = 0, uses = 0;  // uses: boundary sides
  std::vector<double> relative_lengths;  // sorted
  double area = 0, diagonal = 0;
  Vec3 centroid = Vec3::Zero();
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // PCA axes as columns, λ descending
  Eigen::Vector3d lambda = Eigen::Vector3d::Zero();
  std::optional<std::vector<double>> spectrum;
  std::unique_ptr<TriangleBVH> bvh;
  // The lazy members are built once even when pairs are confirmed concurrently.
  std::unique_ptr<std::once_flag> spectrum_once = std::make_unique<std::once_flag>();
  std::unique_ptr<std::once_flag> bvh_once = std::make_unique<std::once_flag>();
};

Shape make_shape(const TriMesh& mesh, const Partition& p, const SubmeshInfo& info, const SubmeshShape& shape) {
  Shape s;
  if (info.faces.empty()) return s;  // matches nothing (signatures need 3 points)
  for (auto f : info.faces)
    for (auto v : mesh.fv_range(mesh.face_handle(static_cast<int>(f)))) s.vertices.push_back(static_cast<std::uint32_t>(v.idx()));
  std::sort(s.vertices.begin(), s.vertices.end());
  s.vertices.erase(std::unique(s.vertices.begin(), s.vertices.end()), s.vertices.end());
  auto local = [&](int v) {
    return static_cast<std::uint32_t>(std::lower_bound(s.vertices.begin(), s.vertices.end(), static_cast<std::uint32_t>(v)) -
                                      s.vertices.begin());
  };
  for (auto v : s.vertices) s.points.push_back(to_eigen(mesh.point(mesh.vertex_handle(static_cast<int>(v)))));
  s.vertex_area.assign(s.points.size(), 0);
  Vec3 lo = s.points.front(), hi = lo;
  for (const auto& q : s.points) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  s.diagonal = (hi - lo).norm();
  for (auto f : info.faces) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto v : mesh.fv_range(mesh.face_handle(static_cast<int>(f)))) t[k++] = local(v.idx());
    const double a = 0.5 * (s.points[t[1]] - s.points[t[0]]).cross(s.points[t[2]] - s.points[t[0]]).norm();
    for (auto v : t) {
      s.triangles.push_back(v);
      s.vertex_area[v] += a / 3;
    }
    s.area += a;
  }
  // Sides: runs of curves between corners.
  double total = 0;
  const std::vector<std::uint32_t>& corners = shape.corners;
  for (const auto& loop : info.loops) {
    ++s.loops;
    std::size_t first = 0;  // a use starting at a corner, if any
    bool any = false;
    for (std::size_t i = 0; i < loop.size() && !any; ++i) {
      const auto& vs = p.curves[loop[i].curve].vertices;
      const std::uint32_t start = loop[i].reversed ? vs.back() : vs.front();
      if (std::find(corners.begin(), corners.end(), start) != corners.end()) {
        first = i;
        any = true;
      }
    }
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const auto& use = loop[(first + k) % loop.size()];
      const auto& vs = p.curves[use.curve].vertices;
      const std::uint32_t start = use.reversed ? vs.back() : vs.front();
      if (k == 0 || std::find(corners.begin(), corners.end(), start) != corners.end()) {
        ++s.uses;
        s.relative_lengths.push_back(0);
      }
      s.relative_lengths.back() += p.curves[use.curve].length;
      total += p.curves[use.curve].length;
    }
  }
  for (auto& l : s.relative_lengths) l = total > 0 ? l / total : 0;
  std::sort(s.relative_lengths.begin(), s.relative_lengths.end());
  // Area-weighted PCA.
  double w = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    s.centroid += s.vertex_area[i] * s.points[i];
    w += s.vertex_area[i];
  }
  if (w <= 0) return s;
  s.centroid /= w;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Vec3 d = s.points[i] - s.centroid;
    cov += s.vertex_area[i] * d * d.transpose();
  }
  cov /= w;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  for (int k = 0; k < 3; ++k) {  // ascending -> descending
    s.lambda[k] = std::max(0.0, eig.eigenvalues()[2 - k]);
    s.frame.col(k) = eig.eigenvectors().col(2 - k);
  }
  if (s.frame.determinant() < 0) s.frame.col(2) = -s.frame.col(2);
  return s;
}

bool signatures_match(const Shape& a, const Shape& b, const RepeatOptions& o) {
  if (a.loops != b.loops || a.uses != b.uses || a.points.size() < 3 || b.points.size() < 3) return false;
  if (std::abs(a.area - b.area) > o.area_tolerance * std::max(a.area, b.area)) return false;
  for (std::size_t i = 0; i < a.relative_lengths.size(); ++i)
    if (std::abs(a.relative_lengths[i] - b.relative_lengths[i]) > o.length_tolerance) return false;
  if (a.lambda[0] <= 0 || b.lambda[0] <= 0) return false;
  for (int k = 1; k < 3; ++k)
    if (std::abs(a.lambda[k] / a.lambda[0] - b.lambda[k] / b.lambda[0]) > o.pca_tolerance) return false;
  return true;
}

const TriangleBVH& bvh_of(Shape& s) {
  std::call_once(*s.bvh_once, [&] { s.bvh = std::make_unique<TriangleBVH>(s.points, s.triangles); });
  return *s.bvh;
}

// The 24 rotations that permute and flip the coordinate axes.
std::vector<Eigen::Matrix3d> axis_rotations() {
  std::vector<Eigen::Matrix3d> out;
  std::array<int, 3> perm{0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
      for (int r = 0; r < 3; ++r) q(r, perm[r]) = (signs >> r) & 1 ? -1.0 : 1.0;
      if (q.determinant() > 0) out.push_back(q);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return out;
}

struct Rigid {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  double rms = std::numeric_limits<double>::infinity();
};

// ICP of `samples` (instance points) onto the target surface. `hints` (one per sample, or empty to
// start) carries each sample's last closest triangle between passes and calls: it only speeds the
// queries up (TriangleBVH's hinted query gives the unhinted result).
// With converged > 0 it stops after a pass that lowered the RMS by less than that fraction.
Rigid icp(const std::vector<Vec3>& samples, const TriangleBVH& target, Rigid x, int iterations,
          std::vector<std::optional<std::uint32_t>>* hints, double converged = 0) {
  const long n = static_cast<long>(samples.size());
  hints->resize(samples.size());
  Eigen::Matrix3Xd src(3, n), dst(3, n);
  for (long i = 0; i < n; ++i) src.col(i) = samples[static_cast<std::size_t>(i)];
  for (int it = 0; it <= iterations; ++it) {
    double sum = 0;
    for (long i = 0; i < n; ++i) {
      auto& hint = (*hints)[static_cast<std::size_t>(i)];
      const ClosestPoint cp = target.closest_point(x.r * src.col(i) + x.t, hint);
      hint = cp.triangle;
      dst.col(i) = cp.point;
      sum += cp.squared_distance;
    }
    const double previous = x.rms;
    x.rms = std::sqrt(sum / static_cast<double>(n));
    if (it == iterations || (converged > 0 && it > 0 && x.rms >= (1 - converged) * previous)) break;
    const Eigen::Matrix4d m = Eigen::umeyama(src, dst, false);
    x.r = m.topLeftCorner<3, 3>();
    x.t = m.topRightCorner<3, 1>();
  }
  return x;
}

// Lowest non-zero eigenvalues of the cotangent Laplacian (L x = λ M x), by shifted subspace
// iteration with a Rayleigh-Ritz step; deterministic start vectors.
std::vector<double> laplace_spectrum(const Shape& s, int k) {
  const int n = static_cast<int>(s.points.size());
  const int want = std::min(k + 1, n);  // including the zero eigenvalue
  std::vector<Eigen::Triplet<double>> trip;
  for (std::size_t f = 0; f + 2 < s.triangles.size(); f += 3) {
    for (int c = 0; c < 3; ++c) {
      const auto i = s.triangles[f + static_cast<std::size_t>(c)];
      const auto j = s.triangles[f + static_cast<std::size_t>((c + 1) % 3)];
      const auto o = s.triangles[f + static_cast<std::size_t>((c + 2) % 3)];
      const Vec3 u = s.points[i] - s.points[o], v = s.points[j] - s.points[o];
      const double cr = u.cross(v).norm();
      if (cr <= 0) continue;
      const double w = 0.5 * u.dot(v) / cr;
      trip.emplace_back(static_cast<int>(i), static_cast<int>(j), -w);
      trip.emplace_back(static_cast<int>(j), static_cast<int>(i), -w);
      trip.emplace_back(static_cast<int>(i), static_cast<int>(i), w);
      trip.emplace_back(static_cast<int>(j), static_cast<int>(j), w);
    }
  }
  Eigen::SparseMatrix<double> lap(n, n);
  lap.setFromTriplets(trip.begin(), trip.end());
  Eigen::VectorXd mass(n);
  for (int i = 0; i < n; ++i) mass[i] = std::max(s.vertex_area[static_cast<std::size_t>(i)], 1e-300);
  const int p = std::min(n, 2 * want + 2);
  std::vector<double> out;
  if (n <= 64 || p == n) {  // small: dense generalized problem
    Eigen::MatrixXd dense(lap);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(dense, Eigen::MatrixXd(mass.asDiagonal()));
    if (eig.info() != Eigen::Success) return {};
    for (int i = 1; i < want; ++i) out.push_back(eig.eigenvalues()[i]);
    return out;
  }
  const double shift = 1e-6 * lap.diagonal().sum() / mass.sum();
  Eigen::SparseMatrix<double> shifted = lap;
  for (int i = 0; i < n; ++i) shifted.coeffRef(i, i) += shift * mass[i];
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(shifted);
  if (solver.info() != Eigen::Success) return {};  // no spectrum: the check rejects
  Eigen::MatrixXd x(n, p);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (int c = 0; c < p; ++c)
    for (int i = 0; i < n; ++i) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      x(i, c) = static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
    }
  Eigen::VectorXd values;
  for (int it = 0; it < 40; ++it) {
    const Eigen::MatrixXd solved = solver.solve(mass.asDiagonal() * x);
    const Eigen::MatrixXd y = Eigen::HouseholderQR<Eigen::MatrixXd>(solved).householderQ() * Eigen::MatrixXd::Identity(n, p);
    const Eigen::MatrixXd a = y.transpose() * (lap * y);
    const Eigen::MatrixXd b = y.transpose() * mass.asDiagonal() * y;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(a, b);
    if (eig.info() != Eigen::Success) return {};
    x = y * eig.eigenvectors();
    x.colwise().normalize();
    values = eig.eigenvalues();
  }
  for (int i = 1; i < want; ++i) out.push_back(values[i]);
  return out;
}

// Do the instance's triangles, moved by x, face the way the representative's nearest ones do?
// (at most 32 triangles, evenly strided; area-weighted vote of the normals' dot products).
bool same_orientation(Shape& rep, const Shape& inst, const Rigid& x) {
  const TriangleBVH& target = bvh_of(rep);
  const std::size_t n = inst.triangles.size() / 3;
  const std::size_t stride = std::max<std::size_t>(1, n / 32);
  double vote = 0;
  std::optional<std::uint32_t> hint;  // the previous centroid's triangle (speed only)
  for (std::size_t f = 0; f < n; f += stride) {
    const Vec3& a = inst.points[inst.triangles[3 * f]];
    const Vec3& b = inst.points[inst.triangles[3 * f + 1]];
    const Vec3& c = inst.points[inst.triangles[3 * f + 2]];
    const Vec3 normal = x.r * (b - a).cross(c - a);
    const ClosestPoint cp = target.closest_point(x.r * ((a + b + c) / 3) + x.t, hint);
    hint = cp.triangle;
    const std::size_t t = 3 * static_cast<std::size_t>(cp.triangle);
    const Vec3& p = rep.points[rep.triangles[t]];
    const Vec3 rep_normal = (rep.points[rep.triangles[t + 1]] - p).cross(rep.points[rep.triangles[t + 2]] - p);
    vote += normal.dot(rep_normal.normalized());
  }
  return vote > 0;
}

class RepeatFinder {
 public:
  RepeatFinder(const TriMesh& mesh, const Partition& p, const RepeatOptions& o, const RunContext& c)
      : mesh_(mesh), partition_(p), options_(o), context_(c), rotations_(axis_rotations()) {}

  RepeatResult run() {
    RepeatResult result;
    const std::size_t n = partition_.submeshes.size();
    shapes_.reserve(n);
    const ClassificationResult classes = classify_submeshes(mesh_, partition_, options_.corners);
    for (std::size_t s = 0; s < n; ++s)
      shapes_.push_back(make_shape(mesh_, partition_, partition_.submeshes[s], classes.submeshes[s]));
    // Blocks of submeshes: first each submesh of the block against the groups found before the
    // block, concurrently (a pair's result depends on the two shapes only), then serially in id
    // order, joining groups and trying the block's own new groups where the candidates are not
    // used up: the same groups as visiting the submeshes one by one, for any thread count.
    std::vector<RepeatGroup> groups;
    constexpr std::size_t kBlock = 64;
    for (std::size_t begin = 0; begin < n; begin += kBlock) {
      context_.throw_if_cancelled();
      const std::size_t end = std::min(n, begin + kBlock), known = groups.size();
      std::vector<Attempt> attempts(end - begin);
      tbb::parallel_for(begin, end, [&](std::size_t s) { attempts[s - begin] = attempt(groups, 0, known, s, Attempt{}); });
      for (std::size_t s = begin; s < end; ++s) {
        context_.throw_if_cancelled();
        Attempt a = std::move(attempts[s - begin]);
        if (!a.instance) a = attempt(groups, known, groups.size(), s, std::move(a));
        result.signature_matches += a.stats.signature_matches;
        result.alignments += a.stats.alignments;
        result.rejected_alignment += a.stats.rejected_alignment;
        result.rejected_spectrum += a.stats.rejected_spectrum;
        if (a.instance) {
          a.instance->submesh = static_cast<int>(s);
          groups[a.group].instances.push_back(std::move(*a.instance));
        } else {
          groups.emplace_back();
          groups.back().representative = static_cast<int>(s);
        }
      }
    }
    result.representative.assign(n, -1);
    for (auto& g : groups) {
      if (g.instances.empty()) continue;
      result.representative[static_cast<std::size_t>(g.representative)] = g.representative;
      for (const auto& inst : g.instances) result.representative[static_cast<std::size_t>(inst.submesh)] = g.representative;
      result.groups.push_back(std::move(g));
    }
    return result;
  }

 private:
  // Submesh s against groups [first, last), continuing `so_far` (its candidates tried, counts).
  struct Attempt {
    std::size_t tried = 0;
    std::size_t group = 0;                   // the group joined, when instance is set
    std::optional<RepeatInstance> instance;
    RepeatResult stats;                      // only the counts
  };
  Attempt attempt(const std::vector<RepeatGroup>& groups, std::size_t first, std::size_t last, std::size_t s,
                  Attempt so_far) {
    for (std::size_t g = first; g < last && so_far.tried < options_.max_candidates; ++g) {
      Shape& rep = shapes_[static_cast<std::size_t>(groups[g].representative)];
      if (!signatures_match(rep, shapes_[s], options_)) continue;
      ++so_far.stats.signature_matches;
      ++so_far.tried;
      ++so_far.stats.alignments;
      so_far.instance = confirm(rep, shapes_[s], &so_far.stats);
      if (so_far.instance) {
        so_far.group = g;
        break;
      }
    }
    return so_far;
  }

  std::optional<RepeatInstance> confirm(Shape& rep, Shape& inst, RepeatResult* stats) {
    const TriangleBVH& target = bvh_of(rep);
    std::vector<Vec3> samples;
    const std::size_t stride = std::max<std::size_t>(1, inst.points.size() / std::max<std::size_t>(1, options_.max_samples));
    for (std::size_t i = 0; i < inst.points.size(); i += stride) samples.push_back(inst.points[i]);
    // The 24 starts on a sparser subset (a quarter of the samples, at least 32).
    std::vector<Vec3> coarse;
    const std::size_t coarse_stride = std::max<std::size_t>(1, samples.size() / std::max<std::size_t>(32, samples.size() / 4));
    for (std::size_t i = 0; i < samples.size(); i += coarse_stride) coarse.push_back(samples[i]);
    Rigid best;
    std::vector<std::optional<std::uint32_t>> coarse_hints, hints;  // closest triangles (speed only)
    std::vector<Rigid> starts;
    for (const auto& q : rotations_) {
      Rigid start;
      start.r = rep.frame * q * inst.frame.transpose();
      start.t = rep.centroid - start.r * inst.centroid;
      starts.push_back(start);
    }
    // With an early exit, the starts are refined in the order of their RMS before any ICP step
    // (ties by index) and the search stops at the first oriented one clearly below the bound.
    std::vector<std::size_t> order(starts.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    const double exit_rms = options_.start_exit_rms * options_.max_alignment_error * rep.diagonal;
    if (exit_rms > 0) {
      std::vector<double> initial(starts.size());
      for (std::size_t k = 0; k < starts.size(); ++k) initial[k] = icp(coarse, target, starts[k], 0, &coarse_hints).rms;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return initial[a] < initial[b]; });
      if (options_.refined_starts > 0 && order.size() > options_.refined_starts) order.resize(options_.refined_starts);
    }
    for (const std::size_t k : order) {
      const Rigid r = icp(coarse, target, starts[k], options_.coarse_iterations, &coarse_hints, options_.converged_rms_ratio);
      // Submeshes are oriented: a motion that lays the instance on the representative's back
      // (a flat part turned over) is not a repeat of it.
      if (r.rms < best.rms && same_orientation(rep, inst, r)) best = r;  // ties keep the earlier start
      if (exit_rms > 0 && best.rms <= exit_rms) break;
    }
    if (!std::isfinite(best.rms)) {
      ++stats->rejected_alignment;
      return std::nullopt;
    }
    best = icp(samples, target, best, options_.fine_iterations, &hints, options_.converged_rms_ratio);
    if (!same_orientation(rep, inst, best)) {
      ++stats->rejected_alignment;
      return std::nullopt;
    }
    // Two-sided maximum distance, all vertices (or error_samples of them). The maximum does not
    // depend on the visiting order, so the strided vertices go first and the pass stops as soon
    // as the error is over the bound (the pair is rejected whatever the other vertices give).
    auto over = [&](double worst) { return rep.diagonal > 0 && worst / rep.diagonal > options_.max_alignment_error; };
    auto reject = [&]() {
      ++stats->rejected_alignment;
      return std::nullopt;
    };
    double worst = 0;
    RepeatInstance out;
    out.rotation = best.r;
    out.translation = best.t;
    out.matched.assign(inst.points.size(), 0);
    std::optional<std::uint32_t> hint;
    auto forward = [&](std::size_t i) {
      const ClosestPoint cp = target.closest_point(best.r * inst.points[i] + best.t, hint);
      hint = cp.triangle;
      worst = std::max(worst, std::sqrt(cp.squared_distance));
      std::uint32_t nearest = rep.triangles[3 * cp.triangle];
      double nd = std::numeric_limits<double>::infinity();
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t v = rep.triangles[3 * cp.triangle + static_cast<std::uint32_t>(c)];
        const double d = (rep.points[v] - cp.point).squaredNorm();
        if (d < nd) {
          nd = d;
          nearest = v;
        }
      }
      out.matched[i] = rep.vertices[nearest];
    };
    // With error_samples, every `every`-th vertex besides the ICP samples (every == 1: all).
    auto every_of = [&](std::size_t n) {
      return options_.error_samples == 0 || n <= options_.error_samples ? std::size_t{1} : n / options_.error_samples;
    };
    const std::size_t n_inst = inst.points.size(), inst_every = every_of(n_inst);
    for (std::size_t i = 0; i < n_inst; i += stride) forward(i);
    if (over(worst)) return reject();
    for (std::size_t i = 0; i < n_inst; ++i) {
      if (i % stride == 0 || i % inst_every != 0) continue;
      forward(i);
      if ((i & 63) == 0 && over(worst)) return reject();
    }
    if (over(worst)) return reject();
    const TriangleBVH& back = bvh_of(inst);
    const Eigen::Matrix3d rt = best.r.transpose();
    hint.reset();
    const std::size_t n_rep = rep.points.size();
    const std::size_t rep_stride = std::max<std::size_t>(1, n_rep / std::max<std::size_t>(1, options_.max_samples));
    const std::size_t rep_every = every_of(n_rep);
    auto backward = [&](std::size_t i) {
      const ClosestPoint cp = back.closest_point(rt * (rep.points[i] - best.t), hint);
      hint = cp.triangle;
      worst = std::max(worst, std::sqrt(cp.squared_distance));
    };
    for (std::size_t i = 0; i < n_rep; i += rep_stride) backward(i);
    if (over(worst)) return reject();
    for (std::size_t i = 0; i < n_rep; ++i) {
      if (i % rep_stride == 0 || i % rep_every != 0) continue;
      backward(i);
      if ((i & 63) == 0 && over(worst)) return reject();
    }
    if (inst_every == 1) {
      out.vertices = inst.vertices;
    } else {  // the measured vertices only
      std::vector<std::uint32_t> matched;
      for (std::size_t i = 0; i < n_inst; ++i)
        if (i % stride == 0 || i % inst_every == 0) {
          out.vertices.push_back(inst.vertices[i]);
          matched.push_back(out.matched[i]);
        }
      out.matched = std::move(matched);
    }
    out.error = rep.diagonal > 0 ? worst / rep.diagonal : 0;
    if (out.error > options_.max_alignment_error) {
      ++stats->rejected_alignment;
      return std::nullopt;
    }
    if (options_.spectrum_size > 0) {
      std::call_once(*rep.spectrum_once, [&] { rep.spectrum = laplace_spectrum(rep, options_.spectrum_size); });
      std::call_once(*inst.spectrum_once, [&] { inst.spectrum = laplace_spectrum(inst, options_.spectrum_size); });
      const auto& a = *rep.spectrum;
      const auto& b = *inst.spectrum;
      for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        const double scale = std::max(std::abs(a[i]), std::abs(b[i]));
        if (scale > 0) out.spectrum_difference = std::max(out.spectrum_difference, std::abs(a[i] - b[i]) / scale);
      }
      if (a.empty() || a.size() != b.size() || out.spectrum_difference > options_.spectrum_tolerance) {
        ++stats->rejected_spectrum;
        return std::nullopt;
      }
    }
    return out;
  }

  const TriMesh& mesh_;
  const Partition& partition_;
  RepeatOptions options_;
  const RunContext& context_;
  std::vector<Eigen::Matrix3d> rotations_;
  std::vector<Shape> shapes_;
};

}  // namespace

RepeatResult find_repeats(const TriMesh& mesh, const Partition& partition, const RepeatOptions& options,
                          const RunContext& context) {
  return RepeatFinder(mesh, partition, options, context).run();
}

std::optional<std::vector<std::pair<std::uint32_t, std::uint32_t>>> corresponding_curves(
    const TriMesh& mesh, const Partition& partition, int representative, const RepeatInstance& instance,
    const CurveCorrespondenceOptions& options) {
  const auto n = static_cast<int>(partition.submeshes.size());
  if (representative < 0 || representative >= n || instance.submesh < 0 || instance.submesh >= n ||
      !(options.distance > 0))
    return std::nullopt;
  auto curves_of = [&](int s) {
    std::vector<std::uint32_t> out;
    for (const auto& loop : partition.submeshes[static_cast<std::size_t>(s)].loops)
      for (const auto& use : loop)
        if (std::find(out.begin(), out.end(), use.curve) == out.end()) out.push_back(use.curve);
    return out;
  };
  auto point = [&](std::uint32_t v) { return to_eigen(mesh.point(mesh.vertex_handle(static_cast<int>(v)))); };
  // Largest distance from the points to the polyline of curve c.
  auto distance_to = [&](const std::vector<Vec3>& points, std::uint32_t c) {
    const auto& vs = partition.curves[c].vertices;
    double worst = 0;
    for (const auto& p : points) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i + 1 < vs.size(); ++i) {
        const Vec3 a = point(vs[i]), ab = point(vs[i + 1]) - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, (a + t * ab - p).norm());
      }
      if (vs.size() == 1) best = (point(vs[0]) - p).norm();
      worst = std::max(worst, best);
    }
    return worst;
  };
  const std::vector<std::uint32_t> rep_curves = curves_of(representative), inst_curves = curves_of(instance.submesh);
  if (rep_curves.size() != inst_curves.size()) return std::nullopt;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  std::vector<bool> taken(rep_curves.size(), false);
  for (auto c : inst_curves) {
    const auto& vs = partition.curves[c].vertices;
    std::vector<Vec3> moved;
    const std::size_t stride = std::max<std::size_t>(1, vs.size() / 16);
    for (std::size_t i = 0; i < vs.size(); i += stride) moved.push_back(instance.rotation * point(vs[i]) + instance.translation);
    moved.push_back(instance.rotation * point(vs.back()) + instance.translation);
    std::optional<std::size_t> found;
    double best = options.distance;
    for (std::size_t j = 0; j < rep_curves.size(); ++j) {
      const Curve& rc = partition.curves[rep_curves[j]];
      const double la = rc.length, lb = partition.curves[c].length;
      if (std::abs(la - lb) > options.length_tolerance * std::max(la, lb)) continue;
      const double d = distance_to(moved, rep_curves[j]);
      if (d <= best) {
        best = d;
        found = j;
      }
    }
    if (!found || taken[*found]) return std::nullopt;
    taken[*found] = true;
    out.emplace_back(rep_curves[*found], c);
  }
  return out;
}

}  // namespace dcquad
