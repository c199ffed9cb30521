#pragma once
// Parameterisation of a disc-shaped triangle mesh onto the plane, and the inverse lookup.
//
// parameterize_disc(): the boundary loop is fixed (by default on the unit circle, by arc length;
// or at positions the caller gives, e.g. a template's square), the interior is the solution of
// the discrete harmonic problem sum_j w_ij (u_j - u_i) = 0 with Floater's mean-value weights
// (Floater 2003), which are positive for every mesh, so the map is a bijection onto a convex
// boundary polygon (Tutte-Floater theorem). Cotangent weights are available as an option; they
// can be negative on obtuse triangles, so the result may fold (flipped_triangles counts it).
// One sparse LU solve (Eigen) per coordinate pair; deterministic; re-entrant, no global state.
//
// UvLocator: point location in the parameter domain (a uniform grid of triangle boxes), so that
// a point placed in uv can be lifted back to the surface by barycentric interpolation.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/SparseCore>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

using Vec2 = Eigen::Vector2d;

enum class HarmonicWeights {
  kMeanValue,  // Floater's mean-value weights: always positive, bijective on convex boundaries
  kCotangent,  // the cotangent Laplacian: conformal-like, may fold on obtuse triangles
};

struct DiscParamOptions {
  HarmonicWeights weights = HarmonicWeights::kMeanValue;
  // uv of the boundary loop's vertices, in the order of disc_boundary_loop(). Unset: the unit
  // circle, counter-clockwise, by arc length from the loop's first vertex.
  std::optional<std::vector<Vec2>> boundary_uv;
};

struct DiscParameterization {
  std::vector<Vec2> uv;                       // #V parameter position per vertex
  std::vector<std::uint32_t> boundary_loop;   // boundary vertices in order, the mesh on the left
  std::size_t flipped_triangles = 0;          // triangles with non-positive signed uv area
};

// The single boundary loop of a disc, in order with the mesh on the left (counter-clockwise seen
// from outside), starting at its lowest vertex id.
// \throw Error(kTopology) if the mesh has no boundary, or more than one boundary loop, or a
//        boundary vertex with two outgoing boundary edges; Error(kInvalidInput) on a non-triangle.
std::vector<std::uint32_t> disc_boundary_loop(const IndexedMesh& disc);

// \pre disc is an all-triangle, manifold, consistently oriented topological disc.
// \throw as disc_boundary_loop(); Error(kInvalidInput) if boundary_uv has the wrong size or a
//        non-finite value; Error(kSolver) if the linear system is singular (a disconnected mesh).
DiscParameterization parameterize_disc(const IndexedMesh& disc, const DiscParamOptions& options = {});

// solve_spd(): X with A X = B for a symmetric positive definite sparse A (the systems of
// harmonic maps: Dirichlet graph Laplacians with positive weights). A stores both triangles,
// compressed, column-major (CSC = CSR by symmetry); B is #A x k. Sparse Cholesky (Eigen
// SimplicialLLT) after Eigen's approximate minimum degree ordering, which is called on A's
// pattern directly: the AMDOrdering wrapper first rebuilds A + A^T, and that cost more than the
// factorisation on mesh Laplacians of 10^3..10^4 unknowns. `a` is taken by value (move it in:
// it is released before the factor is allocated). Deterministic, re-entrant.
// \pre a is symmetric (only its pattern's symmetry and its values are used, not checked).
// \throw Error(kInvalidInput) on mismatched sizes or an uncompressed a; Error(kSolver) if the
//        factorisation fails (a not positive definite) or the result is not finite.
Eigen::MatrixXd solve_spd(Eigen::SparseMatrix<double> a, const Eigen::MatrixXd& b);

// Where a uv point lies: a triangle and barycentric coordinates (summing to 1).
struct UvLocation {
  std::uint32_t face = 0;
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();
};

class UvLocator {
 public:
  // Keeps references to mesh and uv: both must outlive the locator. \pre all-triangle mesh.
  UvLocator(const IndexedMesh& mesh, const std::vector<Vec2>& uv);

  // The triangle containing p (within a relative tolerance), nullopt when p is outside the
  // domain. Among several candidates (p on an edge) the lowest face id wins: deterministic.
  std::optional<UvLocation> locate(const Vec2& p) const;
  // The nearest point of the domain to p (p itself when inside), as a location.
  UvLocation locate_nearest(const Vec2& p) const;
  // The surface point of a location (barycentric interpolation of the mesh's 3D points).
  Vec3 point(const UvLocation& location) const;

 private:
  const IndexedMesh& mesh_;
  const std::vector<Vec2>& uv_;
  Vec2 lo_, cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> cell_start_, cell_faces_;  // CSR: faces whose box meets each cell
};

}  // namespace dcquad
