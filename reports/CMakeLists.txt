# The HTML report of a run: the page, the scene report, the run index, JUnit
# XML, the stress charts (gnuplot) and the particle pictures (cairo).
swellcheck_add_library(swellcheck_reports
  SOURCES
  gnuplot_chart.cc
  html_page.cc
  lesson_page.cc
  junit_report.cc
  particle_pictures.cc
  report_inputs.cc
  run_index.cc
  scene_report.cc
  stress_charts.cc
  PUBLIC swellcheck_rundir swellcheck_compare
  PRIVATE PkgConfig::CAIRO)
