#pragma once
// Repeated submeshes: groups of submeshes with the same shape up to a rigid motion (Zhang et al.,
// sec. 3.1 and sec. 6 "Segmentation and analysis": cheap shape characteristics first, then a 1-1
// mapping; here the mapping is an explicit rigid alignment confirmed by a spectral check).
//
// 1. Signatures (cheap): same number of boundary loops and of boundary *sides* (the runs of curves
//    between two corners of classify.h, a loop without corners being one side: unlike partition
//    curves, sides do not depend on how the neighbours were cut); the sides' lengths relative to
//    the whole boundary, sorted, equal within length_tolerance; areas equal within a
//    relative area_tolerance; PCA aspect ratios λ2/λ1 and λ3/λ1 (area-weighted vertex covariance,
//    λ1 >= λ2 >= λ3) equal within pca_tolerance.
// 2. Alignment: the instance is moved onto the representative by PCA frames under each of the 24
//    proper axis permutations/sign flips, each start refined by coarse_iterations of ICP on a
//    quarter of the samples (closest points on the representative's triangles, Eigen::umeyama
//    without scaling); the start with the lowest RMS (or, with start_exit_rms, the first clearly
//    good one) is refined by fine_iterations on all samples.
//    The error is the two-sided maximum vertex-to-surface distance (all vertices, or error_samples
//    of them) over the representative's bounding-box diagonal; accepted when <=
//    max_alignment_error. Mirror images are not repeats.
// 3. Spectral check: the spectrum_size lowest non-zero eigenvalues of the cotangent
//    Laplace-Beltrami operator (lumped mass, Neumann boundary) agree within spectrum_tolerance
//    (relative), computed by shifted subspace iteration (SimplicialLDLT, 40 sweeps, Rayleigh-Ritz)
//    or densely below 65 vertices. It is intrinsic, so it rejects alignments of shapes that
//    differ in ways the alignment's error bound missed.
// Submeshes are visited in id order; each is compared with the representatives of the groups
// found so far (lowest id first, at most max_candidates that pass the signatures) and joins the
// first that it matches, else starts its own. The representative of a group is its lowest id.
// Groups of one are dropped. The result does not depend on anything but the inputs.
// Thread-safety: re-entrant; no global state. The pairs of a block of 64 submeshes are confirmed
// concurrently (tbb::parallel_for, in the caller's task_arena), then joined serially in id order:
// the result is the same for any thread count.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/mesh_types.h"
#include "core/mesh/partition.h"
#include "core/run_context.h"
#include "segmentation/classify.h"

namespace dcquad {

struct RepeatOptions {
  double length_tolerance = 0.03;      // relative boundary curve lengths (absolute difference, 0-1)
  double area_tolerance = 0.03;        // relative area difference
  double pca_tolerance = 0.05;         // absolute difference of λ2/λ1 and λ3/λ1
  double max_alignment_error = 0.01;   // two-sided max distance after ICP, x representative diagonal
  int coarse_iterations = 6;           // ICP iterations per start (24 starts)
  int fine_iterations = 30;            // ICP iterations for the best start
  // Early exit of the 24 starts, >= 0 (0: all 24 are refined and the lowest RMS wins): the starts
  // are refined in the order of their unrefined RMS (ties by index) and the first oriented one
  // whose coarse RMS is <= start_exit_rms x max_alignment_error x representative diagonal wins.
  double start_exit_rms = 0;
  std::size_t refined_starts = 0;  // with start_exit_rms > 0: at most this many starts refined (0: 24)
  // ICP (coarse and fine) stops after an iteration that lowered the RMS by less than this
  // fraction, in [0, 1) (0: always the full iteration counts).
  double converged_rms_ratio = 0;
  std::size_t max_samples = 300;       // instance vertices used by ICP (evenly strided)
  // The two-sided error on at most about this many vertices per side (evenly strided, with the ICP
  // samples) instead of all (0: all). With it, RepeatInstance::vertices and matched hold the
  // measured instance vertices only.
  std::size_t error_samples = 0;
  int spectrum_size = 6;               // Laplace-Beltrami eigenvalues compared (0: no spectral check)
  double spectrum_tolerance = 0.05;    // relative eigenvalue difference
  std::size_t max_candidates = 8;      // alignments tried per submesh
  ClassifyOptions corners;             // what a corner is (the sides of the signature)
};

struct RepeatInstance {
  int submesh = -1;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // x_rep ≈ rotation * x + translation
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double error = 0;                     // alignment error, x representative bounding-box diagonal
  double spectrum_difference = 0;       // largest relative eigenvalue difference
  std::vector<std::uint32_t> vertices;  // the instance's input vertex ids, ascending (see error_samples)
  std::vector<std::uint32_t> matched;   // per vertex: the representative's vertex (input id) nearest to
                                        // the closest point of its surface (a corner of that triangle)
};

struct RepeatGroup {
  int representative = -1;               // lowest submesh id of the group
  std::vector<RepeatInstance> instances; // the other members, ascending id
};

struct RepeatResult {
  std::vector<RepeatGroup> groups;   // by representative id
  std::vector<int> representative;   // #S: its group's representative, -1 when in no group
  std::size_t signature_matches = 0; // pairs that passed the signatures
  std::size_t alignments = 0;        // pairs aligned (ICP runs, 24 starts each)
  std::size_t rejected_alignment = 0, rejected_spectrum = 0;
};

// \pre partition was built from this mesh. \throw Error(kCancelled) when asked (between submeshes).
// A spectrum that cannot be computed (a failed factorisation) rejects the pair; it never throws.
RepeatResult find_repeats(const TriMesh& mesh, const Partition& partition, const RepeatOptions& options = {},
                          const RunContext& context = {});

// The curve correspondence of a repeated pair (the stitching's repeated-pair rows, sec. 4.4): every
// boundary curve of instance.submesh paired with the representative's curve it lands on under the
// instance's alignment (x_rep = rotation x + translation): (representative curve, instance curve),
// in the instance's loop order. A curve lands on a representative curve when its lengths agree
// within length_tolerance (relative) and its vertices (at most 16, evenly strided) all lie within
// distance (input units) of that curve's polyline.
// std::nullopt unless the pairing is one to one over both submeshes' curves. Never throws.
struct CurveCorrespondenceOptions {
  double distance = 0;             // input units, > 0 (e.g. a few alignment errors)
  double length_tolerance = 0.05;  // relative curve length difference
};
std::optional<std::vector<std::pair<std::uint32_t, std::uint32_t>>> corresponding_curves(
    const TriMesh& mesh, const Partition& partition, int representative, const RepeatInstance& instance,
    const CurveCorrespondenceOptions& options);

}  // namespace dcquad
