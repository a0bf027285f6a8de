// The marker pen pipeline on rendered frames (`stereotrack simulate markerpen`, one 1920x1200
// camera, the true marker layout given): the static and free-motion figures for the
// default method, the baseline beside it, and bad input.

#include "stereotrack/pipeline/markerpen_pipeline.h"

#include <gtest/gtest.h>

#include <iostream>

#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/markerpen_scene.h"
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

PenRun RunMarkerPen(const std::string& method,
                    const sim::MarkerPenSceneOptions& options,
                    int frames) {
  const Camera camera = sim::MarkerPenCamera();
  const sim::MarkerPenScene scene(camera, options);
  std::unique_ptr<MarkerPenPipeline> pipeline =
      CreateMarkerPenPipeline(method, camera, scene.glued().Model());
  const sim::Renderer renderer(camera, sim::RenderOptions());
  std::vector<Eigen::Vector3d> errors;
  double rotation = 0;
  PenRun run;
  for (int f = 0; f < frames; ++f) {
    Frame frame;
    frame.index = f;
    frame.time_s = f / 30.0;
    frame.image = renderer.Render(
        [&](double t) { return scene.SceneAt(t); }, frame.time_s, {}, Random::Mix(options.seed, f));
    const MarkerPenResult r = pipeline->Process(frame);
    if (!r.found) continue;
    ++run.found;
    const Rigid3d truth = scene.CamFromPen(frame.time_s);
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
  std::cout << method << " " << options.motion << " at " << options.distance_mm << " mm, light "
            << options.light << ": found " << run.found << " of " << frames << ", tip bias "
            << run.tip_bias.transpose() << " mm, std " << run.tip_std.transpose() << " mm, RMS "
            << run.tip_rms << " mm, rotation RMS " << run.rotation_rms_deg << " deg\n";
  return run;
}

TEST(MarkerPenPipeline, StaticPenAtSixtyCentimetres) {
  sim::MarkerPenSceneOptions options;
  options.motion = "static";
  options.distance_mm = 600;
  const PenRun d = RunMarkerPen("default", options, 12);
  RunMarkerPen("baseline", options, 12);
  ASSERT_EQ(d.found, 12);
  // Issue targets: std <= 0.05 mm per axis, bias <= 0.2 mm.
  EXPECT_LE(d.tip_std.maxCoeff(), 0.05);
  EXPECT_LE(d.tip_bias.norm(), 0.2);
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
  model.ids[1] = model.ids[0];
  EXPECT_THROW(CreateMarkerPenPipeline("default", camera, model), Error);
}

}  // namespace
}  // namespace stereotrack
