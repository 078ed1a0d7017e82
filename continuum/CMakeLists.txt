# The elastic continuum with metric change: closed forms and the deal.II
# radial finite-element solve with SUNDIALS time integration.
add_library(swellcheck_continuum STATIC
  parameters.cc
)
target_include_directories(swellcheck_continuum PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swellcheck_continuum PUBLIC GSL::gsl)
swellcheck_link_dealii(swellcheck_continuum)
swellcheck_target_defaults(swellcheck_continuum)
