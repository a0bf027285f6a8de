stereotrack_add_library(viz
  SRCS coverage_image.cc overlay_video.cc trajectory_plot.cc viewer.cc
  DEPS stereotrack::calib opencv_imgproc opencv_videoio opencv_highgui)
