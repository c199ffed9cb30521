#include "core/quad/boundary_sampling.h"

#include <map>
#include <string>

#include "core/error.h"
#include "core/stitching/curve_sampling.h"

namespace dcquad {

namespace {

// next[a] = b for every boundary edge a -> b (the surface on its left).
std::map<std::uint32_t, std::uint32_t> boundary_successors(const IndexedMesh& surface) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t f = 0; f < surface.num_faces(); ++f) {
    if (surface.face_degree(f) != 3) throw Error(ErrorKind::kInvalidInput, "sample_task_boundary: a face is not a triangle");
    const std::uint32_t* v = surface.face_begin(f);
    for (int k = 0; k < 3; ++k) ++directed[{v[k], v[(k + 1) % 3]}];
  }
  std::map<std::uint32_t, std::uint32_t> next;
  for (const auto& [edge, count] : directed) {
    if (directed.count({edge.second, edge.first})) continue;
    if (!next.emplace(edge.first, edge.second).second)
      throw Error(ErrorKind::kTopology, "sample_task_boundary: boundary vertex " + std::to_string(edge.first) +
                                            " has two outgoing boundary edges");
  }
  return next;
}

}  // namespace

BoundarySamplingResult sample_task_boundary(const BoundarySamplingInput& input) {
  if (!input.global_id) throw Error(ErrorKind::kInvalidInput, "sample_task_boundary: no global id callback");
  const auto next = boundary_successors(input.surface);
  // Loop of every boundary vertex, and the loops' vertex sequences from their first curve start.
  std::map<std::uint32_t, std::size_t> loop_of;
  std::vector<std::vector<std::uint32_t>> sequence;
  std::vector<std::map<std::uint32_t, int>> starts;  // per loop: start vertex -> gaps
  for (const CurveStart& c : input.curves) {
    if (c.gaps < 1) throw Error(ErrorKind::kInvalidInput, "sample_task_boundary: a curve needs gaps >= 1");
    if (!next.count(c.vertex))
      throw Error(ErrorKind::kInvalidInput,
                  "sample_task_boundary: curve start " + std::to_string(c.vertex) + " is not a boundary vertex");
    auto it = loop_of.find(c.vertex);
    if (it == loop_of.end()) {
      const std::size_t l = sequence.size();
      sequence.emplace_back();
      starts.emplace_back();
      std::uint32_t v = c.vertex;
      do {
        loop_of[v] = l;
        sequence[l].push_back(v);
        v = next.at(v);
      } while (v != c.vertex && sequence[l].size() <= next.size());
      it = loop_of.find(c.vertex);
    }
    starts[it->second][c.vertex] = c.gaps;
  }
  if (loop_of.size() != next.size())
    throw Error(ErrorKind::kInvalidInput, "sample_task_boundary: a boundary loop has no curve");

  BoundarySamplingResult result;
  SubmeshTask& task = result.task;
  task.id = input.id;
  task.surface = input.surface;
  task.edge_length = input.edge_length;
  task.max_deviation = input.max_deviation;
  for (std::size_t l = 0; l < sequence.size(); ++l) {
    const auto& seq = sequence[l];
    std::vector<std::size_t> at;  // positions of curve starts along seq
    for (std::size_t i = 0; i < seq.size(); ++i)
      if (starts[l].count(seq[i])) at.push_back(i);
    std::vector<BoundarySample> samples;
    std::vector<SharedPoint> mids;
    std::vector<std::uint32_t> first;
    for (std::size_t c = 0; c < at.size(); ++c) {
      const std::size_t begin = at[c], end = c + 1 < at.size() ? at[c + 1] : at[0] + seq.size();
      std::vector<std::uint32_t> ids;
      std::vector<Vec3> polyline;
      for (std::size_t i = begin; i <= end; ++i) {
        ids.push_back(seq[i % seq.size()]);
        polyline.push_back(input.surface.points[ids.back()]);
      }
      const int gaps = starts[l].at(seq[begin]);
      const auto arc = sample_equal_arc(polyline, 2 * gaps);
      first.push_back(static_cast<std::uint32_t>(samples.size()));
      for (int k = 0; k < 2 * gaps; ++k) {
        const ArcPoint& p = arc[static_cast<std::size_t>(k)];
        const Vec3 position = k == 0 ? polyline.front() : p.position;
        const std::uint32_t id = input.global_id(position);
        if (k % 2 == 0) {
          samples.push_back({{position, id}, ids[p.segment], ids[p.segment + 1], k == 0 ? 0.0 : p.t});
        } else {
          mids.push_back({position, id});
        }
      }
    }
    task.loops.push_back(std::move(samples));
    task.midpoints.push_back(std::move(mids));
    result.curve_first_sample.push_back(std::move(first));
  }
  return result;
}

}  // namespace dcquad
