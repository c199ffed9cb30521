#include "segmentation/label_ops.h"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <utility>

#include "core/error.h"

namespace dcquad {
namespace {

void check_labels(const TriMesh& mesh, const std::vector<int>& face_label, const char* who) {
  if (face_label.size() != mesh.n_faces())
    throw Error(ErrorKind::kInvalidInput, std::string(who) + ": one label per face is needed");
  for (int l : face_label)
    if (l < 0) throw Error(ErrorKind::kInvalidInput, std::string(who) + ": negative label");
}

// Union-find with the lower id as representative (deterministic).
struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

LabelRegions renumber_labels(const std::vector<int>& face_label) {
  LabelRegions out;
  out.face_label.resize(face_label.size());
  std::map<int, int> map;
  for (std::size_t f = 0; f < face_label.size(); ++f) {
    const auto [it, inserted] = map.emplace(face_label[f], out.count);
    if (inserted) ++out.count;
    out.face_label[f] = it->second;
  }
  return out;
}

LabelRegions connected_regions(const TriMesh& mesh, const std::vector<int>& face_label) {
  check_labels(mesh, face_label, "connected_regions");
  LabelRegions out;
  out.face_label.assign(mesh.n_faces(), -1);
  std::vector<OpenMesh::FaceHandle> stack;
  for (auto seed : mesh.faces()) {
    if (out.face_label[seed.idx()] >= 0) continue;
    out.face_label[seed.idx()] = out.count;
    stack.push_back(seed);
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      for (auto g : mesh.ff_range(f)) {
        if (out.face_label[g.idx()] < 0 && face_label[g.idx()] == face_label[f.idx()]) {
          out.face_label[g.idx()] = out.count;
          stack.push_back(g);
        }
      }
    }
    ++out.count;
  }
  return out;
}

LabelRegions merge_small_regions(const TriMesh& mesh, const std::vector<int>& face_label,
                                 const SmallRegionOptions& options) {
  LabelRegions regions = connected_regions(mesh, face_label);
  if ((options.min_area <= 0 && options.min_faces == 0) || regions.count < 2) return regions;
  const int n = regions.count;
  std::vector<double> area(n, 0);
  std::vector<std::size_t> faces(n, 0);
  for (auto f : mesh.faces()) {
    area[regions.face_label[f.idx()]] += mesh.calc_face_area(f);
    ++faces[regions.face_label[f.idx()]];
  }
  auto is_small = [&](int r) {
    return (options.min_area > 0 && area[r] < options.min_area) || faces[r] < options.min_faces;
  };
  UnionFind uf(n);
  bool changed = true;
  while (changed) {
    changed = false;
    std::vector<int> small;
    for (int r = 0; r < n; ++r)
      if (uf.find(r) == r && is_small(r)) small.push_back(r);
    if (small.empty()) break;
    // Shared boundary lengths between current regions that touch a small one.
    std::vector<char> is_small_now(n, 0);
    for (int r : small) is_small_now[r] = 1;
    std::map<std::pair<int, int>, double> shared;
    for (auto e : mesh.edges()) {
      if (mesh.is_boundary(e)) continue;
      const int a = uf.find(regions.face_label[mesh.face_handle(mesh.halfedge_handle(e, 0)).idx()]);
      const int b = uf.find(regions.face_label[mesh.face_handle(mesh.halfedge_handle(e, 1)).idx()]);
      if (a == b || (!is_small_now[a] && !is_small_now[b])) continue;
      shared[std::minmax(a, b)] += mesh.calc_edge_length(e);
    }
    std::vector<std::vector<std::pair<int, double>>> neighbours(n);
    for (const auto& [key, len] : shared) {
      neighbours[key.first].emplace_back(key.second, len);
      neighbours[key.second].emplace_back(key.first, len);
    }
    std::sort(small.begin(), small.end(), [&](int a, int b) {
      return faces[a] != faces[b] ? faces[a] < faces[b] : (area[a] != area[b] ? area[a] < area[b] : a < b);
    });
    std::vector<char> touched(n, 0);
    for (int r : small) {
      if (touched[r]) continue;
      int best = -1;
      double best_len = 0;
      for (const auto& [other, len] : neighbours[r]) {
        if (touched[other]) continue;
        if (len > best_len || (len == best_len && other < best)) {
          best_len = len;
          best = other;
        }
      }
      if (best < 0) continue;
      touched[r] = touched[best] = 1;
      const double total_area = area[r] + area[best];
      const std::size_t total_faces = faces[r] + faces[best];
      uf.unite(r, best);
      area[uf.find(r)] = total_area;
      faces[uf.find(r)] = total_faces;
      changed = true;
    }
  }
  std::vector<int> merged(regions.face_label.size());
  for (std::size_t f = 0; f < merged.size(); ++f) merged[f] = uf.find(regions.face_label[f]);
  return renumber_labels(merged);
}

IslandReassignment reassign_islands(const TriMesh& mesh, const std::vector<int>& face_label) {
  const LabelRegions pieces = connected_regions(mesh, face_label);
  // Largest piece of each label (pieces are numbered by lowest face, so ties keep the first).
  std::vector<std::size_t> piece_faces(static_cast<std::size_t>(pieces.count), 0);
  std::vector<int> piece_label(static_cast<std::size_t>(pieces.count), -1);
  for (std::size_t f = 0; f < face_label.size(); ++f) {
    ++piece_faces[pieces.face_label[f]];
    piece_label[pieces.face_label[f]] = face_label[f];
  }
  std::map<int, int> kept;  // label -> kept piece
  for (int p = 0; p < pieces.count; ++p) {
    const auto [it, inserted] = kept.emplace(piece_label[p], p);
    if (!inserted && piece_faces[p] > piece_faces[it->second]) it->second = p;
  }
  std::vector<char> is_kept(static_cast<std::size_t>(pieces.count), 0);
  for (const auto& [label, piece] : kept) is_kept[piece] = 1;

  IslandReassignment out;
  out.islands = static_cast<std::size_t>(pieces.count) - kept.size();
  std::vector<int> labels(face_label.size(), -1);
  std::vector<OpenMesh::FaceHandle> frontier;
  for (auto f : mesh.faces())
    if (is_kept[pieces.face_label[f.idx()]]) {
      labels[f.idx()] = face_label[f.idx()];
      frontier.push_back(f);
    }
  if (out.islands > 0) {
    int next_label = face_label.empty() ? 0 : *std::max_element(face_label.begin(), face_label.end()) + 1;
    for (;;) {
      // Breadth first from the kept faces, layer by layer, faces in index order within a layer.
      while (!frontier.empty()) {
        std::vector<OpenMesh::FaceHandle> layer;
        for (auto f : frontier)
          for (auto g : mesh.ff_range(f))
            if (labels[g.idx()] < 0) {
              labels[g.idx()] = labels[f.idx()];
              layer.push_back(g);
            }
        frontier.swap(layer);
      }
      // A component made only of islands: its lowest unlabelled piece becomes a new label.
      int orphan = -1;
      for (auto f : mesh.faces())
        if (labels[f.idx()] < 0) {
          orphan = pieces.face_label[f.idx()];
          break;
        }
      if (orphan < 0) break;
      for (auto f : mesh.faces())
        if (pieces.face_label[f.idx()] == orphan) {
          labels[f.idx()] = next_label;
          frontier.push_back(f);
        }
      ++next_label;
    }
  }
  LabelRegions renumbered = renumber_labels(labels);
  out.face_label = std::move(renumbered.face_label);
  out.count = renumbered.count;
  return out;
}

BoundarySmoothingResult smooth_label_boundaries(const TriMesh& mesh, std::vector<int> face_label,
                                                const BoundarySmoothingOptions& options) {
  check_labels(mesh, face_label, "smooth_label_boundaries");
  BoundarySmoothingResult result;
  std::map<int, std::size_t> label_size;
  for (int l : face_label) ++label_size[l];
  // Faces on a cut; refreshed each pass from the neighbours of the faces that moved.
  std::vector<char> on_cut(mesh.n_faces(), 0);
  for (auto f : mesh.faces())
    for (auto g : mesh.ff_range(f))
      if (face_label[g.idx()] != face_label[f.idx()]) on_cut[f.idx()] = 1;
  for (int pass = 0; pass < options.passes; ++pass) {
    std::size_t moved = 0;
    std::vector<char> next(mesh.n_faces(), 0);
    for (auto f : mesh.faces()) {
      if (!on_cut[f.idx()]) continue;
      const int own = face_label[f.idx()];
      // Cut length around f for each candidate label: total interior edge length minus the
      // length of edges to neighbours with that label.
      std::array<std::pair<int, double>, 3> candidates{};
      int count = 0;
      double total = 0;
      for (auto h : mesh.fh_range(f)) {
        const auto g = mesh.opposite_face_handle(h);
        if (!g.is_valid()) continue;
        const double len = mesh.calc_edge_length(h);
        total += len;
        const int l = face_label[g.idx()];
        int i = 0;
        while (i < count && candidates[i].first != l) ++i;
        if (i == count) candidates[count++] = {l, 0.0};
        candidates[i].second += len;
      }
      double own_shared = 0;
      for (int i = 0; i < count; ++i)
        if (candidates[i].first == own) own_shared = candidates[i].second;
      int best = own;
      double best_cut = total - own_shared;
      for (int i = 0; i < count; ++i) {
        const auto [l, shared] = candidates[i];
        if (l == own) continue;
        const double cut = total - shared;
        if (cut < best_cut - 1e-12 * total || (cut <= best_cut + 1e-12 * total && best != own && l < best)) {
          best_cut = cut;
          best = l;
        }
      }
      if (best == own || label_size[own] <= 1) continue;
      face_label[f.idx()] = best;
      --label_size[own];
      ++label_size[best];
      ++moved;
      next[f.idx()] = 1;
      for (auto g : mesh.ff_range(f)) next[g.idx()] = 1;
    }
    result.moved += moved;
    if (moved == 0) break;
    on_cut.swap(next);
  }
  result.face_label = std::move(face_label);
  return result;
}

}  // namespace dcquad
