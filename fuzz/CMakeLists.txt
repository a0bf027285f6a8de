# Fuzz targets (fuzz_target.h). The table and its regression test build everywhere; the
# libFuzzer binaries (fuzz_<target>, one per folder of corpus/) only with
# STEREOTRACK_BUILD_FUZZ=ON, under clang with the sanitizers (the `asan` preset; `make fuzz` and
# `make test-asan`).

add_library(stereotrack_fuzz_targets STATIC fuzz_target.cc fuzz_targets.cc)
target_include_directories(stereotrack_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stereotrack_fuzz_targets PUBLIC
  stereotrack::pen stereotrack::ball stereotrack::markerpen stereotrack::calib stereotrack::eval
  stereotrack::io)
target_compile_options(stereotrack_fuzz_targets PRIVATE ${STEREOTRACK_WARNINGS})

stereotrack_add_test(fuzz_regression_test
  SRCS fuzz_regression_test.cc
  DEPS stereotrack_fuzz_targets
  LABELS asan)
target_compile_definitions(fuzz_regression_test PRIVATE
    STEREOTRACK_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

if(NOT STEREOTRACK_BUILD_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "STEREOTRACK_BUILD_FUZZ needs clang (libFuzzer); configure with the "
                      "asan preset, which sets CMAKE_CXX_COMPILER=clang++")
endif()

# libFuzzer's coverage counters in the readers only: everywhere, they made the sanitized suite's
# image processing a hundred times slower than Release (PenTracker's figures test, 5 s -> 600 s).
set(readers
  io/csv.cc io/fault_injection.cc io/file_storage_reader.cc io/frame_timestamps.cc io/image_list.cc io/ipv4_address.cc
  io/middlebury_calib.cc io/pose_csv.cc io/rig_file.cc io/ros_camera_info.cc
  io/capture_source.cc io/well_formed_xml.cc io/yaml_to_file_storage.cc
  util/parse.cc calib/board.cc eval/evaluation.cc core/camera.cc core/stereo_rig.cc
  core/rig_timing.cc pen/pen_file.cc pen/pen_description.cc pen/svc_file.cc
  pen/hershey_font.cc ball/goal_file.cc ball/goal_description.cc markerpen/markerpen_file.cc
  markerpen/marker_pen_model.cc)
foreach(reader IN LISTS readers)
  get_filename_component(folder ${reader} DIRECTORY)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/stereotrack/${reader}
      DIRECTORY ${PROJECT_SOURCE_DIR}/src/stereotrack/${folder}
      PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endforeach()
set_source_files_properties(fuzz_target.cc fuzz_targets.cc fuzz_main.cc
    PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)

set(STEREOTRACK_FUZZ_RUNS 4000 CACHE STRING
    "Inputs each fuzz target runs in the fuzz tests (ctest label fuzz)")
file(GLOB corpus_folders LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/corpus
     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*)
add_custom_target(fuzz_targets)
foreach(name IN LISTS corpus_folders)
  add_executable(fuzz_${name} fuzz_main.cc)
  target_compile_definitions(fuzz_${name} PRIVATE STEREOTRACK_FUZZ_TARGET="${name}")
  target_link_libraries(fuzz_${name} PRIVATE stereotrack_fuzz_targets)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets fuzz_${name})
  add_test(NAME fuzz.${name}
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz --build ${CMAKE_BINARY_DIR}
                   --runs ${STEREOTRACK_FUZZ_RUNS} ${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
endforeach()
