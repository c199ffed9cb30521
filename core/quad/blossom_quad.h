#pragma once
// Blossom-Quad recombination (Remacle et al., "Blossom-Quad: a non-uniform quadrilateral mesh
// generator using a minimum-cost perfect-matching algorithm", IJNME 2012): triangles sharing an
// interior edge are paired by a maximum-weight matching on the triangle adjacency graph (LEMON's
// MaxWeightedMatching, exact). By default (PairingPriority::kPairsFirst) the matching has the most
// pairs the candidates allow and, among those, the highest quality sum; kWeighted instead sums a
// base term per pair and the quality of the quad it makes: eta = max(0, 1 - (2/pi) max_k
// |pi/2 - alpha_k|), alpha_k its corner angles. Non-convex pairs, and pairs below min_quality,
// are not candidates. A pair that would leave an interior vertex with only two polygons (a
// valence-2 vertex after refinement), or a boundary vertex wider than min_corner_split_deg with
// only one, stops being a candidate and the matching
// runs again (bounded rounds); what is still left then is split back. Unpaired triangles are
// returned as triangles. Towards Remacle's perfect matching, the triangulation's connectivity is
// changed before and after the matching (vertex positions never):
//  - an interior vertex of degree 3 (the deviation refinement of a coarse mesh inserts them; all
//    pairs of its triangles are reflex there) gets degree 4 by flipping an opposite edge;
//  - where triangles stay unpaired, the interior edges around them (two rings) are flipped, one
//    at a time and then two at a time, and a flip is kept only if the recombination of the
//    flipped mesh leaves fewer triangles (bounded work per mesh).
// A flip is refused if a new triangle is folded or has a corner under 10 degrees. An odd
// triangle count keeps at least one triangle (see the full-quad split). recombine_regions()
// then re-tiles small regions around the triangles left (below).
// Thread-safety: re-entrant; no global state; deterministic (edge order).

#include <cstdint>
#include <functional>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace dcquad {

// What the matching maximises. kWeighted is the default: on t13_data kPairsFirst leaves 1.8 %
// instead of 2.4 % of the coarse triangles but raises the final angle RSD from 0.255 to 0.270
// (and templates then lose to no templates there); on cheese both leave 10.0 %.
enum class PairingPriority {
  kPairsFirst,  // the most pairs (fewest triangles), then the highest sum of quad quality
  kWeighted,    // pair_weight per pair + quality_weight x eta, summed (a long augmenting path
                // through good quads may then lose to leaving two triangles)
};

struct BlossomQuadOptions {
  int pair_weight = 1000;     // weight of any pairing (kWeighted), so that more pairs win over fewer
  int quality_weight = 1000;  // added weight x eta of the quad
  PairingPriority priority = PairingPriority::kWeighted;
  double min_quality = 0.0;   // pairs whose quad has eta below this are not candidates, in [0, 1)
  double min_corner_split_deg = 150;  // boundary vertices with a wider angle keep 2+ polygons
  // Re-quadrangulation of the regions around the triangles left (two triangles and the quads of a
  // dual path between them, at most this many quads; 0: off), kept when its worst quad has at
  // least region_min_quality (eta, in (0, 1]).
  int max_region_quads = 3;
  double region_min_quality = 0.3;
};

struct BlossomQuadResult {
  // Polygons over the input mesh's vertex indices, oriented as the input, tiling the surface of
  // the input's (possibly flipped) triangulation, same boundary edges: quads, then the unpaired
  // triangles, each in face order of the flipped triangulation.
  std::vector<std::vector<std::uint32_t>> polygons;
  std::size_t quads = 0;
  std::size_t triangles = 0;
  double mean_quad_quality = 0;
  std::size_t flips = 0;            // edges flipped (degree-3 vertices and the search) and kept
  std::size_t forbidden_pairs = 0;  // pairs refused after they starved a vertex (matched again)
  std::size_t split_back = 0;       // pairs split back after the last matching
  std::size_t region_pairs = 0;     // pairs of triangles removed by recombine_regions()
  std::size_t polygon_pairs = 0;    // pairs of triangles removed by retile_polygon()
};

// Quality eta in [0, 1] of the quad (a, b, c, d); 0 for a non-convex or degenerate quad.
double quad_quality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// \pre mesh is a triangle mesh without deleted elements.
BlossomQuadResult blossom_quad(const TriMesh& mesh, const BlossomQuadOptions& options = {});

// The closest point of the surface to a point (for new vertices).
using ProjectToSurface = std::function<Vec3(const Vec3&)>;

// Re-quadrangulation of small regions around the triangles that blossom_quad(mesh) left in
// `recombined` (issue 7): a region is two unpaired triangles and the quads of a shortest dual path
// between them (at most options.max_region_quads quads), or two adjacent triangles and a quad
// beside them, with all its vertices on its boundary, a polygon of 2k + 4 vertices for k quads.
// It is re-tiled by the quadrangulation of that polygon (no new vertex; a dynamic program over its
// diagonals) with the best worst quad, then the best quality sum; or, when it has none and the
// polygon has 6 or 8 vertices, by a star of quads around a new vertex at its centroid, projected
// by `project` (empty: no star). A re-tiling is kept when its worst quad has eta at least
// options.region_min_quality, every quad faces the normals at its corners, no new edge doubles
// one outside the region, and no vertex is left with fewer polygons than blossom_quad requires.
// Updates recombined (polygons, quads then triangles; counts; mean quality; region_pairs) and
// returns the new vertices, which the polygons number mesh.n_vertices(), mesh.n_vertices() + 1, ...
// Deterministic (polygon order).
std::vector<Vec3> recombine_regions(const TriMesh& mesh, BlossomQuadResult& recombined,
                                    const BlossomQuadOptions& options, const ProjectToSurface& project);

// The surface near a point: its closest point and the (not necessarily unit) normal there.
struct SurfaceSample {
  Vec3 point;
  Vec3 normal;
};
using SurfaceQuery = std::function<SurfaceSample(const Vec3&)>;

// Re-tiling of a coarse mesh without interior vertex (issue 7: the strips of counter's helical
// thread flanks, whose zig-zag triangulation between two sides of different spacing pairs into
// twisted quads). Such a mesh is a triangulation of its boundary polygon by diagonals, and every
// tiling of that polygon by quads and triangles over its own vertices is a re-triangulation plus
// a pairing: a dynamic program over the polygon's chords (O(n^4) in the worst case, pruned by the
// valid chords) finds the one with the fewest triangles, then the highest quality sum. A chord is
// valid when it is an edge of `mesh`, or it is at most max_chord_factor x the longest edge of
// `mesh` long and its quarter points lie within max_deviation of the surface; a new triangle must
// face the surface normal at its centroid, a quad have eta >= region_min_quality and face the
// surface normals at its centroid and corners, both with the centroid within max_deviation; a
// boundary vertex that needs two polygons (wider than min_corner_split_deg) is never left with
// one. Runs when `mesh` is a disc whose vertices all lie on its one boundary loop of at most
// kMaxTilingPolygon vertices and `recombined` (its blossom_quad() result) leaves more triangles
// than the parity asks; when the tiling leaves fewer triangles it replaces `recombined` (polygons
// over the same vertices: quads, then triangles; counts; polygon_pairs; mean quality) and returns
// true; otherwise recombined is unchanged. (A variant with one new vertex at the polygon's
// centroid, spokes and one face per sector, left the tray's tiny CAD faces as they were after
// recombine_regions(): removed.) Deterministic; re-entrant.
constexpr std::size_t kMaxTilingPolygon = 160;
bool retile_polygon(const TriMesh& mesh, BlossomQuadResult& recombined, const BlossomQuadOptions& options,
                    const SurfaceQuery& surface, double max_deviation, double max_chord_factor = 1.5);

}  // namespace dcquad
