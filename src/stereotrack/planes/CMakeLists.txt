# Sparse planes (README.md beside this file): the band search and matching, the image links,
# the plane search, the photometric links, the labeller, pipeline and baseline, the scene,
# overlay and evaluation.
stereotrack_add_library(planes
  SRCS image_links.cc coherent_plane_search.cc plane_set.cc photometric_links.cc
       plane_labeller.cc planes_pipeline.cc planes_baseline.cc planes_scene.cc plane_overlay.cc
       plane_evaluation.cc
  DEPS stereotrack::calib stereotrack::detect stereotrack::estimate stereotrack::io stereotrack::sim
       stereotrack::viz stereotrack::eval opencv_features2d opencv_calib3d)

stereotrack_add_test(planes_test
  SRCS image_links_test.cc plane_set_test.cc photometric_links_test.cc planes_pipeline_test.cc
       planes_scene_test.cc plane_overlay_test.cc plane_evaluation_test.cc
  DEPS stereotrack::planes)
