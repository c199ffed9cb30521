// The only translation unit that includes CGAL (slow to compile: keep it that way).
#include "segmentation/sdf_segmentation.h"

#include <array>
#include <cmath>
#include <string>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include "core/error.h"
#include "segmentation/label_ops.h"

namespace dcquad {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using CgalFace = CgalMesh::Face_index;

constexpr double kPi = 3.14159265358979323846;

void validate(const TriMesh& mesh, const SdfSegmentationOptions& o) {
  auto bad = [](const std::string& what) { throw Error(ErrorKind::kInvalidInput, "sdf segmentation: " + what); };
  if (mesh.n_faces() == 0) bad("the mesh has no face");
  if (o.clusters < 1) bad("clusters must be >= 1");
  if (!(o.smoothing_lambda >= 0 && o.smoothing_lambda <= 1)) bad("smoothing_lambda must be in [0, 1]");
  if (!(o.cone_angle_deg > 0 && o.cone_angle_deg < 180)) bad("cone_angle_deg must be in (0, 180)");
  if (o.rays < 1) bad("rays must be >= 1");
  if (!(o.min_part_fraction >= 0 && o.min_part_fraction < 1)) bad("min_part_fraction must be in [0, 1)");
  if (o.boundary_smoothing_passes < 0) bad("boundary_smoothing_passes must be >= 0");
  if (o.max_submesh_faces < 1) bad("max_submesh_faces must be >= 1");
  if (o.max_submesh_area && !(*o.max_submesh_area > 0)) bad("max_submesh_area must be > 0");
}

// A CGAL copy of the mesh: vertex i and face i of `mesh` become vertex i and face i.
CgalMesh to_cgal(const TriMesh& mesh) {
  CgalMesh out;
  out.reserve(static_cast<CgalMesh::size_type>(mesh.n_vertices()), static_cast<CgalMesh::size_type>(mesh.n_edges()),
              static_cast<CgalMesh::size_type>(mesh.n_faces()));
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    out.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
  }
  for (auto f : mesh.faces()) {
    std::array<CgalMesh::Vertex_index, 3> corners;
    int i = 0;
    for (auto v : mesh.fv_range(f)) corners[i++] = CgalMesh::Vertex_index(static_cast<CgalMesh::size_type>(v.idx()));
    if (out.add_face(corners[0], corners[1], corners[2]) == CgalMesh::null_face())
      throw Error(ErrorKind::kTopology, "sdf segmentation: CGAL refused face " + std::to_string(f.idx()));
  }
  return out;
}

struct SdfData {
  CgalMesh mesh;
  CgalMesh::Property_map<CgalFace, double> sdf;
};

SdfData sdf_data(const TriMesh& mesh, const SdfSegmentationOptions& options) {
  SdfData data{to_cgal(mesh), {}};
  data.sdf = data.mesh.add_property_map<CgalFace, double>("f:dcquad_sdf", 0.0).first;
  CGAL::sdf_values(data.mesh, data.sdf, options.cone_angle_deg * kPi / 180.0, options.rays, /*postprocess=*/true);
  return data;
}

}  // namespace

std::vector<double> compute_sdf_values(const TriMesh& mesh, const SdfSegmentationOptions& options) {
  validate(mesh, options);
  const SdfData data = sdf_data(mesh, options);
  std::vector<double> out(mesh.n_faces());
  for (auto f : data.mesh.faces()) out[f.idx()] = data.sdf[f];
  return out;
}

SegmentationResult segment_by_sdf(const TriMesh& mesh, const SdfSegmentationOptions& options,
                                  const RunContext& context) {
  validate(mesh, options);
  context.throw_if_cancelled();
  SdfData data = sdf_data(mesh, options);
  context.throw_if_cancelled();
  auto segment = data.mesh.add_property_map<CgalFace, std::size_t>("f:dcquad_segment", 0).first;
  CGAL::segmentation_from_sdf_values(data.mesh, data.sdf, segment, options.clusters, options.smoothing_lambda);
  std::vector<int> labels(mesh.n_faces());
  for (auto f : data.mesh.faces()) labels[f.idx()] = static_cast<int>(segment[f]);
  context.throw_if_cancelled();

  SegmentationResult result;
  result.method = SegmentationMethod::kSdf;
  LabelRegions regions = connected_regions(mesh, labels);
  result.feature_regions = static_cast<std::size_t>(regions.count);

  double total_area = 0;
  for (auto f : mesh.faces()) total_area += mesh.calc_face_area(f);
  SmallRegionOptions small;
  small.min_area = options.min_part_fraction * total_area;
  small.min_faces = 1;
  regions = merge_small_regions(mesh, regions.face_label, small);
  if (options.boundary_smoothing_passes > 0) {
    BoundarySmoothingOptions smoothing;
    smoothing.passes = options.boundary_smoothing_passes;
    regions = merge_small_regions(mesh, smooth_label_boundaries(mesh, regions.face_label, smoothing).face_label, small);
  }
  result.merged_regions = result.feature_regions > static_cast<std::size_t>(regions.count)
                              ? result.feature_regions - static_cast<std::size_t>(regions.count)
                              : 0;
  context.throw_if_cancelled();

  FeatureSegmentationOptions caps;
  caps.max_submesh_faces = options.max_submesh_faces;
  caps.max_submesh_area = options.max_submesh_area;
  caps.keep_cylinders = options.keep_cylinders;
  SegmentationResult discs = split_into_bounded_discs(mesh, std::move(regions.face_label), caps, context);
  result.face_label = std::move(discs.face_label);
  result.submesh_count = discs.submesh_count;
  result.bisections = discs.bisections;
  return result;
}

}  // namespace dcquad
