#pragma once
// SubmeshTask: everything one submesh's quadrangulation needs, self-contained, so that the local
// worker pool (and later remote workers, and the result cache) run a pure function of it:
// same task, same result, wherever and whenever it runs.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

// A point shared with the neighbouring submesh: on a curve, identified by a global id.
struct SharedPoint {
  Vec3 position;
  std::uint32_t global_id;
};

// A coarse boundary sample and where it lies on the submesh's input boundary polyline: on the
// boundary edge from local vertex `from` to local vertex `to`, at parameter t in [0, 1).
struct BoundarySample {
  SharedPoint point;
  std::uint32_t from;
  std::uint32_t to;
  double t;
};

struct SubmeshTask {
  std::uint32_t id = 0;
  IndexedMesh surface;  // the submesh's input triangles in local vertex ids; a disc
  // Per boundary loop, the coarse samples in loop order (submesh on the left), and the point
  // between sample k and sample k+1 (cyclically): the output has exactly 2 edges per sample gap.
  std::vector<std::vector<BoundarySample>> loops;
  std::vector<std::vector<SharedPoint>> midpoints;
  double edge_length = 0;    // half the coarse triangle edge (input units): output quad edge
  double max_deviation = 0;  // allowed distance between the result and the surface (units)
  // The global fields restricted to this submesh (issue 4; remesh() fills them from the whole
  // mesh's size and cross fields). Each is empty or has one entry per vertex / face of `surface`.
  //  - vertex_size: the output edge length at each vertex, in the units of edge_length (which
  //    stays the uniform reference); empty: edge_length everywhere.
  //  - face_size: the anisotropic edge lengths (mu along face_direction, eta across it) per
  //    face, same units; empty: isotropic (vertex_size).
  //  - face_direction: the cross field per face (a unit tangent; the cross is it rotated by
  //    k pi / 2); empty: a quadrangulator that needs a field computes it on `surface` alone. With
  //    the submesh boundary as a hard constraint both give the same field (cross_field.h).
  std::vector<double> vertex_size;
  std::vector<std::array<double, 2>> face_size;
  std::vector<Vec3> face_direction;
};

// The size at local vertex v (task.vertex_size, or task.edge_length).
inline double task_vertex_size(const SubmeshTask& task, std::uint32_t v) {
  return task.vertex_size.empty() ? task.edge_length : task.vertex_size[v];
}

// The submesh's all-quad result. Points with a global id are shared curve points; the others
// belong to this submesh only. In quad-dominant mode (no full-quad split) the result is the
// recombined coarse mesh: quads plus the unpaired `triangles`, one edge per boundary sample gap
// (the task's midpoints are not used); otherwise `triangles` is empty.
struct SubmeshQuads {
  std::vector<Vec3> points;
  std::vector<std::int64_t> global_id;  // per point: shared id, or -1
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // quad-dominant mode only
  // What happened, for the job report.
  std::string method = "blossom";                  // "blossom", "wave", "template-<kind>"
  std::optional<std::string> method_fallback;      // why the requested method was abandoned ("wave refused: ...")
  std::string placement = "isotropic";             // coarse points: "linf" (frontal) or "isotropic"
  std::optional<std::string> placement_fallback;   // why the frontal placement was abandoned
  std::size_t coarse_triangles = 0;
  std::size_t matched_pairs = 0;
  std::size_t unmatched_triangles = 0;
  std::size_t inserted_for_deviation = 0;  // vertices added to keep within max_deviation
  std::size_t forced_collapses = 0;        // boundary vertices removed without a shape check
};

}  // namespace dcquad
