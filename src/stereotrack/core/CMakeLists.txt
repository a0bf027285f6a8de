stereotrack_add_library(core
  SRCS camera.cc epipolar_health.cc rectification.cc rig_timing.cc rigid3.cc stereo_rig.cc
  DEPS stereotrack::util Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d)

stereotrack_add_test(core_test
  SRCS camera_test.cc camera_model_jet_test.cc epipolar_health_test.cc rig_timing_test.cc
       rigid3_test.cc stereo_rig_test.cc
  DEPS stereotrack::core Ceres::ceres
  LABELS asan)
