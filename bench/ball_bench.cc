// The ball pipeline on one core, on one rendered shot of the ball scene (1280x720 ZED-like rig,
// 60 fps, default realism): each iteration runs a fresh pipeline over the whole shot (it learns
// its background again), and the manual time counts only the frames of one kind:
//  - BM_ReadFrames: touching every byte of both frames once (the memory floor);
//  - BM_DefaultTracking: the default method on frames where it tracks (window + epipolar band);
//  - BM_DefaultAcquisition: the default method on frames where it searches the whole frame;
//  - BM_Baseline: the reference algorithm on every frame (remap, equalise, YCrCb, Hough);
//  - BM_MeasureBall/0 and /1: the detector on the ball's window of every in-flight frame
//    against the first frame as background, without and with skipping the outline points on
//    the background's own edges.
// Run: build/bench/ball_bench. Compare ratios within one run (items/s = stereo pairs/s).

#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <opencv2/core/utility.hpp>

#include "stereotrack/ball/ball_detector.h"
#include "stereotrack/ball/ball_pipeline.h"
#include "stereotrack/ball/ball_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"

namespace stereotrack {
namespace {

struct Shot {
  StereoRig rig = sim::ZedLikeRig();
  GoalDescription goal;
  std::vector<StereoFrame> frames;
};

const Shot& RenderedShot() {
  static const Shot shot = [] {
    Shot s;
    sim::BallSceneOptions options;
    options.shots = 1;
    options.rest_s = 0.1;
    options.gap_s = 0.1;
    const sim::BallScene scene(options, s.rig);
    s.goal.goal_from_rig = scene.GoalFromRig();
    s.frames = sim::RenderStereoSequence(
        s.rig,
        [&](double t) { return scene.SceneAt(t); },
        60.0,
        0,
        static_cast<int>(scene.Duration() * 60),
        1);
    return s;
  }();
  return shot;
}

enum class Count { kTracking, kAcquisition, kAll };

void RunShot(benchmark::State& state, const std::string& method, Count count) {
  cv::setNumThreads(1);
  const Shot& shot = RenderedShot();
  int64_t items = 0;
  for (auto _ : state) {
    std::unique_ptr<BallPipeline> pipeline = CreateBallPipeline(method, shot.rig, shot.goal);
    double seconds = 0;
    for (const StereoFrame& frame : shot.frames) {
      const auto start = std::chrono::steady_clock::now();
      const BallResult result = pipeline->Process(frame);
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const bool counted = count == Count::kAll ||
                           (count == Count::kTracking && result.tracking && !result.acquiring) ||
                           (count == Count::kAcquisition && result.acquiring);
      if (!counted) continue;
      seconds += elapsed;
      ++items;
    }
    state.SetIterationTime(seconds);
  }
  state.SetItemsProcessed(items);
}

void BM_ReadFrames(benchmark::State& state) {
  const std::vector<StereoFrame>& frames = RenderedShot().frames;
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ReadEveryByte(frames[i++ % frames.size()]));
  state.SetItemsProcessed(state.iterations());
}
void BM_DefaultTracking(benchmark::State& state) { RunShot(state, "default", Count::kTracking); }
void BM_DefaultAcquisition(benchmark::State& state) {
  RunShot(state, "default", Count::kAcquisition);
}
void BM_Baseline(benchmark::State& state) { RunShot(state, "baseline", Count::kAll); }

void BM_MeasureBall(benchmark::State& state) {
  cv::setNumThreads(1);
  const Shot& shot = RenderedShot();
  const cv::Mat& background = shot.frames.front().left;
  // The windows where a whole-frame search finds the ball, as the tracker would search them
  // (the same windows for both settings).
  std::vector<std::pair<const cv::Mat*, cv::Rect>> windows;
  const cv::Rect whole(0, 0, background.cols, background.rows);
  BallDetectorOptions options;
  options.skip_background_edges = false;
  for (const StereoFrame& frame : shot.frames) {
    for (const BallBlob& blob :
         FindBalls(frame.left, background, shot.rig.left(), whole, options)) {
      const cv::Rect grown(
          blob.box.x - 20, blob.box.y - 20, blob.box.width + 40, blob.box.height + 40);
      windows.emplace_back(&frame.left, grown & whole);
    }
  }
  options.skip_background_edges = state.range(0) != 0;
  size_t i = 0;
  for (auto _ : state) {
    const auto& [image, window] = windows[i++ % windows.size()];
    benchmark::DoNotOptimize(FindBalls(*image, background, shot.rig.left(), window, options));
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_ReadFrames);
BENCHMARK(BM_DefaultTracking)->UseManualTime();
BENCHMARK(BM_DefaultAcquisition)->UseManualTime();
BENCHMARK(BM_Baseline)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeasureBall)->Arg(0)->Arg(1);

}  // namespace
}  // namespace stereotrack

BENCHMARK_MAIN();
