stereotrack_add_library(detect
  SRCS aruco.cc
  DEPS stereotrack::core opencv_aruco opencv_imgproc)

stereotrack_add_test(detect_test
  SRCS aruco_test.cc
  DEPS stereotrack::detect opencv_imgcodecs)
