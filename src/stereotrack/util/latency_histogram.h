#pragma once

// A histogram of durations in milliseconds with logarithmic bins (100 per decade, 1 us to
// 1000 s), so a live run of any length keeps a fixed size and still gives its quantiles to
// within 2.3 %; the exact minimum, maximum and mean are kept beside.

#include <array>
#include <cstdint>
#include <limits>

namespace stereotrack {

class LatencyHistogram {
 public:
  void Add(double ms);
  // Merges another histogram's counts into this one.
  void Merge(const LatencyHistogram& other);

  int64_t count() const { return count_; }
  double min() const { return count_ > 0 ? min_ : 0; }
  double max() const { return count_ > 0 ? max_ : 0; }
  double mean() const { return count_ > 0 ? sum_ / count_ : 0; }
  // The p-quantile by nearest rank, as the upper edge of its bin clamped to [min, max]; 0 when
  // empty.
  double Quantile(double p) const;

 private:
  static constexpr int kBinsPerDecade = 100;
  static constexpr double kLowestMs = 1e-3;
  static constexpr int kBins = 9 * kBinsPerDecade;  // 1e-3 .. 1e6 ms

  std::array<int64_t, kBins + 1> bins_{};  // the last bin holds everything above the range
  int64_t count_ = 0;
  double sum_ = 0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

}  // namespace stereotrack
