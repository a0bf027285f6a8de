// stereotrack demo: until the simulator and the pipelines exist, it calibrates OpenCV's
// sample stereo rig from the reference data and prints the result (README's first command).

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "calibration_job.h"
#include "commands.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {
namespace {

struct DemoArgs {
  std::string data;
  std::string out = "demo_out";
};

std::string DefaultDataDir() {
  if (const char* env = std::getenv("STEREOTRACK_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return STEREOTRACK_DATA_DIR;
}

void RunDemo(const DemoArgs& args) {
  const std::string sample =
      (std::filesystem::weakly_canonical(args.data) / "opencv_stereo_chessboard").string();
  THROW_CHECK(std::filesystem::is_directory(sample),
              "demo: OpenCV's stereo sample is not at {}; pass --data DIR (the folder holding "
              "opencv_stereo_chessboard/) or set STEREOTRACK_DATA_DIR",
              sample);
  std::filesystem::create_directories(args.out);
  CalibrationJob job;
  job.list = sample + "/stereo_calib.xml";
  // OpenCV's sample does not record its square size; 25 mm is assumed, so the baseline is
  // in those units.
  job.board = "chessboard:9x6:25";
  job.out = args.out + "/opencv_sample_rig.yaml";
  const nlohmann::json summary = RunCalibration(job);
  std::cout << "stereotrack demo: stereo calibration of OpenCV's sample rig "
               "(13 pairs, 9x6 chessboard, 25 mm squares assumed)\n\n";
  std::cout << DescribeCalibration(summary);
  std::cout << fmt::format(
      "\nreference (OpenCV's stereo_calib sample, other model): RMS 0.634 px, epipolar "
      "0.445 px summed over both images = {:.3f} px per image; ours: {:.3f} px per image\n",
      0.445411 / 2,
      summary["epipolar_px"].get<double>());
}

}  // namespace

void AddDemoCommand(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  args->data = DefaultDataDir();
  CLI::App* command = app.add_subcommand("demo", "Run the built-in demonstration");
  command->add_option("--data", args->data, "Reference data folder")->capture_default_str();
  command->add_option("--out", args->out, "Folder for the demo's files")->capture_default_str();
  command->callback([args] { RunDemo(*args); });
}

}  // namespace stereotrack::apps
