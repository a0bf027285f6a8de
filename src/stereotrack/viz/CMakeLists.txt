stereotrack_add_library(viz
  SRCS ball_plot.cc coverage_image.cc handwriting_plot.cc pen_overlay.cc trajectory_plot.cc
  DEPS stereotrack::calib opencv_imgproc)
