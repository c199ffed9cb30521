#pragma once
// Stable identities for incremental re-meshing (issue 13): content hashes of a submesh's geometry,
// of a curve between submeshes, and of the options that affect a submesh's result.
//
// Positions are quantised to `tolerance` (remesh() uses 1e-6 x the bounding-box diagonal), so the
// identities do not depend on vertex or face order in the file, on global ids, on where a
// triangle's vertex list starts, nor on noise far below the tolerance. Each identity is 128 bits,
// written as 32 lower-case hex digits. Not cryptographic: a cache keyed by it must still verify
// what it reads (core/pipeline/result_cache.h checksums every entry).
// Thread-safety: pure functions, re-entrant.

#include <cstdint>
#include <string>
#include <vector>

#include "core/merge/smooth.h"
#include "core/mesh/indexed_mesh.h"
#include "core/quad/quadrangulate_submesh.h"
#include "segmentation/feature_segmentation.h"

namespace dcquad {

// Incremental hashing of 64-bit words into a 128-bit digest (two independent lanes).
class Hasher {
 public:
  void add(std::uint64_t word);
  void add(double value);              // by its bit pattern (-0 is folded into +0)
  void add(const std::string& text);   // length, then bytes
  std::string hex() const;             // 32 hex digits
  std::uint64_t low() const { return b_; }

 private:
  std::uint64_t a_ = 0x6a09e667f3bcc908ull, b_ = 0xbb67ae8584caa73bull;
  std::uint64_t count_ = 0;
};

// The geometry of one submesh: its triangles (any order, any rotation of each triangle; the
// orientation counts) and the curve ends on its boundary (any order). Connectivity enters
// through the triangles' quantised corner positions.
// \pre tolerance > 0. \throw Error(kInvalidInput) if the tolerance is not positive or a face is not a triangle.
std::string hash_submesh_geometry(const IndexedMesh& surface, const std::vector<Vec3>& boundary_nodes,
                                  double tolerance);

// A curve's identity: its quantised polyline, the same in either direction. `reversed` is set to
// true when the canonical direction (the one the identity reads) runs from the polyline's last
// point to its first. A closed curve keeps its start point (a different start is a different identity).
// \throw Error(kInvalidInput) for an empty polyline or a non-positive tolerance.
struct CurveIdentity {
  std::string id;
  bool reversed = false;
};
CurveIdentity hash_curve(const std::vector<Vec3>& polyline, double tolerance);

// Everything besides its geometry that decides a submesh's final quads in remesh().
struct SubmeshResultOptions {
  SubmeshQuadOptions quad;  // the general path's options
  std::string path;         // the path chosen before stitching: "template-rectangle", "template-disc", "general"
  double edge_length = 0;   // the task's output edge length h_half (input units)
  double max_deviation = 0; // the task's allowed deviation (input units)
  SmoothOptions smooth;     // the global smoothing (the cached quads are the smoothed ones)
  std::string fields;       // the task's fields besides its geometry (hash_task_fields, fields_stage.h)
};
// Every field enters the hash by value. A new option that changes results must be added here.
std::string hash_submesh_options(const SubmeshResultOptions& options);

// The options that decide a segmentation (every field of `features`, the corner angle of the
// curves, and the tolerance of the face keys): a previous run's face partition is used by an
// incremental run only when this digest is the same (segmentation/incremental_segmentation.h).
std::string hash_segmentation_options(const FeatureSegmentationOptions& features, double corner_angle_deg,
                                      double key_tolerance);

// Two identities in one (order matters).
std::string combine_hashes(const std::string& a, const std::string& b);

}  // namespace dcquad
