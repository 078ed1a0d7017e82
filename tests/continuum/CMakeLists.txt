swellcheck_add_gtest(NAME continuum_unit_tests LABELS unit TEST_PREFIX continuum.
  SOURCES parameters_test.cc closed_forms_test.cc rate_exact_test.cc stability_test.cc
          solve_all_test.cc
  LIBRARIES swellcheck_continuum)
swellcheck_add_gtest(NAME continuum_property_tests LABELS property TEST_PREFIX continuum.
  SOURCES fe_property_test.cc
  LIBRARIES swellcheck_continuum)
swellcheck_add_gtest(NAME continuum_convergence_tests LABELS convergence TEST_PREFIX continuum.
  SOURCES fe_convergence_test.cc
  LIBRARIES swellcheck_continuum)
# Every continuum header is plain C++ (deal.II lives in radial_fe_solver.cc, the continuum's only deal.II translation unit).
add_test(NAME continuum.PlainHeaders.NoDealII
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_dealii.cmake)
set_tests_properties(continuum.PlainHeaders.NoDealII PROPERTIES LABELS unit)
