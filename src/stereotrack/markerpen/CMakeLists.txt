# The marker pen (README.md beside this file): markerpen.yaml, the net, marker edges, the pose
# and its dense refinement, the rig tracker, the baseline, geometry/tip/robot calibration,
# teaching, the scene and the overlay.
stereotrack_add_library(markerpen
  SRCS marker_pen_model.cc markerpen_file.cc polyhedron_net.cc net_pages.cc net_drawing.cc marker_edges.cc marker_pose.cc
       dense_pose_refinement.cc markerpen_rig_tracker.cc markerpen_baseline.cc
       markerpen_pipeline.cc marker_layout_adjustment.cc pose_pivot.cc hand_eye.cc
       teach_path.cc ur_script.cc markerpen_scene.cc markerpen_overlay.cc markerpen_readout.cc
  DEPS stereotrack::calib stereotrack::detect stereotrack::estimate stereotrack::imgproc
       stereotrack::io stereotrack::sim stereotrack::viz opencv_calib3d)

stereotrack_add_test(markerpen_test
  SRCS polyhedron_net_test.cc net_pages_test.cc marker_edges_test.cc markerpen_pipeline_test.cc
       marker_layout_adjustment_test.cc
       pose_pivot_test.cc hand_eye_test.cc teach_path_test.cc markerpen_scene_test.cc
       markerpen_overlay_test.cc
  DEPS stereotrack::markerpen)
