# GoogleTest suites, one folder per library, labelled unit, property,
# convergence or regression (ctest -L LABEL), and the benchmarks.
foreach(folder IN LISTS SWELLCHECK_FOLDERS)
  add_subdirectory(${folder})
endforeach()
add_subdirectory(bench)
