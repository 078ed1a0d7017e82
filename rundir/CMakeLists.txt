# The run directory and its files: atomic writing, CSV reading and writing,
# sample files, DEM files (CSV, VTU + PVD), reading DEM results back, the
# errors of bad input, the version; running a child process (gnuplot, yade).

# The git commit for --version, refreshed at every build.
add_custom_target(swellcheck_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/swellcheck_git_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/swellcheck_git_commit.h
  COMMENT "Reading the git commit")

add_library(swellcheck_rundir STATIC
  check_json.cc
  child_process.cc
  csv_reader.cc
  csv_writer.cc
  dem_contract.cc
  dem_data.cc
  dem_files.cc
  dem_vtu.cc
  json_file.cc
  run_directory.cc
  sample_files.cc
  version.cc
)
add_dependencies(swellcheck_rundir swellcheck_git_commit)
target_include_directories(swellcheck_rundir
  PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(swellcheck_rundir PRIVATE
  SWELLCHECK_VERSION="${PROJECT_VERSION}"
  SWELLCHECK_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(swellcheck_rundir PUBLIC
  swellcheck_dem swellcheck_continuum swellcheck_compare nlohmann_json::nlohmann_json)
# DataOutBase writes the VTU snapshots.
swellcheck_link_dealii(swellcheck_rundir)
swellcheck_target_defaults(swellcheck_rundir)
