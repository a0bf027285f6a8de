stereotrack_add_library(track
  SRCS arm.cc ball_filter.cc ballistic_model.cc goal_crossing.cc kick_detector.cc teach_path.cc
  DEPS stereotrack::core)

stereotrack_add_test(track_test
  SRCS arm_test.cc ball_filter_test.cc goal_crossing_test.cc kick_detector_test.cc teach_path_test.cc
  DEPS stereotrack::track)
