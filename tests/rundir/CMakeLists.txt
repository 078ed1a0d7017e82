swellcheck_add_gtest(NAME rundir_unit_tests LABELS unit
  SOURCES run_directory_test.cc writers_test.cc sample_files_test.cc dem_contract_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
