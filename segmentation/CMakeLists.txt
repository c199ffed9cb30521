# dcquad::segmentation — splits the input into submeshes (step 1 of the divide-and-conquer method).
add_library(dcquad_segmentation STATIC
  feature_segmentation.cpp
)
add_library(dcquad::segmentation ALIAS dcquad_segmentation)
target_link_libraries(dcquad_segmentation PUBLIC dcquad::core PRIVATE dcquad_warnings)
