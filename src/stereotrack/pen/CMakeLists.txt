# The stereo pen (README.md beside this file): pen.yaml, the image measurement, acquisition,
# tracker and baseline, the writing surface, handwriting files and fonts, the scene, overlay
# and plots.
stereotrack_add_library(pen
  SRCS pen_description.cc pen_file.cc pen_image.cc pen_image_motion.cc pen_acquisition.cc
       pen_tracker.cc pen_rig_matches.cc pen_self_calibration.cc band_spacing_health.cc
       pen_time_calibration.cc pen_baseline.cc pen_pipeline.cc
       pen_colour_tuning.cc colour_clashes.cc writing_surface.cc stroke_files.cc svc_file.cc hershey_font.cc
       text_handwriting.cc pen_scene.cc pen_overlay.cc handwriting_plot.cc
  DEPS stereotrack::calib stereotrack::detect stereotrack::estimate stereotrack::imgproc
       stereotrack::io stereotrack::sim stereotrack::viz opencv_calib3d)

stereotrack_add_test(pen_test
  SRCS pen_file_test.cc pen_acquisition_test.cc pen_tracker_test.cc pen_time_calibration_test.cc
       svc_file_test.cc colour_clashes_test.cc
       hershey_font_test.cc text_handwriting_test.cc pen_scene_test.cc
  DEPS stereotrack::pen stereotrack::eval)
