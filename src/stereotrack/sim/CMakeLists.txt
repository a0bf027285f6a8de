stereotrack_add_library(sim
  SRCS ball_scene.cc calibration_scene.cc clutter.cc default_rig.cc markerpen_scene.cc
       pen_scene.cc planes_scene.cc polyhedra.cc polyhedron_net.cc renderer.cc scene.cc shapes.cc stereo_sequence.cc
       text_handwriting.cc textures.cc
  DEPS stereotrack::core stereotrack::calib opencv_imgproc opencv_imgcodecs)

stereotrack_add_test(sim_test
  SRCS ball_scene_test.cc clutter_test.cc markerpen_scene_test.cc pen_scene_test.cc planes_scene_test.cc polyhedron_net_test.cc
       polyhedra_test.cc renderer_test.cc shapes_test.cc text_handwriting_test.cc
  DEPS stereotrack::sim)
