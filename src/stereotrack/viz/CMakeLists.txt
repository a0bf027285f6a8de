stereotrack_add_library(viz
  SRCS coverage_image.cc
  DEPS stereotrack::calib opencv_imgproc)
