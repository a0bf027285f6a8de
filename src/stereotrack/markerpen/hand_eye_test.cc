#include "stereotrack/markerpen/hand_eye.h"

#include <gtest/gtest.h>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

TEST(HandEye, RecoversTheCameraInTheRobotBase) {
  const Rigid3d cam_from_base(
      Eigen::Quaterniond(Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.2, 0.9, -0.3).normalized())),
      Eigen::Vector3d(150, -300, 1200));
  const Rigid3d pen_from_gripper(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 0, 0))),
      Eigen::Vector3d(0, 20, -90));
  Random random(12);
  std::vector<Rigid3d> pens, grippers;
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(random.Gaussian(), random.Gaussian(), random.Gaussian()).normalized();
    const Rigid3d base_from_gripper(
        Eigen::Quaterniond(Eigen::AngleAxisd(random.Uniform(0.3, 1.2), axis)),
        Eigen::Vector3d(
            random.Uniform(300, 600), random.Uniform(-200, 200), random.Uniform(100, 400)));
    Rigid3d cam_from_pen = cam_from_base * base_from_gripper * pen_from_gripper.Inverse();
    cam_from_pen.translation +=
        0.05 * Eigen::Vector3d(random.Gaussian(), random.Gaussian(), random.Gaussian());
    pens.push_back(cam_from_pen);
    grippers.push_back(base_from_gripper);
  }
  const HandEyeResult r = RobotWorldHandEye(pens, grippers);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LT((r.cam_from_base.translation - cam_from_base.translation).norm(), 0.5);
  EXPECT_LT(r.cam_from_base.rotation.angularDistance(cam_from_base.rotation) * 180 / M_PI, 0.05);
  EXPECT_LT((r.pen_from_gripper.translation - pen_from_gripper.translation).norm(), 0.5);
  EXPECT_LT(r.rms_mm, 0.3);
  EXPECT_FALSE(RobotWorldHandEye({pens[0]}, {grippers[0]}).success);
}

}  // namespace
}  // namespace stereotrack
