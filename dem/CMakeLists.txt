# The discrete-element model: no deal.II here (DESIGN.md section 2).
swellcheck_add_library(swellcheck_dem
  SOURCES
  bonds.cc
  contact_forces.cc
  crack_tracker.cc
  energy.cc
  frictional_contacts.cc
  lattice_sample.cc
  neighbour_grid.cc
  elastic_test.cc
  parameters.cc
  particles.cc
  records.cc
  sample_preparation.cc
  simulation.cc
  static_relaxation.cc
  swelling.cc
  system.cc
  time_step.cc
  velocity_verlet.cc
  yield_surface.cc
  PUBLIC Eigen3::Eigen GSL::gsl)
# sqrt and friends need not set errno: lets the inner loop inline them.
target_compile_options(swellcheck_dem PRIVATE -fno-math-errno)
