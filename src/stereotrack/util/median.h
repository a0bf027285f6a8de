#pragma once

// The median of a few values (the upper one of the middle two for an even count), as the
// detectors and benchmarks use it for robust levels and limits; and other quantiles.

#include <algorithm>
#include <cmath>
#include <vector>

#include "stereotrack/util/error.h"

namespace stereotrack {

inline double Median(std::vector<double> values) {
  CHECK(!values.empty(), "median of no values");
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// The p-quantile by nearest rank (the smallest value with at least p of them at or below it);
// values may be infinite (a miss counted as such). Empty: 0.
inline double Quantile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(p * values.size()));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

}  // namespace stereotrack
