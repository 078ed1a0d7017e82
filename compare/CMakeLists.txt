# The comparison layer: reads DEM and continuum results as plain data, never
# runs them. No deal.II here (DESIGN.md section 2).
add_library(swellcheck_compare STATIC
  check.cc
  coarse_grained_stress.cc
  elastic_moduli.cc
  failure_analysis.cc
  field_checks.cc
  sample_checks.cc
  modulus_fit.cc
  sample_radius.cc
  scene_analysis.cc
)
target_include_directories(swellcheck_compare PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swellcheck_compare PUBLIC Eigen3::Eigen GSL::gsl)
swellcheck_target_defaults(swellcheck_compare)
