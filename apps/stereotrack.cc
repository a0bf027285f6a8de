// stereotrack: real-time 3D tracking with calibrated cameras. One binary, one subcommand per
// job (DESIGN.md); exit codes 0 ok, 1 runtime failure, 2 usage error.

#include <signal.h>
#include <spdlog/spdlog.h>

#include <opencv2/core.hpp>

#include "command_line.h"
#include "stereotrack/util/error.h"

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write, which the outputs report naming their
  // file, instead of killing the process with its files half written.
  signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"stereotrack: real-time 3D tracking with calibrated cameras", "stereotrack"};
  int verbosity = 1;
  stereotrack::apps::SetVerbosity(verbosity);
  stereotrack::apps::AddCommands(app, &verbosity);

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
