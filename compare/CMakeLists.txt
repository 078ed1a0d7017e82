# The comparison layer: reads DEM and continuum results as plain data, never
# runs them. No deal.II here (DESIGN.md section 2).
swellcheck_add_library(swellcheck_compare
  SOURCES
  check.cc
  check_table.cc
  coarse_grained_stress.cc
  crack_clusters.cc
  elastic_moduli.cc
  engine_agreement.cc
  failure_analysis.cc
  field_checks.cc
  modulus_fit.cc
  reproduction.cc
  sample_radius.cc
  scene_analysis.cc
  PUBLIC Eigen3::Eigen GSL::gsl)
