#pragma once
// Operations on a per-face labelling of a triangle mesh, shared by the SDF, proxy and balance
// stages: split labels into edge-connected regions, merge small regions into a neighbour, and
// smooth the cut boundaries between regions (each face may move to the label that shortens the
// cut through it). All are deterministic: faces are visited in index order, ties go to the lower
// label. Labels are #F ints >= 0; results are renumbered 0..count-1 in order of each region's
// lowest face.
// Thread-safety: re-entrant; no global state.

#include <cstddef>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace dcquad {

struct LabelRegions {
  std::vector<int> face_label;  // #F region id per face, 0..count-1
  int count = 0;
};

// Every edge-connected component of every label becomes its own region.
// \pre face_label.size() == mesh.n_faces(), labels >= 0 (\throw Error(kInvalidInput) otherwise).
LabelRegions connected_regions(const TriMesh& mesh, const std::vector<int>& face_label);

struct SmallRegionOptions {
  double min_area = 0;          // regions with less area are merged (input units^2; 0: none by area)
  std::size_t min_faces = 0;    // regions with fewer faces are merged (0: none by count)
};

// Connected regions first, then each region below a minimum (smallest first) joins the edge-adjacent
// region it shares the longest boundary with; a region with no neighbour stays. Returns the
// connected, renumbered labels.
// \pre as connected_regions.
LabelRegions merge_small_regions(const TriMesh& mesh, const std::vector<int>& face_label,
                                 const SmallRegionOptions& options);

struct BoundarySmoothingOptions {
  int passes = 4;  // sweeps over the faces (0: no smoothing)
};

struct BoundarySmoothingResult {
  std::vector<int> face_label;  // smoothed labels (same ids as the input; regions may split: run
                                // connected_regions or merge_small_regions afterwards)
  std::size_t moved = 0;        // face moves made in all passes
};

// In each pass, in face order, a face on a cut moves to the label of one of its edge neighbours
// when that strictly shortens the total length of cut edges around it (a majority rule weighted
// by edge length; removes the spikes and zigzags left by label transfer). A face never moves off a
// label it is the last face of.
// \pre as connected_regions.
BoundarySmoothingResult smooth_label_boundaries(const TriMesh& mesh, std::vector<int> face_label,
                                                const BoundarySmoothingOptions& options = {});

struct IslandReassignment {
  std::vector<int> face_label;  // every label edge-connected; ids renumbered
  int count = 0;                // labels
  std::size_t islands = 0;      // label pieces that were reassigned
};

// Keeps each label's largest edge-connected piece (ties: the piece with the lowest face) and
// grows the kept pieces, breadth first in face order, over the faces of the other pieces (stray
// islands). A piece that no kept piece reaches (a mesh component made of islands only) becomes a
// label of its own. \pre as connected_regions.
IslandReassignment reassign_islands(const TriMesh& mesh, const std::vector<int>& face_label);

// Renumbers labels 0..count-1 in order of each label's lowest face (no connectivity split).
LabelRegions renumber_labels(const std::vector<int>& face_label);

}  // namespace dcquad
