#include "stereotrack/ball/goal_crossing.h"

#include <gtest/gtest.h>

#include <random>

namespace stereotrack {
namespace {

TEST(GoalCrossing, DragFreeFlightIsAParabola) {
  BallisticModel model;  // no drag
  BallState state;
  state << 10000, 500, 300, -20000, -1000, 4000;
  const auto crossing = CrossingOf(model, state, 2.0);
  ASSERT_TRUE(crossing.has_value());
  const double t = 0.5;
  EXPECT_NEAR(crossing->z(), t, 1e-6);
  EXPECT_NEAR(crossing->x(), 500 - 1000 * t, 1e-3);
  EXPECT_NEAR(crossing->y(), 300 + 4000 * t - 0.5 * 9810 * t * t, 1e-3);
  // Moving away, or too slow for the horizon: no crossing.
  state(3) = 100;
  EXPECT_FALSE(CrossingOf(model, state, 2.0).has_value());
  state(3) = -1000;
  EXPECT_FALSE(CrossingOf(model, state, 2.0).has_value());
}

TEST(GoalCrossing, DragSlowsTheBallAndBouncesLiftIt) {
  BallisticModel drag;
  drag.drag_per_mm = 1.5e-5;  // a football
  BallState state;
  state << 9000, 0, 110, -25000, 0, 3000;
  const auto free = CrossingOf(BallisticModel(), state, 2.0);
  const auto slowed = CrossingOf(drag, state, 2.0);
  ASSERT_TRUE(free && slowed);
  EXPECT_GT(slowed->z(), free->z() + 0.01);
  // Kicked flat and low it hits the ground before the goal and comes up again.
  state << 9000, 0, 400, -20000, 0, -4000;
  const auto bounced = CrossingOf(drag, state, 2.0);
  ASSERT_TRUE(bounced.has_value());
  EXPECT_GT(bounced->y(), 110);
}

// The first-order covariance agrees with Monte Carlo on the same state distribution.
TEST(GoalCrossing, CovarianceMatchesMonteCarlo) {
  BallisticModel model;
  model.drag_per_mm = 1.5e-5;
  BallState state;
  state << 6000, 200, 800, -22000, -800, 2500;
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  covariance.diagonal() << 100, 100, 100, 250000, 250000, 250000;  // 10 mm, 0.5 m/s
  const auto predicted = PredictGoalCrossing(model, state, covariance);
  ASSERT_TRUE(predicted.has_value());
  std::mt19937 random(5);
  std::normal_distribution<double> normal;
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    BallState sample = state;
    for (int k = 0; k < 6; ++k) sample(k) += std::sqrt(covariance(k, k)) * normal(random);
    const auto c = CrossingOf(model, sample, 2.0);
    ASSERT_TRUE(c.has_value());
    const Eigen::Vector3d d =
        *c - Eigen::Vector3d(predicted->y_mm, predicted->z_mm, predicted->time_left_s);
    sum += d * d.transpose();
  }
  const Eigen::Matrix3d sampled = sum / n;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::sqrt(predicted->covariance(k, k)),
                std::sqrt(sampled(k, k)),
                0.1 * std::sqrt(sampled(k, k)))
        << "axis " << k;
  }
}

}  // namespace
}  // namespace stereotrack
