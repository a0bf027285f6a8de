// Rendering a 1280x720 stereo pair of the calibration scene (board and textured wall) at 2x2
// supersampling on one core: adaptive supersampling (the default) against supersampling every
// pixel (the baseline), on the same scene in one process. Run: build/bench/render_bench
// The figure is <= 100 ms per pair of the pen scene on one core; until that scene
// exists this scene stands in (two objects, like a desk and a pen's bounding volumes).

#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "stereotrack/sim/calibration_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/renderer.h"

namespace stereotrack::sim {
namespace {

void RenderPair(benchmark::State& state, bool adaptive) {
  cv::setNumThreads(1);
  const StereoRig rig = DefaultStereoRig();
  CalibrationSceneOptions scene_options;
  scene_options.frames = 1;
  const CalibrationScene scene(rig, scene_options);
  RenderOptions options;
  options.supersampling = 2;
  options.adaptive = adaptive;
  const Renderer left(rig.left(), options);
  const Renderer right(rig.right(), options);
  const SceneAt scene_at = [&](double) { return scene.SceneOf(0); };
  for (auto _ : state) {
    benchmark::DoNotOptimize(left.Render(scene_at, 0, Rigid3d(), 1).data);
    benchmark::DoNotOptimize(right.Render(scene_at, 0, rig.left_from_right(), 2).data);
  }
}

void BM_RenderPairAdaptive(benchmark::State& state) { RenderPair(state, true); }
void BM_RenderPairFullSupersampling(benchmark::State& state) { RenderPair(state, false); }

BENCHMARK(BM_RenderPairFullSupersampling)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderPairAdaptive)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace stereotrack::sim

BENCHMARK_MAIN();
