// Binary descriptor matching: OpenCV's BFMatcher (Hamming, cross-check) against our matcher
// with each Hamming kernel this CPU runs, all pairs of 1800 x 1800 random 32-byte descriptors
// (the feature count), in one process. Run: build/bench/matcher_bench
// Compare the ratios, not the absolute times (shared machines are noisy).

#include <benchmark/benchmark.h>

#include <array>
#include <opencv2/features2d.hpp>

#include "stereotrack/detect/hamming_matcher.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

constexpr int kFeatures = 1800;

const cv::Mat& Descriptors(int which) {
  static const std::array<cv::Mat, 2> sets = [] {
    Random random(11);
    cv::Mat a(kFeatures, 32, CV_8U), b(kFeatures, 32, CV_8U);
    for (cv::Mat* m : {&a, &b}) {
      for (int r = 0; r < m->rows; ++r) {
        for (int c = 0; c < 32; ++c)
          m->at<uint8_t>(r, c) = static_cast<uint8_t>(random.UniformInt(0, 255));
      }
    }
    return std::array<cv::Mat, 2>{a, b};
  }();
  return sets[which];
}

void BM_OpenCvBfMatcher(benchmark::State& state) {
  const cv::BFMatcher matcher(cv::NORM_HAMMING, true);
  for (auto _ : state) {
    std::vector<cv::DMatch> matches;
    matcher.match(Descriptors(0), Descriptors(1), matches);
    benchmark::DoNotOptimize(matches.data());
  }
  state.counters["pairs_per_s"] = benchmark::Counter(
      double(kFeatures) * kFeatures * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OpenCvBfMatcher)->Unit(benchmark::kMillisecond)->MinTime(0.3);

void BM_OursAllPairs(benchmark::State& state) {
  const std::vector<HammingKernel> kernels = SupportedHammingKernels();
  if (state.range(0) >= static_cast<int>(kernels.size())) {
    state.SkipWithError("kernel not supported on this CPU");
    return;
  }
  HammingMatchOptions options;
  options.kernel = kernels[state.range(0)];
  options.ratio = 1;
  options.max_distance = 256;
  state.SetLabel(Name(options.kernel));
  for (auto _ : state) {
    benchmark::DoNotOptimize(MatchHamming(Descriptors(0), Descriptors(1), nullptr, options).data());
  }
  state.counters["pairs_per_s"] = benchmark::Counter(
      double(kFeatures) * kFeatures * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OursAllPairs)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->MinTime(0.3);

// The distances alone (no best-match bookkeeping), as the kernels' own rate.
void BM_KernelOnly(benchmark::State& state) {
  const std::vector<HammingKernel> kernels = SupportedHammingKernels();
  if (state.range(0) >= static_cast<int>(kernels.size())) {
    state.SkipWithError("kernel not supported on this CPU");
    return;
  }
  const HammingKernel kernel = kernels[state.range(0)];
  state.SetLabel(Name(kernel));
  std::vector<int> all(kFeatures), out(kFeatures);
  for (int k = 0; k < kFeatures; ++k) all[k] = k;
  for (auto _ : state) {
    for (int i = 0; i < kFeatures; ++i) {
      HammingDistances(kernel,
                       Descriptors(0).ptr(i),
                       Descriptors(1).ptr(),
                       32,
                       all.data(),
                       kFeatures,
                       out.data());
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["pairs_per_s"] = benchmark::Counter(
      double(kFeatures) * kFeatures * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KernelOnly)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->MinTime(0.3);

}  // namespace
}  // namespace stereotrack

BENCHMARK_MAIN();
