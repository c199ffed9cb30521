#include "core/quad/quadrangulate_submesh.h"

#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/error.h"
#include "core/geometry/triangle_bvh.h"
#include "core/quad/frontal_placement.h"
#include "core/quad/isotropic_remesh.h"
#include "core/quad/refine_to_quads.h"

namespace dcquad {
namespace {

// The coarse triangulation, from either placement.
struct Coarse {
  TriMesh mesh;
  std::vector<std::int64_t> vertex_global_id;
  std::size_t inserted_for_deviation = 0;
  std::size_t forced_collapses = 0;
  std::string placement;
  std::optional<std::string> fallback;
};

Coarse coarse_triangulation(const SubmeshTask& task, const TriangleBVH& surface, const SubmeshQuadOptions& options) {
  Coarse coarse;
  if (options.placement == Placement::kLinfFrontal) {
    FrontalPlacementOptions frontal;
    frontal.spacing = 2 * task.edge_length;
    frontal.linf_k = options.linf_k;
    frontal.max_deviation = task.max_deviation;
    try {
      FrontalPlacementResult placed = place_frontal(task, frontal);
      coarse.mesh = std::move(placed.mesh);
      coarse.vertex_global_id = std::move(placed.vertex_global_id);
      coarse.inserted_for_deviation = placed.inserted_for_deviation;
      coarse.placement = "linf";
      if (placed.map_fallback) coarse.fallback = "linf placement: " + *placed.map_fallback;
      return coarse;
    } catch (const Error& e) {
      coarse.fallback = std::string("linf placement fell back to isotropic: ") + e.what();
    }
  }
  FixedBoundaryRemeshOptions remesh_options;
  remesh_options.target_edge_length = 2 * task.edge_length;
  remesh_options.iterations = options.remesh_iterations;
  remesh_options.max_deviation = task.max_deviation;
  FixedBoundaryRemeshResult remeshed = remesh_with_fixed_boundary(task, surface, remesh_options);
  coarse.mesh = std::move(remeshed.mesh);
  coarse.vertex_global_id = std::move(remeshed.vertex_global_id);
  coarse.inserted_for_deviation = remeshed.inserted_for_deviation;
  coarse.forced_collapses = remeshed.forced_collapses;
  coarse.placement = "isotropic";
  return coarse;
}

// The recombined coarse mesh itself, without the full-quad split.
SubmeshQuads quad_dominant_result(const Coarse& coarse, const BlossomQuadResult& recombined) {
  SubmeshQuads out;
  for (auto v : coarse.mesh.vertices()) out.points.push_back(to_eigen(coarse.mesh.point(v)));
  out.global_id = coarse.vertex_global_id;
  for (const auto& p : recombined.polygons) {
    if (p.size() == 4) out.quads.push_back({p[0], p[1], p[2], p[3]});
    else if (p.size() == 3) out.triangles.push_back({p[0], p[1], p[2]});
    else throw Error(ErrorKind::kInternal, "blossom-quad returned a polygon of " + std::to_string(p.size()) + " sides");
  }
  return out;
}

// The triangulation a recombination tiles (Blossom-Quad flips a copy of the coarse mesh): each
// quad (u, y, w, x) is the pair of triangles beside its diagonal u-w. Same vertices, same order.
TriMesh recombined_triangulation(const TriMesh& coarse, const BlossomQuadResult& recombined,
                                 std::vector<OpenMesh::FaceHandle>& unpaired) {
  TriMesh mesh;
  for (auto v : coarse.vertices()) mesh.add_vertex(coarse.point(v));
  auto vh = [](std::uint32_t i) { return OpenMesh::VertexHandle(static_cast<int>(i)); };
  for (const auto& p : recombined.polygons) {
    if (p.size() == 4) {
      if (!mesh.add_face(vh(p[0]), vh(p[1]), vh(p[2])).is_valid() ||
          !mesh.add_face(vh(p[0]), vh(p[2]), vh(p[3])).is_valid())
        throw Error(ErrorKind::kInternal, "blossom-quad returned a non-manifold tiling");
    } else {
      const auto f = mesh.add_face(vh(p[0]), vh(p[1]), vh(p[2]));
      if (!f.is_valid()) throw Error(ErrorKind::kInternal, "blossom-quad returned a non-manifold tiling");
      unpaired.push_back(f);
    }
  }
  if (mesh.n_faces() != coarse.n_faces())
    throw Error(ErrorKind::kInternal, "blossom-quad returned a non-manifold tiling");
  return mesh;
}

constexpr int kRelaxSweeps = 3;  // smoothing sweeps over the vertices split_and_relax adds

// Splits `split` at their midpoints (projected onto the surface; new vertices get global id -1),
// then relaxes the new vertices. Returns split.size().
std::size_t split_and_relax(TriMesh& mesh, std::vector<std::int64_t>& global_id,
                            const std::vector<OpenMesh::EdgeHandle>& split, const TriangleBVH& surface) {
  std::vector<OpenMesh::VertexHandle> added;
  for (const auto e : split) {
    const auto h = mesh.halfedge_handle(e, 0);
    const Vec3 mid =
        0.5 * (to_eigen(mesh.point(mesh.from_vertex_handle(h))) + to_eigen(mesh.point(mesh.to_vertex_handle(h))));
    added.push_back(mesh.split(e, to_om(surface.closest_point(mid).point)));
    global_id.push_back(-1);
  }
  // A midpoint makes straight angles (flat quads) with its edge's ends: each new vertex moves to
  // the mean of its neighbours, projected, unless that folds one of its triangles.
  for (int sweep = 0; sweep < kRelaxSweeps; ++sweep)
    for (const auto v : added) {
      Vec3 mean = Vec3::Zero();
      for (auto w : mesh.vv_range(v)) mean += to_eigen(mesh.point(w));
      mean /= static_cast<double>(mesh.valence(v));
      std::vector<Vec3> before;
      for (auto f : mesh.vf_range(v)) before.push_back(to_eigen(mesh.calc_face_normal(f)));
      const auto old = mesh.point(v);
      mesh.set_point(v, to_om(surface.closest_point(mean).point));
      std::size_t k = 0;
      for (auto f : mesh.vf_range(v))
        if (!(to_eigen(mesh.calc_face_normal(f)).dot(before[k++]) > 0)) {
          mesh.set_point(v, old);
          break;
        }
    }
  return split.size();
}

// Room for the triangles that recombination leaves beside the boundary. Such a triangle T can
// only pair with a neighbour N across an interior edge, and that quad is flat or reflex when an
// end w of the shared edge is a boundary vertex whose two triangles are T and N (a straight
// stretch of boundary, or a corner whose ear T is). Splitting N's edge opposite w (at its
// midpoint, projected onto the surface) gives w a third triangle, so T can pair inside w's angle
// and the split N pairs on (two more triangles: the parity is kept). Returns the edges split.
// (Splitting an ear's edge opposite its corner as well was tried: fewer triangles left, but a
// worse mesh after the split — cheese's worst quad -0.17 -> -0.30, 35-50 more singularities on
// tray, cheese and counter, and templates no longer beat the general path on cheese.)
std::size_t split_beside_boundary(TriMesh& mesh, std::vector<std::int64_t>& global_id,
                                  const std::vector<OpenMesh::FaceHandle>& unpaired, const TriangleBVH& surface) {
  std::vector<OpenMesh::EdgeHandle> split;
  std::vector<char> marked(mesh.n_edges(), 0);
  for (const auto t : unpaired) {
    for (auto h : mesh.fh_range(t)) {
      const auto e = mesh.edge_handle(h);
      if (mesh.is_boundary(e)) continue;
      const auto hn = mesh.opposite_halfedge_handle(h);  // in N
      for (const auto w : {mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)}) {
        if (!mesh.is_boundary(w) || mesh.valence(w) > 3) continue;  // valence 3: two triangles
        // N's edge opposite w (hn runs from h's to-vertex to its from-vertex): next(hn) is
        // opposite hn's from-vertex, prev(hn) opposite its to-vertex.
        const auto opposite =
            w == mesh.to_vertex_handle(h) ? mesh.next_halfedge_handle(hn) : mesh.prev_halfedge_handle(hn);
        const auto oe = mesh.edge_handle(opposite);
        if (mesh.is_boundary(oe) || marked[oe.idx()]) continue;
        marked[oe.idx()] = 1;
        split.push_back(oe);
      }
    }
  }
  return split_and_relax(mesh, global_id, split, surface);
}

// Rounds of split_beside_boundary and recombination, each kept only if it leaves fewer triangles.
constexpr int kBoundaryRoomRounds = 2;

// Submeshes of at most this many coarse triangles that leave triangles are triangulated again at
// these multiples of the coarse size, in this order; a later one is kept only if it leaves fewer
// triangles still. Larger sizes first: in the order 0.9, 1.1, 0.8, 1.25 the same triangles were
// left but flange's angle RSD rose by 0.005 (0.2377 -> 0.2429; 0.2384 in this order). The six
// after the first four (issue 7, with the option on): tray 6.36 -> 5.20 %, cheese 5.81 -> 4.05 %.
constexpr std::size_t kRetryMaxCoarseTriangles = 200;
constexpr double kRetrySizes[] = {1.1, 1.25, 0.9, 0.8, 1.4, 0.7, 1.05, 0.95, 1.15, 0.85};

struct Recombination {
  Coarse coarse;
  BlossomQuadResult recombined;
};

// The coarse triangulation and its recombination: Blossom-Quad, the rounds of room beside the
// boundary, and the re-tiled regions (blossom_quad.h; star centres projected onto the surface).
// `task_tree`: a tree over task.surface when `surface` is one (else null: one is built if needed).
Recombination recombine(const SubmeshTask& task, const TriangleBVH& surface, const TriangleBVH* task_tree,
                        const SubmeshQuadOptions& options) {
  Recombination out{coarse_triangulation(task, surface, options), {}};
  Coarse& coarse = out.coarse;
  auto& recombined = out.recombined;
  recombined = blossom_quad(coarse.mesh, options.blossom);
  // A coarse mesh without interior vertex (a strip) that keeps triangles: the best tiling of its
  // boundary polygon, if it leaves fewer (retile_polygon() in blossom_quad.h; normals from the
  // task's surface: its tree when `surface` is it, else one built only when the tiler asks).
  std::optional<TriangleBVH> own_task_tree;
  retile_polygon(coarse.mesh, recombined, options.blossom, [&](const Vec3& p) {
    if (!task_tree && !own_task_tree) own_task_tree.emplace(task.surface);
    const TriangleBVH& on_task = task_tree ? *task_tree : *own_task_tree;
    const ClosestPoint c = on_task.closest_point(p);
    const std::uint32_t* v = task.surface.face_begin(on_task.triangle_to_face(c.triangle));
    const Vec3& a = task.surface.points[v[0]];
    return SurfaceSample{task_tree ? c.point : surface.closest_point(p).point,
                         (task.surface.points[v[1]] - a).cross(task.surface.points[v[2]] - a)};
  }, task.max_deviation);
  for (int round = 0; round < kBoundaryRoomRounds && recombined.triangles > coarse.mesh.n_faces() % 2; ++round) {
    std::vector<OpenMesh::FaceHandle> unpaired;
    TriMesh trial = recombined_triangulation(coarse.mesh, recombined, unpaired);
    std::vector<std::int64_t> trial_id = coarse.vertex_global_id;
    if (split_beside_boundary(trial, trial_id, unpaired, surface) == 0) break;
    trial.garbage_collection();
    auto again = blossom_quad(trial, options.blossom);
    if (again.triangles >= recombined.triangles) break;
    coarse.mesh = std::move(trial);
    coarse.vertex_global_id = std::move(trial_id);
    recombined = std::move(again);
  }
  const auto added = recombine_regions(coarse.mesh, recombined, options.blossom,
                                       [&surface](const Vec3& p) { return surface.closest_point(p).point; });
  for (const Vec3& p : added) {
    coarse.mesh.add_vertex(to_om(p));
    coarse.vertex_global_id.push_back(-1);
  }
  return out;
}

}  // namespace

// Both overloads: projection null means task.surface.
static SubmeshQuads quadrangulate_on(const SubmeshTask& task, const SubmeshQuadOptions& options,
                                     const TriangleBVH* projection) {
  std::optional<std::string> method_fallback;
  if (options.unmatched == UnmatchedMethod::kWave) {
    if (options.quad_dominant) {
      method_fallback = "wave refused: quad-dominant mode (one edge per sample gap)";
    } else {
      try {
        return quadrangulate_wave(task, options.wave);
      } catch (const Error& e) {
        std::string reason = e.what();
        if (reason.rfind("wave: ", 0) == 0) reason.erase(0, 6);
        method_fallback = "wave refused: " + reason;
      }
    }
  }
  const TriangleBVH own_surface = projection ? TriangleBVH() : TriangleBVH(task.surface);
  const TriangleBVH& surface = projection ? *projection : own_surface;
  const TriangleBVH* task_tree = projection ? nullptr : &own_surface;
  Recombination best = recombine(task, surface, task_tree, options);
  // A small submesh whose recombination leaves triangles is triangulated again at other coarse
  // sizes (its boundary samples stay): the one that leaves the fewest triangles is kept.
  const std::size_t parity = best.coarse.mesh.n_faces() % 2;
  if (options.retry_coarse_sizes && best.recombined.triangles > parity &&
      best.coarse.mesh.n_faces() <= kRetryMaxCoarseTriangles) {
    for (const double factor : kRetrySizes) {
      SubmeshTask scaled = task;
      scaled.edge_length *= factor;  // the size field too: its values are in edge_length's units
      for (double& size : scaled.vertex_size) size *= factor;
      for (auto& size : scaled.face_size) size = {size[0] * factor, size[1] * factor};
      std::optional<Recombination> again;
      try {
        again = recombine(scaled, surface, task_tree, options);
      } catch (const Error&) {
        continue;  // that size cannot be conformed to the samples: the others are still tried
      }
      if (again->recombined.triangles < best.recombined.triangles) best = std::move(*again);
      if (best.recombined.triangles <= best.coarse.mesh.n_faces() % 2) break;
    }
  }
  Coarse& coarse = best.coarse;
  BlossomQuadResult& recombined = best.recombined;

  SubmeshQuads quads;
  if (options.quad_dominant) {
    quads = quad_dominant_result(coarse, recombined);
  } else {
    // Shared midpoints of boundary sample gaps, keyed by the (ordered) pair of sample ids.
    std::unordered_map<std::uint64_t, SharedPoint> mid;
    for (std::size_t l = 0; l < task.loops.size(); ++l) {
      const auto& loop = task.loops[l];
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const std::uint64_t a = loop[k].point.global_id, b = loop[(k + 1) % loop.size()].point.global_id;
        mid.emplace((std::min(a, b) << 32) | std::max(a, b), task.midpoints[l][k]);
      }
    }
    auto lookup = [&](std::uint32_t a, std::uint32_t b) -> std::optional<SharedPoint> {
      auto it = mid.find((std::uint64_t{std::min(a, b)} << 32) | std::max(a, b));
      if (it == mid.end()) return std::nullopt;
      return it->second;
    };
    quads = refine_to_quads(coarse.mesh, coarse.vertex_global_id, recombined.polygons, lookup, surface);
  }
  quads.method = "blossom";
  quads.method_fallback = std::move(method_fallback);
  quads.placement = coarse.placement;
  quads.placement_fallback = coarse.fallback;
  quads.coarse_triangles = coarse.mesh.n_faces();
  quads.matched_pairs = recombined.quads;
  quads.unmatched_triangles = recombined.triangles;
  quads.inserted_for_deviation = coarse.inserted_for_deviation;
  quads.forced_collapses = coarse.forced_collapses;
  return quads;
}

SubmeshQuads quadrangulate_submesh(const SubmeshTask& task, const SubmeshQuadOptions& options) {
  return quadrangulate_on(task, options, nullptr);
}

SubmeshQuads quadrangulate_submesh(const SubmeshTask& task, const SubmeshQuadOptions& options,
                                   const TriangleBVH& projection) {
  return quadrangulate_on(task, options, &projection);
}

}  // namespace dcquad
