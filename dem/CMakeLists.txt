# The discrete-element model: no deal.II here (DESIGN.md section 2).
swellcheck_add_library(swellcheck_dem
  SOURCES
  bonds.cc
  contact_forces.cc
  crack_tracker.cc
  energy.cc
  frictional_contacts.cc
  front_packing.cc
  lattice_sample.cc
  neighbour_grid.cc
  network_solver.cc
  network_stiffness.cc
  elastic_test.cc
  parameters.cc
  particles.cc
  records.cc
  sample_preparation.cc
  simulation.cc
  simulation_quasi_static.cc
  spatial_order.cc
  static_relaxation.cc
  swelling.cc
  system.cc
  threads.cc
  time_step.cc
  velocity_verlet.cc
  yield_surface.cc
  PUBLIC Eigen3::Eigen GSL::gsl OpenMP::OpenMP_CXX
  PRIVATE swellcheck_metis)
# sqrt and friends need not set errno: lets the inner loop inline them.
target_compile_options(swellcheck_dem PRIVATE -fno-math-errno)
# Without AVX (the portable build) GCC notes that a 256-bit vector passed by
# value (simd.h's Double4) would differ from an AVX build's ABI; the DEM's
# vectors stay inside its bond loop's file, never cross an interface.
target_compile_options(swellcheck_dem PRIVATE -Wno-psabi)

# The step's loops (the bond loop above all) for the CPU this is built on:
# wide vectors, gathers and FMA (README, "Speed"). Only these files: they
# hold no Eigen, whose aligned types must not mix vector widths across
# translation units. -DSWELLCHECK_NATIVE=OFF builds a portable binary.
if(SWELLCHECK_NATIVE)
  set_source_files_properties(
    bonds.cc contact_forces.cc neighbour_grid.cc simulation.cc swelling.cc system.cc velocity_verlet.cc
    PROPERTIES COMPILE_OPTIONS "-march=native;-mprefer-vector-width=${SWELLCHECK_VECTOR_WIDTH}")
endif()
