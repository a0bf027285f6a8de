#include "stereotrack/util/latency_histogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stereotrack/util/median.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

TEST(LatencyHistogram, QuantilesWithinTheBinWidthOfTheExactOnes) {
  Random random(7);
  std::vector<double> values;
  LatencyHistogram histogram;
  for (int k = 0; k < 5000; ++k) {
    // Log-normal around 1 ms with a tail, as frame latencies look.
    const double v = std::exp(0.8 * random.Gaussian());
    values.push_back(v);
    histogram.Add(v);
  }
  EXPECT_EQ(histogram.count(), 5000);
  for (double p : {0.1, 0.5, 0.9, 0.99}) {
    const double exact = Quantile(values, p);
    EXPECT_NEAR(histogram.Quantile(p), exact, 0.024 * exact) << p;
  }
  EXPECT_DOUBLE_EQ(histogram.Quantile(1.0), Quantile(values, 1.0));
  EXPECT_DOUBLE_EQ(histogram.max(), Quantile(values, 1.0));
}

TEST(LatencyHistogram, EmptyOutOfRangeAndMerged) {
  LatencyHistogram a;
  EXPECT_EQ(a.Quantile(0.5), 0);
  a.Add(-1);   // counted as 0
  a.Add(5e7);  // beyond the bins: still counted, max exact
  EXPECT_EQ(a.count(), 2);
  EXPECT_EQ(a.min(), 0);
  EXPECT_EQ(a.Quantile(1.0), 5e7);
  LatencyHistogram b;
  b.Add(2.0);
  a.Merge(b);
  EXPECT_EQ(a.count(), 3);
  EXPECT_NEAR(a.Quantile(0.5), 2.0, 0.05);
}

}  // namespace
}  // namespace stereotrack
