stereotrack_add_library(detect
  SRCS aruco.cc binary_features.cc hamming_distance.cc hamming_matcher.cc subpixel_match.cc
  DEPS stereotrack::core stereotrack::imgproc opencv_aruco opencv_features2d opencv_imgproc)

stereotrack_add_test(detect_test
  SRCS aruco_test.cc hamming_matcher_test.cc subpixel_match_test.cc
  DEPS stereotrack::detect opencv_imgcodecs
  LABELS asan)
