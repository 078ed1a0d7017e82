# DEM test suites, one executable per label.
swellcheck_add_gtest(NAME dem_unit_tests LABELS unit
  SOURCES parameters_test.cc bond_law_test.cc friction_law_test.cc two_disk_dynamics_test.cc
    simulation_test.cc neighbour_grid_test.cc spatial_order_test.cc
  LIBRARIES swellcheck_dem)
swellcheck_add_gtest(NAME dem_property_tests LABELS property
  SOURCES homothety_test.cc single_particle_test.cc conservation_test.cc crack_test.cc
    sample_preparation_test.cc stability_test.cc static_relaxation_test.cc threads_test.cc
    front_packing_test.cc quasi_static_test.cc
  LIBRARIES swellcheck_dem)
swellcheck_add_gtest(NAME dem_convergence_tests LABELS convergence
  SOURCES verlet_convergence_test.cc quasi_static_convergence_test.cc
  LIBRARIES swellcheck_dem)
swellcheck_add_gtest(NAME dem_regression_tests LABELS regression
  SOURCES regression_test.cc
  LIBRARIES swellcheck_dem)
