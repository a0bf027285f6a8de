#include "command_line.h"

#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <sstream>

#include "commands.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/logging.h"

namespace stereotrack::apps {

void AddCommands(CLI::App& app, int* verbosity) {
  app.require_subcommand(1);
  app.add_option("-v,--verbosity", *verbosity, "0 warnings only, 1 info (default), 2 debug")
      ->check(CLI::Range(0, 2));
  app.set_version_flag("--version", "stereotrack 0.1.0");
  app.parse_complete_callback([verbosity] { SetVerbosity(*verbosity); });
  AddBallCommand(app);
  AddBenchCommand(app);
  AddBoardCommand(app);
  AddCalibrateCommand(app);
  AddCalibrateTimeCommand(app);
  AddDemoCommand(app);
  AddEvalCommand(app);
  AddGoalCommand(app);
  AddMarkerPenCommand(app);
  AddPenCommand(app);
  AddPlanesCommand(app);
  AddRigCommand(app);
  AddSimulateCommand(app);
}

void SetVerbosity(int verbosity) {
  InitLogging(verbosity);
  cv::utils::logging::setLogLevel(verbosity >= 2 ? cv::utils::logging::LOG_LEVEL_INFO
                                                 : cv::utils::logging::LOG_LEVEL_ERROR);
}

std::string RunCommand(const std::vector<std::string>& args) {
  CLI::App app{"stereotrack: real-time 3D tracking with calibrated cameras", "stereotrack"};
  int verbosity = 1;
  AddCommands(app, &verbosity);
  std::vector<std::string> words = {"stereotrack"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  std::ostringstream printed;
  std::streambuf* stdout_buffer = std::cout.rdbuf(printed.rdbuf());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    std::cout.rdbuf(stdout_buffer);
    // --help and --version end the parse with the text to show (exit code 0): that text is
    // what the command printed.
    std::ostringstream out, err;
    const int code = app.exit(e, out, err);
    if (code == 0) return out.str();
    throw UsageError(err.str());
  } catch (...) {
    std::cout.rdbuf(stdout_buffer);
    throw;
  }
  std::cout.rdbuf(stdout_buffer);
  return printed.str();
}

}  // namespace stereotrack::apps
