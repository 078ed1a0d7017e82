swellcheck_add_gtest(NAME app_unit_tests LABELS unit
  SOURCES command_line_test.cc
  LIBRARIES swellcheck_app)
