swellcheck_add_gtest(NAME continuum_unit_tests LABELS unit
  SOURCES parameters_test.cc
  LIBRARIES swellcheck_continuum)
