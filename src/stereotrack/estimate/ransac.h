#pragma once

// A generic RANSAC over a small estimator (as COLMAP's optim/ransac.h): an estimator is a
// struct with
//   using Sample = ...; using Model = ...;
//   static constexpr int kMinNumSamples;
//   std::vector<Model> Estimate(const std::vector<Sample>& minimal) const;
//   double Residual(const Model& model, const Sample& sample) const;
//   std::optional<Model> Refine(const std::vector<Sample>& inliers) const;  // least squares
// Seeded: the same samples and seed give the same model.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "stereotrack/util/error.h"
#include "stereotrack/util/random.h"

namespace stereotrack {

struct RansacOptions {
  /// A sample is an inlier when its residual is at most this (the estimator's units).
  double max_residual = 1.0;
  /// Stop once this confidence of having drawn an all-inlier sample is reached.
  double confidence = 0.999;
  int min_trials = 10;
  int max_trials = 1000;
  uint64_t seed = 1;

  void Check() const {
    THROW_CHECK(max_residual > 0 && confidence > 0 && confidence < 1 && min_trials >= 1 &&
                    max_trials >= min_trials,
                "RANSAC: expected max_residual > 0, 0 < confidence < 1, 1 <= min_trials <= "
                "max_trials");
  }
};

template <typename Model>
struct RansacReport {
  bool success = false;
  int num_trials = 0;
  /// Inliers of the refined model.
  int num_inliers = 0;
  std::vector<char> inlier_mask;
  Model model{};
};

template <typename Estimator>
RansacReport<typename Estimator::Model> Ransac(
    const Estimator& estimator,
    const std::vector<typename Estimator::Sample>& samples,
    const RansacOptions& options) {
  using Model = typename Estimator::Model;
  options.Check();
  RansacReport<Model> report;
  const int n = static_cast<int>(samples.size());
  constexpr int k = Estimator::kMinNumSamples;
  if (n < k) return report;
  Random random(options.seed);
  auto count_inliers = [&](const Model& model, std::vector<char>* mask) {
    int count = 0;
    for (int i = 0; i < n; ++i) {
      const bool inlier = estimator.Residual(model, samples[i]) <= options.max_residual;
      count += inlier;
      if (mask) (*mask)[i] = inlier;
    }
    return count;
  };
  int best = -1;
  Model best_model{};
  int needed = options.max_trials;
  std::vector<typename Estimator::Sample> minimal(k);
  for (int trial = 0; trial < std::min(needed, options.max_trials); ++trial) {
    ++report.num_trials;
    // k distinct indices (k is small: rejection is fine).
    int chosen[k];
    for (int j = 0; j < k; ++j) {
      bool again = true;
      while (again) {
        chosen[j] = random.UniformInt(0, n - 1);
        again = std::find(chosen, chosen + j, chosen[j]) != chosen + j;
      }
      minimal[j] = samples[chosen[j]];
    }
    for (const Model& model : estimator.Estimate(minimal)) {
      const int inliers = count_inliers(model, nullptr);
      if (inliers > best) {
        best = inliers;
        best_model = model;
        const double ratio = static_cast<double>(inliers) / n;
        const double all_inlier = std::pow(ratio, k);
        needed = all_inlier >= 1.0 ? options.min_trials
                 : all_inlier <= 0
                     ? options.max_trials
                     : std::max(options.min_trials,
                                static_cast<int>(std::ceil(std::log(1 - options.confidence) /
                                                           std::log(1 - all_inlier))));
      }
    }
  }
  if (best < k) return report;
  // Refine on the inliers until the inlier set stops growing (at most a few rounds).
  std::vector<char> mask(n, 0);
  count_inliers(best_model, &mask);
  Model model = best_model;
  for (int round = 0; round < 3; ++round) {
    std::vector<typename Estimator::Sample> inliers;
    for (int i = 0; i < n; ++i) {
      if (mask[i]) inliers.push_back(samples[i]);
    }
    const std::optional<Model> refined = estimator.Refine(inliers);
    if (!refined) break;
    std::vector<char> refined_mask(n, 0);
    const int count = count_inliers(*refined, &refined_mask);
    if (count < static_cast<int>(inliers.size())) break;
    model = *refined;
    const bool same = refined_mask == mask;
    mask = std::move(refined_mask);
    if (same) break;
  }
  report.success = true;
  report.model = model;
  report.inlier_mask = std::move(mask);
  report.num_inliers =
      static_cast<int>(std::count(report.inlier_mask.begin(), report.inlier_mask.end(), 1));
  return report;
}

}  // namespace stereotrack
