stereotrack_add_library(runner
  SRCS runner.cc
  DEPS stereotrack::io
  PRIVATE_DEPS spdlog::spdlog)

stereotrack_add_test(runner_test
  SRCS runner_test.cc
  DEPS stereotrack::runner
  LABELS asan)
