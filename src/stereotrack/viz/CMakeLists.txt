stereotrack_add_library(viz
  SRCS coverage_image.cc pen_overlay.cc trajectory_plot.cc
  DEPS stereotrack::calib opencv_imgproc)
