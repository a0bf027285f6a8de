# The include check of DESIGN.md "Layers and applications", run by ctest (include_check):
#   cmake -DSOURCE_DIR=<checkout> -P tests/include_check.cmake
# Fails when a file under src/stereotrack/ includes across a line that the CMake targets also
# draw: an application including another application, a shared layer (its tests too)
# including an application, or a shared layer's library code including a layer above it. The
# layer order and the applications come from cmake/stereotrack_helpers.cmake, so there is one
# list. A folder that is neither a layer nor an application fails too, so a new one is placed.
include(${SOURCE_DIR}/cmake/stereotrack_helpers.cmake)

set(root ${SOURCE_DIR}/src/stereotrack)
file(GLOB modules RELATIVE ${root} ${root}/*)
set(problems "")
set(checked 0)
foreach(module IN LISTS modules)
  if(NOT IS_DIRECTORY ${root}/${module})
    continue()
  endif()
  list(FIND STEREOTRACK_LAYERS ${module} own_rank)
  list(FIND STEREOTRACK_APPLICATIONS ${module} own_application)
  if(own_rank EQUAL -1 AND own_application EQUAL -1)
    string(APPEND problems "  src/stereotrack/${module}/: neither a layer nor an application\n")
    continue()
  endif()
  file(GLOB sources RELATIVE ${root} ${root}/${module}/*.h ${root}/${module}/*.cc)
  foreach(source IN LISTS sources)
    math(EXPR checked "${checked} + 1")
    file(STRINGS ${root}/${source} includes REGEX "^#include \"stereotrack/[^/]+/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"stereotrack/([^/]+)/.*$" "\\1" target "${line}")
      if(target STREQUAL module)
        continue()
      endif()
      list(FIND STEREOTRACK_LAYERS ${target} target_rank)
      set(why "")
      if(target_rank EQUAL -1)
        set(why "includes the application ${target}/")
      elseif(own_rank GREATER -1 AND NOT target_rank LESS own_rank
             AND NOT source MATCHES "_test\\.cc$")
        set(why "a ${module}/ file includes ${target}/, a layer above it")
      endif()
      if(why)
        string(APPEND problems "  src/stereotrack/${source}: ${why} (${line})\n")
      endif()
    endforeach()
  endforeach()
endforeach()

if(problems)
  string(REPLACE ";" " " layers "${STEREOTRACK_LAYERS}")
  string(REPLACE ";" " " applications "${STEREOTRACK_APPLICATIONS}")
  message(FATAL_ERROR "includes that cross the lines of DESIGN.md (layers in order: ${layers}; "
                      "applications: ${applications}):\n${problems}")
endif()
message(STATUS "include check: ${checked} files, no include crosses a line")
