#include "stereotrack/ball/kick_detector.h"

#include <gtest/gtest.h>

namespace stereotrack {
namespace {

BallCandidate At(const Eigen::Vector3d& p, double sigma_mm = 20) {
  return {p, Eigen::Matrix3d::Identity() * sigma_mm * sigma_mm};
}

TEST(KickDetector, StartsOnAKickedBallNotOnStillOnes) {
  BallisticModel model;
  model.drag_per_mm = 1.5e-5;
  KickDetector detector(model, KickDetectorOptions());
  BallState ball;
  ball << 9000, 1000, 110, -22000, -900, 3500;
  const Eigen::Vector3d resting(7000, -2000, 110), ghost(9000, 1000, 110);
  const double dt = 1.0 / 60;
  std::optional<KickStart> start;
  for (int i = 0; i < 3; ++i) {
    ASSERT_FALSE(start.has_value()) << "frame " << i;
    start = detector.Add(i * dt, {At(resting), At(ghost), At(ball.head<3>())});
    ball = model.Propagate(ball, dt);
  }
  ASSERT_TRUE(start.has_value());
  EXPECT_NEAR(start->time_s, 2 * dt, 1e-12);
  // The started state is the third frame's ball, with its velocity.
  BallState third;
  third << 9000, 1000, 110, -22000, -900, 3500;
  third = model.Propagate(third, 2 * dt);
  EXPECT_LT((start->state.head<3>() - third.head<3>()).norm(), 1e-6);
  EXPECT_LT((start->state.tail<3>() - third.tail<3>()).norm(), 150);
  // Still balls alone never start a track.
  KickDetector still(model, KickDetectorOptions());
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(still.Add(i * dt, {At(resting), At(ghost)}));
}

TEST(KickDetector, RejectsAPathNoBallFlies) {
  BallisticModel model;
  KickDetector detector(model, KickDetectorOptions());
  const double dt = 1.0 / 60;
  EXPECT_FALSE(detector.Add(0, {At({9000, 0, 500})}));
  EXPECT_FALSE(detector.Add(dt, {At({8600, 0, 500})}));
  EXPECT_FALSE(detector.Add(2 * dt, {At({8600, 400, 500})}));  // turned 90 degrees
  // A long gap forgets the older frames.
  EXPECT_FALSE(detector.Add(1.0, {At({8200, 0, 500})}));
}

}  // namespace
}  // namespace stereotrack
