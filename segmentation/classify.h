#pragma once
// Template classification of the submeshes of a Partition (Zhang et al., sec. 3.1 and sec. 6,
// Fig. 7: the rectangle, disc and open-cylinder templates of CAD models).
//
// Corners: a vertex where two consecutive curves of a boundary loop meet (a partition node) is a
// corner when the boundary turns there by more than corner_angle_deg. The turn is the angle
// between the incoming and the outgoing direction, each measured over tangent_fraction of the
// shorter of the two curves (at least one edge). Turns inside a curve are not corners: the
// partition already ends sharp curves at their corners (PartitionOptions::corner_angle_deg).
//   rectangle: a disc (one loop, Euler characteristic 1) with exactly 4 corners; corners listed in
//              loop order from the lowest vertex id, sides[i] = the curves from corner i to i+1;
//   disc:      a disc with at most max_disc_corners corners; sides = {the loop, from its lowest
//              corner or, with none, from the curve whose first vertex has the lowest id};
//   cylinder:  an annulus (two loops, Euler characteristic 0) with no corner; sides = the loops;
//   none:      anything else (misc, unless it is repeated: see repeats.h).
// Thread-safety: re-entrant; no global state.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <optional>

#include "core/mesh/mesh_types.h"
#include "core/mesh/partition.h"
#include "core/stitching/stitching.h"
#include "segmentation/feature_segmentation.h"

namespace dcquad {

enum class TemplateKind { kNone, kRectangle, kDisc, kCylinder };

// The report's names: "rectangle", "disc", "cylinder"; "none" for kNone.
const char* template_kind_name(TemplateKind kind);

// The report's class of a submesh: matched to a template, else repeated, else misc.
enum class ReportClass { kMatched, kRepeated, kMisc };
const char* submesh_class_name(ReportClass c);  // "matched", "repeated", "misc"
ReportClass submesh_class(TemplateKind kind, bool in_repeated_group);

struct ClassifyOptions {
  double corner_angle_deg = 40;   // boundary turn at a curve junction that makes a corner (degrees, 0-180)
  double tangent_fraction = 0.1;  // length over which a boundary direction is measured (x shorter curve)
  int max_disc_corners = 2;       // a disc may have up to this many corners (>= 0, < 4)
};

struct SubmeshShape {
  TemplateKind kind = TemplateKind::kNone;
  std::vector<std::uint32_t> corners;        // input vertex ids of the corners, loop order (all loops)
  std::vector<std::vector<CurveUse>> sides;  // see above; empty for kNone
};

struct ClassificationResult {
  std::vector<SubmeshShape> submeshes;  // by submesh id
  std::size_t rectangles = 0, discs = 0, cylinders = 0, unmatched = 0;
};

// \pre partition was built from this mesh (build_partition). Never throws for a valid partition.
ClassificationResult classify_submeshes(const TriMesh& mesh, const Partition& partition,
                                        const ClassifyOptions& options = {});

// The stitching rows of a rectangle whose sides are chains of curves (eq. 5 over sums): opposite
// sides get equal output edge counts, side 0 + ... = side 2 + ... . A pair of opposite sides is
// crossed by quad strips between the chains' inner nodes: the nodes of both sides are placed by
// their relative continuous counts (curve_targets, from the side's start corner for side 0/1 and
// from its end corner for side 2/3, so that both run the same way across the rectangle), and a node
// of one side less than one output edge from a node of the other shares its strip line. Curve j of a
// side is then the sum of the strips between its two ends (multiplicity 1 each, sigma >= 1), so the
// strips keep the nodes' order: the template's grid lines run from side to side. Single-curve
// sides give the one-strip-per-direction rows of the one-quad template.
struct RectangleRows {
  std::size_t n_strips = 0;             // strips of both directions
  std::vector<MatchedCurve> curves;     // one per boundary curve, loop order
};

struct RectangleRowsOptions {
  // Opposite sides whose continuous counts differ by more than this ratio (>= 1) are not tied: the
  // equal sums would pull the neighbours' curves far from their targets and shear the template's
  // grid. max_side_ratio when one of the two sides is a chain of several curves, else
  // max_single_curve_ratio (two single curves: the one-quad template of a trapezoid).
  double max_side_ratio = 1.15;
  double max_single_curve_ratio = 1.3;
};

// \pre shape.kind == kRectangle from classify_submeshes, curve_targets indexed by curve id (> 0).
// std::nullopt when the shape is not a 4-sided rectangle, a curve is used twice on its boundary,
// a target is not positive and finite, or opposite sides exceed max_side_ratio. Never throws.
std::optional<RectangleRows> rectangle_rows(const SubmeshShape& shape, const std::vector<double>& curve_targets,
                                            const RectangleRowsOptions& options = {});

// The stitching rows of an open cylinder (the ring template of template_quad.h): its two loops get
// equal output edge counts. Every junction of two curves of a loop is a strip line, placed by the
// relative continuous counts (curve_targets) from the loop's start, loop 1 walked backwards so that
// both run the same way around; the lines of both loops are sorted around the ring, strip k lies
// between line k and line k + 1 (cyclically), and each curve is the sum of the strips it spans
// (multiplicity 1, sigma >= 1), so each loop's sum is the sum of all strips. Two loops that are
// single closed curves give one strip (kappa equal on both).
// \pre shape.kind == kCylinder from classify_submeshes, curve_targets indexed by curve id.
// std::nullopt when the shape is not a two-loop cylinder, a curve is used twice, a target is not
// positive and finite, or the loops' continuous counts differ by more than max_loop_ratio (>= 1).
// Never throws.
std::optional<RectangleRows> cylinder_rows(const SubmeshShape& shape, const std::vector<double>& curve_targets,
                                           double max_loop_ratio = 1.15);

// Only the open cylinders kept whole. `with_cylinders` is a labelling made with keep_cylinders
// (every annulus within the caps whole), `discs` the same segmentation without it (every submesh a
// disc). The annuli of `with_cylinders` that classify as kCylinder (build_partition with
// partition_options, then classify_submeshes) keep their faces together; every other face takes its
// label in `discs`; the result is split again by split_into_bounded_discs (caps, keep_cylinders on),
// so an annulus with corners (a cheese hole, a ring of faces) is bisected as without
// keep_cylinders. std::nullopt when every annulus is a cylinder (with_cylinders as it is).
// \pre both labellings of this mesh, labels in [0, n) with every label used.
// \throw what build_partition and split_into_bounded_discs throw.
std::optional<SegmentationResult> keep_only_cylinders(const TriMesh& mesh, const std::vector<int>& with_cylinders,
                                                      const std::vector<int>& discs,
                                                      const PartitionOptions& partition_options,
                                                      const ClassifyOptions& classify_options,
                                                      const FeatureSegmentationOptions& caps);

}  // namespace dcquad
