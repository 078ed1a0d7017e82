swellcheck_add_gtest(NAME compare_unit_tests LABELS unit
  SOURCES check_test.cc coarse_grained_stress_test.cc crack_clusters_test.cc failure_analysis_test.cc
    field_checks_test.cc elastic_moduli_test.cc engine_agreement_test.cc modulus_fit_test.cc
  LIBRARIES swellcheck_compare)
