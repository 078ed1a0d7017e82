swellcheck_add_gtest(NAME reports_unit_tests LABELS unit
  SOURCES scene_test.cc run_directory_test.cc command_line_test.cc writers_test.cc
  LIBRARIES swellcheck_reports nlohmann_json::nlohmann_json)
