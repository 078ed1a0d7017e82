# Scenes (schema, built-in scenes, parsing, mapping to the modules'
# parameters), the stages of a run and the verification that chains them,
# the embedded default sample.

# The embedded default sample (pipeline/embedded_data.h), compiled into the
# binary from pipeline/samples/paper/ when its files are there.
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
# The YADE script template (pipeline/yade_engine.h), embedded beside it.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_yade.cc
  COMMAND ${CMAKE_COMMAND} -DDIRECTORY=${CMAKE_CURRENT_SOURCE_DIR}/yade
          -DPREFIX=yade -DNAMES=run_scene.py -DFUNCTION=embedded_yade_file
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_yade.cc
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/yade/run_scene.py ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the YADE script")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_data.cc
  COMMAND ${CMAKE_COMMAND} -DDIRECTORY=${CMAKE_CURRENT_SOURCE_DIR}/samples/paper
          -DPREFIX=paper-sample -DNAMES=${embedded_names_argument}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_data.cc
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${embedded_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the default sample")

swellcheck_add_library(swellcheck_pipeline
  SOURCES
  ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_data.cc
  ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_yade.cc
  builtin_scenes.cc
  compare_stage.cc
  engine_side_by_side.cc
  lammps_import.cc
  lesson.cc
  continuum_stage.cc
  dem_stage.cc
  pipeline.cc
  report_stage.cc
  sample_moduli.cc
  sample_stage.cc
  scene.cc
  scene_mapping.cc
  scene_parsing.cc
  scene_text.cc
  scene_schema.cc
  yade_engine.cc
  PUBLIC swellcheck_dem swellcheck_continuum swellcheck_compare swellcheck_rundir swellcheck_reports)
