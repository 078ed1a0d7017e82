swellcheck_add_gtest(NAME studies_regression_tests LABELS regression
  SOURCES studies_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
# The verdict against wrong models (a few seconds per mutant, small scene).
swellcheck_add_gtest(NAME studies_property_tests LABELS property
  SOURCES mutants_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
