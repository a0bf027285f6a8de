#include "stereotrack/estimate/pivot.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

TEST(AxisPivot, RecoversTheOffsetAndThePivotFromATurningAxis) {
  const Eigen::Vector3d pivot(10, -20, 320);
  const double offset = -1.7;
  Random random(5);
  std::vector<Eigen::Vector3d> tips, axes;
  for (int i = 0; i < 60; ++i) {
    const double altitude = (45 + 30 * random.Uniform()) * M_PI / 180;
    const double azimuth = (90 * random.Uniform()) * M_PI / 180;
    const Eigen::Vector3d a(std::cos(altitude) * std::sin(azimuth),
                            std::cos(altitude) * std::cos(azimuth),
                            std::sin(altitude));
    const Eigen::Vector3d noise(random.Gaussian(), random.Gaussian(), random.Gaussian());
    axes.push_back(a);
    tips.push_back(pivot + offset * a + 0.05 * noise);
  }
  // A frame tracked wrongly.
  tips[7] += Eigen::Vector3d(4, 0, 0);
  const std::optional<AxisPivotResult> result = CalibrateAxisPivot(tips, axes);
  ASSERT_TRUE(result);
  EXPECT_NEAR(result->offset_mm, offset, 0.05);
  EXPECT_LT((result->pivot - pivot).norm(), 0.05);
  EXPECT_EQ(result->frames_used, 59);
  EXPECT_NEAR(result->rms_mm, 0.05 * std::sqrt(3.0), 0.02);
}

TEST(AxisPivot, AnAxisThatDoesNotTurnDeterminesNothing) {
  std::vector<Eigen::Vector3d> tips, axes;
  for (int i = 0; i < 10; ++i) {
    tips.emplace_back(i * 1.0, 0, 300);
    axes.push_back(Eigen::Vector3d::UnitZ());
  }
  EXPECT_FALSE(CalibrateAxisPivot(tips, axes));
}

}  // namespace
}  // namespace stereotrack
