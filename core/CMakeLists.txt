# dcquad::core — the geometry library: mesh core and I/O, validation, spatial queries, fields,
# stitching, quadrangulators, merge, smoothing and metrics. No gRPC, no segmentation, no printing.
# (core/pipeline is a separate target: the driver that also calls segmentation/.)
# Exact solvers of the stitching program (Debian coinor-libcbc-dev, coinor-libbonmin-dev); only
# core/stitching/*.cpp include them. bonmin.pc brings -DHAVE_CSTDDEF, which Ipopt 3.11 needs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DCQUAD_COIN REQUIRED IMPORTED_TARGET cbc bonmin)

add_library(dcquad_core STATIC
  error.cpp
  mesh/convert.cpp
  mesh/partition.cpp
  mesh/io.cpp
  mesh/limits.cpp
  mesh/io_obj.cpp
  mesh/io_off.cpp
  mesh/io_ply.cpp
  mesh/io_stl.cpp
  mesh/io_msh.cpp
  mesh/repair.cpp
  geometry/triangle_bvh.cpp
  geometry/quad_shape.cpp
  geometry/mirror.cpp
  metrics/quality.cpp
  fields/size_field.cpp
  fields/cross_field.cpp
  fields/anisotropic_size.cpp
  stitching/stitching.cpp
  stitching/integer_program.cpp
  stitching/program_solve.cpp
  stitching/bonmin_miqp.cpp
  stitching/curve_sampling.cpp
  quad/isotropic_remesh.cpp
  param/harmonic_map.cpp
  quad/blossom_quad.cpp
  quad/refine_to_quads.cpp
  quad/quadrangulate_submesh.cpp
  quad/wave_quad.cpp
  quad/wave_boundary.cpp
  quad/wave_pattern.cpp
  quad/wave_untangle.cpp
  quad/boundary_sampling.cpp
  quad/template_quad.cpp
  quad/transfer.cpp
  merge/merge.cpp
  merge/smooth.cpp
  merge/untangle.cpp
  merge/star_cleanup.cpp
  metrics/quality_json.cpp
  hex/recombine_exact.cpp
)
add_library(dcquad::core ALIAS dcquad_core)
target_include_directories(dcquad_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dcquad_core
  PUBLIC OpenMeshCore Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE dcquad_warnings dcquad_lemon PkgConfig::DCQUAD_COIN)
# Frontal L-infinity placement (issue 7) uses CGAL 5.5 (header-only, Debian libcgal-dev): it is
# compiled in its own object library so that only that TU gets CGAL::CGAL's -frounding-math;
# dcquad_core takes its objects and CGAL's link libraries (GMP, MPFR).
find_package(CGAL CONFIG REQUIRED)
add_library(dcquad_frontal OBJECT quad/frontal_placement.cpp)
target_include_directories(dcquad_frontal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dcquad_frontal PRIVATE CGAL::CGAL OpenMeshCore Eigen3::Eigen dcquad_warnings)
target_link_libraries(dcquad_core PRIVATE dcquad_frontal $<LINK_ONLY:CGAL::CGAL>)
# Hex-dominant volume meshing (issue 11): core/hex/. The Delaunay tetrahedralisation uses CGAL and
# gets its own object library (as dcquad_frontal); the rest uses TBB for candidate enumeration.
add_library(dcquad_hex OBJECT hex/volume_mesh.cpp hex/closed_surface.cpp hex/point_insertion.cpp
  hex/recombine.cpp hex/hex_mesh.cpp hex/io_msh_volume.cpp hex/volume_frame.cpp)
target_include_directories(dcquad_hex PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dcquad_hex PRIVATE OpenMeshCore Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb dcquad_warnings)
add_library(dcquad_hex_cgal OBJECT hex/tetrahedralize.cpp)
target_include_directories(dcquad_hex_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dcquad_hex_cgal PRIVATE CGAL::CGAL Eigen3::Eigen dcquad_warnings)
target_link_libraries(dcquad_core PRIVATE dcquad_hex dcquad_hex_cgal $<LINK_ONLY:TBB::tbb>)
