#pragma once
// Mirror symmetry of a surface (issue 6, "--symmetry"; Zhang et al., sec. 5.2): the plane
// n.x = d, how far a mesh is from its reflection in it, a plane found automatically, and the two
// operations that make a quad mesh exactly mirror-symmetric — cut the input at the plane (keep
// one side), and glue a mesh of that side to its reflection along the plane.
//
// detect_mirror_plane tries the three planes through the area centroid normal to the principal
// axes of the area-weighted second moment (a mirror plane of a shape is normal to one of them) and
// returns them best first. The distance of a plane is the two-sided distance between the mesh and
// its reflection (compute_quality's Hausdorff and mean distance, core/metrics/quality.h: area-
// weighted samples and every vertex, over the bounding-box diagonal). Deterministic (fixed seed).
// Thread-safety: re-entrant (reads its inputs only).

#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct MirrorPlane {
  Vec3 normal = Vec3::UnitX();  // unit
  double offset = 0;            // d: the plane is normal . x = d
  double signed_distance(const Vec3& p) const { return normal.dot(p) - offset; }
  Vec3 reflect(const Vec3& p) const { return p - 2 * signed_distance(p) * normal; }
};

// From a, b, c, d (ax + by + cz = d). \throw Error(kInvalidInput) if (a, b, c) is zero or any is not finite.
// (Inline: the server's option decoding uses it without the geometry library.)
inline MirrorPlane mirror_plane_from_coefficients(double a, double b, double c, double d) {
  const Vec3 n(a, b, c);
  if (!n.allFinite() || !std::isfinite(d))
    throw Error(ErrorKind::kInvalidInput, "symmetry plane: a, b, c, d must be finite numbers");
  const double len = n.norm();
  if (!(len > 0)) throw Error(ErrorKind::kInvalidInput, "symmetry plane: (a, b, c) must not be zero");
  return {n / len, d / len};
}

struct ReflectionDistance {
  double mean = 0;       // mean distance, / bounding-box diagonal
  double hausdorff = 0;  // / bounding-box diagonal
};

// How far `mesh` (polygons fan-triangulated) is from its reflection in `plane`.
// \throw Error(kInvalidInput) if the mesh has no face of positive area.
ReflectionDistance reflection_distance(const IndexedMesh& mesh, const MirrorPlane& plane,
                                       std::size_t samples = 20000);

struct MirrorCandidate {
  MirrorPlane plane;
  ReflectionDistance distance;
};

// The three principal planes through the area centroid, by increasing mean distance.
// \throw Error(kInvalidInput) if the mesh has no face of positive area.
std::vector<MirrorCandidate> detect_mirror_plane(const IndexedMesh& mesh, std::size_t samples = 20000);

// The part of a triangle mesh on the positive side of the plane (signed distance >= 0): triangles
// that cross it are clipped (one new vertex per crossing edge, exactly on the plane), vertices
// within `snap` of it are first moved onto it (no slivers), triangles on the negative side or in
// the plane are dropped. The cut leaves open boundary edges on the plane. Vertices no kept
// triangle uses are dropped; the rest keep their order.
// \throw Error(kInvalidInput) if a face is not a triangle, or nothing is on the positive side;
// Error(kTopology) if the plane does not cut the mesh (nothing on the negative side either: there
// is nothing to mirror).
IndexedMesh cut_at_plane(const IndexedMesh& triangles, const MirrorPlane& plane, double snap);

// The open edges (used by one face) of `mesh` whose two ends lie within `tolerance` of the plane,
// as (smaller, larger) vertex pairs in increasing order.
std::vector<std::pair<std::uint32_t, std::uint32_t>> open_edges_on_plane(const IndexedMesh& mesh, const MirrorPlane& plane,
                                                                         double tolerance);

struct MirroredMesh {
  IndexedMesh mesh;                       // the half, then its reflection (orientation reversed)
  std::vector<std::uint32_t> source;      // per vertex of mesh: the vertex of the half it comes from
  std::vector<std::uint32_t> face_source; // per face: the face of the half it comes from
  std::size_t seam_vertices = 0;          // vertices on the plane shared by both halves
  std::size_t seam_edges = 0;
};

// Glues `half` (a mesh on the positive side whose open boundary edges within `tolerance` of the
// plane are its cut) to its reflection: the vertices of those seam edges are moved exactly onto
// the plane and shared, every other vertex is duplicated by reflection, and the reflected faces
// are reversed so that both halves are oriented alike. The result is exactly mirror-symmetric.
MirroredMesh mirror_and_glue(const IndexedMesh& half, const MirrorPlane& plane, double tolerance);

}  // namespace dcquad
