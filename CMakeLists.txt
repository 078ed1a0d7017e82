cmake_minimum_required(VERSION 3.16)

# deal.II must be found before project(): it sets the compiler and the
# cached build type (Debug unless CMAKE_BUILD_TYPE=Release is given).
find_package(deal.II 9.4 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

project(swellcheck VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(OpenMP REQUIRED)
# METIS (Debian's): the fill-reducing ordering of the quasi-static network
# solver's sparse factorisation (dem/network_solver.cc).
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
add_library(swellcheck_metis INTERFACE)
target_include_directories(swellcheck_metis SYSTEM INTERFACE ${METIS_INCLUDE_DIR})
target_link_libraries(swellcheck_metis INTERFACE ${METIS_LIBRARY})
# OpenMPI (Debian's, which deal.II links too): study members over ranks.
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Git QUIET)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SwellcheckTargets)

# Sanitizers for the project's own code and tests (README, "Sanitizers"):
# e.g. -DSWELLCHECK_SANITIZE=address,undefined. The libraries from Debian are
# not instrumented; tests/sanitizer/ holds the options and the leak
# suppressions, with reasons, built into every executable.
set(SWELLCHECK_SANITIZE "" CACHE STRING
  "Sanitizers to build with (-fsanitize= list, e.g. address,undefined; empty: none)")
if(SWELLCHECK_SANITIZE)
  add_compile_options(-fsanitize=${SWELLCHECK_SANITIZE} -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SWELLCHECK_SANITIZE})
endif()

# The DEM's step loops for this machine's CPU (dem/CMakeLists.txt); OFF
# gives a binary that runs on any x86-64.
option(SWELLCHECK_NATIVE "Build the DEM's step loops with -march=native" ON)
# The widest vectors the compiler's loop vectoriser may use there, where the
# CPU has them: 512 (AVX-512) measured 5% faster than 256 on this project's
# AMD EPYC (DemPaperSample); 256 suits CPUs that slow their clock for AVX-512.
set(SWELLCHECK_VECTOR_WIDTH 512 CACHE STRING "-mprefer-vector-width of the DEM's step loops (128, 256 or 512)")
include(CheckCXXCompilerFlag)
if(SWELLCHECK_NATIVE)
  # Both flags together: -mprefer-vector-width is x86's.
  check_cxx_compiler_flag("-march=native -mprefer-vector-width=${SWELLCHECK_VECTOR_WIDTH}" SWELLCHECK_HAS_MARCH_NATIVE)
  if(NOT SWELLCHECK_HAS_MARCH_NATIVE)
    message(STATUS "swellcheck: -march=native -mprefer-vector-width=${SWELLCHECK_VECTOR_WIDTH} not supported, portable DEM loops")
    set(SWELLCHECK_NATIVE OFF)
  endif()
endif()

enable_testing()

# The folders in their one-way order (SWELLCHECK_FOLDERS, SwellcheckTargets.cmake).
foreach(folder IN LISTS SWELLCHECK_FOLDERS)
  add_subdirectory(${folder})
endforeach()
add_subdirectory(tests)

# DESIGN.md section 2: dem/ and compare/ stay free of deal.II, and the
# folders use each other in one direction only, checked on includes and links.
swellcheck_forbid_dependency(swellcheck_dem deal.II)
swellcheck_forbid_dependency(swellcheck_compare deal.II)
swellcheck_layer(dem)
swellcheck_layer(distributed MAY_INCLUDE dem)
swellcheck_forbid_dependency(swellcheck_distributed deal.II)
swellcheck_layer(continuum)
swellcheck_layer(compare)
swellcheck_layer(rundir MAY_INCLUDE dem continuum compare)
swellcheck_layer(reports MAY_INCLUDE rundir compare)
swellcheck_layer(pipeline MAY_INCLUDE dem continuum compare rundir reports)
swellcheck_layer(studies MAY_INCLUDE dem continuum compare rundir reports pipeline)
swellcheck_layer(app MAY_INCLUDE rundir pipeline studies)
