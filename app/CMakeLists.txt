# main and the command line (CLI11): the top of the house.
swellcheck_add_library(swellcheck_app
  SOURCES command_line.cc verify_side_by_side.cc
  PUBLIC swellcheck_studies swellcheck_pipeline CLI11::CLI11)

add_executable(swellcheck main.cc)
target_link_libraries(swellcheck PRIVATE swellcheck_app)
swellcheck_target_defaults(swellcheck)
