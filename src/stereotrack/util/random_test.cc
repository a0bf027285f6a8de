#include "stereotrack/util/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stereotrack {
namespace {

TEST(Random, SameSeedSameSequence) {
  Random a(42);
  Random b(42);
  Random c(43);
  int differs = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = a.Uniform();
    EXPECT_EQ(x, b.Uniform());
    differs += x != c.Uniform();
  }
  EXPECT_GT(differs, 90);
  EXPECT_NE(Random::Mix(1, 0), Random::Mix(1, 1));
}

TEST(Random, DistributionsHaveTheirMoments) {
  Random random(7);
  double sum = 0, sum2 = 0, uniform_sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double g = random.Gaussian();
    sum += g;
    sum2 += g * g;
    const double u = random.Uniform(2, 4);
    ASSERT_GE(u, 2);
    ASSERT_LT(u, 4);
    uniform_sum += u;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  EXPECT_NEAR(uniform_sum / n, 3.0, 0.01);
  for (int i = 0; i < 1000; ++i) {
    const int k = random.UniformInt(-2, 3);
    ASSERT_GE(k, -2);
    ASSERT_LE(k, 3);
  }
}

}  // namespace
}  // namespace stereotrack
