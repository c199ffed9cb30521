# dcquad::segmentation — splits the input into submeshes (step 1 of the divide-and-conquer method).
add_library(dcquad_segmentation STATIC
  feature_segmentation.cpp
  classify.cpp
  repeats.cpp
  submesh_extract.cpp
)
add_library(dcquad::segmentation ALIAS dcquad_segmentation)
target_link_libraries(dcquad_segmentation PUBLIC dcquad::core PRIVATE dcquad_warnings)
# Incremental segmentation (issue 13): keeps a previous run's partition away from an edit.
target_sources(dcquad_segmentation PRIVATE incremental_segmentation.cpp)

# Organic (SDF) segmentation, huge-input proxy, balance and the dispatcher (issue 3, part B).
# CGAL (header-only, Debian libcgal-dev) is included by sdf_segmentation.cpp only; METIS (libmetis-dev)
# by balance.cpp only; OpenMesh's decimater (OpenMeshTools) by proxy.cpp only.
find_package(CGAL CONFIG REQUIRED)
find_path(DCQUAD_METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(DCQUAD_METIS_LIBRARY metis REQUIRED)
target_sources(dcquad_segmentation PRIVATE label_ops.cpp sdf_segmentation.cpp)
target_sources(dcquad_segmentation PRIVATE proxy.cpp balance.cpp segment.cpp)
target_include_directories(dcquad_segmentation SYSTEM PRIVATE ${DCQUAD_METIS_INCLUDE_DIR})
target_link_libraries(dcquad_segmentation PRIVATE CGAL::CGAL OpenMeshTools ${DCQUAD_METIS_LIBRARY})
target_link_libraries(dcquad_segmentation PRIVATE TBB::tbb)  # find_repeats: pairs confirmed in parallel
