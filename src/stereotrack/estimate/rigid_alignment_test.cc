#include "stereotrack/estimate/rigid_alignment.h"

#include <gtest/gtest.h>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

TEST(RigidAlignment, SevenNoisyPointsGiveTheCameraToRobotMotion) {
  const Rigid3d robot_from_camera(
      Eigen::Quaterniond(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized())),
      Eigen::Vector3d(400, -250, 900));
  Random random(9);
  std::vector<Eigen::Vector3d> camera, robot;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d x(
        random.Uniform(-200, 200), random.Uniform(-150, 150), random.Uniform(500, 800));
    camera.push_back(
        x + 0.1 * Eigen::Vector3d(random.Gaussian(), random.Gaussian(), random.Gaussian()));
    robot.push_back(robot_from_camera * x);
  }
  robot[7] += Eigen::Vector3d(0, 0, 20);  // a mistyped point
  const RigidAlignmentResult r = AlignRigidRobust(camera, robot);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_FALSE(r.inliers[7]);
  EXPECT_GT(r.residuals_mm[7], 15);
  // Over the workspace, the fitted motion is within 0.5 mm of the true one (the issue's
  // target for 7 noisy points).
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0, 0, 650),
                                   Eigen::Vector3d(150, 100, 550),
                                   Eigen::Vector3d(-180, -120, 780)}) {
    EXPECT_LT((r.b_from_a * x - robot_from_camera * x).norm(), 0.5);
  }
  EXPECT_LT(r.rms_mm, 0.3);
  for (int i = 0; i < 7; ++i) EXPECT_LT(r.leave_one_out_mm[i], 1.0) << i;
}

TEST(RigidAlignment, TooFewOrCollinearPointsAreRefused) {
  const std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(AlignRigidRobust(two, two).success);
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {35, 0, 0}};
  const RigidAlignmentResult r = AlignRigidRobust(line, line);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("line"), std::string::npos);
}

}  // namespace
}  // namespace stereotrack
