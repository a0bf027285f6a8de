# Helpers that give every module the same shape: one library target per folder
# (stereotrack_<module>, alias stereotrack::<module>), warnings on, tests beside the code.

set(STEREOTRACK_WARNINGS -Wall -Wextra)

# stereotrack_add_library(<module> SRCS ... [DEPS ...] [PRIVATE_DEPS ...])
# The DEPS lines are where the layers of DESIGN.md are enforced: a module may only name
# modules below it.
function(stereotrack_add_library module)
  cmake_parse_arguments(ARG "" "" "SRCS;DEPS;PRIVATE_DEPS" ${ARGN})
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
