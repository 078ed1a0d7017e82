swellcheck_add_gtest(NAME reports_unit_tests LABELS unit
  SOURCES report_pieces_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
# Whole small runs and their reports (small-swelling, a few seconds each).
swellcheck_add_gtest(NAME reports_regression_tests LABELS regression
  SOURCES report_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
# The lesson page, run and opened in headless Chromium (skipped without it).
swellcheck_add_gtest(NAME reports_lesson_tests LABELS regression
  SOURCES lesson_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json PkgConfig::CAIRO)
