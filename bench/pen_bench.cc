// The pen pipeline on one core, on the same 30 rendered frames of the pen scene (1280x720,
// default realism), played forwards and backwards so tracking never jumps:
//  - BM_ReadFrames: touching every byte of both frames once (the memory floor);
//  - BM_DefaultTracking: the default method, tracking around the prediction;
//  - BM_DefaultTrackingWebcams: the same on frames of two webcams (the right 12 ms late, 20 ms
//    rolling readouts), the tracker told the timing: what moving each image to the frame's
//    time costs (the same scene rendered so);
//  - BM_DefaultTrackingWithHealth, BM_DefaultTrackingSelfCalibrating: tracking with what
//    `stereotrack pen` adds per frame: the rig health (epipolar and band spacing), and
//    --self-calibrate (the true rig, so refits and no change);
//  - BM_DefaultAcquisition: the default method searching the whole frame every time;
//  - BM_Baseline: the reference algorithm (full-frame remap, HSV, morphology, centroids).
// Run: build/bench/pen_bench. Compare ratios within one run (items/s = stereo pairs/s).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <opencv2/core/utility.hpp>

#include "stereotrack/core/epipolar_health.h"
#include "stereotrack/pen/band_spacing_health.h"
#include "stereotrack/pen/pen_baseline.h"
#include "stereotrack/pen/pen_scene.h"
#include "stereotrack/pen/pen_self_calibration.h"
#include "stereotrack/pen/pen_tracker.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"

namespace stereotrack {
namespace {

// Two webcams: the right 12 ms late, each reading its rows out over 20 ms.
RigTiming Webcams() {
  RigTiming timing;
  timing.time_offset_s = 0.012;
  timing.readout_left_s = timing.readout_right_s = 0.020;
  return timing;
}

StereoRig RigWith(const RigTiming& timing) {
  StereoRig rig = sim::DefaultStereoRig();
  rig.set_timing(timing);
  return rig;
}

std::vector<StereoFrame> Render(const RigTiming& timing, int frames) {
  const StereoRig rig = RigWith(timing);
  const sim::PenScene scene(rig, sim::BuiltInHandwriting(), sim::PenSceneOptions());
  return sim::RenderStereoSequence(
      rig, [&](double t) { return scene.SceneAt(t); }, 30.0, 0, frames, 1);
}

// 30 frames played forwards and back; the webcams' 60 forwards only (played back, a late
// camera would be an early one): one acquisition in 60 frames either way.
const std::vector<StereoFrame>& Frames(bool webcams = false) {
  static const std::vector<StereoFrame> synchronised =
      sim::ForwardsAndBack(Render(RigTiming(), 30), 30.0);
  static const std::vector<StereoFrame> unsynchronised = Render(Webcams(), 60);
  return webcams ? unsynchronised : synchronised;
}

void BM_ReadFrames(benchmark::State& state) {
  const std::vector<StereoFrame>& frames = Frames();
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ReadEveryByte(frames[i++ % frames.size()]));
  }
  state.SetItemsProcessed(state.iterations());
}

// `after`: what the command does with each result besides writing it (health, self-calibration).
void RunPipeline(benchmark::State& state,
                 PenPipeline& pipeline,
                 bool reset_each_frame,
                 bool webcams = false,
                 const std::function<void(const PenResult&)>& after = nullptr) {
  cv::setNumThreads(1);
  const std::vector<StereoFrame>& frames = Frames(webcams);
  size_t i = 0;
  int found = 0, acquired = 0;
  for (auto _ : state) {
    if (reset_each_frame) pipeline.Reset();
    // Times keep growing over repeats of the sequence, as a live stream's do.
    StereoFrame f = frames[i % frames.size()];
    f.Restamp(f.time_s + (i / frames.size()) * frames.size() / 30.0);
    f.index = static_cast<int>(i++);
    const PenResult result = pipeline.Process(f);
    if (after) after(result);
    found += result.found;
    acquired += result.acquired;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["found"] = static_cast<double>(found) / state.iterations();
  state.counters["acquired"] = static_cast<double>(acquired) / state.iterations();
}

void BM_DefaultTracking(benchmark::State& state) {
  PenTracker tracker(sim::DefaultStereoRig(), PenDescription());
  RunPipeline(state, tracker, false);
}
void BM_DefaultTrackingWebcams(benchmark::State& state) {
  PenTracker tracker(RigWith(Webcams()), PenDescription());
  RunPipeline(state, tracker, false, true);
}
void BM_DefaultTrackingWithHealth(benchmark::State& state) {
  const StereoRig rig = sim::DefaultStereoRig();
  PenTracker tracker(rig, PenDescription());
  EpipolarHealth health(rig);
  BandSpacingHealth spacing(rig, PenDescription());
  RunPipeline(state, tracker, false, false, [&](const PenResult& result) {
    if (!result.measured_in_both) return;
    health.Add(result.tip_px_by_view[0], result.tip_px_by_view[1]);
    spacing.Add(result);
  });
}
void BM_DefaultTrackingSelfCalibrating(benchmark::State& state) {
  const StereoRig rig = sim::DefaultStereoRig();
  PenTracker tracker(rig, PenDescription());
  PenSelfCalibration self_calibration{PenDescription()};
  int updates = 0;
  double largest_turn_deg = 0;
  RunPipeline(state, tracker, false, false, [&](const PenResult& result) {
    if (const std::optional<RigUpdate> update = self_calibration.Observe(result, rig)) {
      ++updates;
      largest_turn_deg = std::max(largest_turn_deg, update->turn_deg);
    }
  });
  // The rig is the true one: a change would be a false move.
  state.counters["updates"] = updates;
  state.counters["largest_turn_deg"] = largest_turn_deg;
}
void BM_DefaultAcquisition(benchmark::State& state) {
  PenTracker tracker(sim::DefaultStereoRig(), PenDescription());
  RunPipeline(state, tracker, true);
}
void BM_Baseline(benchmark::State& state) {
  PenBaseline baseline(sim::DefaultStereoRig(), PenDescription());
  RunPipeline(state, baseline, false);
}

BENCHMARK(BM_ReadFrames);
BENCHMARK(BM_DefaultTracking);
BENCHMARK(BM_DefaultTrackingWebcams);
BENCHMARK(BM_DefaultTrackingWithHealth);
BENCHMARK(BM_DefaultTrackingSelfCalibrating);
BENCHMARK(BM_DefaultAcquisition);
BENCHMARK(BM_Baseline)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stereotrack

BENCHMARK_MAIN();
