// The pen pipeline on one core, on the same 30 rendered frames of the pen scene (1280x720,
// default realism), played forwards and backwards so tracking never jumps:
//  - BM_ReadFrames: touching every byte of both frames once (the memory floor);
//  - BM_DefaultTracking: the default method, tracking around the prediction;
//  - BM_DefaultAcquisition: the default method searching the whole frame every time;
//  - BM_Baseline: the reference algorithm (full-frame remap, HSV, morphology, centroids).
// Run: build/bench/pen_bench. Compare ratios within one run (items/s = stereo pairs/s).

#include <benchmark/benchmark.h>

#include <memory>
#include <opencv2/core/utility.hpp>

#include "stereotrack/pen/pen_baseline.h"
#include "stereotrack/pen/pen_scene.h"
#include "stereotrack/pen/pen_tracker.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"

namespace stereotrack {
namespace {

const std::vector<StereoFrame>& Frames() {
  static const std::vector<StereoFrame> frames = [] {
    const sim::PenScene scene(
        sim::DefaultStereoRig(), sim::BuiltInHandwriting(), sim::PenSceneOptions());
    return sim::ForwardsAndBack(
        sim::RenderStereoSequence(
            sim::DefaultStereoRig(), [&](double t) { return scene.SceneAt(t); }, 30.0, 0, 30, 1),
        30.0);
  }();
  return frames;
}

void BM_ReadFrames(benchmark::State& state) {
  const std::vector<StereoFrame>& frames = Frames();
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ReadEveryByte(frames[i++ % frames.size()]));
  }
  state.SetItemsProcessed(state.iterations());
}

void RunPipeline(benchmark::State& state, PenPipeline& pipeline, bool reset_each_frame) {
  cv::setNumThreads(1);
  const std::vector<StereoFrame>& frames = Frames();
  size_t i = 0;
  int found = 0, acquired = 0;
  for (auto _ : state) {
    if (reset_each_frame) pipeline.Reset();
    // Times keep growing over repeats of the sequence, as a live stream's do.
    StereoFrame f = frames[i % frames.size()];
    f.time_s += (i / frames.size()) * frames.size() / 30.0;
    f.index = static_cast<int>(i++);
    const PenResult result = pipeline.Process(f);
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
BENCHMARK(BM_DefaultAcquisition);
BENCHMARK(BM_Baseline)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stereotrack

BENCHMARK_MAIN();
