# The HTML report of a run: the page, the scene report, the run index, JUnit
# XML, the stress charts (gnuplot) and the particle pictures (cairo).
add_library(swellcheck_reports STATIC
  gnuplot_chart.cc
  html_page.cc
  junit_report.cc
  particle_pictures.cc
  report_inputs.cc
  run_index.cc
  scene_report.cc
  stress_charts.cc
)
target_include_directories(swellcheck_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swellcheck_reports PUBLIC swellcheck_rundir swellcheck_compare
  PRIVATE PkgConfig::CAIRO)
swellcheck_target_defaults(swellcheck_reports)
