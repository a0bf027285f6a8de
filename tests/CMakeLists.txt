# End-to-end tests: the binary on real data and on bad input.
stereotrack_add_test(cli_test
  SRCS cli_test.cc
  DEPS stereotrack::io stereotrack::util nlohmann_json::nlohmann_json)
add_dependencies(cli_test stereotrack)
