# Helpers shared by the folders' CMakeLists.txt.
include(GoogleTest)

# Warnings and optimisation for the project's own targets.
# deal_ii_initialize_cached_variables() empties CMAKE_CXX_FLAGS_RELEASE, so
# targets that do not link deal.II (dem/, compare/) get their Release
# optimisation here.
function(swellcheck_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
    $<$<CONFIG:Release>:-O3 -DNDEBUG>)
  # A sanitizer build: every executable carries the sanitizers' default
  # options and the leak suppressions (tests/sanitizer/), so that tests and
  # the subprocesses they start run alike without any environment.
  get_target_property(type ${target} TYPE)
  if(SWELLCHECK_SANITIZE AND type STREQUAL "EXECUTABLE")
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitizer/default_options.cc)
    target_compile_definitions(${target} PRIVATE
      SWELLCHECK_LSAN_SUPPRESSIONS="${PROJECT_SOURCE_DIR}/tests/sanitizer/lsan.supp")
  endif()
endfunction()

# swellcheck_add_gtest(NAME n LABELS l... SOURCES s... LIBRARIES lib...
#                      [TEST_PREFIX p])
# One GoogleTest executable; every test case in it is a ctest test carrying
# the given labels (unit, property, convergence, regression), its name
# prefixed by TEST_PREFIX if given (e.g. "continuum." for ctest -R continuum).
function(swellcheck_add_gtest)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT;TEST_PREFIX" "LABELS;SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBRARIES} GTest::gtest_main)
  target_compile_definitions(${ARG_NAME} PRIVATE
    SWELLCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWELLCHECK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  swellcheck_target_defaults(${ARG_NAME})
  gtest_discover_tests(${ARG_NAME}
    TEST_PREFIX "${ARG_TEST_PREFIX}"
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# Collects every library a target links, transitively, into OUT.
function(_swellcheck_collect_links target out)
  set(seen ${${out}})
  get_target_property(direct ${target} LINK_LIBRARIES)
  get_target_property(iface ${target} INTERFACE_LINK_LIBRARIES)
  foreach(lib IN LISTS direct iface)
    if(lib AND NOT lib IN_LIST seen AND NOT lib MATCHES "-NOTFOUND$")
      list(APPEND seen ${lib})
      if(TARGET ${lib})
        _swellcheck_collect_links(${lib} seen)
      endif()
    endif()
  endforeach()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

# Fails the configuration if TARGET links (directly or not) anything whose
# name mentions PACKAGE, or was set up with its include directories.
function(swellcheck_forbid_dependency target package)
  set(links "")
  _swellcheck_collect_links(${target} links)
  get_target_property(includes ${target} INCLUDE_DIRECTORIES)
  string(TOLOWER "${package}" needle)
  string(REPLACE "." "\\." needle "${needle}")
  foreach(item IN LISTS links includes)
    string(TOLOWER "${item}" lower)
    if(lower MATCHES "${needle}|dealii")
      message(FATAL_ERROR
        "${target} must not depend on ${package} (DESIGN.md section 2), "
        "but it links or includes '${item}'.")
    endif()
  endforeach()
endfunction()

# Links deal.II to TARGET with PUBLIC usage requirements, so that whatever
# links TARGET compiles and links against the same deal.II flavour.
# (deal_ii_setup_target() does the same, but with the plain signature of
# target_link_libraries(), which CMake refuses to mix with the keyword
# signature used everywhere else here.)
function(swellcheck_link_dealii target)
  if(NOT DEAL_II_TARGET_CONFIG_INCLUDED)
    include(${DEAL_II_TARGET_CONFIG})
    set(DEAL_II_TARGET_CONFIG_INCLUDED TRUE PARENT_SCOPE)
  endif()
  if(CMAKE_BUILD_TYPE STREQUAL "Debug" AND DEAL_II_BUILD_TYPE MATCHES "Debug")
    set(flavour DEBUG)
  elseif(CMAKE_BUILD_TYPE STREQUAL "Release")
    set(flavour RELEASE)
  else()
    message(FATAL_ERROR "CMAKE_BUILD_TYPE must be Release or Debug for deal.II, "
      "not '${CMAKE_BUILD_TYPE}'.")
  endif()
  target_include_directories(${target} SYSTEM PUBLIC ${DEAL_II_INCLUDE_DIRS})
  set(flags "${DEAL_II_CXX_FLAGS} ${DEAL_II_CXX_FLAGS_${flavour}}")
  separate_arguments(flags)
  target_compile_options(${target} PUBLIC $<$<COMPILE_LANGUAGE:CXX>:${flags}>)
  target_compile_definitions(${target} PUBLIC
    ${DEAL_II_USER_DEFINITIONS} ${DEAL_II_USER_DEFINITIONS_${flavour}})
  set(link_flags "${DEAL_II_LINKER_FLAGS} ${DEAL_II_LINKER_FLAGS_${flavour}}")
  separate_arguments(link_flags)
  target_link_options(${target} PUBLIC ${link_flags})
  target_link_libraries(${target} PUBLIC ${DEAL_II_TARGET_${flavour}})
endfunction()

# swellcheck_layer(FOLDER MAY_INCLUDE folder...)
# DESIGN.md section 2: the folders form a one-way order. Fails the
# configuration if a source or header of FOLDER includes a header of a
# project folder that is not FOLDER itself or one of MAY_INCLUDE (a folder
# higher in the order, or a sibling it must not know).
set(SWELLCHECK_FOLDERS dem distributed continuum compare rundir reports pipeline studies app)
function(swellcheck_layer folder)
  cmake_parse_arguments(ARG "" "" "MAY_INCLUDE" ${ARGN})
  string(REPLACE ";" ", " allowed "${ARG_MAY_INCLUDE}")
  if(NOT allowed)
    set(allowed "no other project folder")
  endif()
  file(GLOB sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/${folder}/*.h ${PROJECT_SOURCE_DIR}/${folder}/*.cc)
  foreach(source IN LISTS sources)
    file(STRINGS ${source} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"[a-z_]+/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([a-z_]+)/.*" "\\1" included "${line}")
      if(included IN_LIST SWELLCHECK_FOLDERS AND NOT included STREQUAL folder
         AND NOT included IN_LIST ARG_MAY_INCLUDE)
        file(RELATIVE_PATH shown ${PROJECT_SOURCE_DIR} ${source})
        message(FATAL_ERROR "${shown} includes ${included}/, which ${folder}/ may not use "
          "(DESIGN.md section 2: ${folder}/ may use ${allowed}).")
      endif()
    endforeach()
  endforeach()
  # The same order on the link line: no folder's target links directly the
  # target of a folder it may not use.
  get_target_property(links swellcheck_${folder} LINK_LIBRARIES)
  foreach(other IN LISTS SWELLCHECK_FOLDERS)
    if(NOT other STREQUAL folder AND NOT other IN_LIST ARG_MAY_INCLUDE
       AND swellcheck_${other} IN_LIST links)
      message(FATAL_ERROR "swellcheck_${folder} links swellcheck_${other}, which ${folder}/ may not use "
        "(DESIGN.md section 2).")
    endif()
  endforeach()
endfunction()

# swellcheck_add_library(NAME SOURCES s... [PUBLIC lib...] [PRIVATE lib...])
# One folder's static library: its headers are included as "folder/x.h"
# from the project root, with the project's warnings and optimisation.
function(swellcheck_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  swellcheck_target_defaults(${name})
endfunction()
