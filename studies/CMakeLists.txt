# The study runner and the studies: work-precision, stability, adequacy,
# ensemble. Each member is a whole run of the pipeline.
add_library(swellcheck_studies STATIC
  study_adequacy.cc
  study_dem_sweeps.cc
  study_ensemble.cc
  study_runs.cc
  study_stability.cc
  study_work_precision.cc
  study_work_precision_dem.cc
)
target_include_directories(swellcheck_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swellcheck_studies PUBLIC swellcheck_pipeline)
swellcheck_target_defaults(swellcheck_studies)
