// stereotrack demo: the README's first command. Simulates a short scene for each pipeline that
// exists, runs it (default and baseline methods), scores it against the truth, prints one table
// (pipeline, frames, accuracy, pairs per second) and writes the pictures and an index.html into
// demo_out/. Also calibrates OpenCV's sample stereo rig from the reference data and a simulated
// rig from its own images.

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <opencv2/videoio.hpp>

#include "ball/ball_job.h"
#include "calibrate/calibration_job.h"
#include "commands.h"
#include "demo/demo_pictures.h"
#include "markerpen/markerpen_job.h"
#include "pen/pen_job.h"
#include "planes/planes_job.h"
#include "simulate/simulation_job.h"
#include "stereotrack/ball/ball_evaluation.h"
#include "stereotrack/ball/goal_file.h"
#include "stereotrack/eval/evaluation.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/planes/plane_evaluation.h"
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
  int shots = 3;
  /// Which parts run: calibration, pen, ball.
  std::vector<std::string> only = {"calibration", "pen", "ball", "markerpen", "planes"};

  bool Runs(const std::string& part) const {
    return std::find(only.begin(), only.end(), part) != only.end();
  }
};

// Pairs per second of the pipeline itself (its mean time per frame, on one core), from a
// summary with the runner's stage timings; reading the PNGs is left out (decoding them, a thread
// per camera, holds a file run to some 50 pairs/s).
double TrackingRate(const nlohmann::json& summary) {
  const double mean_ms = summary["runner"]["stage_ms"]["track"]["mean"].get<double>();
  return mean_ms > 0 ? 1000 / mean_ms : 0;
}

// One line of the closing table.
struct DemoRow {
  std::string pipeline;
  std::string method;
  int frames = 0;
  std::string accuracy;
  /// Pairs per second of the pipeline (image reading left out); 0: not a streaming step.
  double fps = 0;
};

// What the demo made: the table and the pictures (paths relative to the output folder).
struct DemoReport {
  std::vector<DemoRow> rows;
  std::vector<std::pair<std::string, std::string>> pictures;  // file, caption
};

std::string DefaultDataDir() {
  if (const char* env = std::getenv("STEREOTRACK_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return STEREOTRACK_DATA_DIR;
}

void CalibrateOpenCvSample(const DemoArgs& args, DemoReport* report) {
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
  report->rows.push_back({"calibration (OpenCV sample)",
                          "-",
                          13,
                          fmt::format("stereo RMS {:.3f} px, epipolar {:.3f} px per image",
                                      summary["rms_px"].get<double>(),
                                      summary["epipolar_px"].get<double>()),
                          0});
}

void CalibrateSimulatedRig(const DemoArgs& args, DemoReport* report) {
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
  report->rows.push_back(
      {"calibration (simulated rig)",
       "-",
       args.frames,
       fmt::format("fx {:+.3f} %, baseline {:+.3f} % against the truth",
                   100 * (s["left"]["fx"].get<double>() / truth.left().fx() - 1),
                   100 * (s["baseline_mm"].get<double>() / truth.BaselineMm() - 1)),
       0});
}

void RenderAndTrackPen(const DemoArgs& args, DemoReport* report) {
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
    job.stats = true;
    const nlohmann::json summary = RunPen(job);
    const Evaluation e = Evaluate(truth, CsvTable::Read(job.out));
    const auto angle = [&](const char* column) {
      const auto it = e.angles_deg.find(column);
      return it == e.angles_deg.end() ? std::nan("") : it->second.rms;
    };
    const auto down = e.events.find("pen_down");
    std::cout << fmt::format(
        "    pen --method {:<8}: tip RMS {:.3f} mm (95% {:.3f}), altitude {:.2f} deg, azimuth "
        "{:.2f} deg RMS, pen-down F1 {:.3f}, found {} of {}; {:.0f} pairs/s\n",
        method,
        e.position_mm.rms,
        e.position_mm.p95,
        angle("altitude_deg"),
        angle("azimuth_deg"),
        down == e.events.end() ? 0.0 : down->second.F1(),
        e.detected,
        e.truth_frames,
        TrackingRate(summary));
    report->rows.push_back(
        {"pen",
         method,
         summary["frames"].get<int>(),
         fmt::format("tip RMS {:.3f} mm, altitude {:.2f} deg, pen-down F1 {:.3f}",
                     e.position_mm.rms,
                     angle("altitude_deg"),
                     down == e.events.end() ? 0.0 : down->second.F1()),
         TrackingRate(summary)});
    if (job.method == "default") {
      WriteImageFile(args.out + "/pen_handwriting.png",
                     HandwritingPicture(truth, CsvTable::Read(job.out)));
      report->pictures.push_back(
          {"pen_handwriting.png",
           "Handwriting as the stereo pen captured it (blue) over the truth"});
    }
  }
  std::cout << "    (targets: tip RMS <= 0.3 mm, angles <= 1 deg, F1 >= 0.98; strokes in "
               "pen_strokes.svg / .inkml)\n";
}

void RenderAndTrackBall(const DemoArgs& args, DemoReport* report) {
  SimulationJob simulation;
  simulation.scene = "ball";
  simulation.out = args.out + "/sim_ball";
  simulation.seed = 7;
  simulation.ball.options.shots = args.shots;
  simulation.ball.options.rest_s = 0.1;
  simulation.ball.options.gap_s = 0.15;
  auto start = std::chrono::steady_clock::now();
  std::cout << "\n(4) " << RunSimulation(simulation)
            << fmt::format(" in {:.1f} s\n", SecondsSince(start));
  const CsvTable truth = CsvTable::Read(simulation.out + "/truth.csv");
  const GoalDescription goal = ReadGoalFile(simulation.out + "/goal.yaml");
  for (const char* method : {"default", "baseline"}) {
    BallJob job;
    job.input = simulation.out;
    job.method = method;
    job.out = fmt::format("{}/ball_{}.csv", args.out, method);
    job.stats = true;
    const nlohmann::json summary = RunBall(job);
    const CsvTable estimate = CsvTable::Read(job.out);
    const BallEvaluation e = EvaluateBall(truth, estimate, goal);
    const auto horizon =
        std::find_if(e.horizons.begin(), e.horizons.end(), [](const BallHorizon& h) {
          return std::abs(h.horizon_s - 0.1) < 1e-9;
        });
    const int within = horizon == e.horizons.end()
                           ? 0
                           : static_cast<int>(std::lround(horizon->within_20mm * horizon->shots));
    const std::string accuracy =
        fmt::format("100 ms before crossing {} of {} shots within 2 cm; arm saved {} of {}",
                    within,
                    horizon == e.horizons.end() ? 0 : horizon->shots,
                    e.saved_allowed,
                    e.arm_allowed);
    std::cout << fmt::format(
        "    ball --method {:<8}: {}; {:.0f} pairs/s\n", method, accuracy, TrackingRate(summary));
    report->rows.push_back(
        {"ball", method, summary["frames"].get<int>(), accuracy, TrackingRate(summary)});
    if (job.method == "default") {
      WriteImageFile(args.out + "/ball_shots.png", BallShotsPicture(truth, estimate, goal));
      report->pictures.push_back(
          {"ball_shots.png", "Goal shots: true flights, tracked positions, predicted crossings"});
    }
  }
  std::cout << "    (targets: 100 ms before crossing within 2 cm for 95 % of shots; "
               "paths in ball_shots.png)\n";
}

void RenderAndTrackMarkerPen(const DemoArgs& args, DemoReport* report) {
  SimulationJob simulation;
  simulation.scene = "markerpen";
  simulation.out = args.out + "/sim_markerpen";
  simulation.frames = 20;
  simulation.seed = 5;
  auto start = std::chrono::steady_clock::now();
  std::cout << "\n(5) " << RunSimulation(simulation)
            << fmt::format(" in {:.1f} s\n", SecondsSince(start));
  const CsvTable truth = CsvTable::Read(simulation.out + "/truth.csv");
  for (const char* method : {"default", "baseline"}) {
    MarkerPenJob job;
    job.input = simulation.out;
    job.method = method;
    job.out = fmt::format("{}/markerpen_{}.csv", args.out, method);
    const nlohmann::json summary = RunMarkerPenTrack(job);
    const Evaluation e = Evaluate(truth, CsvTable::Read(job.out));
    const std::string accuracy =
        fmt::format("tip RMS {:.3f} mm, rotation RMS {:.3f} deg, found {} of {}",
                    e.tip_mm.rms,
                    e.rotation_deg.rms,
                    e.detected,
                    e.truth_frames);
    const double fps = summary["fps"].get<double>();
    std::cout << fmt::format(
        "    markerpen --method {:<8}: {}; {:.0f} frames/s\n", method, accuracy, fps);
    report->rows.push_back({"markerpen", method, summary["frames"].get<int>(), accuracy, fps});
  }
  std::cout << "    (targets: tip RMS 0.5 mm, rotation RMS 0.1 deg in free motion)\n";
}

void RenderAndFindPlanes(const DemoArgs& args, DemoReport* report) {
  SimulationJob simulation;
  simulation.scene = "planes";
  simulation.out = args.out + "/sim_planes";
  simulation.frames = 10;
  simulation.seed = 3;
  auto start = std::chrono::steady_clock::now();
  std::cout << "\n(6) " << RunSimulation(simulation)
            << fmt::format(" in {:.1f} s\n", SecondsSince(start));
  const CsvTable truth = CsvTable::Read(simulation.out + "/truth.csv");
  for (const char* method : {"default", "baseline"}) {
    PlanesJob job;
    job.input = simulation.out;
    job.method = method;
    job.out = fmt::format("{}/planes_{}.csv", args.out, method);
    job.points = fmt::format("{}/planes_points_{}.csv", args.out, method);
    job.stats = true;
    if (job.method == "default") job.overlay = args.out + "/planes_overlay.avi";
    const nlohmann::json summary = RunPlanes(job);
    const PlaneEvaluation e =
        EvaluatePlanes(truth, CsvTable::Read(job.out), CsvTable::Read(job.points));
    const std::string accuracy = fmt::format(
        "{} of {} planes, normal 95% {:.2f} deg, offset 95% {:.2f} %, inliers {:.1f} % right",
        e.matched,
        e.truth_planes,
        e.normal_deg.p95,
        e.offset_percent.p95,
        100 * e.Precision());
    std::cout << fmt::format(
        "    planes --method {:<8}: {}; {:.0f} pairs/s\n", method, accuracy, TrackingRate(summary));
    report->rows.push_back(
        {"planes", method, summary["frames"].get<int>(), accuracy, TrackingRate(summary)});
    if (job.method == "default") {
      // The overlay's first frame as a picture.
      cv::VideoCapture video(job.overlay);
      cv::Mat first;
      if (video.read(first)) {
        WriteImageFile(args.out + "/planes_overlay.png", first);
        report->pictures.push_back(
            {"planes_overlay.png", "Planes found in a simulated room: points and extents"});
      }
    }
  }
  std::cout << "    (targets: normal 1 deg, offset 1 % of the distance, 95 % inlier precision; "
               "overlay in planes_overlay.avi)\n";
}

std::string TableText(const std::vector<DemoRow>& rows) {
  std::string text = fmt::format(
      "{:<28} {:<9} {:>6}  {:<72} {:>8}\n", "pipeline", "method", "frames", "accuracy", "pairs/s");
  for (const DemoRow& r : rows) {
    text += fmt::format("{:<28} {:<9} {:>6}  {:<72} {:>8}\n",
                        r.pipeline,
                        r.method,
                        r.frames,
                        r.accuracy,
                        r.fps > 0 ? fmt::format("{:.0f}", r.fps) : "-");
  }
  return text;
}

void WriteIndexHtml(const std::string& path, const DemoReport& report) {
  std::string html =
      "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>stereotrack demo</title>\n"
      "<style>body{font-family:sans-serif;margin:2em}td,th{padding:4px 10px;text-align:left}"
      "img{max-width:100%;border:1px solid #ccc}</style></head><body>\n"
      "<h1>stereotrack demo</h1>\n<table>\n<tr><th>pipeline</th><th>method</th><th>frames</th>"
      "<th>accuracy</th><th>pairs/s</th></tr>\n";
  for (const DemoRow& r : report.rows) {
    html += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                        r.pipeline,
                        r.method,
                        r.frames,
                        r.accuracy,
                        r.fps > 0 ? fmt::format("{:.0f}", r.fps) : "-");
  }
  html += "</table>\n";
  for (const auto& [file, caption] : report.pictures) {
    html +=
        fmt::format("<h2>{}</h2>\n<p><img src=\"{}\" alt=\"{}\"></p>\n", caption, file, caption);
  }
  html += "</body></html>\n";
  WriteTextFile(path, html);
}

void RunDemo(const DemoArgs& args) {
  fs::create_directories(args.out);
  std::cout << "stereotrack demo\n\n";
  DemoReport report;
  if (args.Runs("calibration")) {
    CalibrateOpenCvSample(args, &report);
    CalibrateSimulatedRig(args, &report);
  }
  if (args.Runs("pen")) RenderAndTrackPen(args, &report);
  if (args.Runs("ball")) RenderAndTrackBall(args, &report);
  if (args.Runs("markerpen")) RenderAndTrackMarkerPen(args, &report);
  if (args.Runs("planes")) RenderAndFindPlanes(args, &report);
  std::cout << "\n" << TableText(report.rows);
  WriteIndexHtml(args.out + "/index.html", report);
  std::cout << fmt::format("\nfiles in {}/, pictures in {}/index.html\n", args.out, args.out);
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
  command->add_option("--pen-frames", args->pen_frames, "Frames of the pen scene")
      ->check(CLI::Range(10, 5000))
      ->capture_default_str();
  command->add_option("--shots", args->shots, "Goal shots of the ball scene")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  command
      ->add_option("--only", args->only, "Parts to run: calibration, pen, ball, markerpen, planes")
      ->delimiter(',')
      ->check(CLI::IsMember({"calibration", "pen", "ball", "markerpen", "planes"}));
  command->callback([args] { RunDemo(*args); });
}

}  // namespace stereotrack::apps
