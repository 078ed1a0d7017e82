swellcheck_add_gtest(NAME reports_unit_tests LABELS unit
  SOURCES scene_test.cc run_directory_test.cc command_line_test.cc writers_test.cc
          report_pieces_test.cc
  LIBRARIES swellcheck_reports nlohmann_json::nlohmann_json)
# The report of a whole small run (verify small-swelling, a few seconds).
swellcheck_add_gtest(NAME reports_report_tests LABELS regression
  SOURCES report_test.cc
  LIBRARIES swellcheck_reports nlohmann_json::nlohmann_json)
