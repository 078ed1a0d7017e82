swellcheck_add_gtest(NAME compare_unit_tests LABELS unit
  SOURCES check_test.cc
  LIBRARIES swellcheck_compare)
