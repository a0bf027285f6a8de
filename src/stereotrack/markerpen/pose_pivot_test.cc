#include "stereotrack/markerpen/pose_pivot.h"

#include <gtest/gtest.h>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

// Poses turning about a still tip X by up to `tilt_deg`, with noise and a few bad poses.
std::vector<Rigid3d> PivotPoses(double tilt_deg, int bad, uint64_t seed) {
  const Eigen::Vector3d tip(2, -3, 140), pivot(20, 30, 600);
  Random random(seed);
  std::vector<Rigid3d> poses;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(random.Uniform(-1, 1), random.Uniform(-1, 1), random.Uniform(-1, 1))
            .normalized();
    const Eigen::Quaterniond r(
        Eigen::AngleAxisd(random.Uniform(-1, 1) * tilt_deg * M_PI / 180, axis));
    Rigid3d pose(r, pivot - r * tip);
    pose.translation +=
        0.05 * Eigen::Vector3d(random.Gaussian(), random.Gaussian(), random.Gaussian());
    if (i < bad) pose.translation += Eigen::Vector3d(15, 0, 0);
    poses.push_back(pose);
  }
  return poses;
}

TEST(PosePivot, RecoversTheTipAndThePivotDespiteBadPoses) {
  const PosePivotResult r = CalibratePosePivot(PivotPoses(30, 4, 3));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LT((r.tip_in_body - Eigen::Vector3d(2, -3, 140)).norm(), 0.2);
  EXPECT_LT((r.pivot_in_camera - Eigen::Vector3d(20, 30, 600)).norm(), 0.2);
  EXPECT_EQ(r.inliers, 36);
  EXPECT_LT(r.rms_mm, 0.15);
  // The sphere of the origins agrees.
  EXPECT_LT((r.sphere_centre - r.pivot_in_camera).norm(), 1.0);
  EXPECT_NEAR(r.sphere_radius_mm, r.tip_in_body.norm(), 1.0);
}

TEST(PosePivot, TooLittleRotationIsNoResult) {
  const PosePivotResult r = CalibratePosePivot(PivotPoses(3, 0, 4));
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("not determined"), std::string::npos) << r.message;
  EXPECT_FALSE(CalibratePosePivot({}).success);
}

}  // namespace
}  // namespace stereotrack
