stereotrack_add_library(eval
  SRCS ball_evaluation.cc evaluation.cc plane_evaluation.cc
  DEPS stereotrack::io stereotrack::track)

stereotrack_add_test(eval_test
  SRCS ball_evaluation_test.cc evaluation_test.cc plane_evaluation_test.cc
  DEPS stereotrack::eval)
