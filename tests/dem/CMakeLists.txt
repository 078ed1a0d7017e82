swellcheck_add_gtest(NAME dem_unit_tests LABELS unit
  SOURCES parameters_test.cc
  LIBRARIES swellcheck_dem)
