# The command line, scene files, run directories, summaries and reports.

# The git commit for --version, refreshed at every build.
add_custom_target(swellcheck_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/swellcheck_git_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/swellcheck_git_commit.h
  COMMENT "Reading the git commit")

# The embedded default sample (reports/embedded_data.h), compiled into the
# binary from reports/samples/paper/ when its files are there.
set(embedded_names sample.json particles.csv bonds.csv)
set(embedded_paths "")
foreach(name IN LISTS embedded_names)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/samples/paper/${name})
    list(APPEND embedded_paths ${CMAKE_CURRENT_SOURCE_DIR}/samples/paper/${name})
  endif()
endforeach()
# A file added there re-runs the configuration, so it gets embedded.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/samples/paper)
string(REPLACE ";" "," embedded_names_argument "${embedded_names}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_data.cc
  COMMAND ${CMAKE_COMMAND} -DDIRECTORY=${CMAKE_CURRENT_SOURCE_DIR}/samples/paper
          -DPREFIX=paper-sample -DNAMES=${embedded_names_argument}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_data.cc
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${embedded_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the default sample")

add_library(swellcheck_reports STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_data.cc
  command_line.cc
  compare_stage.cc
  continuum_stage.cc
  csv_reader.cc
  csv_writer.cc
  dem_data.cc
  dem_files.cc
  dem_stage.cc
  dem_vtu.cc
  gnuplot_chart.cc
  html_page.cc
  junit_report.cc
  particle_pictures.cc
  pipeline.cc
  report_inputs.cc
  report_stage.cc
  run_directory.cc
  run_index.cc
  sample_files.cc
  sample_stage.cc
  scene.cc
  scene_report.cc
  stress_charts.cc
  study_adequacy.cc
  study_dem_sweeps.cc
  study_runs.cc
  study_ensemble.cc
  study_stability.cc
  study_work_precision.cc
  study_work_precision_dem.cc
  version.cc
)
add_dependencies(swellcheck_reports swellcheck_git_commit)
target_include_directories(swellcheck_reports
  PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(swellcheck_reports PRIVATE
  SWELLCHECK_VERSION="${PROJECT_VERSION}"
  SWELLCHECK_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(swellcheck_reports PUBLIC
  swellcheck_dem swellcheck_continuum swellcheck_compare
  CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::CAIRO)
swellcheck_link_dealii(swellcheck_reports)
swellcheck_target_defaults(swellcheck_reports)

add_executable(swellcheck main.cc)
target_link_libraries(swellcheck PRIVATE swellcheck_reports)
swellcheck_target_defaults(swellcheck)
