swellcheck_add_gtest(NAME reports_unit_tests LABELS unit
  SOURCES scene_test.cc run_directory_test.cc command_line_test.cc writers_test.cc
    sample_files_test.cc report_pieces_test.cc
  LIBRARIES swellcheck_reports nlohmann_json::nlohmann_json)
# A whole small run (small-swelling, a few seconds each).
swellcheck_add_gtest(NAME reports_regression_tests LABELS regression
  SOURCES pipeline_test.cc report_test.cc studies_test.cc
  LIBRARIES swellcheck_reports nlohmann_json::nlohmann_json)
