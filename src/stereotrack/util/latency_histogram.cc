#include "stereotrack/util/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace stereotrack {

void LatencyHistogram::Add(double ms) {
  if (!(ms >= 0)) ms = 0;  // a clock step backwards (or NaN) counts as no time
  const double decades = std::log10(std::max(ms, kLowestMs) / kLowestMs);
  const int bin = std::min(kBins, static_cast<int>(std::floor(decades * kBinsPerDecade)));
  ++bins_[bin];
  ++count_;
  sum_ += ms;
  min_ = std::min(min_, ms);
  max_ = std::max(max_, ms);
}

void LatencyHistogram::Merge(const LatencyHistogram& other) {
  for (int k = 0; k <= kBins; ++k) bins_[k] += other.bins_[k];
  count_ += other.count_;
  sum_ += other.sum_;
  min_ = std::min(min_, other.min_);
  max_ = std::max(max_, other.max_);
}

double LatencyHistogram::Quantile(double p) const {
  if (count_ == 0) return 0;
  const int64_t rank = std::clamp<int64_t>(static_cast<int64_t>(std::ceil(p * count_)), 1, count_);
  int64_t seen = 0;
  for (int k = 0; k <= kBins; ++k) {
    seen += bins_[k];
    if (seen < rank) continue;
    if (k == kBins) return max_;
    const double upper = kLowestMs * std::pow(10.0, static_cast<double>(k + 1) / kBinsPerDecade);
    return std::clamp(upper, min_, max_);
  }
  return max_;
}

}  // namespace stereotrack
