# End-to-end tests: the binary on real data, on simulated data and on bad input.
stereotrack_add_test(cli_test
  SRCS cli_test.cc
  DEPS stereotrack::io stereotrack::util nlohmann_json::nlohmann_json
  LABELS asan)
add_dependencies(cli_test stereotrack)

stereotrack_add_test(simulate_test
  SRCS simulate_test.cc
  DEPS stereotrack::io stereotrack::sim nlohmann_json::nlohmann_json opencv_calib3d)
add_dependencies(simulate_test stereotrack)

# Longer evaluations: `make test-long` (ctest label `long`), not in the default suite.
stereotrack_add_test(simulated_calibration_long_test
  SRCS simulated_calibration_long_test.cc
  DEPS stereotrack::sim nlohmann_json::nlohmann_json
  LABELS long)
add_dependencies(simulated_calibration_long_test stereotrack)

stereotrack_add_test(pen_cli_test
  SRCS pen_cli_test.cc
  DEPS stereotrack::calib stereotrack::io nlohmann_json::nlohmann_json)
add_dependencies(pen_cli_test stereotrack)

stereotrack_add_test(pen_long_test
  SRCS pen_long_test.cc
  DEPS nlohmann_json::nlohmann_json
  LABELS long)
add_dependencies(pen_long_test stereotrack)

stereotrack_add_test(ball_cli_test
  SRCS ball_cli_test.cc
  DEPS stereotrack::ball stereotrack::calib stereotrack::io nlohmann_json::nlohmann_json opencv_videoio)
add_dependencies(ball_cli_test stereotrack)

stereotrack_add_test(ball_long_test
  SRCS ball_long_test.cc
  DEPS stereotrack::io nlohmann_json::nlohmann_json
  LABELS long)
add_dependencies(ball_long_test stereotrack)

stereotrack_add_test(planes_long_test
  SRCS planes_long_test.cc
  DEPS stereotrack::io nlohmann_json::nlohmann_json
  LABELS long)
add_dependencies(planes_long_test stereotrack)

stereotrack_add_test(fault_run_long_test
  SRCS fault_run_long_test.cc
  DEPS stereotrack::io nlohmann_json::nlohmann_json
  LABELS long)
add_dependencies(fault_run_long_test stereotrack)

stereotrack_add_test(stream_cli_test
  SRCS stream_cli_test.cc
  DEPS stereotrack::io nlohmann_json::nlohmann_json
  LABELS asan)
add_dependencies(stream_cli_test stereotrack)
if(TARGET stream_cli_test)
  add_dependencies(stream_cli_test stream_client)
  target_compile_definitions(stream_cli_test PRIVATE
      STREAM_CLIENT_BINARY="$<TARGET_FILE:stream_client>")
endif()

stereotrack_add_test(demo_test
  SRCS demo_test.cc
  DEPS stereotrack::io opencv_imgcodecs)
add_dependencies(demo_test stereotrack)

stereotrack_add_test(planes_cli_test
  SRCS planes_cli_test.cc
  DEPS stereotrack::io nlohmann_json::nlohmann_json opencv_videoio opencv_imgcodecs)
add_dependencies(planes_cli_test stereotrack)

stereotrack_add_test(rig_refine_cli_test
  SRCS rig_refine_cli_test.cc
  DEPS stereotrack::calib stereotrack::io nlohmann_json::nlohmann_json)
add_dependencies(rig_refine_cli_test stereotrack)

stereotrack_add_test(pen_rig_cli_test
  SRCS pen_rig_cli_test.cc
  DEPS stereotrack::calib stereotrack::io nlohmann_json::nlohmann_json)
add_dependencies(pen_rig_cli_test stereotrack)

stereotrack_add_test(planes_rows_cli_test
  SRCS planes_rows_cli_test.cc
  DEPS stereotrack::estimate stereotrack::io nlohmann_json::nlohmann_json opencv_imgcodecs)
add_dependencies(planes_rows_cli_test stereotrack)

stereotrack_add_test(markerpen_cli_test
  SRCS markerpen_cli_test.cc
  DEPS stereotrack::calib stereotrack::detect stereotrack::io nlohmann_json::nlohmann_json opencv_imgcodecs)
add_dependencies(markerpen_cli_test stereotrack)

stereotrack_add_test(markerpen_hand_cli_test
  SRCS markerpen_hand_cli_test.cc
  DEPS stereotrack::io)
add_dependencies(markerpen_hand_cli_test stereotrack)

stereotrack_add_test(pen_hand_cli_test
  SRCS pen_hand_cli_test.cc
  DEPS stereotrack::io nlohmann_json::nlohmann_json)
add_dependencies(pen_hand_cli_test stereotrack)

stereotrack_add_test(pen_light_cli_test
  SRCS pen_light_cli_test.cc
  DEPS stereotrack::io nlohmann_json::nlohmann_json opencv_imgcodecs)
add_dependencies(pen_light_cli_test stereotrack)

stereotrack_add_test(markerpen_net_cli_test
  SRCS markerpen_net_cli_test.cc
  DEPS stereotrack::detect stereotrack::io opencv_imgcodecs)
add_dependencies(markerpen_net_cli_test stereotrack)

# The layers and applications of DESIGN.md, held by the includes (the CMake targets hold the
# links): fails when a file includes across a line.
add_test(NAME include_check
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/include_check.cmake)
set_tests_properties(include_check PROPERTIES LABELS unit)

stereotrack_add_test(calibrate_time_cli_test
  SRCS calibrate_time_cli_test.cc
  DEPS stereotrack::io nlohmann_json::nlohmann_json)
add_dependencies(calibrate_time_cli_test stereotrack)

# The README's demo table is the demo's own output (scripts/update-readme-demo writes it): the
# whole demo, about a minute, so in the long evaluations.
add_test(NAME ReadmeDemoTable
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/update-readme-demo --check
                 --binary $<TARGET_FILE:stereotrack>)
set_tests_properties(ReadmeDemoTable PROPERTIES LABELS long
                     ENVIRONMENT "STEREOTRACK_DATA_DIR=${STEREOTRACK_DATA_DIR}")

# The README's shell examples marked runnable, run as written in one scratch folder
# (scripts/run-readme-examples): about five minutes on 2 cores, so in the long evaluations.
add_test(NAME ReadmeExamples
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/run-readme-examples
                 --binary $<TARGET_FILE:stereotrack>)
set_tests_properties(ReadmeExamples PROPERTIES LABELS long)
