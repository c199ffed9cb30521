# dcquad::pipeline — the remesh() driver: calls segmentation/ and the core stages in order, runs
# the TBB worker pool, times each stage and builds the job report. Used by the CLI and the server.
add_library(dcquad_pipeline STATIC
  fields_stage.cpp
  mirror_remesh.cpp
  patch_remesh.cpp
  remesh.cpp
  report_json.cpp
  result_cache.cpp
  reuse.cpp
  submesh_hash.cpp
)
add_library(dcquad::pipeline ALIAS dcquad_pipeline)
target_link_libraries(dcquad_pipeline
  PUBLIC dcquad::segmentation dcquad::core nlohmann_json::nlohmann_json
  PRIVATE dcquad_warnings TBB::tbb)
