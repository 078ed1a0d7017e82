# The distributed network solve (distributed/) under mpirun: a program that
# each test starts with mpirun -n 1 and -n 2 (label mpi; skipped without
# mpirun).
add_executable(distributed_elastic_check distributed_elastic_check.cc)
target_link_libraries(distributed_elastic_check PRIVATE swellcheck_distributed)
swellcheck_target_defaults(distributed_elastic_check)
swellcheck_add_gtest(NAME distributed_mpi_tests LABELS mpi
  SOURCES distributed_solve_test.cc
  LIBRARIES swellcheck_app)
add_dependencies(distributed_mpi_tests distributed_elastic_check)
