# The discrete-element model: no deal.II here (DESIGN.md section 2).
add_library(swellcheck_dem STATIC
  parameters.cc
)
target_include_directories(swellcheck_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swellcheck_dem PUBLIC Eigen3::Eigen GSL::gsl)
swellcheck_target_defaults(swellcheck_dem)
