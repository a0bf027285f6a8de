stereotrack_add_library(sim
  SRCS calibration_scene.cc default_rig.cc pen_scene.cc renderer.cc scene.cc shapes.cc
       textures.cc
  DEPS stereotrack::core stereotrack::calib opencv_imgproc opencv_imgcodecs)

stereotrack_add_test(sim_test
  SRCS pen_scene_test.cc renderer_test.cc shapes_test.cc
  DEPS stereotrack::sim)
