#include "stereotrack/track/ball_filter.h"

#include <gtest/gtest.h>

#include <random>

namespace stereotrack {
namespace {

// A kicked ball measured at 60 Hz with 15 mm noise: the filter's error shrinks well below the
// noise, its innovations are consistent with its covariance, and it predicts through a gap.
TEST(BallFilter, ConvergesAndStaysConsistent) {
  BallisticModel model;
  model.drag_per_mm = 1.5e-5;
  BallState truth;
  truth << 9000, -1500, 110, -24000, 1500, 4000;
  const double dt = 1.0 / 60;
  std::mt19937 random(3);
  std::normal_distribution<double> normal(0.0, 15.0);
  const Eigen::Matrix3d r = Eigen::Matrix3d::Identity() * 225;
  BallFilter filter(model, BallFilterOptions());
  Eigen::Matrix<double, 6, 6> p0 = Eigen::Matrix<double, 6, 6>::Zero();
  p0.diagonal() << 225, 225, 225, 4e6, 4e6, 4e6;
  BallState start = truth;
  start.tail<3>() += Eigen::Vector3d(1500, -1000, 800);  // a poor first velocity
  filter.Init(0, start, p0);
  double nis = 0;
  int n = 0;
  for (int i = 1; i <= 20; ++i) {
    truth = model.Propagate(truth, dt);
    filter.PredictTo(i * dt);
    const Eigen::Vector3d measured =
        truth.head<3>() + Eigen::Vector3d(normal(random), normal(random), normal(random));
    if (i > 5) {
      nis += filter.Mahalanobis(measured, r);
      ++n;
    }
    filter.Update(measured, r);
  }
  EXPECT_LT((filter.state().head<3>() - truth.head<3>()).norm(), 12.0);
  EXPECT_LT((filter.state().tail<3>() - truth.tail<3>()).norm(), 600.0);
  EXPECT_GT(nis / n, 1.5);  // 3 expected
  EXPECT_LT(nis / n, 5.0);
  // Three missed frames: the prediction stays near the ball.
  for (int i = 21; i <= 23; ++i) truth = model.Propagate(truth, dt);
  filter.PredictTo(23 * dt);
  EXPECT_LT((filter.state().head<3>() - truth.head<3>()).norm(), 30.0);
}

}  // namespace
}  // namespace stereotrack
