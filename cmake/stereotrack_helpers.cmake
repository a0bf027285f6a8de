# Helpers that give every module the same shape: one library target per folder
# (stereotrack_<module>, alias stereotrack::<module>), warnings on, tests beside the code.

set(STEREOTRACK_WARNINGS -Wall -Wextra)

# The two axes of DESIGN.md "Layers and applications": the shared layers, each of which may
# only link the layers before it in this list, and the applications, which link shared layers
# and never each other. tests/include_check.cmake holds the includes to the same lines.
set(STEREOTRACK_LAYERS util core imgproc estimate detect calib io sim viz eval runner)
set(STEREOTRACK_APPLICATIONS pen ball markerpen planes)

# Fails the configure when `module` names in DEPS a stereotrack module it may not link.
function(stereotrack_check_deps module)
  list(FIND STEREOTRACK_LAYERS ${module} own_rank)
  foreach(dep IN LISTS ARGN)
    if(NOT dep MATCHES "^stereotrack::(.+)$")
      continue()
    endif()
    set(name ${CMAKE_MATCH_1})
    list(FIND STEREOTRACK_LAYERS ${name} dep_rank)
    if(dep_rank EQUAL -1)
      message(FATAL_ERROR "stereotrack_${module} links ${dep}: an application, which only "
                          "apps/, tests/ and bench/ may link (DESIGN.md)")
    endif()
    if(NOT own_rank EQUAL -1 AND NOT dep_rank LESS own_rank)
      message(FATAL_ERROR "stereotrack_${module} links ${dep}, a layer at or above its own "
                          "(order: ${STEREOTRACK_LAYERS})")
    endif()
  endforeach()
endfunction()

# stereotrack_add_library(<module> SRCS ... [DEPS ...] [PRIVATE_DEPS ...])
# One shared layer or one application (the module's name says which). The DEPS lines are where
# the layers of DESIGN.md are enforced: a layer may only name layers below it, an application
# only layers.
function(stereotrack_add_library module)
  cmake_parse_arguments(ARG "" "" "SRCS;DEPS;PRIVATE_DEPS" ${ARGN})
  list(FIND STEREOTRACK_LAYERS ${module} layer_rank)
  list(FIND STEREOTRACK_APPLICATIONS ${module} application_rank)
  if(layer_rank EQUAL -1 AND application_rank EQUAL -1)
    message(FATAL_ERROR "stereotrack_add_library(${module}): neither a layer "
                        "(${STEREOTRACK_LAYERS}) nor an application (${STEREOTRACK_APPLICATIONS})")
  endif()
  stereotrack_check_deps(${module} ${ARG_DEPS} ${ARG_PRIVATE_DEPS})
  set(target stereotrack_${module})
  add_library(${target} STATIC ${ARG_SRCS})
  add_library(stereotrack::${module} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_options(${target} PRIVATE ${STEREOTRACK_WARNINGS})
endfunction()

# stereotrack_add_test(<name> SRCS ... [DEPS ...] [LABELS ...])
# One GoogleTest binary; each TEST becomes a ctest entry (discovered when ctest runs, so the
# build does not execute test binaries).
function(stereotrack_add_test name)
  if(NOT STEREOTRACK_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SRCS;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SRCS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_options(${name} PRIVATE ${STEREOTRACK_WARNINGS})
  target_compile_definitions(${name} PRIVATE
      STEREOTRACK_DATA_DIR="${STEREOTRACK_DATA_DIR}"
      STEREOTRACK_BINARY="$<TARGET_FILE:stereotrack>")
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${name}
      DISCOVERY_MODE PRE_TEST
      PROPERTIES LABELS "${ARG_LABELS}"
      DISCOVERY_TIMEOUT 60)
endfunction()
