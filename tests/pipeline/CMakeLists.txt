swellcheck_add_gtest(NAME pipeline_unit_tests LABELS unit
  SOURCES scene_test.cc independent_modulus_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
# A whole small run (small-swelling, a few seconds each).
swellcheck_add_gtest(NAME pipeline_regression_tests LABELS regression
  SOURCES pipeline_test.cc verdict_test.cc reliability_test.cc yade_export_test.cc lammps_import_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
# The hostile-input corpus (tests/data/hostile/cases.json): every bad input
# gets its exit status and one clear message, and leaves no verdict.
swellcheck_add_gtest(NAME pipeline_property_tests LABELS property
  SOURCES hostile_input_test.cc fuzz_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
# Another engine: the scene run by YADE (Debian's yade; skipped without it).
swellcheck_add_gtest(NAME pipeline_external_tests LABELS external TIMEOUT 900
  SOURCES yade_engine_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
