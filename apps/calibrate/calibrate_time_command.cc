// stereotrack calibrate-time: the rig's time offset (and, with --rolling, the cameras'
// readout) from footage of kicked balls or a waved board (calib/temporal_calibration.h; the
// board's readouts calib/readout_calibration.h) or of the pen writing
// (pen/pen_time_calibration.h), written into a copy of the rig file.

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "calibrate/board_validator.h"
#include "commands.h"
#include "common/number_checks.h"
#include "stereotrack/ball/ball_time_tracks.h"
#include "stereotrack/calib/board_time_tracks.h"
#include "stereotrack/calib/readout_calibration.h"
#include "stereotrack/calib/temporal_calibration.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/pen/pen_file.h"
#include "stereotrack/pen/pen_time_calibration.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {
namespace {

struct CalibrateTimeArgs {
  std::string input;
  std::string rig;
  std::string left;
  std::string right;
  std::string pipeline = "ball";
  std::string pen;
  std::string board = "chessboard:9x6:25";
  std::string out;
  double fps = 30;
  bool json = false;
  TemporalCalibrationOptions options;
};

// Writes the input rig with the timing found, and reports it: the timing with its standard
// deviations and the pipeline's own `figures` as JSON with --json, else one line, "the right
// camera exposes ..." and then `text`.
void WriteAndReport(const CalibrateTimeArgs& args,
                    StereoRig rig,
                    const RigTiming& timing,
                    double offset_sigma_s,
                    double readout_sigma_s,
                    double drift_sigma_ppm,
                    nlohmann::json figures,
                    const std::string& text) {
  rig.set_timing(timing);
  WriteRig(args.out, rig);
  figures["time_offset_s"] = timing.time_offset_s;
  figures["time_offset_sigma_s"] = offset_sigma_s;
  figures["readout_left_s"] = timing.readout_left_s;
  figures["readout_right_s"] = timing.readout_right_s;
  figures["readout_sigma_s"] = readout_sigma_s;
  figures["rolling"] = args.options.rolling;
  figures["clock_drift_ppm"] = timing.clock_drift_ppm;
  figures["clock_drift_sigma_ppm"] = drift_sigma_ppm;
  figures["output"] = args.out;
  if (args.json) {
    std::cout << figures.dump(2) << std::endl;
    return;
  }
  std::cout << fmt::format(
      "the right camera exposes {:.3f} +- {:.3f} ms after the left{}{}; {}; "
      "wrote {}\n",
      1e3 * timing.time_offset_s,
      1e3 * offset_sigma_s,
      args.options.drift ? fmt::format(" at stamp 0, its clock drifting {:.1f} +- {:.1f} ppm",
                                       timing.clock_drift_ppm,
                                       drift_sigma_ppm)
      : timing.clock_drift_ppm != 0
          ? fmt::format(" at stamp 0, with the rig's clock drift of {:.1f} ppm",
                        timing.clock_drift_ppm)
          : std::string(),
      !args.options.rolling ? std::string()
      : timing.readout_left_s == timing.readout_right_s
          ? fmt::format(
                "; readout {:.2f} +- {:.2f} ms", 1e3 * timing.readout_left_s, 1e3 * readout_sigma_s)
          : fmt::format("; readouts {:.2f} (left) and {:.2f} (right) +- {:.2f} ms",
                        1e3 * timing.readout_left_s,
                        1e3 * timing.readout_right_s,
                        1e3 * readout_sigma_s),
      text,
      args.out);
}

// The ball's tracks fitted by their epipolar distances (calib/temporal_calibration.h).
void CalibrateFromBall(const CalibrateTimeArgs& args, StereoSource& source, const StereoRig& rig) {
  TemporalCalibrationOptions options = args.options;
  options.readout_left_s = rig.timing().readout_left_s;
  options.readout_right_s = rig.timing().readout_right_s;
  options.clock_drift_ppm = rig.timing().clock_drift_ppm;
  const BallTimeTracks tracks = MeasureBallTimeTracks(source, rig);
  const TemporalCalibrationResult r = CalibrateTime(rig, tracks.left, tracks.right, options);
  if (!r.success) {
    throw Error(
        fmt::format("calibrate-time: {} (a moving ball in {} left and {} right of {} "
                    "frames); {} not written",
                    r.message,
                    tracks.found_left,
                    tracks.found_right,
                    tracks.frames,
                    args.out));
  }
  WriteAndReport(args,
                 rig,
                 r.timing,
                 r.offset_sigma_s,
                 r.readout_sigma_s,
                 r.drift_sigma_ppm,
                 {{"epipolar_rms_before_px", r.rms_before_px},
                  {"epipolar_rms_after_px", r.rms_after_px},
                  {"points", r.points},
                  {"frames", tracks.frames},
                  {"found_left", tracks.found_left},
                  {"found_right", tracks.found_right}},
                 fmt::format("epipolar RMS {:.3f} -> {:.3f} px over {} points of {} frames",
                             r.rms_before_px,
                             r.rms_after_px,
                             r.points,
                             tracks.frames));
}

// The pen tracked under trial timings, scored by how well the two cameras' band edges agree
// (pen/pen_time_calibration.h). The footage is held in memory for the trials.
void CalibrateFromPen(const CalibrateTimeArgs& args, StereoSource& source, const StereoRig& rig) {
  const PenDescription pen = args.pen.empty() ? PenDescription() : ReadPenFile(args.pen);
  std::vector<StereoFrame> frames;
  StereoFrame frame;
  while (source.Read(&frame)) frames.push_back(frame);
  PenTimeCalibrationOptions options;
  options.max_offset_s = args.options.max_offset_s;
  options.rolling = args.options.rolling;
  options.max_readout_s = args.options.max_readout_s;
  options.readout_s = rig.timing().readout_left_s;
  const PenTimeCalibrationResult r = CalibratePenTime(rig, pen, frames, options);
  if (!r.success) {
    throw Error(fmt::format("calibrate-time: {}; {} not written", r.message, args.out));
  }
  WriteAndReport(args,
                 rig,
                 r.timing,
                 r.offset_sigma_s,
                 r.readout_sigma_s,
                 0,
                 {{"disagreement_rms_before_mm", r.rms_before_mm},
                  {"disagreement_rms_after_mm", r.rms_after_mm},
                  {"found_before", r.frames_before},
                  {"found_after", r.frames_found},
                  {"frames", r.frames},
                  {"trials", r.trials}},
                 fmt::format("the pen found in {} -> {} of {} frames, the two cameras' "
                             "disagreement RMS {:.3f} -> {:.3f} mm ({} timings tracked)",
                             r.frames_before,
                             r.frames_found,
                             r.frames,
                             r.rms_before_mm,
                             r.rms_after_mm,
                             r.trials));
}

// The board's corners: with --rolling each camera's readout from how the moving board's image
// departs from a flat board's (calib/readout_calibration.h), then the offset from the corners'
// epipolar distances (calib/temporal_calibration.h) under those readouts.
void CalibrateFromBoard(const CalibrateTimeArgs& args, StereoSource& source, const StereoRig& rig) {
  BoardTimeTracks tracks(ParseBoardSpec(args.board));
  StereoFrame frame;
  while (source.Read(&frame)) tracks.Add(frame);
  const int found_left = static_cast<int>(tracks.Views(RigSide::kLeft).size());
  const int found_right = static_cast<int>(tracks.Views(RigSide::kRight).size());
  const std::string seen = fmt::format("the board {} found in {} left and {} right of {} frames",
                                       args.board,
                                       found_left,
                                       found_right,
                                       tracks.frames());
  TemporalCalibrationOptions options = args.options;
  options.rolling = false;
  options.readout_left_s = rig.timing().readout_left_s;
  options.readout_right_s = rig.timing().readout_right_s;
  options.clock_drift_ppm = rig.timing().clock_drift_ppm;
  nlohmann::json figures = {
      {"frames", tracks.frames()}, {"found_left", found_left}, {"found_right", found_right}};
  double readout_sigma_s = 0;
  if (args.options.rolling) {
    ReadoutCalibrationOptions readout_options;
    readout_options.max_readout_s = args.options.max_readout_s;
    for (const RigSide side : {RigSide::kLeft, RigSide::kRight}) {
      const char* name = side == RigSide::kLeft ? "left" : "right";
      const ReadoutCalibrationResult r = CalibrateReadout(rig.camera(side),
                                                          tracks.detector().CornerPositions(),
                                                          tracks.Views(side),
                                                          readout_options);
      if (!r.success) {
        throw Error(fmt::format("calibrate-time: the {} camera's readout: {} ({}); {} not written",
                                name,
                                r.message,
                                seen,
                                args.out));
      }
      (side == RigSide::kLeft ? options.readout_left_s : options.readout_right_s) = r.readout_s;
      readout_sigma_s = std::max(readout_sigma_s, r.sigma_s);
      figures[fmt::format("readout_{}_sigma_s", name)] = r.sigma_s;
      figures[fmt::format("board_rms_{}_global_px", name)] = r.rms_global_px;
      figures[fmt::format("board_rms_{}_px", name)] = r.rms_px;
    }
  }
  const TemporalCalibrationResult r =
      CalibrateTime(rig, tracks.Tracks(RigSide::kLeft), tracks.Tracks(RigSide::kRight), options);
  if (!r.success) {
    throw Error(fmt::format("calibrate-time: {} ({}); {} not written", r.message, seen, args.out));
  }
  figures["epipolar_rms_before_px"] = r.rms_before_px;
  figures["epipolar_rms_after_px"] = r.rms_after_px;
  figures["points"] = r.points;
  WriteAndReport(args,
                 rig,
                 r.timing,
                 r.offset_sigma_s,
                 readout_sigma_s,
                 r.drift_sigma_ppm,
                 figures,
                 fmt::format("epipolar RMS {:.3f} -> {:.3f} px over {} corner sightings; {}",
                             r.rms_before_px,
                             r.rms_after_px,
                             r.points,
                             seen));
}

void RunCalibrateTime(CalibrateTimeArgs args) {
  if (!args.input.empty()) {
    const std::filesystem::path input(args.input);
    if (args.rig.empty()) args.rig = (input / "rig.yaml").string();
    if (args.left.empty()) args.left = (input / "left").string();
    if (args.right.empty()) args.right = (input / "right").string();
    if (args.pen.empty() && args.pipeline == "pen" && std::filesystem::exists(input / "pen.yaml")) {
      args.pen = (input / "pen.yaml").string();
    }
  }
  if (args.rig.empty() || args.left.empty() || args.right.empty()) {
    throw UsageError("calibrate-time: give --input DIR, or --rig, --left and --right");
  }
  const StereoRig rig = ReadRig(args.rig);
  FrameSourceOptions source_options;
  source_options.fps = args.fps;
  source_options.deliver_unpaired = true;
  source_options.steady_times = true;
  std::unique_ptr<StereoSource> source = OpenStereoSource(args.left, args.right, source_options);
  if (args.pipeline == "pen" && args.options.drift) {
    throw UsageError(
        "calibrate-time: --drift is for --pipeline ball or board (the pen's calibration tracks "
        "the footage under one offset per trial)");
  }
  if (args.pipeline == "pen") {
    CalibrateFromPen(args, *source, rig);
  } else if (args.pipeline == "board") {
    CalibrateFromBoard(args, *source, rig);
  } else {
    CalibrateFromBall(args, *source, rig);
  }
}

}  // namespace

void AddCalibrateTimeCommand(CLI::App& app) {
  auto args = std::make_shared<CalibrateTimeArgs>();
  CLI::App* command = app.add_subcommand(
      "calibrate-time",
      "The right camera's time offset (and readout) from footage of something moving");
  command->add_option("--input", args->input, "Folder with rig.yaml, left/, right/");
  command->add_option("--rig", args->rig, "Rig file (default: DIR/rig.yaml)");
  command->add_option("--left", args->left, "Left frames (default: DIR/left)");
  command->add_option("--right", args->right, "Right frames (default: DIR/right)");
  command
      ->add_option("--pipeline",
                   args->pipeline,
                   "What the footage shows: ball (kicked), pen (writing on paper; the footage "
                   "is held in memory), board (waved in front of the rig; --rolling: each "
                   "camera's readout from it too)")
      ->check(CLI::IsMember({"ball", "pen", "board"}))
      ->capture_default_str();
  command->add_option("--pen", args->pen, "The pen's pen.yaml (default: DIR/pen.yaml if any)");
  command->add_option("--board", args->board, "The waved board (--pipeline board)")
      ->check(BoardValidator())
      ->capture_default_str();
  command->add_flag(
      "--rolling", args->options.rolling, "Also estimate the rolling-shutter readout");
  command->add_flag("--drift",
                    args->options.drift,
                    "Also estimate the right clock's drift (ppm; the offset grows with the stamps: "
                    "ball and board)");
  command
      ->add_option(
          "--max-offset-s", args->options.max_offset_s, "Search the offset within +-this (s)")
      ->check(CLI::Range(0.001, 0.5))
      ->capture_default_str();
  command
      ->add_option("--max-readout-s", args->options.max_readout_s, "Largest readout searched (s)")
      ->check(CLI::Range(0.001, 0.5))
      ->capture_default_str();
  command->add_option("--fps", args->fps, "Frame rate of image sequences without timestamps.csv")
      ->check(kPositive)
      ->capture_default_str();
  command->add_option("--out", args->out, "Rig file to write: the input rig with the timing")
      ->required();
  command->add_flag("--json", args->json, "Print the summary as JSON on stdout");
  command->callback([args] { RunCalibrateTime(*args); });
}

}  // namespace stereotrack::apps
