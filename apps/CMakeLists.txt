add_executable(stereotrack
  stereotrack.cc
  ball_command.cc
  ball_job.cc
  bench_command.cc
  bench_common.cc
  ball_bench.cc
  board_command.cc
  calibrate_command.cc
  calibration_job.cc
  demo_command.cc
  demo_pictures.cc
  overlay_sink.cc
  eval_command.cc
  goal_command.cc
  markerpen_bench.cc
  markerpen_command.cc
  markerpen_job.cc
  markerpen_net.cc
  pen_command.cc
  pen_job.cc
  planes_bench.cc
  planes_command.cc
  planes_job.cc
  rig_command.cc
  scene_recipes.cc
  simulate_command.cc
  simulation_job.cc
  stop_signal.cc
  stream_flags.cc)
target_link_libraries(stereotrack PRIVATE
  stereotrack::calib stereotrack::eval stereotrack::io stereotrack::pipeline stereotrack::sim stereotrack::viz
  CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
target_compile_options(stereotrack PRIVATE ${STEREOTRACK_WARNINGS})
target_compile_definitions(stereotrack PRIVATE STEREOTRACK_DATA_DIR="${STEREOTRACK_DATA_DIR}")
# The binary sits at build/stereotrack, as README says.
set_target_properties(stereotrack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
