# Fails if any of the continuum headers that other modules read includes
# deal.II (DESIGN.md section 2: compare/ and reports/ must not depend on it).
# Usage: cmake -DSOURCE_DIR=<repo> -P check_no_dealii.cmake
file(GLOB headers ${SOURCE_DIR}/continuum/*.h)
list(LENGTH headers count)
if(count EQUAL 0)
  message(FATAL_ERROR "no headers found under ${SOURCE_DIR}/continuum")
endif()
foreach(header IN LISTS headers)
  file(STRINGS ${header} offending REGEX "#[ \t]*include[ \t]*[<\"](deal\\.II|sundials|arkode|ida)/")
  if(offending)
    message(FATAL_ERROR "${header} includes deal.II/SUNDIALS: ${offending}")
  endif()
endforeach()
message(STATUS "${count} continuum headers, none includes deal.II")
