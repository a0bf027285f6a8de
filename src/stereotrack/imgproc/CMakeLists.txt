stereotrack_add_library(imgproc
  SRCS colour_lut.cc
  DEPS stereotrack::core opencv_imgproc)

stereotrack_add_test(imgproc_test
  SRCS colour_lut_test.cc
  DEPS stereotrack::imgproc)
