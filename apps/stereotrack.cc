// stereotrack: real-time 3D tracking with calibrated cameras. One binary, one subcommand per
// job (DESIGN.md); exit codes 0 ok, 1 runtime failure, 2 usage error.

#include <spdlog/spdlog.h>

#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "commands.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/logging.h"

int main(int argc, char** argv) {
  CLI::App app{"stereotrack: real-time 3D tracking with calibrated cameras", "stereotrack"};
  app.require_subcommand(1);
  int verbosity = 1;
  app.add_option("-v,--verbosity", verbosity, "0 warnings only, 1 info (default), 2 debug")
      ->check(CLI::Range(0, 2));
  app.set_version_flag("--version", "stereotrack 0.1.0");
  // OpenCV's own log lines ("[ WARN:0@0.012] ... imread_(...): can't open/read file") come
  // before, and say less than, our message about the same file: they show at -v 2 only.
  auto init_logging = [&] {
    stereotrack::InitLogging(verbosity);
    cv::utils::logging::setLogLevel(verbosity >= 2 ? cv::utils::logging::LOG_LEVEL_INFO
                                                   : cv::utils::logging::LOG_LEVEL_ERROR);
  };
  init_logging();
  app.parse_complete_callback(init_logging);

  stereotrack::apps::AddBallCommand(app);
  stereotrack::apps::AddBenchCommand(app);
  stereotrack::apps::AddBoardCommand(app);
  stereotrack::apps::AddCalibrateCommand(app);
  stereotrack::apps::AddCalibrateTimeCommand(app);
  stereotrack::apps::AddDemoCommand(app);
  stereotrack::apps::AddEvalCommand(app);
  stereotrack::apps::AddGoalCommand(app);
  stereotrack::apps::AddMarkerPenCommand(app);
  stereotrack::apps::AddPenCommand(app);
  stereotrack::apps::AddPlanesCommand(app);
  stereotrack::apps::AddRigCommand(app);
  stereotrack::apps::AddSimulateCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const stereotrack::UsageError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const stereotrack::Error& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (const cv::Exception& e) {
    spdlog::error("OpenCV: {}", e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
