#pragma once
// Quality metrics of a (quad) mesh: what `dcquad metrics` prints and the job report's `quality`.
// Definitions follow ../shared/notes/peers.md so figures compare with the peers':
//   - angle RSD = std/mean of all quad corner angles (a reflex corner counts as 360° - angle);
//   - scaled Jacobian of a quad = min over corners of ((e_next x e_prev) . n)/(|e_next||e_prev|),
//     n the unit normal of the cross product of the diagonals; <= 0 is a folded corner;
//   - singularities = interior (non-boundary) manifold vertices whose valence != 4;
//   - Hausdorff = two-sided, from area-weighted samples with exact point-to-triangle distances,
//     divided by the reference's bounding-box diagonal.
// Works on any soup, including non-manifold ones. Deterministic for a given seed.
// Thread-safety: re-entrant; no global state.

#include <array>
#include <cstdint>
#include <optional>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct QualityOptions {
  std::uint64_t seed = 1;                  // seed of the Hausdorff sampling (std::mt19937_64)
  std::size_t hausdorff_samples = 200000;  // samples on each of the two meshes (>= 1000; checked
                                           // when a reference is given)
};

struct ScalarStats {
  double min = 0, mean = 0, max = 0;
};

struct QualityReport {
  // Element counts. `vertices` counts every point of the soup; `unreferenced_vertices` those no
  // face (of degree >= 3) uses. `other_polygons` includes faces of degree < 3, which count only
  // here and in degenerate_faces: every other figure ignores them.
  std::size_t vertices = 0, faces = 0, quads = 0, triangles = 0, other_polygons = 0;
  std::size_t unreferenced_vertices = 0;
  double quad_fraction = 0;  // quads / faces
  // Topology. Edges are unordered vertex pairs of consecutive face corners (a collapsed pair u,u is none).
  std::size_t boundary_edges = 0;  // edges used by exactly one face
  std::size_t boundary_loops = 0;  // connected components of the boundary-edge graph
  std::size_t non_manifold_edges = 0;     // edges used by 3+ faces
  std::size_t non_manifold_vertices = 0;  // vertices whose incident faces form 2+ fans (faces
                                          // linked through edges used exactly twice)
  std::size_t degenerate_faces = 0;       // degree < 3, repeated vertex, or zero area (area below
                                          // 1e-12 x the sum of squared edge lengths)
  std::size_t components = 0;             // connected through faces (unreferenced vertices ignored)
  bool orientation_consistent = true;     // no directed edge used twice
  long long euler_characteristic = 0;     // V - E + F over referenced vertices
  // Quad shape (degrees). A corner angle is in [0, 360): the 3D angle between the corner's edges,
  // or 360 minus it when (e_next x e_prev) . n < 0 (n as for the scaled Jacobian). A corner with
  // a zero-length edge has angle 0 and Jacobian 0; so does every corner of a quad whose
  // diagonals are parallel (no normal). All stats are 0 when there is no quad.
  ScalarStats corner_angle_deg;
  double angle_rsd = 0;  // population std / mean of all corner angles
  ScalarStats scaled_jacobian;
  double sj_below_0_3 = 0;   // fraction of quads with SJ < 0.3
  double sj_below_0 = 0;     // fraction of quads with SJ < 0
  std::array<std::size_t, 10> sj_histogram{};  // bins of width 0.2 over [-1, 1]
  // Vertex valence (number of incident edges) of interior manifold vertices: one fan, on no
  // boundary and no non-manifold edge. Index = valence, last bin = "this or more".
  std::array<std::size_t, 13> valence_histogram{};
  std::size_t singularities = 0;  // interior manifold vertices with valence != 4
  ScalarStats edge_length;  // over unique edges
  // With a reference: distances divided by the reference's bounding-box diagonal. hausdorff is
  // the larger one-sided maximum over the area-weighted samples and every referenced vertex;
  // mean_distance averages the two one-sided means over the samples (vertices are not
  // area-weighted, so they enter only the maximum). Unset without a reference, or when either
  // mesh has zero area.
  std::optional<double> hausdorff;
  std::optional<double> mean_distance;
};

// Derived verdicts used by the report and the CLI.
inline bool is_closed(const QualityReport& r) { return r.faces > 0 && r.boundary_edges == 0; }
inline bool is_manifold(const QualityReport& r) {
  return r.non_manifold_edges == 0 && r.non_manifold_vertices == 0;
}

// `reference` (optional) is the surface the mesh should approximate, usually the input.
// \throw Error(kInvalidInput) if an index or a face offset is out of range, a referenced
//        coordinate is not finite, or (with a reference) hausdorff_samples < 1000.
QualityReport compute_quality(const IndexedMesh& mesh, const IndexedMesh* reference = nullptr,
                              const QualityOptions& options = {});

}  // namespace dcquad
