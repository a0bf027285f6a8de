// Undistorting single points: our Newton inversion (Camera::UndistortPoint) against
// cv::undistortPoints with its default 5 fixed-point iterations and with iterations to
// convergence, on the same points in one process. Run: build/bench/camera_bench
// Compare the ratios, not the absolute times (shared machines are noisy).

#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "stereotrack/core/camera.h"

namespace stereotrack {
namespace {

// OpenCV's stereo sample left camera (k1 -0.28, k3 0.15).
const Camera kCamera(640,
                     480,
                     {532.80992,
                      532.93346,
                      342.49522,
                      233.88793,
                      -0.281325576,
                      0.0291130406,
                      0.0012123433,
                      -0.000140825372,
                      0.154865844,
                      0,
                      0,
                      0});

std::vector<cv::Point2d> Pixels() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(0, 639);
  std::uniform_real_distribution<double> y(0, 479);
  std::vector<cv::Point2d> pixels(1000);
  for (cv::Point2d& p : pixels) p = {x(rng), y(rng)};
  return pixels;
}

void BM_OursNewton(benchmark::State& state) {
  const std::vector<cv::Point2d> pixels = Pixels();
  for (auto _ : state) {
    for (const cv::Point2d& p : pixels)
      benchmark::DoNotOptimize(kCamera.UndistortPoint({p.x, p.y}));
  }
  state.SetItemsProcessed(state.iterations() * pixels.size());
}
BENCHMARK(BM_OursNewton);

void BM_OpenCvDefault(benchmark::State& state) {
  const std::vector<cv::Point2d> pixels = Pixels();
  std::vector<cv::Point2d> out;
  for (auto _ : state) {
    cv::undistortPoints(pixels, out, kCamera.CameraMatrix(), kCamera.DistortionCoeffs());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * pixels.size());
}
BENCHMARK(BM_OpenCvDefault);

void BM_OpenCvConverged(benchmark::State& state) {
  const std::vector<cv::Point2d> pixels = Pixels();
  std::vector<cv::Point2d> out;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-12);
  for (auto _ : state) {
    cv::undistortPoints(pixels,
                        out,
                        kCamera.CameraMatrix(),
                        kCamera.DistortionCoeffs(),
                        cv::noArray(),
                        cv::noArray(),
                        criteria);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * pixels.size());
}
BENCHMARK(BM_OpenCvConverged);

}  // namespace
}  // namespace stereotrack

BENCHMARK_MAIN();
