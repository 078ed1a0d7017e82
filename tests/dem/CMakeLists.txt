swellcheck_add_gtest(NAME dem_unit_tests LABELS unit
  SOURCES parameters_test.cc bond_law_test.cc friction_law_test.cc two_disk_dynamics_test.cc
  LIBRARIES swellcheck_dem)
