# The study runner and the studies: work-precision, stability, adequacy,
# ensemble. Each member is a whole run of the pipeline.
swellcheck_add_library(swellcheck_studies
  SOURCES
  study_adequacy.cc
  study_dem_sweeps.cc
  study_ensemble.cc
  study_mutants.cc
  study_ranks.cc
  study_runs.cc
  study_stability.cc
  study_work_precision.cc
  study_work_precision_dem.cc
  PUBLIC swellcheck_pipeline
  PRIVATE MPI::MPI_CXX)
