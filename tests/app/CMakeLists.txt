swellcheck_add_gtest(NAME app_unit_tests LABELS unit
  SOURCES command_line_test.cc
  LIBRARIES swellcheck_app)
swellcheck_add_gtest(NAME app_property_tests LABELS property
  SOURCES verify_side_by_side_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
# It runs the swellcheck binary.
add_dependencies(app_property_tests swellcheck)
