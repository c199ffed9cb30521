#include "segmentation/feature_segmentation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>

#include "core/mesh/partition.h"

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Union-find with deterministic representatives (the lower id).
struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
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

class Segmenter {
 public:
  Segmenter(const TriMesh& mesh, const FeatureSegmentationOptions& options, const RunContext& context)
      : mesh_(mesh), options_(options), context_(context) {
    centroid_.reserve(mesh.n_faces());
    area_.reserve(mesh.n_faces());
    normal_.reserve(mesh.n_faces());
    for (auto f : mesh.faces()) {
      centroid_.push_back(mesh.calc_face_centroid(f));
      area_.push_back(mesh.calc_face_area(f));
      normal_.push_back(mesh.calc_face_normal(f));
    }
  }

  SegmentationResult run() {
    SegmentationResult result;
    grow_feature_regions();
    result.feature_regions = static_cast<std::size_t>(region_count_);
    result.merged_regions = merge_small_regions();
    result.bisections = split_until_bounded_discs();
    result.submesh_count = renumber();
    result.face_label = std::move(label_);
    return result;
  }

 private:
  void grow_feature_regions() {
    const double cos_threshold = std::cos(options_.feature_angle_deg * kPi / 180.0);
    sharp_.assign(mesh_.n_edges(), 0);
    for (auto e : mesh_.edges()) {
      if (mesh_.is_boundary(e)) continue;
      const auto& n0 = normal_[mesh_.face_handle(mesh_.halfedge_handle(e, 0)).idx()];
      const auto& n1 = normal_[mesh_.face_handle(mesh_.halfedge_handle(e, 1)).idx()];
      sharp_[e.idx()] = OpenMesh::dot(n0, n1) < cos_threshold;
    }
    label_.assign(mesh_.n_faces(), -1);
    region_count_ = 0;
    std::vector<OpenMesh::FaceHandle> stack;
    for (auto seed : mesh_.faces()) {
      if (label_[seed.idx()] >= 0) continue;
      label_[seed.idx()] = region_count_;
      stack.push_back(seed);
      while (!stack.empty()) {
        const auto f = stack.back();
        stack.pop_back();
        for (auto h : mesh_.fh_range(f)) {
          if (sharp_[mesh_.edge_handle(h).idx()]) continue;
          const auto g = mesh_.opposite_face_handle(h);
          if (g.is_valid() && label_[g.idx()] < 0) {
            label_[g.idx()] = region_count_;
            stack.push_back(g);
          }
        }
      }
      ++region_count_;
    }
  }

  std::size_t merge_small_regions() {
    if (options_.min_region_area <= 0 || region_count_ < 2) return 0;
    UnionFind uf(region_count_);
    std::vector<double> area(region_count_, 0);
    for (auto f : mesh_.faces()) area[label_[f.idx()]] += area_[f.idx()];
    std::size_t merged = 0;
    bool changed = true;
    while (changed) {
      changed = false;
      // Shared boundary lengths between current regions.
      std::map<std::pair<int, int>, double> shared;
      for (auto e : mesh_.edges()) {
        if (mesh_.is_boundary(e)) continue;
        const int a = uf.find(label_[mesh_.face_handle(mesh_.halfedge_handle(e, 0)).idx()]);
        const int b = uf.find(label_[mesh_.face_handle(mesh_.halfedge_handle(e, 1)).idx()]);
        if (a != b) shared[std::minmax(a, b)] += mesh_.calc_edge_length(e);
      }
      // Smallest region first; each merge decided on this round's adjacency.
      std::vector<int> small;
      for (int r = 0; r < region_count_; ++r)
        if (uf.find(r) == r && area[r] < options_.min_region_area) small.push_back(r);
      std::sort(small.begin(), small.end(), [&](int a, int b) { return area[a] != area[b] ? area[a] < area[b] : a < b; });
      std::vector<char> touched(region_count_, 0);
      for (int r : small) {
        if (touched[r]) continue;
        int best = -1;
        double best_len = 0;
        for (const auto& [key, len] : shared) {
          if (key.first != r && key.second != r) continue;
          const int other = key.first == r ? key.second : key.first;
          if (touched[other]) continue;
          if (len > best_len || (len == best_len && other < best)) {
            best_len = len;
            best = other;
          }
        }
        if (best < 0) continue;
        touched[r] = touched[best] = 1;
        const double total = area[r] + area[best];
        uf.unite(r, best);
        area[uf.find(r)] = total;
        ++merged;
        changed = true;
      }
    }
    for (auto& l : label_) l = uf.find(l);
    return merged;
  }

  // How many pieces the caps ask for (1 when the region is within them).
  std::size_t pieces_needed(const std::vector<std::uint32_t>& faces) const {
    std::size_t n = (faces.size() + options_.max_submesh_faces - 1) / options_.max_submesh_faces;
    if (options_.max_submesh_area) {
      double a = 0;
      for (auto f : faces) a += area_[f];
      n = std::max(n, static_cast<std::size_t>(std::ceil(a / *options_.max_submesh_area)));
    }
    return std::max<std::size_t>(n, 1);
  }

  // Seeds for splitting a large region into about `pieces` parts in one pass: the face nearest to
  // the mean centroid of each cell of a grid whose cells hold about one piece's area.
  std::vector<std::uint32_t> grid_seeds(const std::vector<std::uint32_t>& faces, std::size_t pieces) const {
    double area = 0;
    OpenMesh::Vec3d lo = centroid_[faces.front()], hi = lo;
    for (auto f : faces) {
      area += area_[f];
      lo.minimize(centroid_[f]);
      hi.maximize(centroid_[f]);
    }
    const double cell = std::sqrt(area / static_cast<double>(pieces));
    auto key_of = [&](std::uint32_t f) {
      const auto d = (centroid_[f] - lo) / cell;
      return std::array<long, 3>{static_cast<long>(d[0]), static_cast<long>(d[1]), static_cast<long>(d[2])};
    };
    // Faces grouped by cell (sorted by cell key, then face id).
    std::vector<std::pair<std::array<long, 3>, std::uint32_t>> keyed;
    keyed.reserve(faces.size());
    for (auto f : faces) keyed.emplace_back(key_of(f), f);
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::uint32_t> seeds;
    for (std::size_t begin = 0; begin < keyed.size();) {
      std::size_t end = begin;
      OpenMesh::Vec3d mean(0, 0, 0);
      while (end < keyed.size() && keyed[end].first == keyed[begin].first) mean += centroid_[keyed[end++].second];
      mean /= static_cast<double>(end - begin);
      std::uint32_t best = keyed[begin].second;
      double best_d = std::numeric_limits<double>::infinity();
      for (std::size_t i = begin; i < end; ++i) {
        const double d = (centroid_[keyed[i].second] - mean).sqrnorm();
        if (d < best_d) {  // ties keep the lower face id (sorted order)
          best_d = d;
          best = keyed[i].second;
        }
      }
      seeds.push_back(best);
      begin = end;
    }
    std::sort(seeds.begin(), seeds.end());
    return seeds;
  }

  bool within_caps(const std::vector<std::uint32_t>& faces) const {
    if (faces.size() > options_.max_submesh_faces) return false;
    if (options_.max_submesh_area) {
      double a = 0;
      for (auto f : faces) a += area_[f];
      if (a > *options_.max_submesh_area) return false;
    }
    return true;
  }

  // Dijkstra over the face adjacency graph restricted to `faces` (marked in `member_`), from
  // the given seeds; writes the nearest seed's index into `owner` and returns the farthest face.
  std::uint32_t grow(const std::vector<std::uint32_t>& seeds, std::vector<int>* owner) {
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      dist_[seeds[i]] = 0;
      if (owner) (*owner)[seeds[i]] = static_cast<int>(i);
      queue.push({0.0, seeds[i]});
    }
    std::uint32_t farthest = seeds.front();
    double far_d = -1;
    while (!queue.empty()) {
      const auto [d, f] = queue.top();
      queue.pop();
      if (d > dist_[f]) continue;
      if (d > far_d || (d == far_d && f < farthest)) {
        far_d = d;
        farthest = f;
      }
      for (auto h : mesh_.fh_range(mesh_.face_handle(f))) {
        const auto g = mesh_.opposite_face_handle(h);
        if (!g.is_valid() || member_[g.idx()] != member_stamp_) continue;
        const double nd = d + (centroid_[f] - centroid_[g.idx()]).norm();
        if (nd < dist_[g.idx()]) {
          dist_[g.idx()] = nd;
          if (owner) (*owner)[g.idx()] = (*owner)[f];
          queue.push({nd, static_cast<std::uint32_t>(g.idx())});
        }
      }
    }
    return farthest;
  }

  void reset_distances(const std::vector<std::uint32_t>& faces) {
    for (auto f : faces) dist_[f] = std::numeric_limits<double>::infinity();
  }

  std::size_t split_until_bounded_discs() {
    std::vector<std::vector<std::uint32_t>> regions(region_count_);
    for (auto f : mesh_.faces()) regions[label_[f.idx()]].push_back(f.idx());
    std::vector<std::vector<std::uint32_t>> work;
    for (auto& r : regions)
      if (!r.empty()) work.push_back(std::move(r));
    std::reverse(work.begin(), work.end());  // pop in ascending order of first face

    member_.assign(mesh_.n_faces(), 0);
    dist_.assign(mesh_.n_faces(), std::numeric_limits<double>::infinity());
    std::vector<int> owner(mesh_.n_faces(), -1);
    std::vector<std::vector<std::uint32_t>> done;
    std::size_t bisections = 0;
    while (!work.empty()) {
      context_.throw_if_cancelled();
      auto faces = std::move(work.back());
      work.pop_back();
      if (faces.size() <= 1 || (within_caps(faces) && is_topological_disc(mesh_, faces))) {
        done.push_back(std::move(faces));
        continue;
      }
      ++member_stamp_;
      for (auto f : faces) member_[f] = member_stamp_;
      std::vector<std::uint32_t> seeds;
      const std::size_t pieces = pieces_needed(faces);
      if (pieces >= 4) {  // far over the caps: split into many pieces in one Dijkstra pass
        seeds = grid_seeds(faces, pieces);
      }
      if (seeds.size() < 2) {  // bisect: two far-apart seeds
        reset_distances(faces);
        const std::uint32_t a = grow({faces.front()}, nullptr);
        reset_distances(faces);
        seeds = {a, grow({a}, nullptr)};
      }
      reset_distances(faces);
      grow(seeds, &owner);
      std::vector<std::vector<std::uint32_t>> parts(seeds.size());
      for (auto f : faces) parts[owner[f]].push_back(f);
      parts.erase(std::remove_if(parts.begin(), parts.end(), [](const auto& p) { return p.empty(); }), parts.end());
      if (parts.size() < 2) {  // cannot happen for distinct seeds; keep the region whole
        done.push_back(std::move(faces));
        continue;
      }
      bisections += parts.size() - 1;
      for (auto it = parts.rbegin(); it != parts.rend(); ++it) work.push_back(std::move(*it));
    }
    for (std::size_t r = 0; r < done.size(); ++r)
      for (auto f : done[r]) label_[f] = static_cast<int>(r);
    return bisections;
  }

  // Ids in order of each submesh's lowest face, so labels do not depend on processing order.
  int renumber() {
    std::vector<int> map(mesh_.n_faces(), -1);
    int next = 0;
    for (auto& l : label_) {
      if (map[l] < 0) map[l] = next++;
      l = map[l];
    }
    return next;
  }

  const TriMesh& mesh_;
  FeatureSegmentationOptions options_;
  const RunContext& context_;
  std::vector<OpenMesh::Vec3d> centroid_, normal_;
  std::vector<double> area_;
  std::vector<char> sharp_;
  std::vector<int> label_;
  int region_count_ = 0;
  std::vector<int> member_;
  int member_stamp_ = 0;
  std::vector<double> dist_;
};

}  // namespace

bool is_topological_disc(const TriMesh& mesh, const std::vector<std::uint32_t>& faces) {
  if (faces.empty()) return false;
  std::vector<std::uint32_t> sorted(faces);
  std::sort(sorted.begin(), sorted.end());
  auto inside = [&](OpenMesh::FaceHandle f) {
    return f.is_valid() && std::binary_search(sorted.begin(), sorted.end(), static_cast<std::uint32_t>(f.idx()));
  };
  // Vertices, edges, and the boundary halfedges keyed by their start vertex (sorted vectors).
  std::vector<int> vertices;
  std::vector<std::pair<int, int>> outgoing;  // (from vertex, halfedge)
  vertices.reserve(sorted.size() * 3);
  long edges = 0;
  for (auto fi : sorted) {
    for (auto h : mesh.fh_range(mesh.face_handle(fi))) {
      vertices.push_back(mesh.to_vertex_handle(h).idx());
      const auto opp = mesh.opposite_halfedge_handle(h);
      const bool boundary = !inside(mesh.face_handle(opp));
      if (boundary || h.idx() < opp.idx()) ++edges;
      if (boundary) outgoing.emplace_back(mesh.from_vertex_handle(h).idx(), h.idx());
    }
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  const long chi = static_cast<long>(vertices.size()) - edges + static_cast<long>(sorted.size());
  if (chi != 1 || outgoing.empty()) return false;
  std::sort(outgoing.begin(), outgoing.end());
  for (std::size_t i = 1; i < outgoing.size(); ++i)
    if (outgoing[i].first == outgoing[i - 1].first) return false;  // boundary touches itself
  // Exactly one loop: follow boundary halfedges from the first one.
  const int start = outgoing.front().second;
  int h = start;
  std::size_t steps = 0;
  do {
    const int v = mesh.to_vertex_handle(OpenMesh::HalfedgeHandle(h)).idx();
    const auto it = std::lower_bound(outgoing.begin(), outgoing.end(), std::make_pair(v, -1));
    if (it == outgoing.end() || it->first != v) return false;
    h = it->second;
    ++steps;
  } while (h != start && steps <= outgoing.size());
  return h == start && steps == outgoing.size();
}

SegmentationResult segment_by_features(const TriMesh& mesh, const FeatureSegmentationOptions& options,
                                       const RunContext& context) {
  return Segmenter(mesh, options, context).run();
}

}  // namespace dcquad
