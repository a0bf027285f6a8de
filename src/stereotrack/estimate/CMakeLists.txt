stereotrack_add_library(estimate
  SRCS line_geometry.cc multi_view_pose.cc pivot.cc plane.cc rigid_alignment.cc row_offset.cc
       triangulation.cc two_view_triangulation.cc
  DEPS stereotrack::core Ceres::ceres)

stereotrack_add_test(estimate_test
  SRCS line_geometry_test.cc multi_view_pose_test.cc pivot_test.cc plane_test.cc
       rigid_alignment_test.cc row_offset_test.cc triangulation_test.cc
       two_view_triangulation_test.cc
  DEPS stereotrack::estimate stereotrack::sim opencv_calib3d
  LABELS asan)
