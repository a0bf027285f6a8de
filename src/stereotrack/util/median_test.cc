#include "stereotrack/util/median.h"

#include <gtest/gtest.h>

namespace stereotrack {
namespace {

TEST(Median, MiddleValueUpperOfTwoForEvenCounts) {
  EXPECT_EQ(Median({5, 1, 3}), 3);
  EXPECT_EQ(Median({4, 1, 3, 2}), 3);
  EXPECT_EQ(Median({7}), 7);
}

}  // namespace
}  // namespace stereotrack
