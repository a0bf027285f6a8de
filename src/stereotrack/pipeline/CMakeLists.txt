stereotrack_add_library(pipeline
  SRCS ball_baseline.cc ball_pipeline.cc ball_tracker.cc marker_pose.cc markerpen_baseline.cc markerpen_pipeline.cc markerpen_rig_tracker.cc dense_pose_refinement.cc pen_baseline.cc
       pen_colour_tuning.cc
       pen_pipeline.cc pen_tracker.cc photometric_links.cc plane_labeller.cc planes_baseline.cc planes_pipeline.cc
       runner.cc writing_surface.cc
  DEPS stereotrack::detect stereotrack::estimate stereotrack::imgproc stereotrack::track
       stereotrack::io opencv_video opencv_calib3d)

stereotrack_add_test(pipeline_test
  SRCS ball_tracker_test.cc markerpen_pipeline_test.cc pen_tracker_test.cc photometric_links_test.cc planes_pipeline_test.cc runner_test.cc
  DEPS stereotrack::pipeline stereotrack::sim stereotrack::eval)
