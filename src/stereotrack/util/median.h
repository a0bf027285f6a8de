#pragma once

// The median of a few values (the upper one of the middle two for an even count), as the
// detectors and benchmarks use it for robust levels and limits.

#include <algorithm>
#include <vector>

#include "stereotrack/util/error.h"

namespace stereotrack {

inline double Median(std::vector<double> values) {
  CHECK(!values.empty(), "median of no values");
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

}  // namespace stereotrack
