swellcheck_add_gtest(NAME studies_regression_tests LABELS regression
  SOURCES studies_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
# The verdict against wrong models (a few seconds per mutant, small scene).
swellcheck_add_gtest(NAME studies_property_tests LABELS property
  SOURCES mutants_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
# Study members over MPI ranks (mpirun -n 2; skipped without mpirun).
swellcheck_add_gtest(NAME studies_mpi_tests LABELS mpi
  SOURCES mpi_test.cc
  LIBRARIES swellcheck_app nlohmann_json::nlohmann_json)
add_dependencies(studies_mpi_tests swellcheck)
swellcheck_add_gtest(NAME studies_unit_tests LABELS unit
  SOURCES size_trend_test.cc
  LIBRARIES swellcheck_studies)
