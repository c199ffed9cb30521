#include "core/geometry/triangle_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "core/error.h"

namespace dcquad {
namespace {

constexpr std::uint32_t kLeafSize = 4;
constexpr int kBins = 64;  // centroid bins used to find a near-median split
// Every split keeps at least a quarter of the triangles on each side, so the depth is below
// log_{4/3}(2^32) + 1 < 79 and a traversal stack of this size (one pending sibling per level)
// can never overflow.
constexpr int kStackSize = 96;
// Queries farther than 1e6 x the tree's diagonal from its box are "far" (see closest_point).
constexpr double kFarRatioSquared = 1e12;
constexpr double kFarSlack = 1e-9;

// A triangle during the build: its centroid (float is enough to choose splits; the node boxes
// are refitted exactly from the corners afterwards) and its build-list index.
struct BuildItem {
  float centroid[3];
  std::uint32_t index;
};

struct BuildTask {
  std::uint32_t node, begin, end;
};

double box_squared_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double below = lo[k] - p[k];
    const double above = p[k] - hi[k];
    const double d = below > 0 ? below : (above > 0 ? above : 0.0);
    d2 += d * d;
  }
  return d2;
}

ClosestPoint make_result(const Vec3& p, const Vec3& point, const Vec3& barycentric) {
  return ClosestPoint{point, (p - point).squaredNorm(), 0, barycentric};
}

// Closest point on segment [a, b]: returns the parameter t in [0, 1] of a + t (b - a).
double segment_parameter(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (!(len2 > 0)) return 0.0;
  return std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
}

// A (numerically) collinear or collapsed triangle: the closest of its three edges.
ClosestPoint closest_point_on_degenerate(const Vec3& p, const Vec3& a, const Vec3& b,
                                         const Vec3& c) {
  const double tab = segment_parameter(p, a, b);
  const double tbc = segment_parameter(p, b, c);
  const double tca = segment_parameter(p, c, a);
  std::array<ClosestPoint, 3> candidates{
      make_result(p, a + tab * (b - a), Vec3(1 - tab, tab, 0)),
      make_result(p, b + tbc * (c - b), Vec3(0, 1 - tbc, tbc)),
      make_result(p, c + tca * (a - c), Vec3(tca, 0, 1 - tca)),
  };
  std::size_t best = 0;
  for (std::size_t k = 1; k < 3; ++k)
    if (candidates[k].squared_distance < candidates[best].squared_distance) best = k;
  return candidates[best];
}

}  // namespace

ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                       const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  // Sliver guard: below sin(angle) ~ 1e-10 the region tests divide by (near) zero.
  const double n2 = ab.cross(ac).squaredNorm();
  if (!(n2 > 1e-20 * ab.squaredNorm() * ac.squaredNorm()))
    return closest_point_on_degenerate(p, a, b, c);

  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return make_result(p, a, Vec3(1, 0, 0));

  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return make_result(p, b, Vec3(0, 1, 0));

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return make_result(p, a + v * ab, Vec3(1 - v, v, 0));
  }

  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return make_result(p, c, Vec3(0, 0, 1));

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return make_result(p, a + w * ac, Vec3(1 - w, 0, w));
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return make_result(p, b + w * (c - b), Vec3(0, 1 - w, w));
  }

  const double denom = va + vb + vc;
  if (!(denom > 0)) return closest_point_on_degenerate(p, a, b, c);
  const double v = vb / denom;
  const double w = vc / denom;
  return make_result(p, a + ab * v + ac * w, Vec3(1 - v - w, v, w));
}

TriangleBVH::TriangleBVH(const std::vector<Vec3>& points,
                         const std::vector<std::uint32_t>& triangles) {
  if (triangles.size() % 3 != 0)
    throw Error(ErrorKind::kInvalidInput,
                "TriangleBVH: triangle index list size " + std::to_string(triangles.size()) +
                    " is not a multiple of 3");
  if (triangles.size() / 3 >= std::numeric_limits<std::uint32_t>::max())
    throw Error(ErrorKind::kResourceExhausted, "TriangleBVH: too many triangles");
  for (std::size_t i = 0; i < triangles.size(); ++i)
    if (triangles[i] >= points.size())
      throw Error(ErrorKind::kInvalidInput,
                  "TriangleBVH: triangle " + std::to_string(i / 3) + " references vertex " +
                      std::to_string(triangles[i]) + " but there are " +
                      std::to_string(points.size()) + " points");
  build(points, triangles);
}

TriangleBVH::TriangleBVH(const IndexedMesh& mesh) {
  std::size_t n = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    if (mesh.face_degree(f) >= 3) n += mesh.face_degree(f) - 2;
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw Error(ErrorKind::kResourceExhausted, "TriangleBVH: too many triangles");
  std::vector<std::uint32_t> triangles;
  triangles.reserve(3 * n);
  tri_to_face_.reserve(n);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::uint32_t degree = mesh.face_degree(f);
    const std::uint32_t* fv = mesh.face_begin(f);
    for (std::uint32_t k = 0; k < degree; ++k)
      if (fv[k] >= mesh.num_vertices())
        throw Error(ErrorKind::kInvalidInput,
                    "TriangleBVH: face " + std::to_string(f) + " references vertex " +
                        std::to_string(fv[k]) + " but the mesh has " +
                        std::to_string(mesh.num_vertices()) + " vertices");
    for (std::uint32_t k = 1; k + 1 < degree; ++k) {
      triangles.insert(triangles.end(), {fv[0], fv[k], fv[k + 1]});
      tri_to_face_.push_back(static_cast<std::uint32_t>(f));
    }
  }
  build(mesh.points, triangles);
}

std::uint32_t TriangleBVH::triangle_to_face(std::uint32_t triangle) const {
  if (triangle >= triangle_count_)
    throw Error(ErrorKind::kInvalidInput, "TriangleBVH: triangle index out of range");
  return tri_to_face_.empty() ? triangle : tri_to_face_[triangle];
}

void TriangleBVH::build(const std::vector<Vec3>& points,
                        const std::vector<std::uint32_t>& triangles) {
  const std::uint32_t n = static_cast<std::uint32_t>(triangles.size() / 3);
  triangle_count_ = n;
  if (n == 0) return;

  std::vector<BuildItem> items(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const Vec3 c =
        (points[triangles[3 * t]] + points[triangles[3 * t + 1]] + points[triangles[3 * t + 2]]) /
        3.0;
    items[t] = BuildItem{{static_cast<float>(c.x()), static_cast<float>(c.y()),
                          static_cast<float>(c.z())},
                         t};
  }

  // Top-down split of the longest axis of the centroid bounds near the object median: the
  // centroids are binned along the axis and partitioned at the bin where the count crosses one
  // half; when that leaves fewer than a quarter on one side (clustered centroids), an exact
  // median (nth_element, ties by index) is used instead, so every split keeps at least a quarter
  // on each side and the depth stays below log_{4/3}(n) + 1. Children of a node are allocated
  // together (left = first, right = first + 1), always after their parent.
  const Node empty_node{Vec3::Zero(), Vec3::Zero(), 0, 0, 0};
  nodes_.reserve(2 * (n / 2 + 1));
  nodes_.push_back(empty_node);
  std::vector<BuildTask> stack{{0, 0, n}};
  std::array<std::uint32_t, kBins> bin_count;
  while (!stack.empty()) {
    const BuildTask task = stack.back();
    stack.pop_back();
    const std::uint32_t count = task.end - task.begin;
    if (count <= kLeafSize) {
      nodes_[task.node].first = task.begin;
      nodes_[task.node].count = count;
      nodes_[task.node].right = 0;
      continue;
    }
    float lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::numeric_limits<float>::max();
      hi[k] = std::numeric_limits<float>::lowest();
    }
    for (std::uint32_t i = task.begin; i < task.end; ++i)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], items[i].centroid[k]);
        hi[k] = std::max(hi[k], items[i].centroid[k]);
      }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;

    std::uint32_t mid = task.begin;
    const float extent = hi[axis] - lo[axis];
    if (extent > 0) {
      const float scale = static_cast<float>(kBins) / extent;
      auto bin_of = [&](const BuildItem& item) {
        const int b = static_cast<int>((item.centroid[axis] - lo[axis]) * scale);
        return std::clamp(b, 0, kBins - 1);
      };
      bin_count.fill(0);
      for (std::uint32_t i = task.begin; i < task.end; ++i) ++bin_count[bin_of(items[i])];
      std::uint32_t below = 0;
      int split = 0;  // items in bins [0, split) go left
      while (split < kBins && 2 * (below + bin_count[split]) <= count) below += bin_count[split++];
      // The bin that crosses one half goes left if that lands nearer to it (no underflow:
      // below <= count / 2 < below + bin_count[split]).
      if (split < kBins && below + bin_count[split] - count / 2 < count / 2 - below)
        below += bin_count[split++];
      if (4 * std::min(below, count - below) >= count) {
        mid = static_cast<std::uint32_t>(
            std::partition(items.begin() + task.begin, items.begin() + task.end,
                           [&](const BuildItem& item) { return bin_of(item) < split; }) -
            items.begin());
      }
    }
    if (mid == task.begin) {
      mid = task.begin + count / 2;
      // A total order (ties by index) makes the partition independent of the input order.
      std::nth_element(items.begin() + task.begin, items.begin() + mid,
                       items.begin() + task.end, [axis](const BuildItem& x, const BuildItem& y) {
                         if (x.centroid[axis] != y.centroid[axis])
                           return x.centroid[axis] < y.centroid[axis];
                         return x.index < y.index;
                       });
    }
    const std::uint32_t left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(empty_node);
    nodes_.push_back(empty_node);
    nodes_[task.node].first = left;
    nodes_[task.node].count = 0;
    nodes_[task.node].right = left + 1;
    stack.push_back({left + 1, mid, task.end});
    stack.push_back({left, task.begin, mid});
  }

  // The corners, in tree order.
  original_index_.resize(n);
  slot_of_original_.resize(n);
  a_.resize(n);
  b_.resize(n);
  c_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t t = items[i].index;
    original_index_[i] = t;
    slot_of_original_[t] = i;
    a_[i] = points[triangles[3 * t]];
    b_[i] = points[triangles[3 * t + 1]];
    c_[i] = points[triangles[3 * t + 2]];
  }

  // Exact boxes, bottom-up (children always have larger indices than their parent).
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& node = nodes_[i];
    if (node.count > 0) {
      node.lo = a_[node.first];
      node.hi = a_[node.first];
      for (std::uint32_t t = node.first; t < node.first + node.count; ++t) {
        node.lo = node.lo.cwiseMin(a_[t]).cwiseMin(b_[t]).cwiseMin(c_[t]);
        node.hi = node.hi.cwiseMax(a_[t]).cwiseMax(b_[t]).cwiseMax(c_[t]);
      }
    } else {
      node.lo = nodes_[node.first].lo.cwiseMin(nodes_[node.right].lo);
      node.hi = nodes_[node.first].hi.cwiseMax(nodes_[node.right].hi);
    }
  }
}

ClosestPoint TriangleBVH::closest_point(const Vec3& query) const {
  return closest_point(query, std::nullopt);
}

ClosestPoint TriangleBVH::closest_point(const Vec3& query,
                                        std::optional<std::uint32_t> hint) const {
  if (empty()) throw Error(ErrorKind::kInvalidInput, "TriangleBVH: query on an empty tree");

  ClosestPoint best{Vec3::Zero(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<std::uint32_t>::max(), Vec3::Zero()};
  auto consider = [&](std::uint32_t slot) {
    const ClosestPoint cp = closest_point_on_triangle(query, a_[slot], b_[slot], c_[slot]);
    const std::uint32_t original = original_index_[slot];
    if (cp.squared_distance < best.squared_distance ||
        (cp.squared_distance == best.squared_distance && original < best.triangle)) {
      best = cp;
      best.triangle = original;
    }
  };
  // A query far from the tree sees all of it at (numerically) one distance: exact pruning would
  // visit every node, so there a node is pruned unless it may be closer by a relative kFarSlack.
  const double root_d2 = box_squared_distance(query, nodes_[0].lo, nodes_[0].hi);
  const bool far = root_d2 > kFarRatioSquared * (nodes_[0].hi - nodes_[0].lo).squaredNorm();
  const double shrink = far ? 1.0 - kFarSlack : 1.0;
  // The hint only tightens the initial bound; the result is the same as without it (ignored for
  // far queries, whose answer would depend on it).
  if (!far && hint && *hint < slot_of_original_.size()) consider(slot_of_original_[*hint]);

  struct Entry {
    std::uint32_t node;
    double d2;
  };
  std::array<Entry, kStackSize> stack;
  int top = 0;
  std::uint32_t node = 0;
  double node_d2 = root_d2;
  for (;;) {
    if (node_d2 <= best.squared_distance * shrink) {
      const Node& n = nodes_[node];
      if (n.count > 0) {
        for (std::uint32_t t = n.first; t < n.first + n.count; ++t) consider(t);
      } else {
        const double dl = box_squared_distance(query, nodes_[n.first].lo, nodes_[n.first].hi);
        const double dr = box_squared_distance(query, nodes_[n.right].lo, nodes_[n.right].hi);
        const bool left_first = dl <= dr;
        const std::uint32_t near_node = left_first ? n.first : n.right;
        const std::uint32_t far_node = left_first ? n.right : n.first;
        const double near_d2 = left_first ? dl : dr;
        const double far_d2 = left_first ? dr : dl;
        if (far_d2 <= best.squared_distance * shrink) stack[top++] = Entry{far_node, far_d2};
        node = near_node;
        node_d2 = near_d2;
        continue;
      }
    }
    if (top == 0) break;
    --top;
    node = stack[top].node;
    node_d2 = stack[top].d2;
  }
  return best;
}

}  // namespace dcquad
