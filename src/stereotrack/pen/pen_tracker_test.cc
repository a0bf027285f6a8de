// The pen pipeline on rendered scenes (default realism of `stereotrack simulate pen`): the
// figures the issue asks of the default method, and the baseline as the yardstick.

#include "stereotrack/pen/pen_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stereotrack/eval/evaluation.h"
#include "stereotrack/pen/pen_colour_tuning.h"
#include "stereotrack/pen/pen_pipeline.h"
#include "stereotrack/pen/pen_scene.h"
#include "stereotrack/pen/writing_surface.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"

namespace stereotrack {
namespace {

struct PenRun {
  ErrorStats tip_mm;
  ErrorStats altitude_deg;
  ErrorStats azimuth_deg;
  int truth_frames = 0;
  int found = 0;
  /// Frames reported found although the bands are not both in view.
  int false_reports = 0;
};

// Renders `frames` frames at 30 fps of the pen scene, the cameras exposing as `timing` says,
// and runs `method` over them, told the timing or not.
PenRun RunPen(const std::string& method,
              const sim::PenSceneOptions& options,
              int frames,
              int first_frame = 0,
              std::optional<PenDescription> description = std::nullopt,
              const RigTiming& timing = {},
              bool told = true) {
  StereoRig rig = sim::DefaultStereoRig();
  rig.set_timing(timing);
  const sim::PenScene scene(rig, sim::BuiltInHandwriting(), options);
  StereoRig tracker_rig = rig;
  if (!told) tracker_rig.set_timing(RigTiming());
  std::unique_ptr<PenPipeline> pipeline =
      CreatePenPipeline(method, tracker_rig, description.value_or(options.pen.Description()));
  WritingSurface surface;
  std::vector<HandwritingRow> rows;
  std::vector<sim::PenState> truth;
  const std::vector<StereoFrame> sequence = sim::RenderStereoSequence(
      rig, [&](double t) { return scene.SceneAt(t); }, 30.0, first_frame, frames, options.seed);
  for (const StereoFrame& stereo : sequence) {
    for (const HandwritingRow& row : surface.Add(pipeline->Process(stereo))) rows.push_back(row);
    truth.push_back(scene.StateAt(stereo.time_s));
  }
  for (const HandwritingRow& row : surface.Flush()) rows.push_back(row);
  PenRun run;
  std::vector<double> tip, altitude, azimuth;
  for (size_t i = 0; i < rows.size(); ++i) {
    const bool visible = scene.BandsInView(truth[i]);
    run.truth_frames += visible;
    if (!rows[i].pen.found) continue;
    if (!visible) {
      ++run.false_reports;
      continue;
    }
    ++run.found;
    tip.push_back((rows[i].pen.tip_mm - scene.RigFromDesk() * truth[i].tip_in_desk).norm());
    altitude.push_back(std::abs(rows[i].altitude_deg - truth[i].altitude_deg));
    azimuth.push_back(std::abs(std::remainder(rows[i].azimuth_deg - truth[i].azimuth_deg, 360.0)));
  }
  run.tip_mm = Summarise(tip);
  run.altitude_deg = Summarise(altitude);
  run.azimuth_deg = Summarise(azimuth);
  return run;
}

TEST(PenTracker, MeetsTheIssueFiguresOnHandwritingAt320mm) {
  sim::PenSceneOptions options;
  options.seed = 11;
  const PenRun run = RunPen("default", options, 30);
  ASSERT_EQ(run.truth_frames, 30);
  EXPECT_EQ(run.found, 30);
  EXPECT_LE(run.tip_mm.rms, 0.3);
  EXPECT_LE(run.tip_mm.p95, 0.6);
  EXPECT_LE(run.altitude_deg.rms, 1.0);
  EXPECT_LE(run.azimuth_deg.rms, 1.0);
  RecordProperty("tip_rms_mm", std::to_string(run.tip_mm.rms));
}

// Two cameras 12 ms apart, each reading its rows out over 20 ms (webcams): told the timing, the
// tracker moves each image's measurement, band edge by band edge, along that camera's image
// motion to the frame's time, and meets the synchronised rig's figures (the issue's 0.3 mm RMS,
// 0.6 mm p95) in every frame but the first, which it withholds: no image motion is known
// before a second frame. Not told, it is 1.6 mm off.
TEST(PenTracker, MovesEachImageToTheFramesTimeWhenTheCamerasDoNotExposeTogether) {
  sim::PenSceneOptions options;
  options.seed = 11;
  RigTiming timing;
  timing.time_offset_s = 0.012;
  timing.readout_left_s = timing.readout_right_s = 0.020;
  const PenRun told = RunPen("default", options, 30, 0, std::nullopt, timing, true);
  const PenRun blind = RunPen("default", options, 30, 0, std::nullopt, timing, false);
  RecordProperty("told_found", told.found);
  RecordProperty("told_tip_rms_mm", std::to_string(told.tip_mm.rms));
  RecordProperty("told_tip_p95_mm", std::to_string(told.tip_mm.p95));
  RecordProperty("blind_found", blind.found);
  RecordProperty("blind_tip_rms_mm", std::to_string(blind.tip_mm.rms));
  EXPECT_EQ(told.false_reports, 0);
  EXPECT_EQ(told.found, told.truth_frames - 1);
  EXPECT_LE(told.tip_mm.rms, 0.3);
  EXPECT_LE(told.tip_mm.p95, 0.6);
  EXPECT_GT(blind.tip_mm.rms, 1.0);
}

TEST(PenTracker, HoldsTheTipAtTheNearAndFarEndsOfTheRange) {
  for (double distance : {250.0, 400.0}) {
    sim::PenSceneOptions options;
    options.distance_mm = distance;
    options.seed = 12;
    const PenRun run = RunPen("default", options, 15, 40);
    EXPECT_EQ(run.found, run.truth_frames) << distance;
    EXPECT_LE(run.tip_mm.rms, 0.3) << distance;
    EXPECT_LE(run.tip_mm.max, 0.6) << distance;
  }
}

TEST(PenTracker, SameColouredDistractorsDoNotCaptureTheTrack) {
  sim::PenSceneOptions options;
  options.distractors = 4;  // green, yellow, red and blue patches beside the writing
  options.clutter = 10;     // boxes, balls and rods behind the sheet, half green or yellow
  options.seed = 13;
  const PenRun run = RunPen("default", options, 20, 90);
  EXPECT_EQ(run.found, run.truth_frames);
  EXPECT_LE(run.tip_mm.max, 0.6);
}

TEST(PenBaseline, IsTheReferenceAlgorithmAndFarLessAccurate) {
  sim::PenSceneOptions options;
  options.seed = 11;
  const PenRun baseline = RunPen("baseline", options, 10);
  const PenRun ours = RunPen("default", options, 10);
  EXPECT_EQ(baseline.found, 10);
  // The reference reports about 1 mm; its centroid-and-disparity steps give that here too.
  EXPECT_GT(baseline.tip_mm.rms, 0.5);
  EXPECT_LT(baseline.tip_mm.rms, 5.0);
  EXPECT_LT(ours.tip_mm.rms, baseline.tip_mm.rms / 5);
}

TEST(PenColourTuning, LearnsTapeColoursTheReferenceRuleMisses) {
  // Orange tape (hue about 15, outside the reference's yellow 20..30) and a teal green.
  sim::PenSceneOptions options;
  options.pen.yellow = sim::Colour(0.10f, 0.50f, 0.90f);
  options.pen.green = sim::Colour(0.45f, 0.60f, 0.10f);
  options.seed = 14;
  const PenRun untuned = RunPen("default", options, 6);
  EXPECT_EQ(untuned.found, 0);
  const StereoRig rig = sim::DefaultStereoRig();
  const sim::PenScene scene(rig, sim::BuiltInHandwriting(), options);
  const std::vector<StereoFrame> frames = sim::RenderStereoSequence(
      rig, [&](double t) { return scene.SceneAt(t); }, 30.0, 100, 4, options.seed);
  const PenColourTuning tuning = TunePenColours(rig, options.pen.Description(), frames);
  EXPECT_EQ(tuning.frames_used, 4);
  EXPECT_LT(tuning.pen.yellow.min[0], 20);
  // The learned boxes find the pen in other frames, as accurately as the reference colours do.
  const PenRun tuned = RunPen("default", options, 10, 0, tuning.pen);
  EXPECT_EQ(tuned.found, 10);
  EXPECT_LE(tuned.tip_mm.rms, 0.3);
}

TEST(PenTracker, NothingIsReportedWhileThePenIsGoneAndItIsFoundAgain) {
  const StereoRig rig = sim::DefaultStereoRig();
  sim::PenSceneOptions options;
  options.seed = 15;
  const sim::PenScene scene(rig, sim::BuiltInHandwriting(), options);
  // Frames 4..6 show the desk without the pen (taken out of view).
  auto scene_at = [&](double t) {
    const sim::Scene full = scene.SceneAt(t);
    const int frame = static_cast<int>(std::lround(t * 30));
    if (frame < 4 || frame > 6) return full;
    sim::Scene empty;
    empty.lighting = full.lighting;
    empty.background = full.background;
    for (const sim::Object& object : full.objects()) {
      if (object.name.rfind("pen", 0) != 0) empty.Add(object);
    }
    return empty;
  };
  const std::vector<StereoFrame> frames =
      sim::RenderStereoSequence(rig, scene_at, 30.0, 0, 11, options.seed);
  PenTracker tracker(rig, options.pen.Description());
  for (const StereoFrame& frame : frames) {
    const PenResult result = tracker.Process(frame);
    if (frame.index >= 4 && frame.index <= 6) {
      EXPECT_FALSE(result.found) << frame.index;
      continue;
    }
    ASSERT_TRUE(result.found) << frame.index;
    const Eigen::Vector3d truth = scene.RigFromDesk() * scene.StateAt(frame.time_s).tip_in_desk;
    EXPECT_LT((result.tip_mm - truth).norm(), 0.6) << frame.index;
    if (frame.index == 7) {
      EXPECT_TRUE(result.acquired);
    }
  }
}

TEST(PenTracker, BadFramesAreNotFoundWithAReason) {
  const StereoRig rig = sim::DefaultStereoRig();
  PenTracker tracker(rig, PenDescription());
  StereoFrame frame;
  frame.left = cv::Mat(720, 1280, CV_8UC3, cv::Scalar(200, 205, 210));
  PenResult result = tracker.Process(frame);
  EXPECT_FALSE(result.found);
  EXPECT_EQ(result.message, "missing right frame");
  frame.right = cv::Mat(480, 640, CV_8UC3, cv::Scalar(200, 205, 210));
  result = tracker.Process(frame);
  EXPECT_FALSE(result.found);
  EXPECT_NE(result.message.find("640x480"), std::string::npos);
  // An empty desk: nothing found, nothing reported.
  frame.right = frame.left.clone();
  cv::randn(frame.left, cv::Scalar(200, 205, 210), cv::Scalar(3, 3, 3));
  result = tracker.Process(frame);
  EXPECT_FALSE(result.found);
  EXPECT_EQ(result.message, "pen not found");
}

}  // namespace
}  // namespace stereotrack
