# The elastic continuum with metric change: closed forms and the deal.II
# radial finite-element solve with SUNDIALS time integration.
# Of the continuum's sources only radial_fe_solver.cc includes deal.II (each
# deal.II translation unit costs ~30 s and ~1.4 GB to compile); the rest is
# plain C++ and GSL.
add_library(swellcheck_continuum STATIC
  parameters.cc
  plane_moduli.cc
  paper_solution.cc
  rate_exact_solution.cc
  fe_snapshot.cc
  reference_errors.cc
  solve_all.cc
  radial_fe_solver.cc
)
target_include_directories(swellcheck_continuum PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swellcheck_continuum PUBLIC GSL::gsl)
swellcheck_link_dealii(swellcheck_continuum)
swellcheck_target_defaults(swellcheck_continuum)
