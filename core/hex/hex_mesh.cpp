#include "core/hex/hex_mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <utility>

#include "core/error.h"
#include "core/geometry/triangle_bvh.h"
#include "core/hex/tetrahedralize.h"
#include "core/mesh/repair.h"

namespace dcquad {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Triangles as they are; a quad split along its shorter diagonal (the surface pipeline's quads
// become two right triangles each, the faces a hexahedron's boundary quad needs), a larger
// polygon as a fan.
IndexedMesh triangulated(const IndexedMesh& surface) {
  bool all_triangles = true;
  for (std::size_t f = 0; f < surface.num_faces() && all_triangles; ++f) all_triangles = surface.face_degree(f) == 3;
  if (all_triangles) return surface;
  IndexedMesh out;
  out.points = surface.points;
  for (std::size_t f = 0; f < surface.num_faces(); ++f) {
    const std::uint32_t* v = surface.face_begin(f);
    const std::uint32_t n = surface.face_degree(f);
    if (n < 3) throw Error(ErrorKind::kInvalidInput, "hex mesh: face " + std::to_string(f) + " has fewer than 3 vertices");
    for (std::uint32_t k = 0; k < n; ++k)
      if (v[k] >= surface.points.size())
        throw Error(ErrorKind::kInvalidInput, "hex mesh: vertex index out of range in face " + std::to_string(f));
    if (n == 4) {
      const auto d2 = [&](std::uint32_t a, std::uint32_t b) { return (surface.points[a] - surface.points[b]).squaredNorm(); };
      if (d2(v[0], v[2]) <= d2(v[1], v[3])) {
        out.add_face({v[0], v[1], v[2]});
        out.add_face({v[0], v[2], v[3]});
      } else {
        out.add_face({v[0], v[1], v[3]});
        out.add_face({v[1], v[2], v[3]});
      }
      continue;
    }
    for (std::uint32_t k = 1; k + 1 < n; ++k) out.add_face({v[0], v[k], v[k + 1]});
  }
  return out;
}

// Repairs `surface` and refuses what the mesher cannot take (see hex_mesh.h).
IndexedMesh validated_surface(const IndexedMesh& surface) {
  RepairResult repaired = repair_mesh(surface);
  for (const Repair& r : repaired.repairs)
    if (r.kind == "split_nonmanifold_vertices")
      throw Error(ErrorKind::kTopology, "hex mesh: the surface has " + std::to_string(r.count) +
                                            " non-manifold vertices; a closed manifold surface is required");
  const IndexedMesh& m = repaired.mesh;
  // repair_mesh splits pinch points into copies of one position (counted as welds when the input
  // held unwelded copies): two vertices at one position mean a non-manifold input vertex.
  std::vector<std::uint32_t> order(m.points.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto less = [&](std::uint32_t a, std::uint32_t b) {
    const Vec3 &p = m.points[a], &q = m.points[b];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  };
  std::sort(order.begin(), order.end(), less);
  for (std::size_t i = 1; i < order.size(); ++i)
    if (m.points[order[i]] == m.points[order[i - 1]]) {
      const Vec3& p = m.points[order[i]];
      throw Error(ErrorKind::kTopology, "hex mesh: non-manifold vertex at (" + std::to_string(p.x()) + ", " +
                                            std::to_string(p.y()) + ", " + std::to_string(p.z()) +
                                            "); a closed manifold surface is required");
    }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_use;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const std::uint32_t* v = m.face_begin(f);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = v[k], b = v[(k + 1) % 3];
      ++edge_use[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::size_t open = 0;
  std::pair<std::uint32_t, std::uint32_t> first{0, 0};
  for (const auto& [e, n] : edge_use)
    if (n != 2 && open++ == 0) first = e;
  if (open > 0) {
    const Vec3 mid = (m.points[first.first] + m.points[first.second]) / 2;
    throw Error(ErrorKind::kTopology, "hex mesh: the surface is not closed: " + std::to_string(open) +
                                          " boundary edges; first at (" + std::to_string(mid.x()) + ", " +
                                          std::to_string(mid.y()) + ", " + std::to_string(mid.z()) + ")");
  }
  return std::move(repaired.mesh);
}

double signed_volume(const IndexedMesh& m) {
  double v = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const std::uint32_t* t = m.face_begin(f);
    v += m.points[t[0]].dot(m.points[t[1]].cross(m.points[t[2]])) / 6;
  }
  return v;
}

// The separate solids of a closed, oriented triangle surface: its connected components, each
// solid (a component inside an even number of others) oriented outward with the cavities (inside
// an odd number) whose smallest container it is oriented inward, largest solid first. A single
// component is returned as it is.
std::vector<IndexedMesh> split_into_bodies(const IndexedMesh& boundary) {
  std::vector<std::uint32_t> parent(boundary.points.size());
  for (std::uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  const auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t f = 0; f < boundary.num_faces(); ++f) {
    const std::uint32_t* t = boundary.face_begin(f);
    for (int k = 1; k < 3; ++k) parent[find(t[k])] = find(t[0]);
  }
  std::map<std::uint32_t, std::size_t> component_of_root;  // in order of first face
  std::vector<std::size_t> face_component(boundary.num_faces());
  for (std::size_t f = 0; f < boundary.num_faces(); ++f) {
    const auto [it, fresh] = component_of_root.try_emplace(find(boundary.face_begin(f)[0]), component_of_root.size());
    face_component[f] = it->second;
  }
  if (component_of_root.size() == 1) return {boundary};
  std::vector<IndexedMesh> parts(component_of_root.size());
  std::vector<std::uint32_t> local(boundary.points.size(), UINT32_MAX);
  for (std::size_t f = 0; f < boundary.num_faces(); ++f) {
    IndexedMesh& part = parts[face_component[f]];
    const std::uint32_t* t = boundary.face_begin(f);
    std::array<std::uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      if (local[t[k]] == UINT32_MAX) {
        local[t[k]] = static_cast<std::uint32_t>(part.points.size());
        part.points.push_back(boundary.points[t[k]]);
      }
      tri[static_cast<std::size_t>(k)] = local[t[k]];
    }
    part.add_face(tri.begin(), tri.end());
  }
  // Nesting: a component inside an odd number of others bounds a cavity (oriented inward, whatever
  // orientation repair_mesh gave it), the others bound solids (oriented outward).
  std::vector<std::unique_ptr<ClosedSurface>> shells;
  std::vector<double> volume(parts.size());
  for (std::size_t c = 0; c < parts.size(); ++c) {
    shells.push_back(std::make_unique<ClosedSurface>(parts[c]));
    volume[c] = std::abs(shells.back()->enclosed_volume());
  }
  std::vector<std::size_t> depth(parts.size(), 0), container(parts.size(), parts.size());
  for (std::size_t c = 0; c < parts.size(); ++c)
    for (std::size_t o = 0; o < parts.size(); ++o) {
      if (o == c || !(volume[o] > volume[c]) || !shells[o]->inside(parts[c].points.front())) continue;
      ++depth[c];
      if (container[c] == parts.size() || volume[o] < volume[container[c]]) container[c] = o;  // the smallest
    }
  const auto orient = [](IndexedMesh& m, bool outward) {
    if ((signed_volume(m) > 0) == outward) return;
    for (std::size_t f = 0; f < m.num_faces(); ++f)
      std::swap(m.face_vertices[m.face_offsets[f] + 1], m.face_vertices[m.face_offsets[f] + 2]);
  };
  std::vector<std::size_t> solids;
  for (std::size_t c = 0; c < parts.size(); ++c) {
    orient(parts[c], depth[c] % 2 == 0);
    if (depth[c] % 2 == 0) solids.push_back(c);
  }
  std::stable_sort(solids.begin(), solids.end(), [&](std::size_t a, std::size_t b) { return volume[a] > volume[b]; });
  std::vector<IndexedMesh> bodies;
  std::vector<std::size_t> body_of(parts.size(), parts.size());
  for (const std::size_t c : solids) {
    body_of[c] = bodies.size();
    bodies.push_back(parts[c]);
  }
  for (std::size_t c = 0; c < parts.size(); ++c) {
    if (depth[c] % 2 == 0) continue;
    IndexedMesh& b = bodies[body_of[container[c]]];  // a cavity's smallest container is a solid
    const auto offset = static_cast<std::uint32_t>(b.points.size());
    b.points.insert(b.points.end(), parts[c].points.begin(), parts[c].points.end());
    for (std::size_t f = 0; f < parts[c].num_faces(); ++f) {
      const std::uint32_t* t = parts[c].face_begin(f);
      b.add_face({t[0] + offset, t[1] + offset, t[2] + offset});
    }
  }
  return bodies;
}

// The quads of a surface by their corners' positions (each sorted): the volume mesh copies the
// remeshed surface's points, so a quad and an element face with the same four corners match.
using PositionKey = std::array<double, 3>;
using QuadKeys = std::set<std::array<PositionKey, 4>>;

PositionKey position_key(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

QuadKeys quad_keys(const IndexedMesh& m) {
  QuadKeys keys;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    if (m.face_degree(f) != 4) continue;
    std::array<PositionKey, 4> q;
    for (int k = 0; k < 4; ++k) q[static_cast<std::size_t>(k)] = position_key(m.points[m.face_begin(f)[k]]);
    std::sort(q.begin(), q.end());
    keys.insert(q);
  }
  return keys;
}

// How many of `quads` are a face of a hexahedron, and how many a quad face of a prism, of `mesh`
// (corner orders of core/hex/volume_mesh.h); each quad is counted once.
std::pair<std::size_t, std::size_t> quads_as_element_faces(const VolumeMesh& mesh, const QuadKeys& quads) {
  static constexpr int kHexFaces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                          {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  static constexpr int kPrismFaces[3][4] = {{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
  std::set<std::array<PositionKey, 4>> hex_found, prism_found;
  if (quads.empty()) return {0, 0};
  for (const VolumeElement& e : mesh.elements) {
    const bool hex = e.type == ElementType::kHexahedron;
    if (!hex && e.type != ElementType::kPrism) continue;
    for (int f = 0; f < (hex ? 6 : 3); ++f) {
      const int* face = hex ? kHexFaces[f] : kPrismFaces[f];
      std::array<PositionKey, 4> q;
      for (int k = 0; k < 4; ++k)
        q[static_cast<std::size_t>(k)] = position_key(mesh.points[e.v[static_cast<std::size_t>(face[k])]]);
      std::sort(q.begin(), q.end());
      if (quads.count(q)) (hex ? hex_found : prism_found).insert(q);
    }
  }
  return {hex_found.size(), prism_found.size()};
}

// The stages 2-6 of hex_dominant_mesh on one solid (a validated boundary) at size h.
HexMeshResult mesh_one_body(const IndexedMesh& boundary, double h, const HexMeshOptions& options,
                            const RunContext& context);

// Adds a solid's result to the whole's: elements appended, counts and volumes summed, the worst
// Jacobian per type kept, stages' times summed; the frame and lattice are the first solid's.
void append_body(HexMeshResult& all, HexMeshResult&& body) {
  const auto offset = static_cast<std::uint32_t>(all.mesh.points.size());
  all.mesh.points.insert(all.mesh.points.end(), body.mesh.points.begin(), body.mesh.points.end());
  for (VolumeElement e : body.mesh.elements) {
    for (int k = 0; k < corner_count(e.type); ++k) e.v[static_cast<std::size_t>(k)] += offset;
    all.mesh.elements.push_back(e);
  }
  if (all.bodies == 0) {
    all.frame = body.frame;
    all.lattice_step = body.lattice_step;
    all.hex_selection = body.hex_selection;
    all.frame_field = body.frame_field;
    all.hex_selection_optimal = true;
  }
  all.hex_selection_optimal = all.hex_selection_optimal && body.hex_selection_optimal;
  all.hex_volume_bound += body.hex_volume_bound;
  ++all.bodies;
  for (std::size_t t = 0; t < all.by_type.size(); ++t) {
    ElementTypeStats &a = all.by_type[t], &b = body.by_type[t];
    if (b.count == 0) continue;
    a.min_scaled_jacobian = a.count == 0 ? b.min_scaled_jacobian : std::min(a.min_scaled_jacobian, b.min_scaled_jacobian);
    a.count += b.count;
    a.volume += b.volume;
  }
  all.axis_plane_area += body.axis_plane_area;
  all.fitted_plane_area += body.fitted_plane_area;
  all.surface_vertices += body.surface_vertices;
  all.interior_points += body.interior_points;
  all.boundary_points += body.boundary_points;
  all.tetrahedra += body.tetrahedra;
  all.flat_boundary_tets += body.flat_boundary_tets;
  all.split_input_edges += body.split_input_edges;
  all.steiner_points += body.steiner_points;
  all.removed_points += body.removed_points;
  all.recovery_rounds = std::max(all.recovery_rounds, body.recovery_rounds);
  all.missing_boundary_triangles += body.missing_boundary_triangles;
  all.enclosed_volume += body.enclosed_volume;
  all.meshed_volume += body.meshed_volume;
  all.nonconforming_quad_faces += body.nonconforming_quad_faces;
  all.hex_candidates += body.hex_candidates;
  all.prism_candidates += body.prism_candidates;
  all.pyramid_candidates += body.pyramid_candidates;
  auto &a = all.timings_ms, &b = body.timings_ms;
  a.frame += b.frame;
  a.points += b.points;
  a.tetrahedralize += b.tetrahedralize;
  a.recombine += b.recombine;
  a.hexahedra += b.hexahedra;
  a.prisms += b.prisms;
  a.pyramids += b.pyramids;
  a.check += b.check;
}

}  // namespace

HexMeshResult hex_dominant_mesh(const IndexedMesh& surface, const HexMeshOptions& options, const RunContext& context) {
  const auto start = Clock::now();
  auto t0 = Clock::now();
  if (options.boundary == HexBoundary::kRemesh && !options.boundary_mesher)
    throw Error(ErrorKind::kInvalidInput,
                "hex mesh: the remeshed boundary needs a boundary mesher (core/pipeline/hex_boundary.h)");
  IndexedMesh whole = validated_surface(triangulated(surface));
  Vec3 lo = whole.points.front(), hi = lo;
  for (const Vec3& p : whole.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double h = options.size.value_or((hi - lo).norm() / 20);
  if (!(h > 0) || !std::isfinite(h)) throw Error(ErrorKind::kInvalidInput, "hex mesh: the size must be positive and finite");
  double validate_ms = ms_since(t0);
  context.throw_if_cancelled();

  HexMeshResult::Boundary boundary;
  boundary.method = options.boundary;
  QuadKeys remeshed_quads;
  HexMeshOptions body_options = options;
  double boundary_ms = 0;
  if (options.boundary == HexBoundary::kRemesh) {
    t0 = Clock::now();
    double input_volume = 0;
    for (const IndexedMesh& body : split_into_bodies(whole)) input_volume += signed_volume(body);
    boundary.input_enclosed_volume = input_volume;
    RemeshedBoundary remeshed = options.boundary_mesher(whole, h, context);
    context.throw_if_cancelled();
    boundary.pipeline = std::move(remeshed.summary);
    for (std::size_t f = 0; f < remeshed.mesh.num_faces(); ++f) {
      const std::uint32_t n = remeshed.mesh.face_degree(f);
      ++(n == 4 ? boundary.quads : n == 3 ? boundary.triangles : boundary.other_faces);
    }
    try {
      whole = validated_surface(triangulated(remeshed.mesh));
    } catch (const Error& e) {
      throw Error(e.kind(), "hex mesh: the remeshed boundary (" + std::to_string(boundary.quads) + " quads, " +
                                std::to_string(boundary.triangles) + " triangles) is refused: " + e.what());
    }
    // The surface pipeline may fold its surface through itself near features (tiny edges); the
    // volume mesher cannot keep such a boundary, so it is refused here, by name.
    std::vector<std::array<std::uint32_t, 3>> triangles(whole.num_faces());
    for (std::size_t f = 0; f < whole.num_faces(); ++f)
      std::copy(whole.face_begin(f), whole.face_begin(f) + 3, triangles[f].begin());
    const SelfIntersections crossing = find_self_intersections(whole.points, triangles);
    if (crossing.pairs > 0)
      throw Error(ErrorKind::kTopology, "hex mesh: the remeshed boundary (" + std::to_string(boundary.quads) +
                                            " quads) intersects itself: " + std::to_string(crossing.pairs) +
                                            " triangle pairs, the first near (" + std::to_string(crossing.first.x()) +
                                            ", " + std::to_string(crossing.first.y()) + ", " +
                                            std::to_string(crossing.first.z()) +
                                            "); mesh the input's boundary instead");
    remeshed_quads = quad_keys(remeshed.mesh);
    if (!options.refine_remeshed_boundary) {
      body_options.project_to_surface = false;
      body_options.edge_sampling_factor.reset();
    }
    boundary_ms = ms_since(t0);
    t0 = Clock::now();
  }
  std::vector<IndexedMesh> bodies = split_into_bodies(whole);
  validate_ms += ms_since(t0);
  context.throw_if_cancelled();
  HexMeshResult out;
  if (bodies.size() == 1) {
    out = mesh_one_body(bodies.front(), h, body_options, context);
  } else {
    // Separate solids (an assembly: parts that touch or nearly touch each other) are meshed one by
    // one: no tetrahedron spans two of them, so a gap far thinner than h between them costs nothing.
    out.bodies = 0;
    out.size = h;
    for (const IndexedMesh& body : bodies) append_body(out, mesh_one_body(body, h, body_options, context));
    out.volume_error = std::abs(out.meshed_volume - out.enclosed_volume) / out.enclosed_volume;
    out.inverted = find_inverted_elements(out.mesh);
  }
  if (options.boundary == HexBoundary::kRemesh) {
    std::tie(boundary.quads_as_hex_faces, boundary.quads_as_prism_faces) =
        quads_as_element_faces(out.mesh, remeshed_quads);
  } else {
    boundary.input_enclosed_volume = out.enclosed_volume;
  }
  out.boundary = std::move(boundary);
  out.timings_ms.boundary = boundary_ms;
  out.timings_ms.validate += validate_ms;
  out.timings_ms.total = ms_since(start);
  return out;
}

namespace {

HexMeshResult mesh_one_body(const IndexedMesh& boundary, double h, const HexMeshOptions& options,
                            const RunContext& context) {
  HexMeshResult out;
  auto t0 = Clock::now();
  const ClosedSurface domain(boundary);
  out.enclosed_volume = domain.enclosed_volume();
  if (!(out.enclosed_volume > 0))
    throw Error(ErrorKind::kTopology, "hex mesh: the surface encloses no positive volume");
  out.size = h;
  out.timings_ms.validate = ms_since(t0);
  context.throw_if_cancelled();

  t0 = Clock::now();
  out.frame = compute_volume_frame(boundary, options.frame);
  out.timings_ms.frame = ms_since(t0);

  t0 = Clock::now();
  const TriangleBVH bvh(boundary);
  PointInsertionOptions po;
  po.size = out.size;
  po.seeding = options.seeding;
  po.frame_kind = options.frame;  // kField: along the volume frame field (point_insertion.h)
  po.box_factor = options.box_factor;
  po.surface_factor = options.surface_factor;
  po.project_to_surface = options.project_to_surface;
  po.fit_planes = options.fit_planes;
  po.max_points = options.max_points;
  PointInsertionResult points = insert_points_frontal(boundary, domain, bvh, out.frame, po);
  out.surface_vertices = points.surface_points;
  out.interior_points = points.interior_end - points.surface_points;
  out.boundary_points = points.points.size() - points.interior_end;
  out.lattice_step = points.lattice_step;
  out.frame_field = points.field_stats;
  out.axis_plane_area = points.axis_plane_area;
  out.fitted_plane_area = points.fitted_plane_area;
  out.timings_ms.points = ms_since(t0);
  context.report("points", 1);
  context.throw_if_cancelled();

  t0 = Clock::now();
  std::vector<std::array<std::uint32_t, 3>> triangles(boundary.num_faces());
  for (std::size_t f = 0; f < boundary.num_faces(); ++f)
    std::copy(boundary.face_begin(f), boundary.face_begin(f) + 3, triangles[f].begin());
  std::vector<BoundaryPoint> on_surface(points.projected_face.size());
  for (std::size_t i = 0; i < on_surface.size(); ++i)
    on_surface[i] = {static_cast<std::uint32_t>(points.interior_end + i), points.projected_face[i]};
  BoundedTetrahedralizationOptions to;
  to.min_edge_length = 1e-4 * out.size;
  if (options.boundary_edge_factor) to.max_boundary_edge = *options.boundary_edge_factor * out.size;
  if (options.edge_sampling_factor) to.boundary_edge_spacing = *options.edge_sampling_factor * out.size;
  if (options.removal_radius_factor) to.max_removal_radius = *options.removal_radius_factor * out.size;
  BoundedTetrahedralization bounded =
      tetrahedralize_bounded(std::move(points.points), std::move(triangles), on_surface,
                             [&](const Vec3& c) { return domain.inside(c); }, to);
  out.split_input_edges = bounded.split_edges;
  out.steiner_points = bounded.steiner_points;
  out.recovery_rounds = bounded.rounds;
  out.missing_boundary_triangles = bounded.missing_triangles;
  out.removed_points = bounded.removed_points;
  std::vector<Vec3>& all_points = bounded.points;
  std::vector<Tetrahedron>& tets = bounded.tets;
  if (bounded.removed_points > 0) {  // compact: the removed points are in no tetrahedron
    std::vector<std::uint32_t> renumber(all_points.size(), 0);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < all_points.size(); ++i) {
      if (bounded.removed[i]) continue;
      renumber[i] = static_cast<std::uint32_t>(kept);
      all_points[kept++] = all_points[i];
    }
    all_points.resize(kept);
    for (Tetrahedron& t : tets)
      for (std::uint32_t& v : t) v = renumber[v];
  }
  // Slivers of 4 (nearly) coplanar points (on a flat part of the boundary, or 4 corners of a
  // lattice cell's face, coplanar up to rounding) are positive in exact arithmetic but their
  // volume is below what doubles resolve, so they would count as inverted. They are dropped (a
  // zero-volume gap between the faces around them).
  const auto flat_on_boundary = [&](const Tetrahedron& t) {
    const Vec3 *p[4] = {&all_points[t[0]], &all_points[t[1]], &all_points[t[2]], &all_points[t[3]]};
    double longest = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) longest = std::max(longest, (*p[i] - *p[j]).norm());
    const Vec3 a = *p[1] - *p[0], b = *p[2] - *p[0], c = *p[3] - *p[0];
    return a.cross(b).dot(c) <= 1e-9 * longest * longest * longest;
  };
  const std::size_t before = tets.size();
  tets.erase(std::remove_if(tets.begin(), tets.end(), flat_on_boundary), tets.end());
  out.flat_boundary_tets = before - tets.size();
  out.tetrahedra = tets.size();
  out.timings_ms.tetrahedralize = ms_since(t0);
  context.report("tetrahedralize", 1);
  context.throw_if_cancelled();

  t0 = Clock::now();
  RecombineResult rec = recombine_tetrahedra(all_points, tets, options.recombine);
  out.timings_ms.recombine = ms_since(t0);
  out.timings_ms.hexahedra = rec.hex_ms;
  out.timings_ms.prisms = rec.prism_ms;
  out.timings_ms.pyramids = rec.pyramid_ms;
  out.hex_candidates = rec.hex_candidates;
  out.prism_candidates = rec.prism_candidates;
  out.pyramid_candidates = rec.pyramid_candidates;
  out.nonconforming_quad_faces = rec.nonconforming_quad_faces;
  out.hex_selection = options.recombine.hex_selection;
  out.hex_selection_optimal = rec.hex_selection_optimal;
  out.hex_volume_bound = rec.hex_volume_bound;
  context.report("recombine", 1);

  t0 = Clock::now();
  out.mesh = std::move(rec.mesh);
  std::array<bool, kElementTypeCount> seen{};
  for (std::size_t i = 0; i < out.mesh.elements.size(); ++i) {
    const VolumeElement& e = out.mesh.elements[i];
    ElementTypeStats& s = out.by_type[static_cast<std::size_t>(e.type)];
    const double q = scaled_jacobian(out.mesh, e);
    s.min_scaled_jacobian = seen[static_cast<std::size_t>(e.type)] ? std::min(s.min_scaled_jacobian, q) : q;
    seen[static_cast<std::size_t>(e.type)] = true;
    ++s.count;
    s.volume += rec.element_volume[i];
    out.meshed_volume += rec.element_volume[i];
  }
  out.volume_error = std::abs(out.meshed_volume - out.enclosed_volume) / out.enclosed_volume;
  out.inverted = find_inverted_elements(out.mesh);
  out.timings_ms.check = ms_since(t0);
  return out;
}

}  // namespace

nlohmann::json hex_mesh_report_json(const HexMeshResult& r) {
  nlohmann::json j;
  j["vertices"] = r.mesh.points.size();
  j["size"] = r.size;
  j["bodies"] = r.bodies;
  j["lattice"] = {{"step", {r.lattice_step.x(), r.lattice_step.y(), r.lattice_step.z()}},
                  {"axis_plane_area", r.axis_plane_area}, {"fitted_plane_area", r.fitted_plane_area}};
  std::size_t total = 0;
  for (const ElementTypeStats& s : r.by_type) total += s.count;
  nlohmann::json elements;
  for (int t = 0; t < kElementTypeCount; ++t) {
    const ElementTypeStats& s = r.by_type[static_cast<std::size_t>(t)];
    elements[element_type_name(static_cast<ElementType>(t))] = {
        {"count", s.count},
        {"percent_count", total ? 100.0 * static_cast<double>(s.count) / static_cast<double>(total) : 0.0},
        {"volume", s.volume},
        {"percent_volume", r.meshed_volume > 0 ? 100.0 * s.volume / r.meshed_volume : 0.0},
        {"min_scaled_jacobian", s.min_scaled_jacobian}};
  }
  j["elements"] = elements;
  j["element_count"] = total;
  j["enclosed_volume"] = r.enclosed_volume;
  j["meshed_volume"] = r.meshed_volume;
  j["volume_error"] = r.volume_error;
  j["inverted_elements"] = r.inverted.count;
  j["nonconforming_quad_faces"] = r.nonconforming_quad_faces;
  j["flat_boundary_tets_dropped"] = r.flat_boundary_tets;
  j["boundary_recovery"] = {{"split_input_edges", r.split_input_edges}, {"steiner_points", r.steiner_points},
                            {"removed_points", r.removed_points}, {"rounds", r.recovery_rounds},
                            {"missing_triangles", r.missing_boundary_triangles}};
  j["candidates"] = {{"hexahedra", r.hex_candidates}, {"prisms", r.prism_candidates}, {"pyramids", r.pyramid_candidates}};
  if (r.frame_field) {
    const VolumeFrameField::Stats& f = *r.frame_field;
    j["frame_field"] = {{"active_nodes", f.active}, {"fixed_nodes", f.fixed}, {"inside_nodes", f.inside},
                        {"iterations", f.iterations}, {"last_change_rad", f.last_change},
                        {"initial_roughness_rad", f.initial_roughness}, {"roughness_rad", f.roughness},
                        {"degenerate_updates", f.degenerate}, {"snapped_faces", f.snapped_faces},
                        {"cross_field_ms", f.cross_field_ms}, {"nodes_ms", f.nodes_ms}, {"smoothing_ms", f.smoothing_ms}};
  } else {
    j["frame_field"] = nullptr;
  }
  if (r.hex_selection == HexSelection::kExact)  // recombine_exact.h
    j["hex_selection"] = {{"method", "exact"}, {"proven_optimal", r.hex_selection_optimal},
                          {"hex_volume_bound", r.hex_volume_bound}};
  else
    j["hex_selection"] = {{"method", "greedy"}};
  j["points"] = {{"surface", r.surface_vertices}, {"interior", r.interior_points}, {"boundary", r.boundary_points},
                 {"tetrahedra", r.tetrahedra}};
  j["frame"] = {{r.frame(0, 0), r.frame(1, 0), r.frame(2, 0)}, {r.frame(0, 1), r.frame(1, 1), r.frame(2, 1)},
                {r.frame(0, 2), r.frame(1, 2), r.frame(2, 2)}};
  const HexMeshResult::Boundary& b = r.boundary;
  const double input_volume = b.input_enclosed_volume;
  j["boundary"] = {{"method", b.method == HexBoundary::kRemesh ? "remesh" : "refine"},
                   {"quads", b.quads}, {"triangles", b.triangles}, {"other_faces", b.other_faces},
                   {"quads_as_hex_faces", b.quads_as_hex_faces}, {"quads_as_prism_faces", b.quads_as_prism_faces},
                   {"input_enclosed_volume", input_volume}, {"enclosed_volume", r.enclosed_volume},
                   {"volume_change", input_volume > 0 ? (r.enclosed_volume - input_volume) / input_volume : 0.0},
                   {"input_volume_error",
                    input_volume > 0 ? std::abs(r.meshed_volume - input_volume) / input_volume : 0.0},
                   {"pipeline", b.pipeline}};
  const auto& t = r.timings_ms;
  j["timings_ms"] = {{"boundary", t.boundary}, {"validate", t.validate}, {"frame", t.frame}, {"points", t.points},
                     {"tetrahedralize", t.tetrahedralize}, {"recombine", t.recombine}, {"recombine_hexahedra", t.hexahedra},
                     {"recombine_prisms", t.prisms}, {"recombine_pyramids", t.pyramids}, {"check", t.check},
                     {"total", t.total}};
  return j;
}

}  // namespace dcquad
