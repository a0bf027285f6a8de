stereotrack_add_library(estimate
  SRCS coherent_plane_search.cc hand_eye.cc image_links.cc line_geometry.cc marker_layout_adjustment.cc multi_view_pose.cc pivot.cc plane.cc pose_pivot.cc rigid_alignment.cc plane_set.cc triangulation.cc two_view_triangulation.cc
  DEPS stereotrack::core Ceres::ceres)

stereotrack_add_test(estimate_test
  SRCS hand_eye_test.cc image_links_test.cc line_geometry_test.cc marker_layout_adjustment_test.cc multi_view_pose_test.cc pivot_test.cc pose_pivot_test.cc rigid_alignment_test.cc plane_set_test.cc plane_test.cc triangulation_test.cc
       two_view_triangulation_test.cc
  DEPS stereotrack::estimate stereotrack::sim opencv_calib3d)
