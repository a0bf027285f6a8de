// The marker pen on one core, on rendered free motion at 0.6 m (1920x1200, the scene of
// `stereotrack bench markerpen`): each iteration runs the method over all frames.
//  - BM_DefaultTracking: the default method frame to frame (a window round the last pose);
//  - BM_DefaultAcquisition: the default method searching every frame whole;
//  - BM_DefaultTrackingWithoutStepEdges: tracking with the border lines through the gradient's
//    peaks alone (MarkerPenOptions::step_edges off), what the step fit costs;
//  - BM_DefaultAcquisitionAtThreeSizes: acquisition thresholding the whole frame at OpenCV's
//    three sizes at once (MarkerPenOptions::acquisition_threshold_px 0), what one size saves;
//  - BM_Baseline: the reference's method with its dense refinement.
// Run: build/bench/markerpen_bench. Compare ratios within one run (items/s = frames/s); a
// profiler on BM_DefaultTracking shows where the tracking time goes.

#include <benchmark/benchmark.h>

#include <memory>
#include <opencv2/core/utility.hpp>

#include "stereotrack/markerpen/markerpen_pipeline.h"
#include "stereotrack/markerpen/markerpen_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/renderer.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

struct Take {
  Camera camera = sim::MarkerPenCamera();
  MarkerPenModel model;
  std::vector<Frame> frames;
};

const Take& RenderedTake() {
  static const Take take = [] {
    Take t;
    const sim::MarkerPenSceneOptions options;
    const sim::MarkerPenScene scene(t.camera, options);
    t.model = scene.glued().Model();
    const sim::Renderer renderer(t.camera, sim::RenderOptions());
    for (int f = 0; f < 10; ++f) {
      Frame frame;
      frame.index = f;
      frame.time_s = f / 30.0;
      frame.image = renderer.Render([&](double time) { return scene.SceneAt(time); },
                                    frame.time_s,
                                    {},
                                    Random::Mix(options.seed, f));
      t.frames.push_back(frame);
    }
    return t;
  }();
  return take;
}

void RunTake(benchmark::State& state,
             const std::string& method,
             bool acquire_every_frame,
             const MarkerPenOptions& options = {}) {
  cv::setNumThreads(1);
  const Take& take = RenderedTake();
  int found = 0;
  for (auto _ : state) {
    std::unique_ptr<MarkerPenPipeline> pipeline =
        CreateMarkerPenPipeline(method, take.camera, take.model, options);
    for (const Frame& frame : take.frames) {
      if (acquire_every_frame) pipeline->Reset();
      found += pipeline->Process(frame).found;
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(take.frames.size()));
  state.counters["found"] = static_cast<double>(found) / state.iterations();
}

void BM_DefaultTracking(benchmark::State& state) { RunTake(state, "default", false); }
void BM_DefaultAcquisition(benchmark::State& state) { RunTake(state, "default", true); }
void BM_DefaultTrackingWithoutStepEdges(benchmark::State& state) {
  MarkerPenOptions options;
  options.step_edges = false;
  RunTake(state, "default", false, options);
}
void BM_DefaultAcquisitionAtThreeSizes(benchmark::State& state) {
  MarkerPenOptions options;
  options.acquisition_threshold_px = 0;
  RunTake(state, "default", true, options);
}
void BM_Baseline(benchmark::State& state) { RunTake(state, "baseline", false); }

BENCHMARK(BM_DefaultTracking)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DefaultAcquisition)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DefaultTrackingWithoutStepEdges)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DefaultAcquisitionAtThreeSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Baseline)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stereotrack

BENCHMARK_MAIN();
