# The goalkeeper (README.md beside this file): goal.yaml and the goal from a board, the
# detector, kick detection, the ballistic filter, the crossing, the arm, tracker and baseline,
# the scene, overlay, plots and evaluation.
stereotrack_add_library(ball
  SRCS goal_description.cc goal_file.cc goal_from_board.cc ball_detector.cc kick_detector.cc
       ballistic_model.cc ball_filter.cc goal_crossing.cc arm.cc ball_tracker.cc
       ball_baseline.cc ball_pipeline.cc ball_time_tracks.cc ball_scene.cc ball_overlay.cc
       ball_plot.cc ball_evaluation.cc
  DEPS stereotrack::detect stereotrack::estimate stereotrack::imgproc stereotrack::calib
       stereotrack::io stereotrack::sim stereotrack::viz stereotrack::eval opencv_video
       opencv_calib3d)

stereotrack_add_test(ball_test
  SRCS goal_file_test.cc ball_detector_test.cc kick_detector_test.cc ball_filter_test.cc goal_crossing_test.cc
       arm_test.cc ball_tracker_test.cc ball_runner_test.cc ball_scene_test.cc
       ball_overlay_test.cc ball_evaluation_test.cc
  DEPS stereotrack::ball stereotrack::runner)
