#include "stereotrack/calib/track_interpolation.h"

#include <algorithm>

namespace stereotrack {

Eigen::Vector2d PolynomialAt(const double* times, const Eigen::Vector2d* values, int n, double t) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int a = 0; a < n; ++a) {
    double weight = 1;
    for (int b = 0; b < n; ++b) {
      if (b != a) weight *= (t - times[b]) / (times[a] - times[b]);
    }
    sum += weight * values[a];
  }
  return sum;
}

std::optional<Eigen::Vector2d> InterpolateTrack(const std::vector<double>& times,
                                                const std::vector<Eigen::Vector2d>& values,
                                                double t,
                                                double max_gap_s) {
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  if (after == times.begin() || after == times.end()) return std::nullopt;
  const int j = static_cast<int>(after - times.begin());  // times[j - 1] <= t < times[j]
  if (times[j] - times[j - 1] > max_gap_s) return std::nullopt;
  int first = j - 1, last = j;
  if (first > 0 && times[first] - times[first - 1] <= max_gap_s) --first;
  if (last + 1 < static_cast<int>(times.size()) && times[last + 1] - times[last] <= max_gap_s) {
    ++last;
  }
  return PolynomialAt(&times[first], &values[first], last - first + 1, t);
}

}  // namespace stereotrack
