stereotrack_add_library(viz
  SRCS coverage_image.cc overlay_video.cc trajectory_plot.cc vector_sheet.cc viewer.cc
  DEPS stereotrack::calib stereotrack::io opencv_imgproc opencv_videoio opencv_highgui
  PRIVATE_DEPS PkgConfig::CAIRO)
