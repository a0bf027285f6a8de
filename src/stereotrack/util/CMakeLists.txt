stereotrack_add_library(util
  SRCS error.cc latency_histogram.cc logging.cc natural_sort.cc parse.cc progress_bar.cc random.cc
  DEPS fmt::fmt spdlog::spdlog)

stereotrack_add_test(util_test
  SRCS error_test.cc latency_histogram_test.cc median_test.cc natural_sort_test.cc parse_test.cc random_test.cc
       task_thread_test.cc
  DEPS stereotrack::util
  LABELS asan)
