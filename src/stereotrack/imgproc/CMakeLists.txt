stereotrack_add_library(imgproc
  SRCS background_model.cc colour_lut.cc
  DEPS stereotrack::core opencv_imgproc)

stereotrack_add_test(imgproc_test
  SRCS background_model_test.cc colour_lut_test.cc
  DEPS stereotrack::imgproc
  LABELS asan)
