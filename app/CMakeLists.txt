# main and the command line (CLI11): the top of the house.
add_library(swellcheck_app STATIC command_line.cc)
target_include_directories(swellcheck_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swellcheck_app PUBLIC swellcheck_studies swellcheck_pipeline CLI11::CLI11)
swellcheck_target_defaults(swellcheck_app)

add_executable(swellcheck main.cc)
target_link_libraries(swellcheck PRIVATE swellcheck_app)
swellcheck_target_defaults(swellcheck)
