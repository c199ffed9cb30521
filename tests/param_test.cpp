// Disc parameterisation (core/param/harmonic_map.h): bijectivity, linear precision of the
// mean-value weights, boundary placement, point location and the refusal of non-discs.
#include <cmath>
#include <random>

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

}  // namespace
}  // namespace dcquad
