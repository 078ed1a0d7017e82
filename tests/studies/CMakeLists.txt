swellcheck_add_gtest(NAME studies_regression_tests LABELS regression
  SOURCES studies_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
