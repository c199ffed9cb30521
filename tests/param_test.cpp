// Disc parameterisation (core/param/harmonic_map.h): bijectivity, linear precision of the
// mean-value weights, boundary placement, point location and the refusal of non-discs; the
// sparse SPD solve of harmonic systems against a dense Cholesky.
#include <cmath>
#include <map>
#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/param/harmonic_map.h"

namespace dcquad {
namespace {

// An n x n grid of the unit square in the z = 0 plane, optionally bent into a half cylinder,
// with the diagonal of each cell alternating (so that it is not symmetric by accident).
IndexedMesh grid(int n, bool bent) {
  IndexedMesh mesh;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      if (bent) {
        const double a = u * 3.14159265358979;
        mesh.points.emplace_back(std::cos(a), v, std::sin(a));
      } else {
        mesh.points.emplace_back(u, v, 0);
      }
    }
  }
  auto id = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if ((i + j) % 2 == 0) {
        mesh.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        mesh.add_face({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        mesh.add_face({id(i, j), id(i + 1, j), id(i, j + 1)});
        mesh.add_face({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  }
  return mesh;
}

TEST(DiscBoundaryLoop, IsOrderedWithTheMeshOnTheLeft) {
  const IndexedMesh mesh = grid(4, false);
  const auto loop = disc_boundary_loop(mesh);
  ASSERT_EQ(loop.size(), 16u);
  EXPECT_EQ(loop.front(), 0u);
  // Counter-clockwise in the plane: positive signed area of the polygon.
  double area = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec3 &a = mesh.points[loop[i]], &b = mesh.points[loop[(i + 1) % loop.size()]];
    area += 0.5 * (a.x() * b.y() - b.x() * a.y());
  }
  EXPECT_NEAR(area, 1.0, 1e-12);
}

TEST(ParameterizeDisc, CircleBoundaryHasNoFlippedTriangleOnABentPatch) {
  const IndexedMesh mesh = grid(12, true);
  const auto param = parameterize_disc(mesh);
  EXPECT_EQ(param.flipped_triangles, 0u);
  for (std::uint32_t v : param.boundary_loop) EXPECT_NEAR(param.uv[v].norm(), 1.0, 1e-12);
  for (const Vec2& p : param.uv) EXPECT_LE(p.norm(), 1.0 + 1e-12);
}

TEST(ParameterizeDisc, MeanValueWeightsReproduceAPlanarMeshFromItsBoundary) {
  IndexedMesh mesh = grid(8, false);
  // Move interior vertices off the regular grid: linear precision must still give them back.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  const auto loop = disc_boundary_loop(mesh);
  std::vector<bool> on_boundary(mesh.num_vertices(), false);
  for (std::uint32_t v : loop) on_boundary[v] = true;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    if (!on_boundary[v]) mesh.points[v] += Vec3(jitter(rng), jitter(rng), 0);
  }
  DiscParamOptions options;
  std::vector<Vec2> boundary;
  for (std::uint32_t v : loop) boundary.emplace_back(mesh.points[v].x(), mesh.points[v].y());
  options.boundary_uv = boundary;
  const auto param = parameterize_disc(mesh, options);
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_NEAR(param.uv[v].x(), mesh.points[v].x(), 1e-9) << v;
    EXPECT_NEAR(param.uv[v].y(), mesh.points[v].y(), 1e-9) << v;
  }
}

TEST(UvLocator, LiftsPointsBackToTheSurface) {
  const IndexedMesh mesh = grid(10, false);
  DiscParamOptions options;
  std::vector<Vec2> boundary;
  const auto loop = disc_boundary_loop(mesh);
  for (std::uint32_t v : loop) boundary.emplace_back(mesh.points[v].x(), mesh.points[v].y());
  options.boundary_uv = boundary;
  const auto param = parameterize_disc(mesh, options);
  const UvLocator locator(mesh, param.uv);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int k = 0; k < 500; ++k) {
    const Vec2 p(u01(rng), u01(rng));
    const auto where = locator.locate(p);
    ASSERT_TRUE(where.has_value()) << p.transpose();
    EXPECT_NEAR(where->barycentric.sum(), 1.0, 1e-12);
    EXPECT_GE(where->barycentric.minCoeff(), 0.0);
    const Vec3 q = locator.point(*where);
    EXPECT_NEAR(q.x(), p.x(), 1e-9);
    EXPECT_NEAR(q.y(), p.y(), 1e-9);
  }
  EXPECT_FALSE(locator.locate(Vec2(1.5, 0.5)).has_value());
  EXPECT_FALSE(locator.locate(Vec2(-0.01, 0.5)).has_value());
  const Vec3 nearest = locator.point(locator.locate_nearest(Vec2(1.5, 0.5)));
  EXPECT_NEAR(nearest.x(), 1.0, 1e-12);
  EXPECT_NEAR(nearest.y(), 0.5, 1e-12);
}

TEST(ParameterizeDisc, RefusesAnAnnulus) {
  // The grid with its centre cells removed: two boundary loops.
  const IndexedMesh full = grid(6, false);
  IndexedMesh annulus;
  annulus.points = full.points;
  for (std::size_t f = 0; f < full.num_faces(); ++f) {
    const std::uint32_t* t = full.face_begin(f);
    const Vec3 c = (full.points[t[0]] + full.points[t[1]] + full.points[t[2]]) / 3;
    if (std::abs(c.x() - 0.5) < 0.17 && std::abs(c.y() - 0.5) < 0.17) continue;
    annulus.add_face(t, t + 3);
  }
  try {
    parameterize_disc(annulus);
    FAIL() << "an annulus was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kTopology);
  }
}

TEST(ParameterizeDisc, RefusesABoundaryOfTheWrongSize) {
  const IndexedMesh mesh = grid(3, false);
  DiscParamOptions options;
  options.boundary_uv = std::vector<Vec2>(3, Vec2::Zero());
  EXPECT_THROW(parameterize_disc(mesh, options), Error);
}

// The Dirichlet graph Laplacian of a mesh over its interior vertices, with random positive edge
// weights: the matrix of a harmonic map, both triangles stored.
Eigen::SparseMatrix<double> random_dirichlet_laplacian(const IndexedMesh& mesh, std::mt19937& rng) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) ++directed[{mesh.face_begin(f)[k], mesh.face_begin(f)[(k + 1) % 3]}];
  std::vector<bool> boundary(mesh.num_vertices(), false);
  for (const auto& [e, count] : directed)
    if (!directed.count({e.second, e.first})) boundary[e.first] = boundary[e.second] = true;
  std::vector<int> unknown(mesh.num_vertices(), -1);
  int m = 0;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
    if (!boundary[v]) unknown[v] = m++;
  std::uniform_real_distribution<double> weight(0.1, 3.0);
  std::vector<Eigen::Triplet<double>> entries;
  for (const auto& [e, count] : directed) {
    if (e.first > e.second && directed.count({e.second, e.first})) continue;  // each edge once
    const double w = weight(rng);
    const int a = unknown[e.first], b = unknown[e.second];
    if (a >= 0) entries.emplace_back(a, a, w);
    if (b >= 0) entries.emplace_back(b, b, w);
    if (a >= 0 && b >= 0) {
      entries.emplace_back(a, b, -w);
      entries.emplace_back(b, a, -w);
    }
  }
  Eigen::SparseMatrix<double> a(m, m);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

TEST(SolveSpd, MatchesADenseCholeskyOnAHarmonicSystem) {
  std::mt19937 rng(7);
  const Eigen::SparseMatrix<double> a = random_dirichlet_laplacian(grid(14, true), rng);
  ASSERT_EQ(a.rows(), 13 * 13);
  std::uniform_real_distribution<double> value(-1, 1);
  Eigen::MatrixXd b(a.rows(), 2);
  for (Eigen::Index i = 0; i < b.rows(); ++i) b(i, 0) = value(rng), b(i, 1) = value(rng);
  const Eigen::MatrixXd x = solve_spd(a, b);
  const Eigen::MatrixXd dense = Eigen::MatrixXd(a).llt().solve(b);
  ASSERT_EQ(x.rows(), b.rows());
  ASSERT_EQ(x.cols(), 2);
  EXPECT_LT((x - dense).norm(), 1e-10 * dense.norm());
  EXPECT_LT((a * x - b).norm(), 1e-12 * b.norm());
}

TEST(SolveSpd, RefusesAnIndefiniteMatrixAndMismatchedSizes) {
  std::mt19937 rng(3);
  Eigen::SparseMatrix<double> a = random_dirichlet_laplacian(grid(5, false), rng);
  try {
    solve_spd(a, Eigen::MatrixXd::Ones(a.rows() + 1, 1));
    FAIL() << "a right-hand side of the wrong size was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  }
  a.coeffRef(2, 2) = -a.coeff(2, 2);
  try {
    solve_spd(a, Eigen::MatrixXd::Ones(a.rows(), 1));
    FAIL() << "an indefinite matrix was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kSolver);
  }
}

}  // namespace
}  // namespace dcquad
