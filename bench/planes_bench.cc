// The plane search of `stereotrack planes` on one rendered 1280x720 room pair, on one core
// (CPU time; with --benchmark_repetitions the `min` statistic is the figure least disturbed
// by a shared machine's other load): plain sequential RANSAC (the reference's step, what the
// baseline runs), the coherent search with links by distance alone, and the default, the
// coherent search with photometric links. The points are the default pipeline's matches on
// that pair. The epipolar health of its matches. Then the whole baseline and default pipelines
// on that pair, on two cores.
// Run: build/bench/planes_bench --benchmark_repetitions=5; compare within one run.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "stereotrack/core/epipolar_health.h"
#include "stereotrack/planes/image_links.h"
#include "stereotrack/planes/photometric_links.h"
#include "stereotrack/planes/plane_set.h"
#include "stereotrack/planes/planes_pipeline.h"
#include "stereotrack/planes/planes_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"

namespace stereotrack {
namespace {

struct RoomPair {
  StereoRig rig = sim::DefaultStereoRig();
  cv::Mat colour_left, colour_right, left, right;
  std::vector<UncertainPoint> points;
  std::vector<Eigen::Vector2d> pixels, undistorted, right_undistorted;
};

const RoomPair& Room() {
  static const RoomPair room = [] {
    RoomPair pair;
    const sim::PlanesScene scene(pair.rig, sim::PlanesSceneOptions());
    const StereoFrame frame = sim::RenderStereoSequence(
        pair.rig, [&](double t) { return scene.SceneAt(t); }, 30.0, 0, 1, 1)[0];
    pair.colour_left = frame.left;
    pair.colour_right = frame.right;
    cv::cvtColor(frame.left, pair.left, cv::COLOR_BGR2GRAY);
    cv::cvtColor(frame.right, pair.right, cv::COLOR_BGR2GRAY);
    for (const StereoMatch& m : CreatePlanesPipeline("default", pair.rig)->Process(frame).matches) {
      if (!m.triangulated) continue;
      pair.points.push_back({m.point_mm, m.sigma_mm});
      pair.pixels.push_back(m.left_px);
      pair.undistorted.push_back(pair.rig.left().UndistortPoint(m.left_px));
      pair.right_undistorted.push_back(pair.rig.right().UndistortPoint(m.right_px));
    }
    return pair;
  }();
  return room;
}

void BM_SequentialRansac(benchmark::State& state) {
  const RoomPair& room = Room();
  cv::setNumThreads(1);
  for (auto _ : state) benchmark::DoNotOptimize(ExtractPlanes(room.points).size());
  state.counters["points"] = static_cast<double>(room.points.size());
}

void BM_CoherentDistanceLinks(benchmark::State& state) {
  const RoomPair& room = Room();
  cv::setNumThreads(1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ExtractPlanes(room.points, {}, &room.pixels).size());
  }
}

void BM_CoherentPhotometricLinks(benchmark::State& state) {
  const RoomPair& room = Room();
  cv::setNumThreads(1);
  const PhotometricLinkTest test(room.left, room.right, room.rig, room.pixels, room.undistorted);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ExtractPlanes(room.points, {}, &room.pixels, test).size());
  }
}

// The image graph that the coherent search links points along (its default: the 16 nearest
// within 6 mean spacings).
void BM_NeighbourGraph(benchmark::State& state) {
  const RoomPair& room = Room();
  cv::setNumThreads(1);
  const double radius = 6 * MeanSpacing(room.pixels);
  for (auto _ : state) benchmark::DoNotOptimize(NeighbourGraph(room.pixels, radius, 16).size());
}

// The epipolar health of the pair's matches as the pipeline gathers it (each residual from
// the undistorted points it has, then into the run's regions), to set against the pipeline's
// own time below.
void BM_EpipolarHealth(benchmark::State& state) {
  const RoomPair& room = Room();
  const Eigen::Matrix3d essential = room.rig.EssentialMatrix();
  EpipolarHealth health(room.rig);
  for (auto _ : state) {
    for (size_t i = 0; i < room.pixels.size(); ++i) {
      health.AddResidual(room.pixels[i],
                         SignedEpipolarResidualPx(
                             room.rig, essential, room.undistorted[i], room.right_undistorted[i]));
    }
  }
  benchmark::DoNotOptimize(health.Report().median_px);
}

// The whole pipeline on the same pair on two cores (wall time: the default finds each image's
// corners on a thread of its own and spreads parts of the plane search over OpenCV's threads).
void BM_Pipeline(benchmark::State& state, const char* method) {
  const RoomPair& room = Room();
  cv::setNumThreads(2);
  StereoFrame frame;
  frame.left = room.colour_left;
  frame.right = room.colour_right;
  const std::unique_ptr<PlanesPipeline> pipeline = CreatePlanesPipeline(method, room.rig);
  for (auto _ : state) benchmark::DoNotOptimize(pipeline->Process(frame).planes.size());
}
void BM_PipelineDefault(benchmark::State& state) { BM_Pipeline(state, "default"); }
void BM_PipelineBaseline(benchmark::State& state) { BM_Pipeline(state, "baseline"); }

double Minimum(const std::vector<double>& values) {
  return *std::min_element(values.begin(), values.end());
}

BENCHMARK(BM_SequentialRansac)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", Minimum);
BENCHMARK(BM_NeighbourGraph)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", Minimum);
BENCHMARK(BM_CoherentDistanceLinks)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Minimum);
BENCHMARK(BM_CoherentPhotometricLinks)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Minimum);
BENCHMARK(BM_EpipolarHealth)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", Minimum);
BENCHMARK(BM_PipelineBaseline)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", Minimum);
BENCHMARK(BM_PipelineDefault)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", Minimum);

}  // namespace
}  // namespace stereotrack

BENCHMARK_MAIN();
