// Rendering a 1280x720 stereo pair at 2x2 supersampling on one core (/1) and two (/2): adaptive
// supersampling (the default) against supersampling every pixel (the baseline), on the same scene
// in one process, for the pen scene (the figure: <= 100 ms per pair) and the calibration
// scene. Run: build/bench/render_bench --benchmark_repetitions=5. Compare ratios within one run.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <vector>

#include "stereotrack/pen/pen_scene.h"
#include "stereotrack/sim/calibration_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/renderer.h"

namespace stereotrack::sim {
namespace {

void RenderPair(benchmark::State& state, const SceneAt& scene_at, bool adaptive) {
  cv::setNumThreads(static_cast<int>(state.range(0)));
  const StereoRig rig = DefaultStereoRig();
  RenderOptions options;
  options.supersampling = 2;
  options.adaptive = adaptive;
  const Renderer left(rig.left(), options);
  const Renderer right(rig.right(), options);
  for (auto _ : state) {
    benchmark::DoNotOptimize(left.Render(scene_at, 1.0, Rigid3d(), 1).data);
    benchmark::DoNotOptimize(right.Render(scene_at, 1.0, rig.left_from_right(), 2).data);
  }
}

SceneAt PenSceneAt() {
  auto scene =
      std::make_shared<PenScene>(DefaultStereoRig(), BuiltInHandwriting(), PenSceneOptions());
  return [scene](double t) { return scene->SceneAt(t); };
}

SceneAt CalibrationSceneAt() {
  CalibrationSceneOptions options;
  options.frames = 1;
  auto scene = std::make_shared<CalibrationScene>(DefaultStereoRig(), options);
  return [scene](double) { return scene->SceneOf(0); };
}

void BM_PenPairFullSupersampling(benchmark::State& state) {
  RenderPair(state, PenSceneAt(), false);
}
void BM_PenPairAdaptive(benchmark::State& state) { RenderPair(state, PenSceneAt(), true); }
void BM_CalibrationPairFullSupersampling(benchmark::State& state) {
  RenderPair(state, CalibrationSceneAt(), false);
}
void BM_CalibrationPairAdaptive(benchmark::State& state) {
  RenderPair(state, CalibrationSceneAt(), true);
}

// One core: the CPU time of the benchmark's thread, which a shared machine's other load does
// not inflate the way it does wall time; two cores: wall time. With --benchmark_repetitions,
// the minimum is the figure least disturbed by that load.
double Minimum(const std::vector<double>& values) {
  return *std::min_element(values.begin(), values.end());
}

BENCHMARK(BM_PenPairFullSupersampling)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Minimum);
BENCHMARK(BM_PenPairFullSupersampling)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", Minimum);
BENCHMARK(BM_PenPairAdaptive)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Minimum);
BENCHMARK(BM_PenPairAdaptive)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", Minimum);
BENCHMARK(BM_CalibrationPairFullSupersampling)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Minimum);
BENCHMARK(BM_CalibrationPairFullSupersampling)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", Minimum);
BENCHMARK(BM_CalibrationPairAdaptive)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Minimum);
BENCHMARK(BM_CalibrationPairAdaptive)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", Minimum);

}  // namespace
}  // namespace stereotrack::sim

BENCHMARK_MAIN();
