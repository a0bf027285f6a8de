stereotrack_add_library(eval
  SRCS evaluation.cc
  DEPS stereotrack::io)

stereotrack_add_test(eval_test
  SRCS evaluation_test.cc
  DEPS stereotrack::eval
  LABELS asan)
