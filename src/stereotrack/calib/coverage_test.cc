#include "stereotrack/calib/coverage.h"

#include <gtest/gtest.h>

namespace stereotrack {
namespace {

TEST(CornerCoverage, CountsCornersPerCellAndSkipsRejectedViews) {
  CalibrationView centre;
  centre.image_points = {{320, 240}, {330, 250}};
  CalibrationView corner;
  corner.image_points = {{1, 1}, {639, 479}};
  std::vector<ViewReport> reports(2);
  const CoverageGrid all = CornerCoverage({centre, corner}, {}, {640, 480}, {4, 4});
  EXPECT_EQ(all.counts[2 * 4 + 2], 2);
  EXPECT_EQ(all.counts[0], 1);
  EXPECT_EQ(all.counts[15], 1);
  EXPECT_DOUBLE_EQ(all.Fraction(), 3.0 / 16.0);
  reports[1].rejected = true;
  EXPECT_DOUBLE_EQ(CornerCoverage({centre, corner}, reports, {640, 480}, {4, 4}).Fraction(),
                   1.0 / 16.0);
}

}  // namespace
}  // namespace stereotrack
