// The marker pen pipeline on rendered frames (`stereotrack simulate markerpen`, one 1920x1200
// camera, the true marker layout given): the static and free-motion figures for the
// default method, the baseline beside it, two cameras against one, and bad input.

#include "stereotrack/markerpen/markerpen_pipeline.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <iostream>
#include <tuple>

#include "stereotrack/markerpen/markerpen_rig_tracker.h"
#include "stereotrack/markerpen/markerpen_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/renderer.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

struct PenRun {
  int found = 0;
  /// Tip: per-axis mean error (bias) and standard deviation (mm); RMS of the 3D error (mm).
  Eigen::Vector3d tip_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_std = Eigen::Vector3d::Zero();
  double tip_rms = 0;
  double rotation_rms_deg = 0;
};

// The figures of `results` against the scene's truth, printed under `label`.
PenRun Score(const std::string& label,
             const sim::MarkerPenScene& scene,
             const sim::MarkerPenSceneOptions& options,
             const std::vector<MarkerPenResult>& results) {
  std::vector<Eigen::Vector3d> errors;
  double rotation = 0;
  PenRun run;
  for (const MarkerPenResult& r : results) {
    if (!r.found) continue;
    ++run.found;
    const Rigid3d truth = scene.CamFromPen(r.time_s);
    errors.push_back(r.tip_mm - truth * scene.glued().tip_mm);
    rotation += std::pow(r.cam_from_pen.rotation.angularDistance(truth.rotation) * 180 / M_PI, 2);
  }
  if (errors.empty()) return run;
  for (const Eigen::Vector3d& e : errors) run.tip_bias += e / errors.size();
  for (const Eigen::Vector3d& e : errors) {
    run.tip_std += (e - run.tip_bias).cwiseAbs2() / errors.size();
    run.tip_rms += e.squaredNorm() / errors.size();
  }
  run.tip_std = run.tip_std.cwiseSqrt();
  run.tip_rms = std::sqrt(run.tip_rms);
  run.rotation_rms_deg = std::sqrt(rotation / errors.size());
  std::cout << label << " " << options.motion << " at " << options.distance_mm << " mm, light "
            << options.light << ": found " << run.found << " of " << results.size() << ", tip bias "
            << run.tip_bias.transpose() << " mm, std " << run.tip_std.transpose() << " mm, RMS "
            << run.tip_rms << " mm, rotation RMS " << run.rotation_rms_deg << " deg\n";
  return run;
}

// Frame f of a camera of the scene, `cam_from_reference` away from the scene's camera.
Frame RenderFrame(const sim::MarkerPenScene& scene,
                  const sim::Renderer& renderer,
                  const Rigid3d& reference_from_cam,
                  uint64_t seed,
                  int f) {
  Frame frame;
  frame.index = f;
  frame.time_s = f / 30.0;
  frame.image = renderer.Render([&](double t) { return scene.SceneAt(t); },
                                frame.time_s,
                                reference_from_cam,
                                Random::Mix(seed, f));
  return frame;
}

// `frames` frames of the scene through `method` with `tracker_options`; the camera reads its
// rows out over `readout_s` (0: a global shutter).
PenRun RunMarkerPen(const std::string& method,
                    const sim::MarkerPenSceneOptions& options,
                    int frames,
                    double readout_s = 0,
                    const MarkerPenOptions& tracker_options = {}) {
  const Camera camera = sim::MarkerPenCamera();
  const sim::MarkerPenScene scene(camera, options);
  std::unique_ptr<MarkerPenPipeline> pipeline =
      CreateMarkerPenPipeline(method, camera, scene.glued().Model(), tracker_options);
  sim::RenderOptions render;
  render.readout_s = readout_s;
  const sim::Renderer renderer(camera, render);
  std::vector<MarkerPenResult> results;
  for (int f = 0; f < frames; ++f) {
    results.push_back(pipeline->Process(RenderFrame(scene, renderer, {}, options.seed, f)));
  }
  return Score(method, scene, options, results);
}

// The rig tracker with the scene's camera and a second one `baseline_mm` to its right turned
// in towards the pen (as `simulate markerpen --stereo-baseline-mm` places it); beside it, the
// same tracker on the first camera's frames alone. Returns {one camera, two}.
std::pair<PenRun, PenRun> RunRig(const sim::MarkerPenSceneOptions& options,
                                 double baseline_mm,
                                 int frames) {
  const Camera camera = sim::MarkerPenCamera();
  const sim::MarkerPenScene scene(camera, options);
  const Rigid3d left_from_right = sim::SecondCameraLeftFromRight(baseline_mm, options.distance_mm);
  MarkerPenRigTracker mono({camera}, {Rigid3d()}, scene.glued().Model(), {});
  MarkerPenRigTracker stereo(
      {camera, camera}, {Rigid3d(), left_from_right.Inverse()}, scene.glued().Model(), {});
  const sim::Renderer renderer(camera, sim::RenderOptions());
  std::vector<MarkerPenResult> one, two;
  for (int f = 0; f < frames; ++f) {
    const Frame left = RenderFrame(scene, renderer, {}, options.seed, f);
    const Frame right = RenderFrame(scene, renderer, left_from_right, options.seed + 1, f);
    one.push_back(mono.Process({left}));
    two.push_back(stereo.Process({left, right}));
  }
  return {Score("one camera", scene, options, one), Score("two cameras", scene, options, two)};
}

TEST(MarkerPenPipeline, StaticPenAtSixtyCentimetres) {
  sim::MarkerPenSceneOptions options;
  options.motion = "static";
  options.distance_mm = 600;
  const PenRun d = RunMarkerPen("default", options, 12);
  const PenRun baseline = RunMarkerPen("baseline", options, 12);
  const PenRun approximate = RunMarkerPen("baseline-ape", options, 12);
  ASSERT_EQ(d.found, 12);
  // Issue targets: std <= 0.05 mm per axis, bias <= 0.2 mm.
  EXPECT_LE(d.tip_std.maxCoeff(), 0.05);
  EXPECT_LE(d.tip_bias.norm(), 0.2);
  // The reference's dense refinement earns its place in the baseline (1.7 mm -> 0.4 mm).
  ASSERT_EQ(baseline.found, 12);
  EXPECT_LT(baseline.tip_rms, 0.5 * approximate.tip_rms);
  EXPECT_LT(baseline.rotation_rms_deg, approximate.rotation_rms_deg);
}

// The static targets kept with the hand round the shaft (seeds 1-4 x 20 frames, CLI:
// std at most 0.047 mm per axis, bias 0.025-0.121 mm; without the hand 0.028 mm, 0.019-0.135
// mm). The hand of a still pen covers no marker in these seeds, only the shaft below the body.
TEST(MarkerPenPipeline, StaticPenInAHandAtSixtyCentimetres) {
  sim::MarkerPenSceneOptions options;
  options.motion = "static";
  options.hand = true;
  for (const int seed : {1, 3}) {
    options.seed = seed;
    const PenRun d = RunMarkerPen("default", options, 12);
    ASSERT_EQ(d.found, 12);
    EXPECT_LE(d.tip_std.maxCoeff(), 0.05);
    EXPECT_LE(d.tip_bias.norm(), 0.2);
  }
}

TEST(MarkerPenPipeline, StaticPenAtOneMetreInDimLight) {
  sim::MarkerPenSceneOptions options;
  options.motion = "static";
  options.distance_mm = 1000;
  options.light = 0.4;
  const PenRun d = RunMarkerPen("default", options, 12);
  RunMarkerPen("baseline", options, 12);
  ASSERT_EQ(d.found, 12);
  // Issue target: std <= 0.2 mm per axis (the reference's worst case 0.475 / 0.189 / 0.446).
  EXPECT_LE(d.tip_std.maxCoeff(), 0.2);
}

TEST(MarkerPenPipeline, FreeMotion) {
  sim::MarkerPenSceneOptions options;
  options.motion = "free";
  const PenRun d = RunMarkerPen("default", options, 15);
  RunMarkerPen("baseline", options, 15);
  ASSERT_GE(d.found, 14);
  // Issue targets: tip RMS <= 0.5 mm, rotation RMS <= 0.1 degrees.
  EXPECT_LE(d.tip_rms, 0.5);
  EXPECT_LE(d.rotation_rms_deg, 0.1);
}

// A rolling shutter reading the 1200 rows out over 30 ms (the case): told the readout,
// the tracker moves each corner back along its own image motion to the frame's time and meets
// the free-motion targets as a global shutter does, in every frame but the first (withheld: no
// motion yet); not told, the tip is 2 mm off.
TEST(MarkerPenPipeline, FreeMotionWithARollingShutter) {
  sim::MarkerPenSceneOptions options;
  options.motion = "free";
  MarkerPenOptions told_options;
  told_options.readout_s = 0.030;
  const PenRun told = RunMarkerPen("default", options, 15, 0.030, told_options);
  const PenRun blind = RunMarkerPen("default", options, 15, 0.030);
  ASSERT_EQ(told.found, 14);
  EXPECT_LE(told.tip_rms, 0.5);
  EXPECT_LE(told.rotation_rms_deg, 0.1);
  EXPECT_GT(blind.tip_rms, 1.0);
  EXPECT_GT(blind.rotation_rms_deg, 0.2);
}

// One camera at 1 m (markers 20-28 px a side): the targets, 0.1 degrees and 0.5 mm,
// met with each border line fitted to its pixels as a blurred step, missed with the line
// through the gradient's peaks (seeds 1-6, 30 frames each: 0.073-0.095 against 0.102-0.115
// degrees, tip 0.27-0.37 against 0.40-0.44 mm).
TEST(MarkerPenPipeline, FreeMotionAtOneMetreWithOneCamera) {
  sim::MarkerPenSceneOptions options;
  options.motion = "free";
  options.distance_mm = 1000;
  MarkerPenOptions peaks;
  peaks.step_edges = false;
  for (const int seed : {2, 5}) {
    options.seed = seed;
    const PenRun step = RunMarkerPen("default", options, 30);
    const PenRun peak = RunMarkerPen("default", options, 30, 0, peaks);
    ASSERT_EQ(step.found, 30);
    EXPECT_LE(step.rotation_rms_deg, 0.1);
    EXPECT_LE(step.tip_rms, 0.5);
    EXPECT_LT(step.rotation_rms_deg, peak.rotation_rms_deg);
    EXPECT_LT(step.tip_rms, peak.tip_rms);
  }
}

TEST(MarkerPenPipeline, TwoCamerasAtOneMetre) {
  // The pen's turn about axes across the view is the weakly seen one; a second camera 250 mm
  // to the side sees it as a shift.
  sim::MarkerPenSceneOptions options;
  options.motion = "free";
  options.distance_mm = 1000;
  const auto [one, two] = RunRig(options, 250, 12);
  ASSERT_EQ(two.found, 12);
  // The two-camera targets (measured 0.035 degrees, 0.12 mm).
  EXPECT_LE(two.rotation_rms_deg, 0.05);
  EXPECT_LE(two.tip_rms, 0.25);
  EXPECT_LT(two.rotation_rms_deg, one.rotation_rms_deg);
  EXPECT_LT(two.tip_rms, one.tip_rms);
}

// Acquisition (every frame searched whole) thresholds the frame at one size (7 px) before
// OpenCV's three: in a near, a far and dim, and a held pen, it finds the pen in the same
// frames, as well, at a third of the cost (`markerpen_bench`, BM_DefaultAcquisition*).
TEST(MarkerPenPipeline, AcquisitionAtOneThresholdSizeFindsWhatThreeFind) {
  const Camera camera = sim::MarkerPenCamera();
  const sim::Renderer renderer(camera, sim::RenderOptions());
  MarkerPenOptions three;
  three.acquisition_threshold_px = 0;
  for (const auto& [distance_mm, light, hand, seed] :
       std::vector<std::tuple<double, double, bool, int>>{
           {350, 1.0, false, 1}, {1000, 0.4, false, 4}, {600, 1.0, true, 5}}) {
    sim::MarkerPenSceneOptions options;
    options.distance_mm = distance_mm;
    options.light = light;
    options.hand = hand;
    options.seed = seed;
    const sim::MarkerPenScene scene(camera, options);
    std::vector<Frame> frames;
    for (int f = 0; f < 8; ++f) frames.push_back(RenderFrame(scene, renderer, {}, seed, f));
    PenRun runs[2];
    for (int k = 0; k < 2; ++k) {
      std::unique_ptr<MarkerPenPipeline> pipeline = CreateMarkerPenPipeline(
          "default", camera, scene.glued().Model(), k == 0 ? MarkerPenOptions() : three);
      std::vector<MarkerPenResult> results;
      for (const Frame& frame : frames) {
        pipeline->Reset();
        results.push_back(pipeline->Process(frame));
      }
      runs[k] =
          Score(k == 0 ? "acquired at one size" : "acquired at three", scene, options, results);
    }
    EXPECT_EQ(runs[0].found, runs[1].found);
    EXPECT_LE(runs[0].tip_rms, 1.25 * runs[1].tip_rms);
    EXPECT_LE(runs[0].rotation_rms_deg, 1.25 * runs[1].rotation_rms_deg);
  }
}

TEST(MarkerPenPipeline, BadInput) {
  const Camera camera = sim::MarkerPenCamera();
  const sim::MarkerPenScene scene(camera, sim::MarkerPenSceneOptions());
  MarkerPenModel model = scene.glued().Model();
  for (const std::string method : {"default", "baseline"}) {
    std::unique_ptr<MarkerPenPipeline> pipeline = CreateMarkerPenPipeline(method, camera, model);
    Frame small;
    small.image = cv::Mat(480, 640, CV_8UC1, cv::Scalar(128));
    EXPECT_THROW(pipeline->Process(small), Error);
    Frame empty;
    empty.image = cv::Mat(camera.size(), CV_8UC1, cv::Scalar(128));
    const MarkerPenResult r = pipeline->Process(empty);
    EXPECT_FALSE(r.found);
    EXPECT_FALSE(r.message.empty());
  }
  // A marker glued over another, 5 mm along its side: named, both.
  MarkerPenModel overlapping = model;
  const Eigen::Vector3d along = 5 * (model.corners[0][1] - model.corners[0][0]).normalized();
  for (int c = 0; c < 4; ++c) overlapping.corners[1][c] = model.corners[0][c] + along;
  try {
    CreateMarkerPenPipeline("default", camera, overlapping);
    ADD_FAILURE() << "overlapping markers accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  fmt::format("markers {} and {} overlap", model.ids[0], model.ids[1])),
              std::string::npos)
        << e.what();
  }
  model.ids[1] = model.ids[0];
  EXPECT_THROW(CreateMarkerPenPipeline("default", camera, model), Error);
}

}  // namespace
}  // namespace stereotrack
