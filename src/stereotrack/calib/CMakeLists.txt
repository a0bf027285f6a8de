stereotrack_add_library(calib
  SRCS board.cc board_detector.cc board_render.cc calibration.cc coverage.cc
       readout_calibration.cc board_time_tracks.cc moving_board_calibration.cc
       online_rig_refinement.cc rig_matches.cc rig_refinement.cc stereo_calibration.cc temporal_calibration.cc track_interpolation.cc
  DEPS stereotrack::core stereotrack::detect Ceres::ceres opencv_calib3d)

stereotrack_add_test(calib_test
  SRCS board_test.cc calibration_test.cc coverage_test.cc moving_board_calibration_test.cc
       readout_calibration_test.cc rig_refinement_test.cc temporal_calibration_test.cc
  DEPS stereotrack::calib opencv_imgcodecs)
