# The binary: the subcommand table (stereotrack.cc, commands.h), one folder per application for
# its commands, and the shared commands (calibrate, simulate, eval, bench, demo) with what the
# streaming commands share (common/). Includes are relative to this folder ("pen/pen_job.h").
# Everything but main() is the library stereotrack_cli, which the Python module links too (its
# `simulate` is the command's own job), so that no job is written twice.
add_library(stereotrack_cli STATIC
  command_line.cc
  pen/pen_command.cc
  pen/pen_job.cc
  pen/pen_bench.cc
  ball/ball_command.cc
  ball/ball_job.cc
  ball/ball_bench.cc
  ball/goal_command.cc
  markerpen/markerpen_command.cc
  markerpen/markerpen_job.cc
  markerpen/markerpen_net.cc
  markerpen/markerpen_pose_jobs.cc
  markerpen/markerpen_bench.cc
  planes/planes_command.cc
  planes/planes_job.cc
  planes/planes_bench.cc
  calibrate/calibrate_command.cc
  calibrate/calibrate_time_command.cc
  calibrate/calibration_job.cc
  calibrate/board_command.cc
  calibrate/rig_command.cc
  calibrate/rig_refine_command.cc
  simulate/simulate_command.cc
  simulate/simulation_job.cc
  simulate/scene_recipes.cc
  eval/eval_command.cc
  bench/bench_command.cc
  bench/bench_common.cc
  demo/demo_command.cc
  demo/demo_pictures.cc
  common/overlay_sink.cc
  common/number_checks.cc
  common/stop_signal.cc
  common/stream_flags.cc)
target_include_directories(stereotrack_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stereotrack_cli PUBLIC
  stereotrack::pen stereotrack::ball stereotrack::markerpen stereotrack::planes
  stereotrack::calib stereotrack::eval stereotrack::io stereotrack::runner stereotrack::sim
  stereotrack::viz
  CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
target_compile_options(stereotrack_cli PRIVATE ${STEREOTRACK_WARNINGS})
target_compile_definitions(stereotrack_cli PRIVATE STEREOTRACK_DATA_DIR="${STEREOTRACK_DATA_DIR}")

add_executable(stereotrack stereotrack.cc)
target_link_libraries(stereotrack PRIVATE stereotrack_cli)
target_compile_options(stereotrack PRIVATE ${STEREOTRACK_WARNINGS})
# The binary sits at build/stereotrack, as README says.
set_target_properties(stereotrack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
