#include "stereotrack/core/epipolar_health.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace stereotrack {
namespace {

// A side-by-side 1280x720 rig, and the same with the right camera turned `deg` about its x axis.
StereoRig Rig(double deg = 0) {
  const Camera camera(1280, 720, {1000, 1000, 640, 360, -0.1, 0.02, 0, 0, 0, 0, 0, 0});
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // right_from_left: the right camera 100 mm to the right, turned about its own centre.
  const Rigid3d right_from_left(turn, turn * Eigen::Vector3d(-100, 0, 0));
  return StereoRig(camera, camera, right_from_left.Inverse());
}

TEST(EpipolarHealth, AFittingRigIsQuietAKnockedOneSaysHowFarOff) {
  const StereoRig truth = Rig(), knocked = Rig(0.3);
  EpipolarHealth fits(truth), off(knocked);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.1);
  const Rigid3d right_from_left = truth.right_from_left();
  for (int k = 0; k < 900; ++k) {
    const Eigen::Vector2d left(20 + 1240 * u(random), 20 + 680 * u(random));
    const Eigen::Vector3d x = truth.left().Unproject(left) * (800 + 3000 * u(random));
    const Eigen::Vector2d right =
        truth.right().Project(right_from_left * x) + Eigen::Vector2d(noise(random), noise(random));
    fits.Add(left, right);
    off.Add(left, right);
  }
  const EpipolarHealthReport good = fits.Report();
  EXPECT_EQ(good.matches, 900);
  EXPECT_NEAR(good.rms_px, 0.1, 0.02);
  EXPECT_NEAR(good.median_px, 0, 0.03);
  for (int r = 0; r < 9; ++r) EXPECT_GT(good.region_matches[r], 50);
  EXPECT_EQ(fits.Warning(), "");
  // 0.3 degrees at 1000 px: about 5 px off in every region.
  const EpipolarHealthReport bad = off.Report();
  EXPECT_NEAR(std::abs(bad.median_px), 5.2, 0.5);
  for (int r = 0; r < 9; ++r) EXPECT_GT(std::abs(bad.region_median_px[r]), 4) << r;
  const std::string warning = off.Warning();
  EXPECT_NE(warning.find("turned about 0.3"), std::string::npos) << warning;
}

}  // namespace
}  // namespace stereotrack
