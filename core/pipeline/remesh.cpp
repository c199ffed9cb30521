#include "core/pipeline/remesh.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <thread>
#include <unordered_map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/error.h"
#include "core/geometry/quad_shape.h"
#include "core/geometry/triangle_bvh.h"
#include "core/merge/merge.h"
#include "core/merge/star_cleanup.h"
#include "core/mesh/io.h"
#include "core/mesh/mesh_types.h"
#include "core/mesh/partition.h"
#include "core/pipeline/fields_stage.h"
#include "core/pipeline/mirror_remesh.h"
#include "core/pipeline/patch_remesh.h"
#include "core/pipeline/submesh_hash.h"
#include "core/stitching/curve_sampling.h"
#include "core/stitching/stitching.h"
#include "core/quad/template_quad.h"
#include "core/quad/transfer.h"
#include "segmentation/classify.h"
#include "segmentation/feature_segmentation.h"
#include "segmentation/repeats.h"

namespace dcquad {
namespace {

using Clock = std::chrono::steady_clock;

// An open cylinder's two loops are tied to equal counts (cylinder_rows) when their continuous
// counts differ by at most this ratio: a taper (a spout, a cone) gives trapezoids, which the
// template's own checks refuse when too skewed (then the stitching is re-solved without the rows).
constexpr double kMaxCylinderLoopRatio = 1.6;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void check_cancelled(const RunContext& context) {
  if (context.cancelled()) throw Error(ErrorKind::kCancelled, "remesh cancelled");
}

// Where the k-th of kappa equal-arc points of a curve lies: segment j, parameter t, position.
struct CurvePoint {
  std::uint32_t global_id;
  std::size_t segment;
  double t;
};

// The stitched discretisation of every curve: kappa + 1 points each (closed curves repeat the
// first at the end), and the positions of all global ids.
struct CurveNetwork {
  std::vector<std::vector<CurvePoint>> points;  // per curve
  std::vector<Vec3> shared_points;              // by global id
};

std::vector<Vec3> curve_polyline(const TriMesh& mesh, const Curve& curve) {
  std::vector<Vec3> p;
  p.reserve(curve.vertices.size());
  for (auto v : curve.vertices) p.push_back(to_eigen(mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)))));
  return p;
}

// Where p lies on the polyline: the closest segment and its parameter in [0, 1) (t = 1 moves to
// the next segment's start, except at the very end).
std::pair<std::size_t, double> locate_on_polyline(const std::vector<Vec3>& line, const Vec3& p) {
  std::size_t best_seg = 0;
  double best_t = 0, best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec3 ab = line[i + 1] - line[i];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - line[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (line[i] + t * ab - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best_seg = i;
      best_t = t;
    }
  }
  if (best_t >= 1 && best_seg + 2 < line.size()) {
    ++best_seg;
    best_t = 0;
  }
  return {best_seg, best_t};
}

// `fixed[c]`, when set, gives curve c's kappa + 1 output points (in the curve's direction): the
// points of a reused neighbour, kept exactly; the others are equal-arc points.
CurveNetwork discretise_curves(const TriMesh& mesh, const Partition& partition, const std::vector<int>& kappa,
                               const std::vector<std::optional<std::vector<Vec3>>>& fixed) {
  CurveNetwork net;
  std::map<std::uint32_t, std::uint32_t> node_id;  // input vertex -> global id
  auto node = [&](std::uint32_t v) {
    auto [it, inserted] = node_id.emplace(v, static_cast<std::uint32_t>(net.shared_points.size()));
    if (inserted) net.shared_points.push_back(to_eigen(mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)))));
    return it->second;
  };
  net.points.resize(partition.curves.size());
  for (std::size_t c = 0; c < partition.curves.size(); ++c) {
    const auto& vs = partition.curves[c].vertices;
    const std::vector<Vec3> polyline = curve_polyline(mesh, partition.curves[c]);
    std::vector<ArcPoint> arc;
    if (fixed[c] && fixed[c]->size() == static_cast<std::size_t>(kappa[c]) + 1) {
      for (const auto& p : *fixed[c]) {
        const auto [segment, t] = locate_on_polyline(polyline, p);
        arc.push_back({segment, t, p});
      }
      arc.front() = {0, 0, polyline.front()};
      arc.back() = {polyline.size() - 1, 0, polyline.back()};
    } else {
      arc = sample_equal_arc(polyline, kappa[c]);
    }
    auto& out = net.points[c];
    for (std::size_t k = 0; k < arc.size(); ++k) {
      std::uint32_t id;
      if (k == 0) {
        id = node(vs.front());
      } else if (k + 1 == arc.size()) {
        id = node(vs.back());
      } else {
        id = static_cast<std::uint32_t>(net.shared_points.size());
        net.shared_points.push_back(arc[k].position);
      }
      out.push_back({id, arc[k].segment, arc[k].t});
    }
  }
  return net;
}

// Quad-dominant parts (no full-quad split) use only the sample points of every curve, its even
// points (the odd ones are the split's gap midpoints): the midpoints leave the network, the
// other points are renumbered in order and the parts' global ids follow, so that every curve has
// kappa / 2 edges and shared points still come first, by global id, in the merged mesh.
// \throw Error(kInternal) if a part uses a gap midpoint (a part that was split).
void drop_gap_midpoints(CurveNetwork& net, std::vector<SubmeshQuads>& parts) {
  std::vector<std::int64_t> new_id(net.shared_points.size(), -1);
  for (const auto& pts : net.points)
    for (std::size_t k = 0; k < pts.size(); k += 2) new_id[pts[k].global_id] = 0;
  std::vector<Vec3> kept;
  for (std::size_t g = 0; g < new_id.size(); ++g)
    if (new_id[g] == 0) {
      new_id[g] = static_cast<std::int64_t>(kept.size());
      kept.push_back(net.shared_points[g]);
    }
  for (auto& pts : net.points) {
    std::vector<CurvePoint> samples;
    for (std::size_t k = 0; k < pts.size(); k += 2) {
      samples.push_back(pts[k]);
      samples.back().global_id = static_cast<std::uint32_t>(new_id[pts[k].global_id]);
    }
    pts = std::move(samples);
  }
  net.shared_points = std::move(kept);
  for (auto& part : parts)
    for (auto& g : part.global_id) {
      if (g < 0) continue;
      if (static_cast<std::size_t>(g) >= new_id.size() || new_id[static_cast<std::size_t>(g)] < 0)
        throw Error(ErrorKind::kInternal, "quad-dominant merge: a submesh uses a curve's gap midpoint (it was split)");
      g = new_id[static_cast<std::size_t>(g)];
    }
}

// Quad-dominant parts keep their coarse edges, so an interior edge of one part between two curve
// points (a chord) can be, in the merged mesh, an edge of another part between the same points
// (its boundary, or its own chord): more than two faces on one edge. Each such chord is split in
// the parts where it is interior (all of them if a boundary uses it, else all but the first): a
// point of the part's own at its midpoint (smoothing puts it on the surface), a triangle beside
// it becomes a quad, a quad a quad and a triangle. Global ids as in `parts` (after
// drop_gap_midpoints). Returns the chords split.
std::size_t split_shared_chords(std::vector<SubmeshQuads>& parts) {
  struct Use {
    std::size_t part;
    int faces;
  };
  const auto key = [](std::int64_t a, std::int64_t b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<Use>> uses;
  for (std::size_t s = 0; s < parts.size(); ++s) {
    std::map<std::pair<std::int64_t, std::int64_t>, int> faces;
    const auto& g = parts[s].global_id;
    const auto count = [&](const std::uint32_t* v, std::size_t n) {
      for (std::size_t k = 0; k < n; ++k)
        if (g[v[k]] >= 0 && g[v[(k + 1) % n]] >= 0) ++faces[key(g[v[k]], g[v[(k + 1) % n]])];
    };
    for (const auto& q : parts[s].quads) count(q.data(), 4);
    for (const auto& t : parts[s].triangles) count(t.data(), 3);
    for (const auto& [e, n] : faces) uses[e].push_back({s, n});
  }
  std::size_t split = 0;
  for (const auto& [e, list] : uses) {
    int total = 0;
    bool boundary = false;
    for (const auto& u : list) {
      total += u.faces;
      boundary = boundary || u.faces == 1;
    }
    if (total <= 2) continue;
    bool kept = boundary;
    for (const auto& u : list) {
      if (u.faces != 2) continue;
      if (!kept) {
        kept = true;
        continue;
      }
      SubmeshQuads& part = parts[u.part];
      std::int64_t a = -1, b = -1;  // local ids of the chord's ends
      for (std::size_t i = 0; i < part.global_id.size(); ++i) {
        if (part.global_id[i] == e.first) a = static_cast<std::int64_t>(i);
        if (part.global_id[i] == e.second) b = static_cast<std::int64_t>(i);
      }
      const auto m = static_cast<std::uint32_t>(part.points.size());
      const Vec3 mid = 0.5 * (part.points[static_cast<std::size_t>(a)] + part.points[static_cast<std::size_t>(b)]);
      part.points.push_back(mid);
      part.global_id.push_back(-1);
      std::vector<std::array<std::uint32_t, 4>> quads;
      std::vector<std::array<std::uint32_t, 3>> triangles;
      // The polygon with m inserted after position k (its edge k, k+1 is the chord), from m on.
      const auto around = [&](const std::uint32_t* v, std::size_t n) -> std::optional<std::vector<std::uint32_t>> {
        for (std::size_t k = 0; k < n; ++k) {
          const std::int64_t x = v[k], y = v[(k + 1) % n];
          if ((x == a && y == b) || (x == b && y == a)) {
            std::vector<std::uint32_t> out{m};
            for (std::size_t i = 1; i <= n; ++i) out.push_back(v[(k + i) % n]);
            return out;
          }
        }
        return std::nullopt;
      };
      for (const auto& q : part.quads) {
        const auto p = around(q.data(), 4);
        if (!p) {
          quads.push_back(q);
          continue;
        }
        quads.push_back({(*p)[0], (*p)[1], (*p)[2], (*p)[3]});  // m, y, and two more
        triangles.push_back({(*p)[0], (*p)[3], (*p)[4]});       // m, the last, x
      }
      for (const auto& t : part.triangles) {
        const auto p = around(t.data(), 3);
        if (p) quads.push_back({(*p)[0], (*p)[1], (*p)[2], (*p)[3]});
        else triangles.push_back(t);
      }
      part.quads = std::move(quads);
      part.triangles = std::move(triangles);
      ++split;
    }
  }
  return split;
}

// A template result must be a patch whose only open edges are the task's boundary (2 per sample
// gap, between shared points). (Its distance to the surface is checked by quadrangulate_template.)
// \throw Error(kInternal) naming what is wrong (the caller falls back to the general path).
void check_template_result(const SubmeshQuads& q, const SubmeshTask& task) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // every quad edge, (min, max), with repeats
  edges.reserve(4 * q.quads.size());
  for (const auto& f : q.quads)
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t a = f[k], b = f[(k + 1) % 4];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  std::size_t open = 0, expected = 0;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i > 2) throw Error(ErrorKind::kInternal, "template result has a non-manifold edge");
    if (j - i == 1) {
      ++open;
      if (q.global_id[edges[i].first] < 0 || q.global_id[edges[i].second] < 0)
        throw Error(ErrorKind::kInternal, "template result has an open edge inside the submesh (a crack)");
    }
    i = j;
  }
  for (const auto& loop : task.loops) expected += 2 * loop.size();
  if (open != expected)
    throw Error(ErrorKind::kInternal, "template result has " + std::to_string(open) + " open edges, the boundary " +
                                          std::to_string(expected));
}

double surface_area(const IndexedMesh& m) {
  double a = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto* v = m.face_begin(f);
    for (std::uint32_t k = 1; k + 1 < m.face_degree(f); ++k)
      a += 0.5 * (m.points[v[k]] - m.points[v[0]]).cross(m.points[v[k + 1]] - m.points[v[0]]).norm();
  }
  return a;
}

struct OneSided {
  double max = 0, mean = 0;
};

// Distances to `to` from `count` area-weighted random points on the listed faces of `meshes`
// (fan triangles; std::mt19937_64 seeded with `seed`) and from every vertex of those faces: the
// quality's one-sided Hausdorff and mean restricted to part of a mesh. Queries run in `arena`;
// the result does not depend on the thread count.
OneSided sampled_distances(const std::vector<const IndexedMesh*>& meshes,
                           const std::vector<std::vector<std::uint32_t>>& faces, std::size_t count,
                           const TriangleBVH& to, std::uint64_t seed, tbb::task_arena& arena) {
  struct Tri {
    const IndexedMesh* mesh;
    std::uint32_t a, b, c;
  };
  std::vector<Tri> tris;
  std::vector<double> cumulative;
  std::vector<Vec3> vertices;
  double total = 0;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const IndexedMesh& mesh = *meshes[m];
    std::vector<bool> seen(mesh.num_vertices(), false);
    for (auto f : faces[m]) {
      const auto* v = mesh.face_begin(f);
      for (std::uint32_t k = 0; k < mesh.face_degree(f); ++k)
        if (!seen[v[k]]) {
          seen[v[k]] = true;
          vertices.push_back(mesh.points[v[k]]);
        }
      for (std::uint32_t k = 1; k + 1 < mesh.face_degree(f); ++k) {
        total += 0.5 * (mesh.points[v[k]] - mesh.points[v[0]]).cross(mesh.points[v[k + 1]] - mesh.points[v[0]]).norm();
        tris.push_back({&mesh, v[0], v[k], v[k + 1]});
        cumulative.push_back(total);
      }
    }
  }
  std::vector<Vec3> points;
  if (total > 0) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    // Samples in triangle order, so that consecutive queries are close (the BVH's hint).
    std::vector<std::array<double, 3>> draws(count);
    for (auto& d : draws) d = {unit(rng) * total, unit(rng), unit(rng)};
    std::sort(draws.begin(), draws.end());
    for (const auto& draw : draws) {
      const double r = draw[0];
      const std::size_t t = std::min<std::size_t>(
          tris.size() - 1, static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin()));
      double u = draw[1], w = draw[2];
      if (u + w > 1) {
        u = 1 - u;
        w = 1 - w;
      }
      const auto& p = tris[t].mesh->points;
      points.push_back(p[tris[t].a] + u * (p[tris[t].b] - p[tris[t].a]) + w * (p[tris[t].c] - p[tris[t].a]));
    }
  }
  const std::size_t n_samples = points.size();
  points.insert(points.end(), vertices.begin(), vertices.end());
  std::vector<double> d(points.size());
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 512), [&](const tbb::blocked_range<std::size_t>& range) {
      std::optional<std::uint32_t> hint;  // the previous query's triangle: same result, fewer nodes visited
      for (std::size_t i = range.begin(); i != range.end(); ++i) {
        const ClosestPoint c = to.closest_point(points[i], hint);
        d[i] = std::sqrt(c.squared_distance);
        hint = c.triangle;
      }
    });
  });
  OneSided out;
  double sum = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    out.max = std::max(out.max, d[i]);
    if (i < n_samples) sum += d[i];
  }
  out.mean = n_samples > 0 ? sum / static_cast<double>(n_samples) : 0;
  return out;
}

// The submesh's input triangles in local ids (the task's); `order`, when given, receives the
// input vertex id of every local vertex.
IndexedMesh submesh_surface(const TriMesh& mesh, const Partition& partition, int s, std::vector<std::int64_t>& local_of,
                            std::vector<std::uint32_t>* order = nullptr) {
  IndexedMesh surface;
  std::vector<std::uint32_t> touched;
  for (auto fi : partition.submeshes[s].faces) {
    std::uint32_t tri[3];
    int k = 0;
    for (auto v : mesh.fv_range(OpenMesh::FaceHandle(static_cast<int>(fi)))) {
      if (local_of[v.idx()] < 0) {
        local_of[v.idx()] = static_cast<std::int64_t>(surface.points.size());
        surface.points.push_back(to_eigen(mesh.point(v)));
        touched.push_back(v.idx());
      }
      tri[k++] = static_cast<std::uint32_t>(local_of[v.idx()]);
    }
    surface.add_face({tri[0], tri[1], tri[2]});
  }
  for (auto v : touched) local_of[v] = -1;
  if (order) *order = std::move(touched);
  return surface;
}

// The distinct curves of a submesh's loops, in loop order.
std::vector<std::uint32_t> submesh_curves(const Partition& partition, std::size_t s) {
  std::vector<std::uint32_t> out;
  for (const auto& loop : partition.submeshes[s].loops)
    for (const auto& use : loop)
      if (std::find(out.begin(), out.end(), use.curve) == out.end()) out.push_back(use.curve);
  return out;
}

// The self-contained task of one submesh: its triangles in local ids, its boundary samples and
// its restriction of the fields.
SubmeshTask make_task(const TriMesh& mesh, const Partition& partition, const CurveNetwork& net, const FieldStage& fields,
                      int s, double h, std::vector<std::int64_t>& local_of) {
  SubmeshTask task;
  task.id = static_cast<std::uint32_t>(s);
  task.edge_length = h;
  const auto& info = partition.submeshes[s];
  std::vector<std::uint32_t> touched;
  task.surface = submesh_surface(mesh, partition, s, local_of, &touched);
  restrict_fields(fields, info.faces, touched, task);
  for (std::size_t i = 0; i < touched.size(); ++i) local_of[touched[i]] = static_cast<std::int64_t>(i);
  auto local = [&](std::uint32_t v) {
    if (local_of[v] < 0) throw Error(ErrorKind::kInternal, "remesh: curve vertex outside its submesh");
    return static_cast<std::uint32_t>(local_of[v]);
  };
  for (const auto& loop : info.loops) {
    std::vector<BoundarySample> samples;
    std::vector<SharedPoint> mids;
    for (const auto& use : loop) {
      const auto& vs = partition.curves[use.curve].vertices;
      const auto& pts = net.points[use.curve];
      const int kappa = static_cast<int>(pts.size()) - 1;
      for (int i = 0; i < kappa; i += 2) {
        // Walk forward (k = i) or backward (k = kappa - i) along the curve.
        const int k = use.reversed ? kappa - i : i;
        const int k_mid = use.reversed ? k - 1 : k + 1;
        const CurvePoint& cp = pts[k];
        BoundarySample sample;
        sample.point = {net.shared_points[cp.global_id], cp.global_id};
        if (!use.reversed) {
          sample.from = local(vs[cp.segment]);
          sample.to = local(vs[cp.segment + 1]);
          sample.t = cp.t;
        } else if (cp.t == 0) {  // at vertex `segment`: the reversed edge leaving it
          sample.from = local(vs[cp.segment]);
          sample.to = local(vs[cp.segment - 1]);
          sample.t = 0;
        } else {  // inside forward segment (j, j+1): reversed edge (j+1, j)
          sample.from = local(vs[cp.segment + 1]);
          sample.to = local(vs[cp.segment]);
          sample.t = 1 - cp.t;
        }
        samples.push_back(sample);
        const CurvePoint& mp = pts[k_mid];
        mids.push_back({net.shared_points[mp.global_id], mp.global_id});
      }
    }
    task.loops.push_back(std::move(samples));
    task.midpoints.push_back(std::move(mids));
  }
  for (auto v : touched) local_of[v] = -1;
  return task;
}

}  // namespace

RemeshResult remesh(const IndexedMesh& input, const RemeshOptions& options, const RunContext& context) {
  if (options.symmetry.mode != SymmetryMode::kNone) return remesh_mirrored(input, options, context);
  // Quad-dominant output (no full-quad split) has one edge per sample gap on every curve, so both
  // sides of every curve must skip the split: every submesh takes the Blossom path (templates,
  // repeats and transfer off), and nothing is cached or reused (cached results are all-quad).
  if (options.quad.quad_dominant && (options.templates != TemplateMode::kOff || options.cache || options.reuse)) {
    RemeshOptions all_blossom = options;
    all_blossom.templates = TemplateMode::kOff;
    all_blossom.cache = nullptr;
    all_blossom.reuse = std::nullopt;
    std::vector<std::string> overridden;
    const std::string why = ": quad-dominant output has one edge per sample gap on every curve (Blossom path only)";
    if (options.templates != TemplateMode::kOff) overridden.push_back("templates and repeated-submesh transfer off" + why);
    if (options.cache) overridden.push_back("result cache off" + why);
    if (options.reuse) overridden.push_back("reuse of the previous run off" + why);
    for (const std::string& o : overridden) context.message(LogLevel::kInfo, o);
    RemeshResult result = remesh(input, all_blossom, context);
    result.report.overridden.insert(result.report.overridden.begin(), overridden.begin(), overridden.end());
    return result;
  }
  const auto t_total = Clock::now();
  RemeshResult result;
  RemeshReport& report = result.report;
  const unsigned threads = std::max(1u, options.threads.value_or(std::max(1u, std::thread::hardware_concurrency())));
  report.threads = threads;
  tbb::task_arena arena(static_cast<int>(threads));

  // Validate and repair; segment.
  auto t0 = Clock::now();
  context.report("segment", 0);
  RepairResult repaired = repair_mesh(input, options.repair);
  check_cancelled(context);
  report.input_vertices = input.num_vertices();
  report.input_faces = input.num_faces();
  report.repairs = repaired.repairs;
  const TriMesh mesh = to_trimesh(repaired.mesh);
  Vec3 lo = repaired.mesh.points.front(), hi = lo;
  for (const auto& p : repaired.mesh.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double bbox_diagonal = (hi - lo).norm();
  // Tolerances and the allowed deviation scale with the diagonal; an incremental run keeps the
  // previous run's, so that an edit that grows the bounding box does not change every submesh.
  const double diagonal = options.reuse && options.reuse->diagonal > 0.5 * bbox_diagonal &&
                                  options.reuse->diagonal < 2 * bbox_diagonal
                              ? options.reuse->diagonal
                              : bbox_diagonal;
  report.input_diagonal = diagonal;
  check_cancelled(context);
  const auto t_fields = Clock::now();
  SizeFieldOptions size_options = options.size;
  size_options.target_quads = options.target_quads;
  size_options.feature_angle_deg = options.feature_angle_deg;
  const SizeField size = compute_size_field(repaired.mesh, size_options);  // per-vertex h
  double h = size.edge_length;
  // Incremental runs keep the previous edge length when the target is the same, so that an
  // unchanged submesh gets the same task (the default target follows the triangle count).
  if (options.reuse && options.reuse->edge_length > 0 &&
      (!options.target_quads || *options.target_quads == options.reuse->target_quads))
    h = options.reuse->edge_length;
  // Half the edge of the coarse triangles: isotropic triangles of side 2 h_half, paired into
  // quads and split 1:4, give quads of area h^2 (2 (sqrt(3)/4) (2 h_half)^2 / 4 = h^2).
  const double h_half = h * std::sqrt(2.0 / std::sqrt(3.0));
  report.target_edge_length = h;
  report.target_quads = h == size.edge_length ? size.target_quads : options.reuse->target_quads;
  report.timings_ms.fields = ms_since(t_fields);

  FeatureSegmentationOptions seg_options;
  seg_options.feature_angle_deg = options.feature_angle_deg;
  seg_options.min_region_area = options.min_region_quads * h * h;
  seg_options.max_submesh_faces = options.max_submesh_faces;
  seg_options.max_submesh_area = options.max_submesh_quads * h * h;
  // Open cylinders (annuli: hole walls) stay whole for their template (issue 5).
  seg_options.keep_cylinders = options.templates == TemplateMode::kOn;
  check_cancelled(context);
  // Incremental runs (issue 13) keep the previous run's face partition away from the edit when it
  // was made with the same segmentation options and most faces are still there; every run with a
  // cache stores its own partition for the next one.
  const double key_tolerance = 1e-6 * diagonal;
  const std::string seg_digest = hash_segmentation_options(seg_options, options.corner_angle_deg, key_tolerance);
  std::vector<std::uint64_t> face_keys;
  if (options.cache) face_keys = face_position_keys(mesh, key_tolerance);
  std::optional<FacePartitionRecord> previous_partition;
  if (options.reuse && options.reuse->partition && options.cache) {
    try {
      previous_partition = options.cache->get_partition(*options.reuse->partition);
    } catch (const Error&) {  // a malformed key in the previous report: no partition
    }
    if (previous_partition && previous_partition->options != seg_digest) previous_partition.reset();
  }
  std::optional<SegmentationResult> kept;
  std::vector<std::int32_t> previous_label;  // incremental: per face, its previous submesh or -1 (changed)
  if (previous_partition) {
    IncrementalSegmentationResult incremental =
        segment_incrementally(mesh, face_keys, *previous_partition, seg_options, context);
    if (2 * incremental.matched_faces >= mesh.n_faces()) {
      report.reuse.segmentation = "incremental";
      report.reuse.kept_submeshes = incremental.kept_submeshes;
      report.reuse.changed_faces = incremental.changed_faces;
      kept = std::move(incremental.segmentation);
      previous_label = previous_face_labels(face_keys, *previous_partition);
    }
  }
  SegmentationResult segmentation = kept ? std::move(*kept) : segment_by_features(mesh, seg_options, context);
  if (!kept && seg_options.keep_cylinders) {  // issue 5: only the annuli that are open cylinders stay whole
    FeatureSegmentationOptions discs_only = seg_options;
    discs_only.keep_cylinders = false;
    ClassifyOptions classify_corners;
    classify_corners.corner_angle_deg = options.corner_angle_deg;
    PartitionOptions cylinder_partition;
    cylinder_partition.feature_angle_deg = options.feature_angle_deg;
    cylinder_partition.corner_angle_deg = options.corner_angle_deg;
    if (auto only = keep_only_cylinders(mesh, segmentation.face_label,
                                        segment_by_features(mesh, discs_only, context).face_label,
                                        cylinder_partition, classify_corners, seg_options)) {
      segmentation.face_label = std::move(only->face_label);
      segmentation.submesh_count = only->submesh_count;
    }
  }
  if (options.cache)
    report.reuse.partition =
        options.cache->put_partition(make_partition_record(face_keys, segmentation.face_label, seg_digest));
  PartitionOptions part_options;
  part_options.feature_angle_deg = options.feature_angle_deg;
  part_options.corner_angle_deg = options.corner_angle_deg;
  const Partition partition = build_partition(mesh, std::move(segmentation.face_label), part_options);
  for (std::size_t s = 0; s < partition.submeshes.size(); ++s)
    if (partition.submeshes[s].loops.size() != 1 && !(seg_options.keep_cylinders && partition.submeshes[s].loops.size() == 2))
      throw Error(ErrorKind::kInternal, "segmentation: submesh " + std::to_string(s) + " is not a disc" +
                                            (seg_options.keep_cylinders ? " or an annulus" : ""));
  report.timings_ms.segment = ms_since(t0) - report.timings_ms.fields;
  context.message(LogLevel::kInfo, std::to_string(partition.submeshes.size()) + " submeshes, " +
                                       std::to_string(partition.curves.size()) + " curves");
  check_cancelled(context);

  // The fields on the whole mesh, with the partition's curves as the cross field's constraints.
  const auto t_cross = Clock::now();
  FieldStageOptions field_options;
  field_options.anisotropic = options.anisotropic;
  field_options.cross_field = options.anisotropic || options.quad.placement == Placement::kLinfFrontal ||
                              options.quad.unmatched == UnmatchedMethod::kWave;
  field_options.cross = options.cross_field;
  field_options.cross.feature_angle_deg = options.feature_angle_deg;
  field_options.curl = options.curl;
  const FieldStage fields = compute_field_stage(repaired.mesh, partition, size, h_half / size.edge_length, field_options);
  {
    FieldReport& fr = report.fields;
    fr.size_mode = options.size.mode == SizeFieldMode::kCurvature ? "curvature"
                   : options.size.mode == SizeFieldMode::kDensity ? "density"
                                                                   : "uniform";
    fr.anisotropic = options.anisotropic;
    // In the output quad's units (h), as target_edge_length.
    const auto [lo_size, hi_size] = std::minmax_element(fields.vertex_size.begin(), fields.vertex_size.end());
    fr.min_edge_length = *lo_size * h / h_half;
    fr.max_edge_length = *hi_size * h / h_half;
    fr.expected_quads = size.expected_quads * (size.edge_length / h) * (size.edge_length / h);
    fr.cross_field = fields.cross.has_value();
    if (fields.cross) {
      fr.singularities = fields.cross->singularities.size();
      fr.total_index = fields.cross->total_index;
    }
    if (fields.curl) {
      fr.curl_energy_before = fields.curl->curl_energy_before;
      fr.curl_energy_after = fields.curl->curl_energy_after;
    }
  }
  report.timings_ms.fields += ms_since(t_cross);
  check_cancelled(context);

  // Stitching: kappa per curve.
  t0 = Clock::now();
  context.report("stitch", 0);
  StitchingInput stitch_input;
  for (const auto& c : partition.curves) {
    // eqs. (1-2), (14): kappa0 and weight from the size field along the curve, scaled to the output
    // edge length h_half of the full-quad path.
    const CurveTarget target = stitching_target(curve_polyline(mesh, c), curve_sizes(repaired.mesh, fields, c));
    stitch_input.curve_targets.push_back(target.kappa0);
    stitch_input.curve_weights.push_back(target.weight);
    stitch_input.curve_lengths.push_back(c.length);
    stitch_input.curve_closed.push_back(c.closed);
    // Enough segments for the curve's chords to stay within the allowed deviation.
    const int cap = std::max(1, static_cast<int>(c.vertices.size()));
    stitch_input.min_segments.push_back(min_segments_within(curve_polyline(mesh, c), options.max_deviation * diagonal, cap));
  }
  // Quad-dominant output has kappa / 2 edges per curve: an open curve of one edge would be the
  // same edge as a chord, between the same two curve ends, of any other submesh that has both
  // ends on its boundary (or as a second such curve, a hole cut in two); such curves get two.
  if (options.quad.quad_dominant) {
    std::vector<std::set<std::uint32_t>> ends_on(partition.submeshes.size());
    for (std::size_t s = 0; s < partition.submeshes.size(); ++s)
      for (const auto& loop : partition.submeshes[s].loops)
        for (const auto& use : loop) {
          ends_on[s].insert(partition.curves[use.curve].vertices.front());
          ends_on[s].insert(partition.curves[use.curve].vertices.back());
        }
    for (std::size_t c = 0; c < partition.curves.size(); ++c) {
      const Curve& curve = partition.curves[c];
      if (curve.closed) continue;
      for (std::size_t s = 0; s < partition.submeshes.size(); ++s) {
        if (static_cast<int>(s) == curve.submeshes[0] || static_cast<int>(s) == curve.submeshes[1]) continue;
        if (ends_on[s].count(curve.vertices.front()) && ends_on[s].count(curve.vertices.back())) {
          stitch_input.min_segments[c] = std::max(stitch_input.min_segments[c], 2);
          break;
        }
      }
    }
  }
  // Classification (sec. 3.1): a rectangle (4 sides, each a chain of curves) is matched to the
  // one-quad template, so the sums of its opposite sides' counts are equal (eq. 5, rows from
  // rectangle_rows(): quad strips between the chains' nodes); a disc needs only an even loop of at
  // least 4 edges, which every-curve-even stitching already gives.
  std::vector<SubmeshShape> shapes(partition.submeshes.size());
  if (options.templates == TemplateMode::kOn) {
    ClassifyOptions classify_options;
    classify_options.corner_angle_deg = options.corner_angle_deg;
    shapes = classify_submeshes(mesh, partition, classify_options).submeshes;
  }
  std::vector<std::optional<RectangleRows>> rectangle_rows_of(partition.submeshes.size());
  for (std::size_t s = 0; s < partition.submeshes.size(); ++s)
    rectangle_rows_of[s] = rectangle_rows(shapes[s], stitch_input.curve_targets);
  auto rectangle_curves = [&](std::size_t s) -> const std::optional<RectangleRows>& { return rectangle_rows_of[s]; };
  // An open cylinder (the ring template) asks equal counts on its two loops (cylinder_rows()).
  std::vector<std::optional<RectangleRows>> cylinder_rows_of(partition.submeshes.size());
  for (std::size_t s = 0; s < partition.submeshes.size(); ++s)
    cylinder_rows_of[s] = cylinder_rows(shapes[s], stitch_input.curve_targets, kMaxCylinderLoopRatio);
  // Why a matched shape has no template (the report's fallback when it takes the general path).
  std::vector<std::string> no_template(partition.submeshes.size());
  for (std::size_t s = 0; s < partition.submeshes.size(); ++s)
    if (shapes[s].kind == TemplateKind::kRectangle && !rectangle_rows_of[s]) {
      RectangleRowsOptions unlimited;  // the side-ratio limits are one reason for no rows, not the only one
      unlimited.max_side_ratio = unlimited.max_single_curve_ratio = std::numeric_limits<double>::infinity();
      no_template[s] = rectangle_rows(shapes[s], stitch_input.curve_targets, unlimited)
                           ? "no template: opposite sides' counts differ beyond the side-ratio limit (no stitching rows)"
                           : "no template: its sides give no strip rows (a curve used twice on its boundary, or a "
                             "side without a positive target)";
    }
    else if (shapes[s].kind == TemplateKind::kCylinder && !cylinder_rows_of[s])
      no_template[s] = "no template: the two loops' counts differ beyond the loop-ratio limit (no stitching rows)";
  // Repeated submeshes (sec. 3.1, 4.4, 5): congruent submeshes (find_repeats) whose curves pair up
  // one to one under their alignment; each instance gets its representative's counts (the
  // stitching's repeated-pair rows) and, after the parallel loop, its representative's quads.
  struct RepeatPlan {
    std::size_t representative = 0;
    RigidTransform to_instance;                                    // representative -> instance
    std::vector<std::pair<std::uint32_t, std::uint32_t>> curves;  // (representative's, instance's)
  };
  std::vector<std::optional<RepeatPlan>> repeat_plan(partition.submeshes.size());
  std::vector<std::optional<int>> repeat_group(partition.submeshes.size());  // its group's representative
  if (options.templates == TemplateMode::kOn) {
    // Cheaper than segment's: fewer candidates and ICP rounds per pair, and no spectral check (the
    // transfer checks every instance anyway: boundary points on its samples, valid quads).
    RepeatOptions repeat_options;
    repeat_options.corners.corner_angle_deg = options.corner_angle_deg;
    repeat_options.max_candidates = 2;
    repeat_options.coarse_iterations = 3;
    repeat_options.fine_iterations = 15;
    repeat_options.spectrum_size = 0;
    // Issue #9: the 24 starts best-first with an early exit, ICP until converged (same groups on
    // every shared mesh as refining all 24; tests/segmentation_test.cpp prints them).
    repeat_options.start_exit_rms = 0.1;
    repeat_options.refined_starts = 6;
    repeat_options.converged_rms_ratio = 1e-3;
    repeat_options.error_samples = 4000;  // the transfer uses the motion and error, not `matched`
    repeat_options.max_samples = 150;
    RepeatResult repeats;  // pairs confirmed in the arena; the groups do not depend on its size
    arena.execute([&] { repeats = find_repeats(mesh, partition, repeat_options, context); });
    for (const auto& g : repeats.groups) {
      repeat_group[static_cast<std::size_t>(g.representative)] = g.representative;
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
      for (auto f : partition.submeshes[static_cast<std::size_t>(g.representative)].faces)
        for (auto v : mesh.fv_range(OpenMesh::FaceHandle(static_cast<int>(f)))) {
          lo = lo.cwiseMin(to_eigen(mesh.point(v)));
          hi = hi.cwiseMax(to_eigen(mesh.point(v)));
        }
      for (const auto& inst : g.instances) {
        repeat_group[static_cast<std::size_t>(inst.submesh)] = g.representative;
        CurveCorrespondenceOptions correspondence;
        correspondence.distance = std::max(3 * inst.error, repeat_options.max_alignment_error) * (hi - lo).norm();
        auto curves = corresponding_curves(mesh, partition, g.representative, inst, correspondence);
        if (!curves) continue;
        RepeatPlan plan;
        plan.representative = static_cast<std::size_t>(g.representative);
        plan.to_instance.rotation = inst.rotation.transpose();
        plan.to_instance.translation = -(inst.rotation.transpose() * inst.translation);
        plan.curves = std::move(*curves);
        repeat_plan[static_cast<std::size_t>(inst.submesh)] = std::move(plan);
      }
    }
  }
  for (std::size_t s = 0; s < partition.submeshes.size(); ++s) {
    StitchingSubmesh sub;
    for (const auto& loop : partition.submeshes[s].loops) {
      StitchingLoop l;
      for (const auto& use : loop) l.curves.push_back(use.curve);
      sub.loops.push_back(std::move(l));
    }
    // Blossom-path submeshes (all but disc templates, and not the wave method) ask sum kappa = 0
    // mod 4 per loop: their coarse mesh has kappa/2 edges per curve, an odd sum leaves a triangle.
    // A rectangle template ignores it unless the stitching demotes it to the Blossom path.
    const bool disc_template = options.templates == TemplateMode::kOn && shapes[s].kind == TemplateKind::kDisc;
    if (!disc_template && (options.quad.unmatched == UnmatchedMethod::kBlossom || options.quad.quad_dominant))
      sub.loop_parity = LoopParity::kMultipleOfFour;
    if (const auto& rows = rectangle_curves(s)) {
      sub.kind = SubmeshClass::kMatched;
      sub.n_strips = rows->n_strips;
      sub.matched_curves = rows->curves;
    } else if (const auto& ring = cylinder_rows_of[s]) {
      sub.kind = SubmeshClass::kMatched;
      sub.n_strips = ring->n_strips;
      sub.matched_curves = ring->curves;
    }
    stitch_input.submeshes.push_back(std::move(sub));
  }
  for (std::size_t s = 0; s < partition.submeshes.size(); ++s)
    if (repeat_plan[s])
      stitch_input.repeated.push_back({static_cast<std::uint32_t>(repeat_plan[s]->representative),
                                       static_cast<std::uint32_t>(s), repeat_plan[s]->curves});
  // Identities (issue 13): every curve by its quantised polyline, every submesh by its geometry
  // and the options that decide its quads.
  const std::size_t n_sub = partition.submeshes.size();
  const std::size_t n_curves = partition.curves.size();
  const double tolerance = 1e-6 * diagonal;
  SmoothOptions smooth_options = options.smooth;
  if (smooth_options.max_deviation == 0) smooth_options.max_deviation = 0.5 * options.max_deviation * diagonal;
  if (smooth_options.max_curve_sag == 0) smooth_options.max_curve_sag = options.max_deviation * diagonal;
  std::vector<CurveIdentity> curve_identity(n_curves);
  for (std::size_t c = 0; c < n_curves; ++c) curve_identity[c] = hash_curve(curve_polyline(mesh, partition.curves[c]), tolerance);
  report.submeshes.resize(n_sub);
  // Per submesh: the identity of its options, and whether a patch of it may be re-meshed alone
  // (no per-vertex or per-face fields: the patch task has none).
  std::vector<std::string> options_hash(n_sub);
  std::vector<char> patchable(n_sub, 0);
  {
    std::vector<std::int64_t> local_of(mesh.n_vertices(), -1);
    for (std::size_t s = 0; s < n_sub; ++s) {
      std::vector<Vec3> nodes;
      for (auto c : submesh_curves(partition, s)) {
        const auto& vs = partition.curves[c].vertices;
        nodes.push_back(to_eigen(mesh.point(OpenMesh::VertexHandle(static_cast<int>(vs.front())))));
        nodes.push_back(to_eigen(mesh.point(OpenMesh::VertexHandle(static_cast<int>(vs.back())))));
      }
      SubmeshResultOptions result_options;
      result_options.quad = options.quad;
      result_options.path = rectangle_curves(s)                          ? "template-rectangle"
                            : shapes[s].kind == TemplateKind::kDisc ? "template-disc"
                            : cylinder_rows_of[s]                   ? "template-cylinder"
                                                                    : "general";
      result_options.edge_length = h_half;
      result_options.max_deviation = options.max_deviation * diagonal;
      result_options.smooth = smooth_options;
      SubmeshTask scratch;  // the task's fields, for the identity
      std::vector<std::uint32_t> order;
      scratch.surface = submesh_surface(mesh, partition, static_cast<int>(s), local_of, &order);
      restrict_fields(fields, partition.submeshes[s].faces, order, scratch);
      result_options.fields = hash_task_fields(scratch, h_half, field_options.cross);
      SubmeshReport& sr = report.submeshes[s];
      sr.geometry_hash = hash_submesh_geometry(scratch.surface, nodes, tolerance);
      options_hash[s] = hash_submesh_options(result_options);
      sr.hash = combine_hashes(sr.geometry_hash, options_hash[s]);
      sr.reuse_reason = "no previous run";
      patchable[s] = scratch.vertex_size.empty() && scratch.face_size.empty() && scratch.face_direction.empty();
    }
  }
  // Which submeshes come back from the cache: the hash is the previous run's, the entry is the
  // one that run wrote (its digest), and the entry's curves are this submesh's curves.
  std::vector<std::optional<ResultCache::Hit>> hits(n_sub);
  std::vector<std::vector<std::uint32_t>> hit_curve(n_sub);  // per entry curve: the partition curve
  // Changed submeshes that continue a previous one: hits[s] holds that one's entry (so its curve
  // counts and points are fixed as a reused submesh's are), and only the patch around the changed
  // faces is re-meshed (the patch block below); patch_source[s] is the previous submesh.
  std::vector<std::optional<std::size_t>> patch_source(n_sub);
  report.reuse.requested = options.reuse.has_value();
  // The entry's curves as this submesh's partition curves (empty when they differ).
  const auto entry_curves = [&](std::size_t s, const CacheEntry& entry) {
    std::map<std::string, std::uint32_t> by_identity;
    for (auto c : submesh_curves(partition, s)) by_identity.emplace(curve_identity[c].id, c);
    std::vector<std::uint32_t> out;
    if (by_identity.size() != entry.curves.size()) return out;
    for (const auto& cc : entry.curves) {
      const auto found = by_identity.find(cc.identity);
      if (found == by_identity.end()) return std::vector<std::uint32_t>{};
      out.push_back(found->second);
    }
    return out;
  };
  // A changed submesh continues previous submesh p when all its faces are p's or changed, at least
  // half are p's, and its options are p's; then p's entry is taken if it is the previous run's and
  // its curves are this submesh's. Returns the reuse reason: why not, or the patch source.
  const auto take_patch_source = [&](std::size_t s) -> std::string {
    if (!options.reuse_patches || previous_label.empty() || !options.cache) return "changed";
    std::map<std::int32_t, std::size_t> count;
    for (auto f : partition.submeshes[s].faces) ++count[previous_label[f]];
    std::int32_t p = -1;
    std::size_t most = 0;
    for (const auto& [label, n] : count)
      if (label >= 0 && n > most) {
        p = label;
        most = n;
      }
    const std::size_t n_changed = count.count(-1) ? count.at(-1) : 0;
    if (p < 0 || n_changed == 0 || most + n_changed != partition.submeshes[s].faces.size() ||
        2 * most < partition.submeshes[s].faces.size())
      return "changed";
    if (!patchable[s]) return "re-meshed whole: only submeshes with a uniform size field and no cross field are patched";
    if (static_cast<std::size_t>(p) >= options.reuse->submeshes.size()) return "changed";
    const PreviousSubmesh& prev = options.reuse->submeshes[static_cast<std::size_t>(p)];
    if (combine_hashes(prev.geometry_hash, options_hash[s]) != prev.hash || !prev.result)
      return "re-meshed whole: the previous submesh " + std::to_string(p) + " had other options or no cached result";
    std::optional<ResultCache::Hit> hit = options.cache->get(prev.hash);
    if (!hit || hit->digest != *prev.result)
      return "re-meshed whole: the cache entry of previous submesh " + std::to_string(p) + " is missing or not the previous run's";
    std::vector<std::uint32_t> curves = entry_curves(s, hit->entry);
    if (curves.empty()) return "re-meshed whole: its boundary curves differ from previous submesh " + std::to_string(p) + "'s";
    hits[s] = std::move(hit);
    hit_curve[s] = std::move(curves);
    patch_source[s] = static_cast<std::size_t>(p);
    return "patch of previous submesh " + std::to_string(p);
  };
  if (options.reuse) {
    std::unordered_map<std::string, std::optional<std::string>> previous;
    std::set<std::string> previous_geometry;
    for (const auto& p : options.reuse->submeshes) {
      previous.emplace(p.hash, p.result);
      previous_geometry.insert(p.geometry_hash);
    }
    for (std::size_t s = 0; s < n_sub; ++s) {
      SubmeshReport& sr = report.submeshes[s];
      const auto it = previous.find(sr.hash);
      if (it == previous.end()) {
        sr.reuse_reason = previous_geometry.count(sr.geometry_hash) ? "option changed" : take_patch_source(s);
        continue;
      }
      if (!options.cache) {
        sr.reuse_reason = "no result cache";
        continue;
      }
      std::optional<ResultCache::Hit> hit = options.cache->get(sr.hash);
      if (!hit) {
        sr.reuse_reason = "cache entry missing or damaged";
        continue;
      }
      if (!it->second || hit->digest != *it->second) {
        sr.reuse_reason = "cache entry is not the previous run's";
        continue;
      }
      std::map<std::string, std::uint32_t> by_identity;
      for (auto c : submesh_curves(partition, s)) by_identity.emplace(curve_identity[c].id, c);
      bool match = by_identity.size() == hit->entry.curves.size();
      for (const auto& cc : hit->entry.curves) {
        const auto found = by_identity.find(cc.identity);
        if (!match || found == by_identity.end()) {
          match = false;
          break;
        }
        hit_curve[s].push_back(found->second);
      }
      if (!match) {
        hit_curve[s].clear();
        sr.reuse_reason = "boundary curves changed";
        continue;
      }
      hits[s] = std::move(hit);
      sr.reuse_reason = "hash match";
    }
    // Two reused neighbours must agree on their shared curve (entries of one run always do).
    std::vector<std::optional<std::pair<std::size_t, std::size_t>>> curve_source(n_curves);  // (submesh, entry curve)
    for (std::size_t s = 0; s < n_sub; ++s) {
      if (!hits[s]) continue;
      bool agree = true;
      for (std::size_t j = 0; j < hit_curve[s].size() && agree; ++j) {
        const auto c = hit_curve[s][j];
        if (!curve_source[c]) continue;
        const auto& other = hits[curve_source[c]->first]->entry.curves[curve_source[c]->second];
        const auto& mine = hits[s]->entry.curves[j];
        agree = other.kappa == mine.kappa && other.points == mine.points;
      }
      if (!agree) {
        hits[s].reset();
        hit_curve[s].clear();
        patch_source[s].reset();
        report.submeshes[s].reuse_reason = "its curve points differ from a reused neighbour's";
        continue;
      }
      for (std::size_t j = 0; j < hit_curve[s].size(); ++j)
        if (!curve_source[hit_curve[s][j]]) curve_source[hit_curve[s][j]] = std::make_pair(s, j);
    }
  }
  // Stitching with the reused curves' counts fixed; when that is infeasible, the template rows of
  // the re-meshed submeshes on fixed curves are dropped first (they take the general path, which
  // their report says: on the tray a changed cylinder's rows met its fixed curves infeasibly, and
  // releasing rings freed 41 of 101 reused submeshes), then the reused submeshes next to
  // re-meshed ones are released, ring by ring.
  StitchingResult stitching;
  std::vector<bool> fixed_curve(n_curves, false);
  // A reused submesh's quads already fit its fixed counts: its template and repeated-pair rows
  // (which the previous run may have dropped after a refusal) are not asked again.
  const std::vector<StitchingSubmesh> stitch_submeshes = stitch_input.submeshes;
  const auto stitch_repeated = stitch_input.repeated;
  // Re-meshed template submeshes whose rows met the fixed counts infeasibly: demoted (the general
  // path, reported) before any reused neighbour is released.
  std::vector<std::string> demoted_for_fixed(n_sub);
  for (;;) {
    stitch_input.submeshes = stitch_submeshes;
    stitch_input.repeated.clear();
    for (std::size_t s = 0; s < n_sub; ++s)
      if (hits[s]) {
        StitchingSubmesh& sub = stitch_input.submeshes[s];
        sub.kind = SubmeshClass::kUnmatched;
        sub.loop_parity = LoopParity::kEven;
        sub.n_strips = 0;
        sub.matched_curves.clear();
      }
    for (std::size_t s = 0; s < n_sub; ++s)
      if (!hits[s] && !demoted_for_fixed[s].empty()) {
        stitch_input.submeshes[s].kind = SubmeshClass::kUnmatched;
        stitch_input.submeshes[s].n_strips = 0;
        stitch_input.submeshes[s].matched_curves.clear();
      }
    for (const auto& pair : stitch_repeated)
      if (!hits[pair.a] && !hits[pair.b]) stitch_input.repeated.push_back(pair);
    stitch_input.fixed_kappa.assign(n_curves, std::nullopt);
    std::fill(fixed_curve.begin(), fixed_curve.end(), false);
    bool any = false;
    for (std::size_t s = 0; s < n_sub; ++s)
      for (std::size_t j = 0; hits[s] && j < hit_curve[s].size(); ++j) {
        stitch_input.fixed_kappa[hit_curve[s][j]] = hits[s]->entry.curves[j].kappa;
        fixed_curve[hit_curve[s][j]] = true;
        any = true;
      }
    if (!any) stitch_input.fixed_kappa.clear();
    try {
      stitching = solve_stitching(stitch_input);
      break;
    } catch (const Error& e) {
      if (!any || e.kind() != ErrorKind::kSolver) throw;
      bool demoted = false;  // first the template rows of re-meshed submeshes on fixed curves
      for (std::size_t s = 0; s < n_sub; ++s) {
        if (hits[s] || stitch_input.submeshes[s].kind != SubmeshClass::kMatched) continue;
        bool on_fixed = false;
        for (auto c : submesh_curves(partition, s)) on_fixed = on_fixed || fixed_curve[c];
        if (!on_fixed) continue;
        demoted_for_fixed[s] = std::string("its template rows and the reused curve counts were infeasible (") + e.what() + ")";
        demoted = true;
      }
      if (demoted) continue;
      // Patch candidates first: re-meshed whole, their curves free, before any reused submesh goes.
      bool released_patch = false;
      for (std::size_t s = 0; s < n_sub; ++s)
        if (patch_source[s]) {
          hits[s].reset();
          hit_curve[s].clear();
          patch_source[s].reset();
          report.submeshes[s].reuse_reason =
              std::string("re-meshed whole: its previous curve counts left the stitching infeasible (") + e.what() + ")";
          released_patch = true;
        }
      if (released_patch) continue;
      std::vector<std::size_t> release;
      for (std::size_t s = 0; s < n_sub; ++s) {
        if (!hits[s]) continue;
        for (auto c : submesh_curves(partition, s))
          for (int side : partition.curves[c].submeshes)
            if (side >= 0 && !hits[static_cast<std::size_t>(side)]) {
              if (release.empty() || release.back() != s) release.push_back(s);
            }
      }
      if (release.empty())
        for (std::size_t s = 0; s < n_sub; ++s)
          if (hits[s]) release.push_back(s);
      for (auto s : release) {
        hits[s].reset();
        hit_curve[s].clear();
        patch_source[s].reset();
        report.submeshes[s].reuse_reason = std::string("released: the fixed curve counts left the stitching infeasible (") +
                                           e.what() + ")";
        ++report.reuse.released;
      }
    }
  }
  // Loops next to a template or repeated-pair row get no sum kappa = 0 mod 4 row in the solve
  // (stitching.h: it would join the parity rows to those rows' Cbc part), so a Blossom submesh
  // there can get a loop of 2 mod 4, which leaves an unpaired triangle (3 singular quads): on
  // cheese, 90 such loops with templates on, none off. Second pass: the tied curves keep the
  // counts just solved (fixed; they meet the template and repeated-pair rows, which are left
  // out), and the free curves are solved again with the mod-4 row on every Blossom-path loop (a
  // parity part: a T-join). Kept when it leaves fewer such loops and drops no mod-4 row.
  const auto repair_loop_parity = [&](const StitchingInput& in, StitchingResult& solved) {
    if (in.submeshes.size() != n_sub) return;
    std::vector<bool> demoted(n_sub, false), tied(n_curves, false);
    for (const auto& d : solved.demoted) demoted[d.submesh] = true;
    for (std::size_t s = 0; s < n_sub; ++s)
      if (in.submeshes[s].kind == SubmeshClass::kMatched && !demoted[s])
        for (const auto& mc : in.submeshes[s].matched_curves) tied[mc.curve] = true;
    for (const auto& pair : in.repeated)
      for (const auto& [a, b] : pair.curves) tied[a] = tied[b] = true;
    const auto bad_loops = [&](const std::vector<int>& kappa, const StitchingInput& program) {
      std::size_t bad = 0;
      for (const auto& sub : program.submeshes)
        if (sub.loop_parity == LoopParity::kMultipleOfFour && sub.kind == SubmeshClass::kUnmatched)
          for (const auto& loop : sub.loops) {
            int sum = 0;
            for (auto c : loop.curves) sum += kappa[c];
            bad += sum % 4 != 0;
          }
      return bad;
    };
    StitchingInput second = in;
    for (std::size_t s = 0; s < n_sub; ++s) {
      StitchingSubmesh& sub = second.submeshes[s];
      if (sub.kind == SubmeshClass::kMatched && !demoted[s]) {  // a template: all its curves fixed, no loop rows
        sub.loop_parity = LoopParity::kEven;
        sub.loops.clear();
      }
      sub.kind = SubmeshClass::kUnmatched;
      sub.n_strips = 0;
      sub.matched_curves.clear();
    }
    const std::size_t before = bad_loops(solved.kappa, second);
    if (before == 0) return;
    second.repeated.clear();
    if (second.fixed_kappa.empty()) second.fixed_kappa.assign(n_curves, std::nullopt);
    for (std::size_t c = 0; c < n_curves; ++c)
      if (tied[c] && !second.fixed_kappa[c]) second.fixed_kappa[c] = solved.kappa[c];
    // Feasibility, part by part (one infeasible mod-4 row would drop them all): the mod-4 loops
    // joined by free curves form parts; a part with a free curve to anything else (the open
    // boundary, a loop without the row) can always be met; one without is met only when the
    // fixed curves' halves sum to an even number over its loops. Otherwise its lowest submesh
    // asks only an even loop.
    {
      std::vector<std::pair<std::size_t, std::size_t>> nodes;  // (submesh, loop) with the mod-4 row
      std::vector<std::vector<std::size_t>> node_of_curve(n_curves);
      std::vector<std::size_t> uses(n_curves, 0);
      for (std::size_t s = 0; s < n_sub; ++s) {
        const StitchingSubmesh& sub = second.submeshes[s];
        for (std::size_t l = 0; l < sub.loops.size(); ++l) {
          const bool row = sub.loop_parity == LoopParity::kMultipleOfFour;
          for (auto c : sub.loops[l].curves) {
            ++uses[c];
            if (row) node_of_curve[c].push_back(nodes.size());
          }
          if (row) nodes.emplace_back(s, l);
        }
      }
      std::vector<std::size_t> root(nodes.size());
      for (std::size_t i = 0; i < root.size(); ++i) root[i] = i;
      const auto find = [&](std::size_t i) {
        while (root[i] != i) i = root[i] = root[root[i]];
        return i;
      };
      std::vector<char> escape(nodes.size(), 0);
      std::vector<int> halves(nodes.size(), 0);  // fixed curves' kappa / 2 over the loop, mod 2
      for (std::size_t c = 0; c < n_curves; ++c) {
        const auto& at = node_of_curve[c];
        if (at.empty()) continue;
        if (second.fixed_kappa[c]) {
          for (auto i : at) halves[i] ^= (*second.fixed_kappa[c] / 2) & 1;
          continue;
        }
        for (std::size_t j = 1; j < at.size(); ++j) root[find(at[j])] = find(at[0]);
        if (uses[c] != 2 || at.size() != 2) escape[at[0]] = 1;  // open boundary or a loop without the row
      }
      std::vector<char> part_escape(nodes.size(), 0);
      std::vector<int> part_halves(nodes.size(), 0);
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        part_escape[find(i)] |= escape[i];
        part_halves[find(i)] ^= halves[i];
      }
      std::vector<char> relaxed(nodes.size(), 0);
      for (std::size_t i = 0; i < nodes.size(); ++i) {  // nodes are in submesh order: the first is the lowest
        const std::size_t r = find(i);
        if (part_escape[r] || part_halves[r] == 0 || relaxed[r]) continue;
        relaxed[r] = 1;
        second.submeshes[nodes[i].first].loop_parity = LoopParity::kEven;
      }
    }
    StitchingResult again;
    try {
      again = solve_stitching(second);
    } catch (const Error& e) {
      context.message(LogLevel::kWarning, std::string("stitching: loop-parity pass failed, first solution kept: ") + e.what());
      return;
    }
    if (again.mod4_dropped || bad_loops(again.kappa, second) >= before) return;
    solved.kappa = std::move(again.kappa);
    solved.curve_objective = std::move(again.curve_objective);
    solved.objective = again.objective;
    solved.solve_ms += again.solve_ms;
  };
  if (options.templates == TemplateMode::kOn) repair_loop_parity(stitch_input, stitching);
  report.stitching = {stitching.solver, stitching.n_integer_vars, stitching.objective, stitching.solve_ms,
                      stitching.demoted.size()};
  std::vector<std::optional<std::vector<Vec3>>> fixed_points(n_curves);
  for (std::size_t s = 0; s < n_sub; ++s)
    for (std::size_t j = 0; hits[s] && j < hit_curve[s].size(); ++j) {
      const auto c = hit_curve[s][j];
      if (fixed_points[c]) continue;
      fixed_points[c] = hits[s]->entry.curves[j].points;  // canonical direction
      if (curve_identity[c].reversed) std::reverse(fixed_points[c]->begin(), fixed_points[c]->end());
    }
  CurveNetwork net = discretise_curves(mesh, partition, stitching.kappa, fixed_points);  // re-made after template refusals
  report.timings_ms.stitch = ms_since(t0);
  check_cancelled(context);

  // Patches (issue 13): a changed submesh that continues a previous one keeps that one's quads
  // away from its changed faces and re-meshes only the disc around them on its new input
  // (core/pipeline/patch_remesh.h); its curves keep the previous counts and points. A refused
  // patch re-meshes the submesh whole (it is then no hit: it gets a task below), and says why.
  const auto t_patch = Clock::now();
  std::vector<std::optional<PatchRemeshResult>> patches(n_sub);
  std::vector<IndexedMesh> patch_surface(n_sub);  // the new input of each patched submesh (local ids)
  {
    std::vector<std::size_t> todo;
    for (std::size_t s = 0; s < n_sub; ++s)
      if (patch_source[s] && hits[s]) todo.push_back(s);
    std::vector<std::string> refused(n_sub);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t i) {
        const std::size_t s = todo[i];
        std::vector<std::int64_t> local_of(mesh.n_vertices(), -1);
        patch_surface[s] = submesh_surface(mesh, partition, static_cast<int>(s), local_of);
        std::vector<std::uint32_t> changed_faces;  // local face ids: the submesh's faces in order
        const auto& faces = partition.submeshes[s].faces;
        for (std::uint32_t k = 0; k < faces.size(); ++k)
          if (previous_label[faces[k]] < 0) changed_faces.push_back(k);
        PatchRemeshOptions patch_options;
        patch_options.edge_length = h;
        patch_options.coarse_half_edge = h_half;
        patch_options.max_deviation = options.max_deviation * diagonal;
        patch_options.id = static_cast<std::uint32_t>(s);
        patch_options.quad = options.quad;
        patch_options.smooth = smooth_options;
        try {
          patches[s] = remesh_patch(hits[s]->entry, patch_surface[s], changed_faces, patch_options);
        } catch (const Error& e) {
          refused[s] = e.what();
        }
      });
    });
    for (auto s : todo) {
      SubmeshReport& sr = report.submeshes[s];
      if (patches[s]) {
        sr.reuse_reason = "patch re-meshed: " + std::to_string(patches[s]->removed_quads) + " of " +
                          std::to_string(hits[s]->entry.quads.size()) + " quads replaced by " +
                          std::to_string(patches[s]->quads.size() - patches[s]->kept_quads) +
                          (patches[s]->touches_boundary ? " (reaching its curves, their points kept)" : "") +
                          ", worst scaled Jacobian " + std::to_string(patches[s]->min_scaled_jacobian).substr(0, 6) +
                          (patches[s]->attempt > 1 ? "; attempt " + std::to_string(patches[s]->attempt) +
                                                         ", the hole grown by " + std::to_string(patches[s]->grown_rings) +
                                                         " rings after: " + patches[s]->first_refusal
                                                   : "");
        continue;
      }
      sr.reuse_reason = "re-meshed whole: " + refused[s];
      hits[s].reset();  // re-meshed whole; its curves stay fixed as they were stitched
      patch_source[s].reset();
      patch_surface[s] = IndexedMesh();
    }
  }
  report.timings_ms.patch = ms_since(t_patch);
  check_cancelled(context);

  // Quadrangulate every submesh in the worker pool.
  t0 = Clock::now();
  context.report("quadrangulate", 0);
  // Submeshes largest first (ties by id): the workers take them in this order from one shared
  // counter, so the last ones to start are the smallest and the workers finish together. Every
  // result is stored by submesh id, so nothing depends on the order or the thread count.
  std::vector<std::size_t> by_size(n_sub);
  for (std::size_t s = 0; s < n_sub; ++s) by_size[s] = s;
  std::stable_sort(by_size.begin(), by_size.end(), [&](std::size_t a, std::size_t b) {
    return partition.submeshes[a].faces.size() > partition.submeshes[b].faces.size();
  });
  const std::size_t workers = std::max<std::size_t>(1, std::min<std::size_t>(threads, n_sub));
  std::vector<SubmeshTask> tasks(n_sub);
  // Every re-meshed submesh's task from the current curve network, largest first, one scratch
  // array per worker (also after a re-solve of the stitching, below).
  const auto build_tasks = [&] {
    std::atomic<std::size_t> next{0};
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, workers, 1),
          [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t w = range.begin(); w != range.end(); ++w) {
              std::vector<std::int64_t> local_of(mesh.n_vertices(), -1);  // the worker's scratch
              for (std::size_t i = next++; i < n_sub; i = next++) {
                const std::size_t s = by_size[i];
                if (hits[s]) continue;  // reused: no task
                tasks[s] = make_task(mesh, partition, net, fields, static_cast<int>(s), h_half, local_of);
                tasks[s].max_deviation = options.max_deviation * diagonal;
              }
            }
          },
          tbb::simple_partitioner());
    });
  };
  build_tasks();
  // The template of each matched submesh: its corners as sample indices of its loop (a side
  // starts where its first curve starts; every curve contributes kappa / 2 samples).
  std::vector<std::optional<TemplateSpec>> specs(n_sub);
  std::vector<std::string> demoted_reason(n_sub);
  const auto make_specs = [&] {
    std::fill(specs.begin(), specs.end(), std::nullopt);
    for (std::size_t s = 0; s < n_sub; ++s)
      if (demoted_reason[s].empty() && !hits[s]) demoted_reason[s] = demoted_for_fixed[s];
    for (const auto& d : stitching.demoted)
      if (demoted_reason[d.submesh].empty()) demoted_reason[d.submesh] = d.reason;
    for (std::size_t s = 0; s < n_sub && options.templates == TemplateMode::kOn; ++s) {
      if (hits[s]) continue;
      const auto& loop = partition.submeshes[s].loops[0];
      if (shapes[s].kind == TemplateKind::kDisc && tasks[s].loops[0].size() >= 2) {
        specs[s] = TemplateSpec{QuadTemplate::kDisc, {{}}};
      } else if (rectangle_curves(s) && demoted_reason[s].empty()) {
        std::vector<std::uint32_t> start(loop.size(), 0);
        for (std::size_t j = 1; j < loop.size(); ++j)
          start[j] = start[j - 1] + static_cast<std::uint32_t>(stitching.kappa[loop[j - 1].curve] / 2);
        std::vector<std::uint32_t> corners;
        for (const auto& side : shapes[s].sides)
          for (std::size_t j = 0; j < loop.size(); ++j)
            if (loop[j].curve == side[0].curve && loop[j].reversed == side[0].reversed) corners.push_back(start[j]);
        std::sort(corners.begin(), corners.end());
        if (corners.size() == 4) specs[s] = TemplateSpec{QuadTemplate::kRectangle, {corners}};
      } else if (cylinder_rows_of[s] && demoted_reason[s].empty() && tasks[s].loops.size() == 2) {
        specs[s] = TemplateSpec{QuadTemplate::kOpenCylinder, {{}, {}}};
      }
    }
  };
  make_specs();
  // Repeated instances take their representative's quads after the parallel loop (neither reused).
  std::vector<char> transferred(n_sub, 0);
  for (std::size_t s = 0; s < n_sub; ++s)
    transferred[s] = repeat_plan[s] && !hits[s] && !hits[repeat_plan[s]->representative];
  // Templates computed before the parallel loop, once: a template that is refused (its own checks
  // or check_template_result) while its rows tie curve counts is demoted, and the stitching
  // re-solved without its rows, so that its curves (and its neighbours') get their natural counts;
  // every task and spec then follows the new counts and the templates are computed again. At most
  // 3 re-solves. The last round's results (quads, or the refusal) are the ones the parallel loop
  // takes. A refused disc has no rows: it takes the general path there.
  std::vector<std::optional<SubmeshQuads>> template_quads(n_sub);
  std::vector<std::string> template_refusal(n_sub);
  std::vector<double> template_ms(n_sub, 0.0);  // the last round's time per template (the report's ms)
  for (int round = 0; options.templates == TemplateMode::kOn; ++round) {
    std::fill(template_quads.begin(), template_quads.end(), std::nullopt);
    std::fill(template_refusal.begin(), template_refusal.end(), std::string());
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, n_sub, [&](std::size_t s) {
        if (!specs[s] || transferred[s] || context.cancelled()) return;
        const auto start = Clock::now();
        try {
          SubmeshQuads q = quadrangulate_template(tasks[s], *specs[s]);
          check_template_result(q, tasks[s]);
          template_quads[s] = std::move(q);
        } catch (const Error& e) {
          template_refusal[s] = e.what();
        }
        template_ms[s] = ms_since(start);
      });
    });
    check_cancelled(context);
    if (round == 3) break;
    StitchingInput demoted_input = stitch_input;
    std::vector<char> refused(n_sub, 0);
    bool any_refused = false;
    for (std::size_t s = 0; s < n_sub; ++s) {
      if (template_refusal[s].empty() || stitch_input.submeshes[s].kind != SubmeshClass::kMatched) continue;
      StitchingSubmesh& sub = demoted_input.submeshes[s];
      sub.kind = SubmeshClass::kUnmatched;
      sub.n_strips = 0;
      sub.matched_curves.clear();
      refused[s] = 1;
      any_refused = true;
    }
    if (!any_refused) break;
    StitchingResult resolved;
    // First a local re-solve: only the curves of the refused submeshes and of the submeshes next
    // to them are free, every other curve keeps the count just solved (the dropped rows make the
    // program a relaxation of the solved one there, so those counts stay feasible), which keeps
    // the program small (on the tray the whole re-solve ran into Cbc's time limit). The whole
    // program again only when the local one is infeasible.
    bool resolved_locally = false;
    {
      std::vector<char> near(n_sub, 0), free_curve(n_curves, 0);
      for (std::size_t s = 0; s < n_sub; ++s)
        if (refused[s])
          for (const auto& loop : partition.submeshes[s].loops)
            for (const auto& use : loop) free_curve[use.curve] = 1;
      for (std::size_t s = 0; s < n_sub; ++s)
        for (const auto& loop : partition.submeshes[s].loops)
          for (const auto& use : loop) near[s] = near[s] || free_curve[use.curve];
      for (std::size_t s = 0; s < n_sub; ++s)
        if (near[s])
          for (const auto& loop : partition.submeshes[s].loops)
            for (const auto& use : loop) free_curve[use.curve] = 1;
      StitchingInput local = demoted_input;
      if (local.fixed_kappa.empty()) local.fixed_kappa.assign(n_curves, std::nullopt);
      for (std::size_t c = 0; c < n_curves; ++c)
        if (!free_curve[c] && !local.fixed_kappa[c]) local.fixed_kappa[c] = stitching.kappa[c];
      try {
        resolved = solve_stitching(local);
        repair_loop_parity(local, resolved);
        resolved_locally = true;
      } catch (const Error&) {  // infeasible with the far counts fixed: the whole program below
      }
    }
    try {
      if (!resolved_locally) {
        resolved = solve_stitching(demoted_input);
        repair_loop_parity(demoted_input, resolved);
      }
    } catch (const Error& e) {  // keep the first solution: the refused templates take the general path
      context.message(LogLevel::kWarning, std::string("stitching re-solve after template refusals failed: ") + e.what());
      break;
    }
    stitch_input = std::move(demoted_input);
    for (std::size_t s = 0; s < n_sub; ++s)
      if (refused[s])
        demoted_reason[s] = "its template was refused (" + template_refusal[s] + "): rows dropped, stitching re-solved";
    stitching = std::move(resolved);
    report.stitching = {stitching.solver, stitching.n_integer_vars, stitching.objective, stitching.solve_ms,
                        stitching.demoted.size()};
    net = discretise_curves(mesh, partition, stitching.kappa, fixed_points);
    build_tasks();
    make_specs();
  }
  std::vector<SubmeshQuads> parts(n_sub);
  std::vector<std::string> errors(n_sub);
  // A submesh's report: its id, size and class, whichever way its quads come.
  const auto start_report = [&](std::size_t s) -> SubmeshReport& {
    SubmeshReport& sr = report.submeshes[s];
    sr.id = static_cast<int>(s);
    sr.faces = partition.submeshes[s].faces.size();
    if (shapes[s].kind != TemplateKind::kNone) {
      sr.tmpl = template_kind_name(shapes[s].kind);
      sr.cls = "matched";
    }
    return sr;
  };
  // Reused submeshes: their cached quads, boundary points mapped to this run's global ids; and
  // patched ones: the kept quads with their patch (the same refs, its own points -1).
  for (std::size_t s = 0; s < n_sub; ++s) {
    if (!hits[s]) continue;
    const CacheEntry& entry = hits[s]->entry;
    SubmeshQuads& q = parts[s];
    q.points = patches[s] ? patches[s]->points : entry.points;
    for (const auto& ref : patches[s] ? patches[s]->refs : entry.refs) {
      if (ref.curve < 0) {
        q.global_id.push_back(-1);
        continue;
      }
      const auto c = hit_curve[s][static_cast<std::size_t>(ref.curve)];
      const int kappa = stitching.kappa[c];
      const int k = curve_identity[c].reversed ? kappa - ref.index : ref.index;
      q.global_id.push_back(net.points[c][static_cast<std::size_t>(k)].global_id);
    }
    q.quads = patches[s] ? patches[s]->quads : entry.quads;
    q.method = entry.method;
    q.placement = entry.placement;
    SubmeshReport& sr = start_report(s);
    sr.method = q.method;
    sr.placement = q.placement;
    sr.quads = q.quads.size();
    if (patches[s]) {  // re-meshed in part: its result is cached again below
      ++report.reuse.patched;
      continue;
    }
    sr.reused = true;
    sr.result = hits[s]->digest;
    ++report.reuse.reused;
  }
  report.reuse.remeshed = n_sub - report.reuse.reused - report.reuse.patched;
  std::atomic<std::size_t> done{0};
  const auto run_task = [&options](const SubmeshTask& task, const SubmeshQuadOptions& quad) {
    return options.submesh_executor ? options.submesh_executor(task, quad) : quadrangulate_submesh(task, quad);
  };
  std::atomic<std::size_t> next_submesh{0};  // into by_size, shared by the workers
  arena.execute([&] {
    // One body per worker (simple_partitioner splits to single indices), each taking the next
    // submesh in by_size order until none is left.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, workers, 1), [&](const tbb::blocked_range<std::size_t>&) {
      for (std::size_t i = next_submesh++; i < n_sub; i = next_submesh++) {
        const std::size_t s = by_size[i];
        if (context.cancelled()) return;
        if (transferred[s]) continue;  // after the loop, from its representative
        if (hits[s]) {
          context.report("quadrangulate", static_cast<double>(++done) / static_cast<double>(n_sub));
          continue;
        }
        const auto start = Clock::now();
        SubmeshReport& sr = start_report(s);
        if (!demoted_reason[s].empty()) sr.fallback = "template demoted by the stitching: " + demoted_reason[s];
        auto general_path = [&] {
          try {
            parts[s] = run_task(tasks[s], options.quad);
          } catch (const Error& first) {
            // Fallback: the same method with twice the remeshing rounds; reported per submesh.
            sr.fallback = (sr.fallback ? *sr.fallback + "; " : std::string()) +
                          "blossom retried with more remeshing rounds: " + first.what();
            SubmeshQuadOptions retry = options.quad;
            retry.remesh_iterations *= 2;
            try {
              parts[s] = run_task(tasks[s], retry);
            } catch (const Error& second) {
              errors[s] = second.what();
            }
          }
        };
        if (!specs[s]) {
          general_path();
        } else {
          try {
            if (!template_refusal[s].empty()) throw Error(ErrorKind::kSolver, template_refusal[s]);
            if (template_quads[s]) {
              parts[s] = std::move(*template_quads[s]);  // computed before the loop
            } else {
              parts[s] = quadrangulate_template(tasks[s], *specs[s]);
              check_template_result(parts[s], tasks[s]);
            }
          } catch (const Error& e) {
            sr.fallback = std::string("template refused, general path: ") + e.what();
            general_path();
          }
        }
        sr.method = parts[s].method;
        sr.placement = parts[s].placement;  // a frontal placement that fell back says why
        if (parts[s].placement_fallback)
          sr.fallback = sr.fallback ? *sr.fallback + "; " + *parts[s].placement_fallback : *parts[s].placement_fallback;
        if (parts[s].method_fallback)
          sr.fallback = sr.fallback ? *sr.fallback + "; " + *parts[s].method_fallback : *parts[s].method_fallback;
        sr.quads = parts[s].quads.size();
        sr.coarse_triangles = parts[s].coarse_triangles;
        sr.matched_pairs = parts[s].matched_pairs;
        sr.unmatched_triangles = parts[s].unmatched_triangles;
        sr.inserted_for_deviation = parts[s].inserted_for_deviation;
        sr.forced_collapses = parts[s].forced_collapses;
        sr.ms = ms_since(start) + template_ms[s];  // a template computed before the loop counts here
        context.report("quadrangulate", static_cast<double>(++done) / static_cast<double>(n_sub));
      }
    }, tbb::simple_partitioner());
  });
  // Repeated instances (sec. 5): the representative's quads moved onto each instance, boundary
  // points snapped to its own samples (transfer_quads checks the counts and the quads); when that
  // fails, the instance is re-meshed on its own (template, else the general path) and says why.
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, n_sub, [&](std::size_t s) {
      if (!transferred[s] || context.cancelled()) return;
      const auto start = Clock::now();
      const std::size_t rep = repeat_plan[s]->representative;
      SubmeshReport& sr = start_report(s);
      sr.cls = submesh_class_name(submesh_class(shapes[s].kind, true));  // matched stays matched
      sr.representative = static_cast<int>(rep);
      try {
        if (!errors[rep].empty()) throw Error(ErrorKind::kInternal, "the representative failed");
        parts[s] = transfer_quads(parts[rep], repeat_plan[s]->to_instance, tasks[s]);
      } catch (const Error& e) {
        sr.fallback = std::string("transfer from submesh ") + std::to_string(rep) + " refused, re-meshed: " + e.what();
        bool meshed = false;
        if (specs[s]) {
          try {
            parts[s] = quadrangulate_template(tasks[s], *specs[s]);
            check_template_result(parts[s], tasks[s]);
            meshed = true;
          } catch (const Error& t) {
            *sr.fallback += std::string("; template refused: ") + t.what();
          }
        }
        for (int round = 0; round < 2 && !meshed; ++round) {
          SubmeshQuadOptions quad = options.quad;
          quad.remesh_iterations *= round + 1;
          try {
            parts[s] = run_task(tasks[s], quad);
            meshed = true;
          } catch (const Error& g) {
            if (round == 0)
              *sr.fallback += std::string("; blossom retried with more remeshing rounds: ") + g.what();
            else
              errors[s] = g.what();
          }
        }
      }
      sr.method = parts[s].method;
      sr.placement = parts[s].placement;
      sr.quads = parts[s].quads.size();
      sr.coarse_triangles = parts[s].coarse_triangles;
      sr.matched_pairs = parts[s].matched_pairs;
      sr.unmatched_triangles = parts[s].unmatched_triangles;
      sr.ms = ms_since(start);
      context.report("quadrangulate", static_cast<double>(++done) / static_cast<double>(n_sub));
    });
  });
  for (std::size_t s = 0; s < n_sub; ++s) {
    SubmeshReport& sr = report.submeshes[s];
    if (!no_template[s].empty() && !hits[s] && !transferred[s] && sr.method.rfind("template-", 0) != 0)
      sr.fallback = sr.fallback ? no_template[s] + "; " + *sr.fallback : no_template[s];
  }
  for (std::size_t s = 0; s < n_sub; ++s) {
    if (!repeat_group[s]) continue;
    SubmeshReport& sr = report.submeshes[s];
    sr.representative = *repeat_group[s];
    if (sr.cls == "misc") sr.cls = "repeated";
    if (transferred[s] || hits[s] || *repeat_group[s] == static_cast<int>(s)) continue;
    const std::string why = !repeat_plan[s] ? "its curves do not pair one to one with the representative's"
                                            : "the representative was reused from the previous run";
    sr.fallback = (sr.fallback ? *sr.fallback + "; " : std::string()) + "not transferred, meshed on its own: " + why;
  }
  check_cancelled(context);
  for (std::size_t s = 0; s < n_sub; ++s)
    if (!errors[s].empty())
      throw Error(ErrorKind::kInternal, "submesh " + std::to_string(s) + " could not be quadrangulated: " + errors[s]);
  report.timings_ms.quadrangulate = ms_since(t0);

  // Merge, and count the output edges along every curve.
  t0 = Clock::now();
  context.report("merge", 0);
  if (options.quad.quad_dominant) {  // one edge per sample gap; no chord on another part's edge
    drop_gap_midpoints(net, parts);
    split_shared_chords(parts);
  }
  MergedMesh merged = merge_submeshes(net.shared_points, parts);
  // For the HTML report: merged faces are the parts' quads (then triangles, quad-dominant) in
  // submesh order, and curve points' global ids are output vertex ids (shared points come
  // first); smoothing keeps both orders.
  for (std::size_t s = 0; s < n_sub; ++s)
    result.face_submesh.insert(result.face_submesh.end(), parts[s].quads.size() + parts[s].triangles.size(),
                               static_cast<int>(s));
  for (const auto& pts : net.points) {
    result.curve_vertices.emplace_back();
    for (const auto& p : pts) result.curve_vertices.back().push_back(p.global_id);
  }
  {
    std::vector<std::uint64_t> edges;
    for (std::size_t f = 0; f < merged.mesh.num_faces(); ++f) {
      const auto* v = merged.mesh.face_begin(f);
      const std::uint32_t d = merged.mesh.face_degree(f);
      for (std::uint32_t k = 0; k < d; ++k) {
        const std::uint64_t a = v[k], b = v[(k + 1) % d];
        edges.push_back((std::min(a, b) << 32) | std::max(a, b));
      }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t c = 0; c < partition.curves.size(); ++c) {
      CurveReport cr;
      cr.id = static_cast<int>(c);
      cr.submeshes = partition.curves[c].submeshes;
      cr.kappa = stitching.kappa[c];
      cr.continuous = stitching.continuous[c];
      cr.objective = stitching.curve_objective[c];
      cr.identity = curve_identity[c].id;
      cr.fixed = fixed_curve[c];
      const auto& pts = net.points[c];
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        const std::uint64_t a = pts[k].global_id, b = pts[k + 1].global_id;
        cr.output_edges += std::binary_search(edges.begin(), edges.end(), (std::min(a, b) << 32) | std::max(a, b));
      }
      report.curves.push_back(cr);
    }
  }
  report.timings_ms.merge = ms_since(t0);
  check_cancelled(context);

  // Smooth, projecting each vertex onto its own submesh's input surface.
  t0 = Clock::now();
  context.report("smooth", 0);
  std::vector<TriangleBVH> surfaces(n_sub);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, n_sub, [&](std::size_t s) {
      if (!hits[s]) surfaces[s] = TriangleBVH(tasks[s].surface);
    });
  });
  std::vector<const TriangleBVH*> surface_ptrs;
  for (std::size_t s = 0; s < n_sub; ++s) surface_ptrs.push_back(hits[s] ? nullptr : &surfaces[s]);
  // Curve points slide along their input curves (shared points come first in the merged mesh, so
  // a curve point's global id is its vertex id). Reused submeshes and the curves they touch are
  // locked: their vertices are passed as fixed (owner -1) and their curves do not slide.
  std::vector<int> owner = merged.vertex_owner;
  for (auto& o : owner)
    if (o >= 0 && hits[static_cast<std::size_t>(o)]) o = -1;
  std::vector<SlidingCurve> sliding(partition.curves.size());
  for (std::size_t c = 0; c < partition.curves.size(); ++c) {
    if (fixed_curve[c]) continue;
    for (const auto& p : net.points[c]) sliding[c].vertices.push_back(p.global_id);
    sliding[c].polyline = curve_polyline(mesh, partition.curves[c]);
  }
  SmoothResult smoothed = smooth_quad_mesh(merged.mesh, owner, surface_ptrs, smooth_options, sliding);
  result.mesh = std::move(smoothed.mesh);
  // Folded stars (core/merge/star_cleanup.h): an interior vertex of valence 2 or 3 whose quads
  // are still folded after smoothing is removed from its submesh, and the submeshes changed are
  // merged again and smoothed once more with everything else fixed (their boundaries stay).
  {
    std::vector<char> folded(n_sub, 0);
    bool any = false;
    for (std::size_t f = 0; f < result.mesh.num_faces(); ++f) {
      const auto* v = result.mesh.face_begin(f);
      const auto& p = result.mesh.points;
      const auto s = static_cast<std::size_t>(result.face_submesh[f]);
      if (hits[s] || !parts[s].triangles.empty()) continue;
      if (quad_scaled_jacobian(p[v[0]], p[v[1]], p[v[2]], p[v[3]]) <= 0) folded[s] = 1, any = true;
    }
    std::size_t removed = 0;
    if (any) {
      // The smoothed positions back into the parts (merged order: shared points, then each
      // part's own points in order), so that the removal judges the quads as they are.
      std::size_t next = net.shared_points.size();
      for (std::size_t s = 0; s < n_sub; ++s) {
        SubmeshQuads& part = parts[s];
        for (std::size_t i = 0; i < part.points.size(); ++i)
          part.points[i] = result.mesh.points[part.global_id[i] >= 0 ? static_cast<std::size_t>(part.global_id[i]) : next++];
      }
      for (std::size_t s = 0; s < n_sub; ++s) {
        if (!folded[s]) continue;
        const StarCleanupResult cleaned = remove_folded_stars(parts[s]);
        const std::size_t n = cleaned.removed_valence2 + cleaned.removed_valence3;
        if (n == 0) {
          folded[s] = 0;
          continue;
        }
        removed += n;
        report.submeshes[s].removed_stars = n;
        report.submeshes[s].quads = parts[s].quads.size();
      }
    }
    if (removed > 0) {
      const std::vector<Vec3> shared(result.mesh.points.begin(),
                                     result.mesh.points.begin() + static_cast<std::ptrdiff_t>(net.shared_points.size()));
      MergedMesh again = merge_submeshes(shared, parts);
      result.face_submesh.clear();
      for (std::size_t s = 0; s < n_sub; ++s)
        result.face_submesh.insert(result.face_submesh.end(), parts[s].quads.size() + parts[s].triangles.size(),
                                   static_cast<int>(s));
      std::vector<int> movable = again.vertex_owner;
      for (auto& o : movable)
        if (o >= 0 && !folded[static_cast<std::size_t>(o)]) o = -1;
      SmoothResult resmoothed = smooth_quad_mesh(again.mesh, movable, surface_ptrs, smooth_options, {});
      result.mesh = std::move(resmoothed.mesh);
    }
  }
  report.timings_ms.smooth = ms_since(t0);
  check_cancelled(context);

  // Cache every re-meshed submesh's final quads, its boundary points relative to its curves.
  if (options.cache) {
    std::size_t next = net.shared_points.size();  // merged order: shared points, then parts' own
    for (std::size_t s = 0; s < n_sub; ++s) {
      const SubmeshQuads& part = parts[s];
      std::vector<std::uint32_t> merged_index(part.points.size());
      for (std::size_t i = 0; i < part.points.size(); ++i)
        merged_index[i] = part.global_id[i] >= 0 ? static_cast<std::uint32_t>(part.global_id[i])
                                                 : static_cast<std::uint32_t>(next++);
      if (hits[s] && !patches[s]) continue;  // reused: its entry is already the cache's
      // Released: same key as the previous run's entry, which other runs from that report still
      // reuse; this run's different result is not written over it (the next run re-meshes it).
      if (report.submeshes[s].reuse_reason.rfind("released: ", 0) == 0) continue;
      CacheEntry entry;
      std::unordered_map<std::uint32_t, CachedPointRef> ref_of;  // global id -> place on a curve
      for (auto c : submesh_curves(partition, s)) {
        CachedCurve cc;
        cc.identity = curve_identity[c].id;
        cc.kappa = stitching.kappa[c];
        const auto& pts = net.points[c];
        const auto j = static_cast<std::int32_t>(entry.curves.size());
        for (std::size_t k = 0; k < pts.size(); ++k) {
          const std::size_t canonical = curve_identity[c].reversed ? pts.size() - 1 - k : k;
          ref_of.emplace(pts[k].global_id, CachedPointRef{j, static_cast<std::int32_t>(canonical)});
        }
        for (std::size_t k = 0; k < pts.size(); ++k) {
          const std::size_t at = curve_identity[c].reversed ? pts.size() - 1 - k : k;
          cc.points.push_back(result.mesh.points[pts[at].global_id]);
        }
        entry.curves.push_back(std::move(cc));
      }
      bool complete = true;
      for (std::size_t i = 0; i < part.points.size(); ++i) {
        entry.points.push_back(result.mesh.points[merged_index[i]]);
        if (part.global_id[i] < 0) {
          entry.refs.push_back({});
          continue;
        }
        const auto found = ref_of.find(static_cast<std::uint32_t>(part.global_id[i]));
        if (found == ref_of.end()) {
          complete = false;
          break;
        }
        entry.refs.push_back(found->second);
      }
      if (!complete || !part.triangles.empty()) continue;  // not representable: not cached
      entry.quads = part.quads;
      entry.method = part.method;
      entry.placement = part.placement;
      report.submeshes[s].result = options.cache->put(report.submeshes[s].hash, entry);
      if (report.submeshes[s].result) ++report.reuse.cached;
    }
    options.cache->trim();
  }
  parts.clear();

  if (options.compute_quality) {
    context.report("quality", 0);
    const auto t_quality = Clock::now();
    QualityOptions quality_options = options.quality;
    quality_options.seed = options.seed;
    // The re-meshed part: whole re-meshed submeshes (their input), and patches (the input faces
    // under them, and the patch's quads); its share of the input area (when most is re-meshed, a
    // full sampling is as cheap).
    std::vector<const IndexedMesh*> in_parts;
    std::vector<std::vector<std::uint32_t>> in_faces;
    for (std::size_t s = 0; s < n_sub; ++s) {
      if (!hits[s]) {
        in_parts.push_back(&tasks[s].surface);
        in_faces.emplace_back(tasks[s].surface.num_faces());
        for (std::uint32_t f = 0; f < tasks[s].surface.num_faces(); ++f) in_faces.back()[f] = f;
      } else if (patches[s]) {
        in_parts.push_back(&patch_surface[s]);
        in_faces.push_back(patches[s]->input_faces);
      }
    }
    double local_area = 0;
    for (std::size_t i = 0; i < in_parts.size(); ++i) {
      IndexedMesh part;
      part.points = in_parts[i]->points;
      for (auto f : in_faces[i]) part.add_face({in_parts[i]->face_begin(f)[0], in_parts[i]->face_begin(f)[1], in_parts[i]->face_begin(f)[2]});
      local_area += surface_area(part);
    }
    const double total_area = surface_area(repaired.mesh);
    const double fraction = total_area > 0 ? std::clamp(local_area / total_area, 0.0, 1.0) : 1.0;
    const bool incremental_distances = options.reuse && options.reuse_quality == ReuseQuality::kRemeshed &&
                                       options.reuse->hausdorff && options.reuse->mean_distance && fraction <= 0.5;
    if (!incremental_distances) {
      report.quality = compute_quality(result.mesh, &repaired.mesh, quality_options);
    } else {
      // Shape and topology over the whole output; distances on the re-meshed part only (against
      // its own input triangles, with the full run's sample density), merged with the previous
      // run's figures, which stand for the reused part.
      report.quality = compute_quality(result.mesh, nullptr, quality_options);
      report.quality_distances = "remeshed";
      double hausdorff = *options.reuse->hausdorff, mean = *options.reuse->mean_distance;
      std::vector<std::uint32_t> out_faces;
      std::vector<std::size_t> nth(n_sub, 0);  // faces of each submesh so far (a patch's follow its kept quads)
      for (std::size_t f = 0; f < result.mesh.num_faces(); ++f) {
        const auto s = static_cast<std::size_t>(result.face_submesh[f]);
        if (!hits[s] || (patches[s] && nth[s] >= patches[s]->kept_quads)) out_faces.push_back(static_cast<std::uint32_t>(f));
        ++nth[s];
      }
      if (!out_faces.empty() && bbox_diagonal > 0) {
        const auto samples = static_cast<std::size_t>(
            std::ceil(fraction * static_cast<double>(quality_options.hausdorff_samples)));
        const TriangleBVH input_bvh(repaired.mesh), output_bvh(result.mesh);
        const OneSided forward = sampled_distances({&result.mesh}, {out_faces}, samples, input_bvh,
                                                   quality_options.seed, arena);
        const OneSided backward =
            sampled_distances(in_parts, in_faces, samples, output_bvh, quality_options.seed + 1, arena);
        hausdorff = std::max(hausdorff, std::max(forward.max, backward.max) / bbox_diagonal);
        mean = (1 - fraction) * mean + fraction * 0.5 * (forward.mean + backward.mean) / bbox_diagonal;
      }
      report.quality->hausdorff = hausdorff;
      report.quality->mean_distance = mean;
    }
    report.timings_ms.quality = ms_since(t_quality);
  }
  check_cancelled(context);
  report.timings_ms.total = ms_since(t_total);
  context.report("done", 1);
  return result;
}

RemeshResult remesh_file(const std::string& input_path, const std::string& output_path, const RemeshOptions& options,
                         const RunContext& context) {
  const auto start = Clock::now();
  auto t0 = Clock::now();
  const IndexedMesh input = read_mesh(input_path);
  const double load_ms = ms_since(t0);
  RemeshResult result = remesh(input, options, context);
  t0 = Clock::now();
  write_mesh(output_path, result.mesh);
  result.report.timings_ms.load = load_ms;
  result.report.timings_ms.write = ms_since(t0);
  result.report.timings_ms.total = ms_since(start);
  return result;
}

}  // namespace dcquad
