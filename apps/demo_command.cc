// stereotrack demo: what exists so far, end to end. (1) Calibrates OpenCV's sample stereo rig
// from the reference data; (2) simulates a calibration scene of the default rig, calibrates it
// and scores the result against the simulated truth; (3) renders the pen scene from the tablet
// recording, runs the pen pipeline (default and baseline) on it and scores both. The other
// pipelines' issues extend it.

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "calibration_job.h"
#include "commands.h"
#include "pen_job.h"
#include "simulation_job.h"
#include "stereotrack/eval/evaluation.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/timing.h"

namespace stereotrack::apps {
namespace {

namespace fs = std::filesystem;

struct DemoArgs {
  std::string data;
  std::string out = "demo_out";
  int frames = 20;
  int pen_frames = 90;
};

std::string DefaultDataDir() {
  if (const char* env = std::getenv("STEREOTRACK_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return STEREOTRACK_DATA_DIR;
}

void CalibrateOpenCvSample(const DemoArgs& args) {
  const std::string sample =
      (fs::weakly_canonical(args.data) / "opencv_stereo_chessboard").string();
  if (!fs::is_directory(sample)) {
    std::cout << fmt::format(
        "(1) skipped: OpenCV's stereo sample is not at {}; pass --data DIR or "
        "set STEREOTRACK_DATA_DIR\n\n",
        sample);
    return;
  }
  CalibrationJob job;
  job.list = sample + "/stereo_calib.xml";
  // OpenCV's sample does not record its square size; 25 mm is assumed, so the baseline is in
  // those units.
  job.board = "chessboard:9x6:25";
  job.out = args.out + "/opencv_sample_rig.yaml";
  const nlohmann::json summary = RunCalibration(job);
  std::cout << "(1) stereo calibration of OpenCV's sample rig (13 pairs, 9x6 chessboard, 25 mm "
               "squares assumed)\n\n";
  std::cout << DescribeCalibration(summary);
  std::cout << fmt::format(
      "reference (OpenCV's stereo_calib sample, another model): RMS 0.634 px, epipolar 0.445 px "
      "summed over both images = {:.3f} px per image; here {:.3f} px per image\n\n",
      0.445411 / 2,
      summary["epipolar_px"].get<double>());
}

void CalibrateSimulatedRig(const DemoArgs& args) {
  SimulationJob simulation;
  simulation.scene = "calibration";
  simulation.out = args.out + "/sim_calibration";
  simulation.frames = args.frames;
  const auto start = std::chrono::steady_clock::now();
  std::cout << "(2) " << RunSimulation(simulation)
            << fmt::format(" in {:.1f} s\n", SecondsSince(start));
  CalibrationJob job;
  job.left = simulation.out + "/left";
  job.right = simulation.out + "/right";
  job.out = simulation.out + "/calibrated_rig.yaml";
  const nlohmann::json s = RunCalibration(job);
  const StereoRig truth = ReadRig(simulation.out + "/rig.yaml");
  std::cout << "    calibrated from its images, against the simulated truth:\n";
  std::cout << fmt::format("    {:<6} {:>10} {:>10} {:>9} {:>9} {:>9}\n",
                           "camera",
                           "fx err %",
                           "fy err %",
                           "cx err",
                           "cy err",
                           "k1 err");
  for (const auto& [side, camera] : {std::pair{"left", truth.left()}, {"right", truth.right()}}) {
    const nlohmann::json& c = s[side];
    std::cout << fmt::format("    {:<6} {:>10.3f} {:>10.3f} {:>6.2f} px {:>6.2f} px {:>9.4f}\n",
                             side,
                             100 * (c["fx"].get<double>() / camera.fx() - 1),
                             100 * (c["fy"].get<double>() / camera.fy() - 1),
                             c["cx"].get<double>() - camera.cx(),
                             c["cy"].get<double>() - camera.cy(),
                             c["distortion"][0].get<double>() - camera.params()[4]);
  }
  std::cout << fmt::format(
      "    baseline {:.3f} mm (truth {:.3f} mm, {:+.3f} %), stereo RMS {:.3f} px, "
      "epipolar {:.3f} px\n\n",
      s["baseline_mm"].get<double>(),
      truth.BaselineMm(),
      100 * (s["baseline_mm"].get<double>() / truth.BaselineMm() - 1),
      s["rms_px"].get<double>(),
      s["epipolar_px"].get<double>());
}

void RenderAndTrackPen(const DemoArgs& args) {
  SimulationJob simulation;
  simulation.scene = "pen";
  simulation.out = args.out + "/sim_pen";
  simulation.frames = args.pen_frames;
  // BDALab's recording in raw tablet units: its first stroke curves enough to fix the writing
  // surface. (signal.svc opens with a nearly straight stroke and a long hover, which leave the
  // surface's tilt about that stroke undetermined for its first 3 s.)
  const std::string svc =
      args.data + "/bdalab_handwriting_svc/jack_18-07-2014_M_0006_Doe_12-10-2020.svc";
  if (fs::exists(svc)) simulation.pen.trajectory = svc;
  auto start = std::chrono::steady_clock::now();
  std::cout << "(3) " << RunSimulation(simulation)
            << fmt::format(" in {:.1f} s\n", SecondsSince(start));
  const CsvTable truth = CsvTable::Read(simulation.out + "/truth.csv");
  for (const char* method : {"default", "baseline"}) {
    PenJob job;
    job.input = simulation.out;
    job.method = method;
    job.out = fmt::format("{}/pen_{}.csv", args.out, method);
    if (job.method == "default") {
      job.svg = args.out + "/pen_strokes.svg";
      job.inkml = args.out + "/pen_strokes.inkml";
    }
    start = std::chrono::steady_clock::now();
    const nlohmann::json summary = RunPen(job);
    const double seconds = SecondsSince(start);
    const Evaluation e = Evaluate(truth, CsvTable::Read(job.out));
    const auto angle = [&](const char* column) {
      const auto it = e.angles_deg.find(column);
      return it == e.angles_deg.end() ? std::nan("") : it->second.rms;
    };
    const auto down = e.events.find("pen_down");
    std::cout << fmt::format(
        "    pen --method {:<8}: tip RMS {:.3f} mm (95% {:.3f}), altitude {:.2f} deg, azimuth "
        "{:.2f} deg RMS, pen-down F1 {:.3f}, found {} of {}; {:.0f} pairs/s with PNG reading\n",
        method,
        e.position_mm.rms,
        e.position_mm.p95,
        angle("altitude_deg"),
        angle("azimuth_deg"),
        down == e.events.end() ? 0.0 : down->second.F1(),
        e.detected,
        e.truth_frames,
        summary["frames"].get<int>() / seconds);
  }
  std::cout << "    (targets: tip RMS <= 0.3 mm, angles <= 1 deg, F1 >= 0.98; strokes in "
               "pen_strokes.svg / .inkml)\n";
}

void RunDemo(const DemoArgs& args) {
  fs::create_directories(args.out);
  std::cout << "stereotrack demo\n\n";
  CalibrateOpenCvSample(args);
  CalibrateSimulatedRig(args);
  RenderAndTrackPen(args);
  std::cout << fmt::format("\nfiles in {}/\n", args.out);
}

}  // namespace

void AddDemoCommand(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  args->data = DefaultDataDir();
  CLI::App* command = app.add_subcommand("demo", "Run the built-in demonstration");
  command->add_option("--data", args->data, "Reference data folder")->capture_default_str();
  command->add_option("--out", args->out, "Folder for the demo's files")->capture_default_str();
  command->add_option("--frames", args->frames, "Frames of the simulated calibration")
      ->check(CLI::Range(4, 500))
      ->capture_default_str();
  command->callback([args] { RunDemo(*args); });
}

}  // namespace stereotrack::apps
