#include "segmentation/incremental_segmentation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>

#include "core/error.h"
#include "core/hash_mix.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t position_key(const OpenMesh::Vec3d& p, double tolerance) {
  std::uint64_t h = 0x243f6a8885a308d3ull;
  for (int k = 0; k < 3; ++k) {
    const double v = std::round(p[k] / tolerance);
    if (!std::isfinite(v) || std::abs(v) > 9.0e18)
      throw Error(ErrorKind::kInvalidInput, "face keys: coordinate out of range for the tolerance");
    h = splitmix64(h ^ static_cast<std::uint64_t>(static_cast<std::int64_t>(v)));
  }
  return h;
}

}  // namespace

std::vector<std::uint64_t> face_position_keys(const TriMesh& mesh, double tolerance) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw Error(ErrorKind::kInvalidInput, "face keys: the tolerance must be positive");
  std::vector<std::uint64_t> vertex_key(mesh.n_vertices());
  for (auto v : mesh.vertices()) vertex_key[v.idx()] = position_key(mesh.point(v), tolerance);
  std::vector<std::uint64_t> keys(mesh.n_faces());
  for (auto f : mesh.faces()) {
    std::array<std::uint64_t, 3> c{};
    int k = 0;
    for (auto v : mesh.fv_range(f))
      if (k < 3) c[k++] = vertex_key[v.idx()];
    // Start at the smallest corner key: the same key whatever the rotation, not the reflection.
    const int first = static_cast<int>(std::min_element(c.begin(), c.end()) - c.begin());
    std::uint64_t h = 0x13198a2e03707344ull;
    for (int j = 0; j < 3; ++j) h = splitmix64(h ^ splitmix64(c[(first + j) % 3] + static_cast<std::uint64_t>(j)));
    keys[f.idx()] = h;
  }
  return keys;
}

FacePartitionRecord make_partition_record(const std::vector<std::uint64_t>& keys, const std::vector<int>& labels,
                                          std::string options_digest) {
  if (keys.size() != labels.size())
    throw Error(ErrorKind::kInvalidInput, "partition record: one label per face key is needed");
  std::vector<std::pair<std::uint64_t, std::int32_t>> pairs(keys.size());
  for (std::size_t f = 0; f < keys.size(); ++f) {
    if (labels[f] < 0) throw Error(ErrorKind::kInvalidInput, "partition record: negative label");
    pairs[f] = {keys[f], static_cast<std::int32_t>(labels[f])};
  }
  std::sort(pairs.begin(), pairs.end());
  FacePartitionRecord record;
  record.options = std::move(options_digest);
  for (std::size_t i = 0; i < pairs.size();) {
    std::size_t j = i + 1;
    while (j < pairs.size() && pairs[j].first == pairs[i].first) ++j;
    if (j == i + 1) {
      record.keys.push_back(pairs[i].first);
      record.labels.push_back(pairs[i].second);
    }
    i = j;
  }
  return record;
}

std::vector<std::int32_t> previous_face_labels(const std::vector<std::uint64_t>& keys,
                                               const FacePartitionRecord& previous) {
  if (previous.keys.size() != previous.labels.size())
    throw Error(ErrorKind::kInvalidInput, "incremental segmentation: the record needs one label per key");
  std::vector<std::int32_t> label(keys.size(), -1);
  for (std::size_t f = 0; f < keys.size(); ++f) {
    const auto it = std::lower_bound(previous.keys.begin(), previous.keys.end(), keys[f]);
    if (it != previous.keys.end() && *it == keys[f])
      label[f] = previous.labels[static_cast<std::size_t>(it - previous.keys.begin())];
  }
  return label;
}

IncrementalSegmentationResult segment_incrementally(const TriMesh& mesh, const std::vector<std::uint64_t>& keys,
                                                    const FacePartitionRecord& previous,
                                                    const FeatureSegmentationOptions& options,
                                                    const RunContext& context) {
  const std::size_t n = mesh.n_faces();
  if (keys.size() != n) throw Error(ErrorKind::kInvalidInput, "incremental segmentation: one key per face is needed");
  if (previous.keys.size() != previous.labels.size())
    throw Error(ErrorKind::kInvalidInput, "incremental segmentation: the record needs one label per key");
  IncrementalSegmentationResult result;
  int previous_count = 0;
  for (auto l : previous.labels) {
    if (l < 0) throw Error(ErrorKind::kInvalidInput, "incremental segmentation: negative label in the record");
    previous_count = std::max(previous_count, l + 1);
  }
  std::vector<std::size_t> recorded(static_cast<std::size_t>(previous_count), 0), found(recorded.size(), 0);
  for (auto l : previous.labels) ++recorded[static_cast<std::size_t>(l)];

  // Matched faces keep their previous submesh.
  std::vector<int> label(n, -1);
  for (std::size_t f = 0; f < n; ++f) {
    const auto it = std::lower_bound(previous.keys.begin(), previous.keys.end(), keys[f]);
    if (it == previous.keys.end() || *it != keys[f]) continue;
    label[f] = previous.labels[static_cast<std::size_t>(it - previous.keys.begin())];
    ++found[static_cast<std::size_t>(label[f])];
  }
  // A key found twice in the new mesh (a duplicated triangle) would over-count: treat as changed.
  for (std::size_t l = 0; l < recorded.size(); ++l)
    if (found[l] > recorded[l]) {
      for (std::size_t f = 0; f < n; ++f)
        if (label[f] == static_cast<int>(l)) label[f] = -1;
      found[l] = 0;
    }
  for (std::size_t l = 0; l < recorded.size(); ++l) {
    if (found[l] == 0) continue;
    if (found[l] == recorded[l])
      ++result.kept_submeshes;
    else
      ++result.changed_submeshes;
  }
  context.throw_if_cancelled();

  // Non-sharp adjacency, as segment_by_features's region growing sees it.
  std::vector<OpenMesh::Vec3d> normal(n);
  for (auto f : mesh.faces()) normal[f.idx()] = mesh.calc_face_normal(f);
  const double cos_threshold = std::cos(options.feature_angle_deg * kPi / 180.0);
  auto smooth_neighbours = [&](std::size_t f, auto&& visit) {
    for (auto h : mesh.fh_range(OpenMesh::FaceHandle(static_cast<int>(f)))) {
      const auto g = mesh.opposite_face_handle(h);
      if (!g.is_valid()) continue;
      if (OpenMesh::dot(normal[f], normal[g.idx()]) < cos_threshold) continue;
      visit(static_cast<std::size_t>(g.idx()));
    }
  };

  // A label is untouched if it is a previous submesh none of whose faces changed.
  auto untouched = [&](int l) {
    return l < previous_count && found[static_cast<std::size_t>(l)] == recorded[static_cast<std::size_t>(l)];
  };
  // 1. Changed faces take the submesh of a matched neighbour that lost faces, breadth first
  //    (untouched submeshes do not grow: the changed faces replace faces of the others).
  std::deque<std::size_t> queue;
  for (std::size_t f = 0; f < n; ++f) {
    if (label[f] >= 0) {
      ++result.matched_faces;
      if (untouched(label[f])) continue;
      bool next_to_changed = false;
      smooth_neighbours(f, [&](std::size_t g) { next_to_changed = next_to_changed || label[g] < 0; });
      if (next_to_changed) queue.push_back(f);
    }
  }
  result.changed_faces = n - result.matched_faces;
  // Breadth-first: each queued face gives its label to its unlabelled smooth neighbours.
  const auto flood = [&] {
    while (!queue.empty()) {
      const std::size_t f = queue.front();
      queue.pop_front();
      smooth_neighbours(f, [&](std::size_t g) {
        if (label[g] >= 0) return;
        label[g] = label[f];
        queue.push_back(g);
      });
    }
  };
  flood();
  context.throw_if_cancelled();

  // 2. New regions of the changed faces left over.
  int next_label = previous_count;
  const int first_new = next_label;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (label[seed] >= 0) continue;
    label[seed] = next_label;
    queue.push_back(seed);
    flood();
    ++next_label;
  }
  result.new_regions = static_cast<std::size_t>(next_label - first_new);
  if (options.min_region_area > 0 && next_label > first_new) {
    std::vector<double> area(static_cast<std::size_t>(next_label), 0);
    for (auto f : mesh.faces()) area[static_cast<std::size_t>(label[f.idx()])] += mesh.calc_face_area(f);
    for (int r = first_new; r < next_label; ++r) {
      if (area[static_cast<std::size_t>(r)] >= options.min_region_area) continue;
      // Shared boundary length with each neighbouring label (ordered map: deterministic ties).
      std::map<int, double> shared;
      for (std::size_t f = 0; f < n; ++f) {
        if (label[f] != r) continue;
        for (auto h : mesh.fh_range(OpenMesh::FaceHandle(static_cast<int>(f)))) {
          const auto g = mesh.opposite_face_handle(h);
          if (g.is_valid() && label[g.idx()] != r) shared[label[g.idx()]] += mesh.calc_edge_length(h);
        }
      }
      int best = -1;
      bool best_untouched = true;
      double best_length = -1;
      for (const auto& [l, length] : shared) {
        const bool u = untouched(l);
        if (best < 0 || (best_untouched && !u) || (u == best_untouched && length > best_length)) {
          best = l;
          best_untouched = u;
          best_length = length;
        }
      }
      if (best < 0) continue;  // a whole component: stays
      for (std::size_t f = 0; f < n; ++f)
        if (label[f] == r) label[f] = best;
      area[static_cast<std::size_t>(best)] += area[static_cast<std::size_t>(r)];
      area[static_cast<std::size_t>(r)] = 0;
    }
  }
  context.throw_if_cancelled();

  // 3. Discs within the caps (untouched submeshes already are).
  result.segmentation = split_into_bounded_discs(mesh, std::move(label), options, context);
  result.segmentation.feature_regions = 0;
  return result;
}

}  // namespace dcquad
