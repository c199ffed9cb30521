#include "segmentation/feature_segmentation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <string>

#include "core/error.h"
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
    centroid_.resize(mesh.n_faces());
    area_.resize(mesh.n_faces());
    have_geometry_.assign(mesh.n_faces(), 0);
  }

  // Bisection only, from given labels: each label's connected components become the regions.
  SegmentationResult split(std::vector<int> labels) {
    if (labels.size() != mesh_.n_faces())
      throw Error(ErrorKind::kInvalidInput, "split_into_bounded_discs: one label per face is needed");
    for (int l : labels)
      if (l < 0) throw Error(ErrorKind::kInvalidInput, "split_into_bounded_discs: negative label");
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
        for (auto g : mesh_.ff_range(f)) {
          if (label_[g.idx()] < 0 && labels[g.idx()] == labels[f.idx()]) {
            label_[g.idx()] = region_count_;
            stack.push_back(g);
          }
        }
      }
      ++region_count_;
    }
    SegmentationResult result;
    result.feature_regions = static_cast<std::size_t>(region_count_);
    result.bisections = split_until_bounded_discs();
    result.submesh_count = renumber();
    result.face_label = std::move(label_);
    return result;
  }

  SegmentationResult run() {
    SegmentationResult result;
    find_sharp_edges();
    result.gaps_closed = close_feature_gaps();
    result.dangling_spurs = count_dangling_ends();
    grow_feature_regions();
    result.feature_regions = static_cast<std::size_t>(region_count_);
    result.merged_regions = merge_small_regions();
    result.bisections = split_until_bounded_discs();
    result.submesh_count = renumber();
    if (!options_.merge_groups.empty()) {  // ids of the result so far, as the user saw them
      SegmentationResult merged = apply_merge_list(mesh_, std::move(label_), options_.merge_groups, options_, context_);
      result.bisections += merged.bisections;
      result.submesh_count = merged.submesh_count;
      label_ = std::move(merged.face_label);
    }
    result.face_label = std::move(label_);
    result.sharp_edge = std::move(sharp_);
    return result;
  }

 private:
  void find_sharp_edges() {
    normal_.reserve(mesh_.n_faces());
    for (auto f : mesh_.faces()) normal_.push_back(mesh_.calc_face_normal(f));
    const double cos_threshold = std::cos(options_.feature_angle_deg * kPi / 180.0);
    sharp_.assign(mesh_.n_edges(), 0);
    for (auto e : mesh_.edges()) {
      if (mesh_.is_boundary(e)) continue;
      const auto& n0 = normal_[mesh_.face_handle(mesh_.halfedge_handle(e, 0)).idx()];
      const auto& n1 = normal_[mesh_.face_handle(mesh_.halfedge_handle(e, 1)).idx()];
      sharp_[e.idx()] = OpenMesh::dot(n0, n1) < cos_threshold;
    }
  }

  int sharp_degree(OpenMesh::VertexHandle v) const {
    int d = 0;
    for (auto e : mesh_.ve_range(v)) d += sharp_[e.idx()];
    return d;
  }

  // A chain end: one sharp edge, not on the open boundary.
  bool is_chain_end(OpenMesh::VertexHandle v) const { return !mesh_.is_boundary(v) && sharp_degree(v) == 1; }

  // Closes short gaps: from every chain end (ascending vertex id), Dijkstra over non-sharp edges
  // up to the gap length; the first vertex reached that is another chain end, on another chain,
  // or on the open boundary is joined to it by marking the path's edges sharp.
  std::size_t close_feature_gaps() {
    if (options_.max_gap_edges <= 0 || mesh_.n_edges() == 0) return 0;
    double total = 0;
    for (auto e : mesh_.edges()) total += mesh_.calc_edge_length(e);
    const double max_gap = options_.max_gap_edges * total / static_cast<double>(mesh_.n_edges());
    // Chains: connected components of the sharp edges, over vertices.
    UnionFind chains(static_cast<int>(mesh_.n_vertices()));
    for (auto e : mesh_.edges())
      if (sharp_[e.idx()])
        chains.unite(mesh_.to_vertex_handle(mesh_.halfedge_handle(e, 0)).idx(),
                     mesh_.from_vertex_handle(mesh_.halfedge_handle(e, 0)).idx());
    std::vector<double> dist(mesh_.n_vertices(), std::numeric_limits<double>::infinity());
    std::vector<int> via(mesh_.n_vertices(), -1);  // halfedge arriving at the vertex
    std::vector<int> touched;
    std::size_t closed = 0;
    for (auto v : mesh_.vertices()) {
      if (!is_chain_end(v)) continue;
      context_.throw_if_cancelled();
      using Item = std::pair<double, int>;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
      dist[v.idx()] = 0;
      touched.push_back(v.idx());
      queue.push({0.0, v.idx()});
      int target = -1;
      while (!queue.empty()) {
        const auto [d, u] = queue.top();
        queue.pop();
        if (d > dist[u]) continue;
        const OpenMesh::VertexHandle uh(u);
        if (u != v.idx()) {
          const bool other_chain = sharp_degree(uh) > 0 && chains.find(u) != chains.find(v.idx());
          if (is_chain_end(uh) || other_chain || mesh_.is_boundary(uh)) {
            target = u;
            break;
          }
        }
        for (auto h : mesh_.voh_range(uh)) {
          if (sharp_[mesh_.edge_handle(h).idx()]) continue;
          const int w = mesh_.to_vertex_handle(h).idx();
          const double nd = d + mesh_.calc_edge_length(h);
          if (nd <= max_gap && nd < dist[w]) {
            if (!std::isfinite(dist[w])) touched.push_back(w);
            dist[w] = nd;
            via[w] = h.idx();
            queue.push({nd, w});
          }
        }
      }
      if (target >= 0) {
        for (int u = target; u != v.idx();) {
          const OpenMesh::HalfedgeHandle h(via[u]);
          sharp_[mesh_.edge_handle(h).idx()] = 1;
          chains.unite(u, mesh_.from_vertex_handle(h).idx());
          u = mesh_.from_vertex_handle(h).idx();
        }
        ++closed;
      }
      for (int u : touched) {
        dist[u] = std::numeric_limits<double>::infinity();
        via[u] = -1;
      }
      touched.clear();
    }
    return closed;
  }

  std::size_t count_dangling_ends() const {
    std::size_t n = 0;
    for (auto v : mesh_.vertices()) n += is_chain_end(v);
    return n;
  }

  void grow_feature_regions() {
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
    for (auto f : mesh_.faces()) area[label_[f.idx()]] += face_area(f.idx());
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
  std::size_t pieces_needed(const std::vector<std::uint32_t>& faces) {
    std::size_t n = (faces.size() + options_.max_submesh_faces - 1) / options_.max_submesh_faces;
    if (options_.max_submesh_area) {
      double a = 0;
      for (auto f : faces) a += face_area(f);
      n = std::max(n, static_cast<std::size_t>(std::ceil(a / *options_.max_submesh_area)));
    }
    return std::max<std::size_t>(n, 1);
  }

  // Seeds for splitting a large region into about `pieces` parts in one pass: the face nearest to
  // the mean centroid of each cell of a grid whose cells hold about one piece's area.
  std::vector<std::uint32_t> grid_seeds(const std::vector<std::uint32_t>& faces, std::size_t pieces) {
    double area = 0;
    OpenMesh::Vec3d lo = face_centroid(faces.front()), hi = lo;
    for (auto f : faces) {
      area += face_area(f);
      lo.minimize(face_centroid(f));
      hi.maximize(face_centroid(f));
    }
    const double cell = std::sqrt(area / static_cast<double>(pieces));
    auto key_of = [&](std::uint32_t f) {
      const auto d = (face_centroid(f) - lo) / cell;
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
      while (end < keyed.size() && keyed[end].first == keyed[begin].first) mean += face_centroid(keyed[end++].second);
      mean /= static_cast<double>(end - begin);
      std::uint32_t best = keyed[begin].second;
      double best_d = std::numeric_limits<double>::infinity();
      for (std::size_t i = begin; i < end; ++i) {
        const double d = (face_centroid(keyed[i].second) - mean).sqrnorm();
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

  bool is_kept_whole(const std::vector<std::uint32_t>& faces) {
    const RegionTopology t = topology(faces);
    if (!options_.keep_cylinders)
      return t.components == 1 && t.euler_characteristic == 1 && t.boundary_loops == 1 && t.simple_boundary;
    return t.components == 1 && t.simple_boundary &&
           ((t.euler_characteristic == 1 && t.boundary_loops == 1) ||
            (t.euler_characteristic == 0 && t.boundary_loops == 2));
  }

  // region_topology(mesh_, faces) with stamped marks instead of sorted look-ups: O(faces), the
  // same figures (faces are distinct). Leaves member_ marking `faces`.
  RegionTopology topology(const std::vector<std::uint32_t>& faces) {
    RegionTopology t;
    if (faces.empty()) return t;
    if (vertex_mark_.empty()) {
      vertex_mark_.assign(mesh_.n_vertices(), 0);
      vertex_out_.assign(mesh_.n_vertices(), 0);
      face_seen_.assign(mesh_.n_faces(), 0);
      halfedge_mark_.assign(mesh_.n_halfedges(), 0);
    }
    const int stamp = ++member_stamp_;
    for (auto f : faces) member_[f] = stamp;
    auto inside = [&](OpenMesh::FaceHandle f) { return f.is_valid() && member_[f.idx()] == stamp; };
    long vertices = 0, edges = 0;
    boundary_.clear();
    for (auto fi : faces) {
      for (auto h : mesh_.fh_range(mesh_.face_handle(static_cast<int>(fi)))) {
        const int v = mesh_.to_vertex_handle(h).idx();
        if (vertex_mark_[v] != stamp) {
          vertex_mark_[v] = stamp;
          vertex_out_[v] = 0;
          ++vertices;
        }
        const auto opp = mesh_.opposite_halfedge_handle(h);
        const bool boundary = !inside(mesh_.face_handle(opp));
        if (boundary || h.idx() < opp.idx()) ++edges;
        if (boundary) boundary_.push_back(h.idx());
      }
    }
    for (int h : boundary_) {
      const int from = mesh_.from_vertex_handle(OpenMesh::HalfedgeHandle(h)).idx();
      if (++vertex_out_[from] > 1) t.simple_boundary = false;
      halfedge_mark_[h] = stamp;  // a boundary halfedge of the region, not yet walked
    }
    t.euler_characteristic = static_cast<int>(vertices - edges + static_cast<long>(faces.size()));
    std::vector<std::uint32_t>& stack = stack_;
    for (auto seed : faces) {
      if (face_seen_[seed] == stamp) continue;
      ++t.components;
      face_seen_[seed] = stamp;
      stack.push_back(seed);
      while (!stack.empty()) {
        const auto f = stack.back();
        stack.pop_back();
        for (auto g : mesh_.ff_range(mesh_.face_handle(static_cast<int>(f)))) {
          if (member_[g.idx()] == stamp && face_seen_[g.idx()] != stamp) {
            face_seen_[g.idx()] = stamp;
            stack.push_back(static_cast<std::uint32_t>(g.idx()));
          }
        }
      }
    }
    const int walked = -stamp;
    for (int start : boundary_) {
      if (halfedge_mark_[start] != stamp) continue;
      ++t.boundary_loops;
      OpenMesh::HalfedgeHandle h(start);
      for (std::size_t steps = 0; steps <= boundary_.size(); ++steps) {
        if (halfedge_mark_[h.idx()] != stamp) break;
        halfedge_mark_[h.idx()] = walked;
        OpenMesh::HalfedgeHandle n = mesh_.next_halfedge_handle(h);
        while (inside(mesh_.face_handle(mesh_.opposite_halfedge_handle(n))))
          n = mesh_.next_halfedge_handle(mesh_.opposite_halfedge_handle(n));
        h = n;
      }
    }
    return t;
  }

  bool within_caps(const std::vector<std::uint32_t>& faces) {
    if (faces.size() > options_.max_submesh_faces) return false;
    if (options_.max_submesh_area) {
      double a = 0;
      for (auto f : faces) a += face_area(f);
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
        const double nd = d + (face_centroid(f) - face_centroid(g.idx())).norm();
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
      if (faces.size() <= 1 || (within_caps(faces) && is_kept_whole(faces))) {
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
  // Centroid and area of a face, computed on first use (a full-mesh split visits few faces' geometry).
  const OpenMesh::Vec3d& face_centroid(std::size_t f) {
    if (!have_geometry_[f]) compute_geometry(f);
    return centroid_[f];
  }
  double face_area(std::size_t f) {
    if (!have_geometry_[f]) compute_geometry(f);
    return area_[f];
  }
  void compute_geometry(std::size_t f) {
    const auto fh = mesh_.face_handle(static_cast<int>(f));
    centroid_[f] = mesh_.calc_face_centroid(fh);
    area_[f] = mesh_.calc_face_area(fh);
    have_geometry_[f] = 1;
  }

  std::vector<OpenMesh::Vec3d> centroid_, normal_;
  std::vector<char> have_geometry_;
  std::vector<double> area_;
  std::vector<char> sharp_;
  std::vector<int> label_;
  int region_count_ = 0;
  std::vector<int> member_;
  int member_stamp_ = 0;
  // Scratch of topology(): stamps per vertex, face and halfedge, outgoing boundary counts.
  std::vector<int> vertex_mark_, vertex_out_, face_seen_, halfedge_mark_;
  std::vector<int> boundary_;
  std::vector<std::uint32_t> stack_;
  std::vector<double> dist_;
};

}  // namespace

SegmentationResult split_into_bounded_discs(const TriMesh& mesh, std::vector<int> face_label,
                                            const FeatureSegmentationOptions& options, const RunContext& context) {
  return Segmenter(mesh, options, context).split(std::move(face_label));
}

RegionTopology region_topology(const TriMesh& mesh, const std::vector<std::uint32_t>& faces) {
  RegionTopology t;
  if (faces.empty()) return t;
  std::vector<std::uint32_t> sorted(faces);
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  auto index_of = [&](OpenMesh::FaceHandle f) -> long {
    if (!f.is_valid()) return -1;
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), static_cast<std::uint32_t>(f.idx()));
    return it != sorted.end() && *it == static_cast<std::uint32_t>(f.idx()) ? it - sorted.begin() : -1;
  };
  auto inside = [&](OpenMesh::FaceHandle f) { return index_of(f) >= 0; };
  std::vector<int> vertices;
  std::vector<std::pair<int, int>> outgoing;  // (from vertex, boundary halfedge)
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
  t.euler_characteristic =
      static_cast<int>(static_cast<long>(vertices.size()) - edges + static_cast<long>(sorted.size()));
  std::sort(outgoing.begin(), outgoing.end());
  for (std::size_t i = 1; i < outgoing.size(); ++i)
    if (outgoing[i].first == outgoing[i - 1].first) t.simple_boundary = false;
  // Components: flood fill over edges shared by two member faces.
  std::vector<char> seen(sorted.size(), 0);
  std::vector<std::size_t> stack;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (seen[i]) continue;
    ++t.components;
    seen[i] = 1;
    stack.push_back(i);
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      for (auto g : mesh.ff_range(mesh.face_handle(sorted[k]))) {
        const long j = index_of(g);
        if (j >= 0 && !seen[j]) {
          seen[j] = 1;
          stack.push_back(static_cast<std::size_t>(j));
        }
      }
    }
  }
  // Boundary loops: the next boundary halfedge turns round the end vertex inside the region.
  std::vector<int> boundary_halfedges;
  for (const auto& o : outgoing) boundary_halfedges.push_back(o.second);
  std::sort(boundary_halfedges.begin(), boundary_halfedges.end());
  std::vector<char> visited(boundary_halfedges.size(), 0);
  auto slot = [&](OpenMesh::HalfedgeHandle h) {
    return static_cast<std::size_t>(std::lower_bound(boundary_halfedges.begin(), boundary_halfedges.end(), h.idx()) -
                                    boundary_halfedges.begin());
  };
  for (std::size_t i = 0; i < boundary_halfedges.size(); ++i) {
    if (visited[i]) continue;
    ++t.boundary_loops;
    OpenMesh::HalfedgeHandle h(boundary_halfedges[i]);
    for (std::size_t steps = 0; steps <= boundary_halfedges.size(); ++steps) {
      const std::size_t k = slot(h);
      if (k >= visited.size() || visited[k]) break;
      visited[k] = 1;
      OpenMesh::HalfedgeHandle n = mesh.next_halfedge_handle(h);
      while (inside(mesh.face_handle(mesh.opposite_halfedge_handle(n))))
        n = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(n));
      h = n;
    }
  }
  return t;
}

SegmentationResult apply_merge_list(const TriMesh& mesh, std::vector<int> face_label,
                                    const std::vector<std::vector<int>>& groups,
                                    const FeatureSegmentationOptions& caps, const RunContext& context) {
  if (face_label.size() != mesh.n_faces())
    throw Error(ErrorKind::kInvalidInput, "apply_merge_list: one label per face is needed");
  int count = 0;
  for (int l : face_label) {
    if (l < 0) throw Error(ErrorKind::kInvalidInput, "apply_merge_list: negative label");
    count = std::max(count, l + 1);
  }
  UnionFind uf(count);
  for (const auto& group : groups)
    for (int id : group) {
      if (id < 0 || id >= count)
        throw Error(ErrorKind::kInvalidInput, "segmentation: merge group names submesh " + std::to_string(id) +
                                                  " but there are " + std::to_string(count));
      uf.unite(group.front(), id);
    }
  for (auto& l : face_label) l = uf.find(l);
  FeatureSegmentationOptions split_options = caps;
  split_options.merge_groups.clear();
  return split_into_bounded_discs(mesh, std::move(face_label), split_options, context);
}

bool is_topological_disc(const TriMesh& mesh, const std::vector<std::uint32_t>& faces) {
  const RegionTopology t = region_topology(mesh, faces);
  return t.components == 1 && t.euler_characteristic == 1 && t.boundary_loops == 1 && t.simple_boundary;
}

bool is_topological_annulus(const TriMesh& mesh, const std::vector<std::uint32_t>& faces) {
  const RegionTopology t = region_topology(mesh, faces);
  return t.components == 1 && t.euler_characteristic == 0 && t.boundary_loops == 2 && t.simple_boundary;
}

SegmentationResult segment_by_features(const TriMesh& mesh, const FeatureSegmentationOptions& options,
                                       const RunContext& context) {
  return Segmenter(mesh, options, context).run();
}

}  // namespace dcquad
