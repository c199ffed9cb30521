#include "segmentation/classify.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace dcquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The vertices of a curve use in walking order.
std::vector<std::uint32_t> walk_of(const Partition& p, const CurveUse& use) {
  std::vector<std::uint32_t> vs = p.curves[use.curve].vertices;
  if (use.reversed) std::reverse(vs.begin(), vs.end());
  return vs;
}

// The first vertex at least `length` along the walk from its start (or its last vertex).
OpenMesh::Vec3d point_along(const TriMesh& mesh, const std::vector<std::uint32_t>& walk, double length) {
  double acc = 0;
  for (std::size_t i = 1; i < walk.size(); ++i) {
    acc += (mesh.point(mesh.vertex_handle(walk[i])) - mesh.point(mesh.vertex_handle(walk[i - 1]))).norm();
    if (acc >= length) return mesh.point(mesh.vertex_handle(walk[i]));
  }
  return mesh.point(mesh.vertex_handle(walk.back()));
}

// Turn (degrees) where use `a` ends and use `b` starts.
double turn_deg(const TriMesh& mesh, const Partition& p, const CurveUse& a, const CurveUse& b, double fraction) {
  std::vector<std::uint32_t> in = walk_of(p, a);
  std::reverse(in.begin(), in.end());  // from the junction backwards
  const std::vector<std::uint32_t> out = walk_of(p, b);
  const double len = fraction * std::min(p.curves[a.curve].length, p.curves[b.curve].length);
  const auto v = mesh.point(mesh.vertex_handle(out.front()));
  const auto d0 = v - point_along(mesh, in, len);
  const auto d1 = point_along(mesh, out, len) - v;
  const double n0 = d0.norm(), n1 = d1.norm();
  if (n0 <= 0 || n1 <= 0) return 0;
  return std::acos(std::clamp(OpenMesh::dot(d0, d1) / (n0 * n1), -1.0, 1.0)) * 180.0 / kPi;
}

std::uint32_t start_vertex(const Partition& p, const CurveUse& use) {
  const auto& vs = p.curves[use.curve].vertices;
  return use.reversed ? vs.back() : vs.front();
}

// Indices i of the loop's uses that start at a corner (the junction of use i-1 and use i).
std::vector<std::size_t> corner_uses(const TriMesh& mesh, const Partition& p, const std::vector<CurveUse>& loop,
                                     const ClassifyOptions& options) {
  std::vector<std::size_t> out;
  if (loop.size() < 2) return out;  // one closed curve: no junction
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto& prev = loop[(i + loop.size() - 1) % loop.size()];
    if (turn_deg(mesh, p, prev, loop[i], options.tangent_fraction) > options.corner_angle_deg) out.push_back(i);
  }
  return out;
}

// The loop rotated to start at use `first`.
std::vector<CurveUse> rotated(const std::vector<CurveUse>& loop, std::size_t first) {
  std::vector<CurveUse> out(loop.begin() + static_cast<long>(first), loop.end());
  out.insert(out.end(), loop.begin(), loop.begin() + static_cast<long>(first));
  return out;
}

// Index of the use whose start vertex has the lowest id, among `candidates` (all uses if empty).
std::size_t lowest_start(const Partition& p, const std::vector<CurveUse>& loop, const std::vector<std::size_t>& candidates) {
  std::size_t best = candidates.empty() ? 0 : candidates.front();
  auto consider = [&](std::size_t i) {
    if (start_vertex(p, loop[i]) < start_vertex(p, loop[best])) best = i;
  };
  if (candidates.empty())
    for (std::size_t i = 0; i < loop.size(); ++i) consider(i);
  else
    for (auto i : candidates) consider(i);
  return best;
}

SubmeshShape classify_one(const TriMesh& mesh, const Partition& p, const SubmeshInfo& info,
                          const ClassifyOptions& options) {
  SubmeshShape shape;
  std::vector<std::vector<std::size_t>> corners;
  for (const auto& loop : info.loops) {
    corners.push_back(corner_uses(mesh, p, loop, options));
    const std::size_t first = corners.back().empty() ? 0 : lowest_start(p, loop, corners.back());
    // Corners listed in loop order from the lowest-id corner of this loop.
    const auto& c = corners.back();
    const auto at = std::find(c.begin(), c.end(), first);
    for (std::size_t k = 0; k < c.size(); ++k)
      shape.corners.push_back(start_vertex(p, loop[c[(static_cast<std::size_t>(at - c.begin()) + k) % c.size()]]));
  }
  const bool disc = info.loops.size() == 1 && info.euler_characteristic == 1;
  const bool annulus = info.loops.size() == 2 && info.euler_characteristic == 0;
  if (disc && corners[0].size() == 4) {
    shape.kind = TemplateKind::kRectangle;
    const auto& loop = info.loops[0];
    const std::size_t first = lowest_start(p, loop, corners[0]);
    const auto walk = rotated(loop, first);
    std::vector<char> is_corner(loop.size(), 0);
    for (auto i : corners[0]) is_corner[i] = 1;
    for (std::size_t k = 0; k < walk.size(); ++k) {
      if (is_corner[(first + k) % loop.size()]) shape.sides.emplace_back();
      shape.sides.back().push_back(walk[k]);
    }
  } else if (disc && static_cast<int>(corners[0].size()) <= options.max_disc_corners) {
    shape.kind = TemplateKind::kDisc;
    shape.sides.push_back(rotated(info.loops[0], lowest_start(p, info.loops[0], corners[0])));
  } else if (annulus && corners[0].empty() && corners[1].empty()) {
    shape.kind = TemplateKind::kCylinder;
    for (const auto& loop : info.loops) shape.sides.push_back(rotated(loop, lowest_start(p, loop, {})));
  }
  return shape;
}

}  // namespace

const char* template_kind_name(TemplateKind kind) {
  switch (kind) {
    case TemplateKind::kRectangle: return "rectangle";
    case TemplateKind::kDisc: return "disc";
    case TemplateKind::kCylinder: return "cylinder";
    case TemplateKind::kNone: break;
  }
  return "none";
}

const char* submesh_class_name(ReportClass c) {
  switch (c) {
    case ReportClass::kMatched: return "matched";
    case ReportClass::kRepeated: return "repeated";
    case ReportClass::kMisc: break;
  }
  return "misc";
}

ReportClass submesh_class(TemplateKind kind, bool in_repeated_group) {
  if (kind != TemplateKind::kNone) return ReportClass::kMatched;
  return in_repeated_group ? ReportClass::kRepeated : ReportClass::kMisc;
}

ClassificationResult classify_submeshes(const TriMesh& mesh, const Partition& partition,
                                        const ClassifyOptions& options) {
  ClassificationResult result;
  result.submeshes.reserve(partition.submeshes.size());
  for (const auto& info : partition.submeshes) {
    result.submeshes.push_back(classify_one(mesh, partition, info, options));
    switch (result.submeshes.back().kind) {
      case TemplateKind::kRectangle: ++result.rectangles; break;
      case TemplateKind::kDisc: ++result.discs; break;
      case TemplateKind::kCylinder: ++result.cylinders; break;
      case TemplateKind::kNone: ++result.unmatched; break;
    }
  }
  return result;
}

std::optional<RectangleRows> rectangle_rows(const SubmeshShape& shape, const std::vector<double>& curve_targets,
                                            const RectangleRowsOptions& options) {
  if (shape.kind != TemplateKind::kRectangle || shape.sides.size() != 4) return std::nullopt;
  std::vector<std::uint32_t> seen;
  for (const auto& side : shape.sides) {
    if (side.empty()) return std::nullopt;
    for (const auto& use : side) {
      if (use.curve >= curve_targets.size() || !(curve_targets[use.curve] > 0) ||
          !std::isfinite(curve_targets[use.curve]))
        return std::nullopt;
      seen.push_back(use.curve);
    }
  }
  std::sort(seen.begin(), seen.end());
  if (std::adjacent_find(seen.begin(), seen.end()) != seen.end()) return std::nullopt;

  RectangleRows rows;
  std::array<std::vector<MatchedCurve>, 4> by_use;
  for (std::size_t first = 0; first < 2; ++first) {
    // Side `first` from its start corner, the opposite side from its end corner.
    std::vector<CurveUse> a = shape.sides[first];
    std::vector<CurveUse> c(shape.sides[first + 2].rbegin(), shape.sides[first + 2].rend());
    struct Node {
      double at;   // relative position across the rectangle, (0, 1)
      int side;    // 0: a, 1: c
      std::size_t after;  // the node ends curve `after` of its chain
    };
    std::vector<Node> nodes;
    double total_a = 0, total_c = 0;
    for (const auto& u : a) total_a += curve_targets[u.curve];
    for (const auto& u : c) total_c += curve_targets[u.curve];
    const double ratio = a.size() > 1 || c.size() > 1 ? options.max_side_ratio : options.max_single_curve_ratio;
    if (std::max(total_a, total_c) > ratio * std::min(total_a, total_c)) return std::nullopt;
    double acc = 0;
    for (std::size_t j = 0; j + 1 < a.size(); ++j) nodes.push_back({(acc += curve_targets[a[j].curve]) / total_a, 0, j});
    acc = 0;
    for (std::size_t j = 0; j + 1 < c.size(); ++j) nodes.push_back({(acc += curve_targets[c[j].curve]) / total_c, 1, j});
    std::sort(nodes.begin(), nodes.end(), [](const Node& x, const Node& y) {
      return x.at != y.at ? x.at < y.at : x.side != y.side ? x.side < y.side : x.after < y.after;
    });
    // Strip line of every node: consecutive nodes of different sides closer than one output edge share one.
    const double edge = 1.0 / std::max(1.0, std::min(total_a, total_c));
    std::vector<std::size_t> line_of_a(a.size(), 0), line_of_c(c.size(), 0);  // line ending curve j
    std::size_t lines = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      ++lines;
      (nodes[i].side == 0 ? line_of_a : line_of_c)[nodes[i].after] = lines;
      if (i + 1 < nodes.size() && nodes[i + 1].side != nodes[i].side && nodes[i + 1].at - nodes[i].at < edge) {
        ++i;
        (nodes[i].side == 0 ? line_of_a : line_of_c)[nodes[i].after] = lines;
      }
    }
    const std::size_t strips = lines + 1;  // line k separates strips k - 1 and k
    line_of_a.back() = line_of_c.back() = strips;
    auto rows_of = [&](const std::vector<CurveUse>& chain, const std::vector<std::size_t>& end_line,
                       std::vector<MatchedCurve>& out) {
      std::size_t begin = 0;
      for (std::size_t j = 0; j < chain.size(); ++j) {
        MatchedCurve mc;
        mc.curve = chain[j].curve;
        for (std::size_t k = begin; k < end_line[j]; ++k)
          mc.strips.push_back({static_cast<std::uint32_t>(rows.n_strips + k), 1});
        begin = end_line[j];
        out.push_back(std::move(mc));
      }
    };
    rows_of(a, line_of_a, by_use[first]);
    rows_of(c, line_of_c, by_use[first + 2]);
    std::reverse(by_use[first + 2].begin(), by_use[first + 2].end());  // back to the side's own order
    rows.n_strips += strips;
  }
  for (auto& side : by_use)
    for (auto& mc : side) rows.curves.push_back(std::move(mc));
  return rows;
}

std::optional<RectangleRows> cylinder_rows(const SubmeshShape& shape, const std::vector<double>& curve_targets,
                                           double max_loop_ratio) {
  if (shape.kind != TemplateKind::kCylinder || shape.sides.size() != 2) return std::nullopt;
  std::vector<std::uint32_t> seen;
  std::array<double, 2> total{0, 0};
  for (std::size_t l = 0; l < 2; ++l) {
    if (shape.sides[l].empty()) return std::nullopt;
    for (const auto& use : shape.sides[l]) {
      if (use.curve >= curve_targets.size() || !(curve_targets[use.curve] > 0) ||
          !std::isfinite(curve_targets[use.curve]))
        return std::nullopt;
      seen.push_back(use.curve);
      total[l] += curve_targets[use.curve];
    }
  }
  std::sort(seen.begin(), seen.end());
  if (std::adjacent_find(seen.begin(), seen.end()) != seen.end()) return std::nullopt;
  if (!(max_loop_ratio >= 1) || std::max(total[0], total[1]) > max_loop_ratio * std::min(total[0], total[1]))
    return std::nullopt;
  // Loop 1 backwards, so that both loops run the same way around the ring.
  const std::array<std::vector<CurveUse>, 2> loop{
      shape.sides[0], std::vector<CurveUse>(shape.sides[1].rbegin(), shape.sides[1].rend())};
  struct Line {
    double at;           // relative position around the ring, [0, 1)
    std::size_t loop;    // 0 or 1
    std::size_t before;  // the line starts curve `before` of its loop (in `loop` order)
  };
  std::vector<Line> lines;
  for (std::size_t l = 0; l < 2; ++l) {
    if (loop[l].size() < 2) continue;  // one closed curve: no junction
    double acc = 0;
    for (std::size_t j = 0; j < loop[l].size(); ++j) {
      lines.push_back({acc / total[l], l, j});
      acc += curve_targets[loop[l][j].curve];
    }
  }
  std::sort(lines.begin(), lines.end(), [](const Line& x, const Line& y) {
    return x.at != y.at ? x.at < y.at : x.loop != y.loop ? x.loop < y.loop : x.before < y.before;
  });
  RectangleRows rows;
  rows.n_strips = std::max<std::size_t>(1, lines.size());
  std::array<std::vector<MatchedCurve>, 2> by_use;
  for (std::size_t l = 0; l < 2; ++l) {
    if (loop[l].size() < 2) {  // the closed curve spans every strip once
      MatchedCurve mc;
      mc.curve = loop[l][0].curve;
      for (std::size_t k = 0; k < rows.n_strips; ++k) mc.strips.push_back({static_cast<std::uint32_t>(k), 1});
      by_use[l].push_back(std::move(mc));
      continue;
    }
    std::vector<std::size_t> line_of(loop[l].size(), 0);  // the line where curve j starts
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (lines[i].loop == l) line_of[lines[i].before] = i;
    for (std::size_t j = 0; j < loop[l].size(); ++j) {
      MatchedCurve mc;
      mc.curve = loop[l][j].curve;
      const std::size_t end = line_of[(j + 1) % loop[l].size()];
      for (std::size_t k = line_of[j]; k != end; k = (k + 1) % rows.n_strips)
        mc.strips.push_back({static_cast<std::uint32_t>(k), 1});
      by_use[l].push_back(std::move(mc));
    }
  }
  std::reverse(by_use[1].begin(), by_use[1].end());  // back to the loop's own order
  for (auto& side : by_use)
    for (auto& mc : side) rows.curves.push_back(std::move(mc));
  return rows;
}

std::optional<SegmentationResult> keep_only_cylinders(const TriMesh& mesh, const std::vector<int>& with_cylinders,
                                                      const std::vector<int>& discs,
                                                      const PartitionOptions& partition_options,
                                                      const ClassifyOptions& classify_options,
                                                      const FeatureSegmentationOptions& caps) {
  const Partition partition = build_partition(mesh, with_cylinders, partition_options);
  const ClassificationResult classes = classify_submeshes(mesh, partition, classify_options);
  bool other_annulus = false;
  for (std::size_t s = 0; s < partition.submeshes.size(); ++s)
    other_annulus = other_annulus || (partition.submeshes[s].loops.size() != 1 &&
                                      classes.submeshes[s].kind != TemplateKind::kCylinder);
  if (!other_annulus) return std::nullopt;
  int next = 0;
  for (int l : discs) next = std::max(next, l + 1);
  std::vector<int> cylinder_label(partition.submeshes.size(), -1);
  for (std::size_t s = 0; s < partition.submeshes.size(); ++s)
    if (classes.submeshes[s].kind == TemplateKind::kCylinder) cylinder_label[s] = next++;
  std::vector<int> combined(discs);
  for (std::size_t f = 0; f < combined.size(); ++f) {
    const int c = cylinder_label[static_cast<std::size_t>(with_cylinders[f])];
    if (c >= 0) combined[f] = c;
  }
  FeatureSegmentationOptions split = caps;
  split.keep_cylinders = true;
  return split_into_bounded_discs(mesh, std::move(combined), split);
}

}  // namespace dcquad
