# GoogleTest suites, one folder per library, labelled unit, property,
# convergence or regression (ctest -L LABEL), and the benchmarks.
add_subdirectory(dem)
add_subdirectory(continuum)
add_subdirectory(compare)
add_subdirectory(rundir)
add_subdirectory(reports)
add_subdirectory(pipeline)
add_subdirectory(studies)
add_subdirectory(app)
add_subdirectory(bench)
