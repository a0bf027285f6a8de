#include "stereotrack/ball/ball_filter.h"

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

// A curling shot (a constant 5 m/s^2 sideways and 2 m/s^2 up, as a spinning ball's Magnus lift
// gives) measured for 0.4 s: with the lift state the filter finds the lift (4.5 and 2.0 m/s^2)
// and predicts the next 0.1 s within 25 mm; without it the prediction is 173 mm off.
TEST(BallFilter, EstimatesTheLiftOfACurlingShot) {
  BallisticModel truth_model;
  truth_model.drag_per_mm = 1.5e-5;
  truth_model.lift_mm_s2 = Eigen::Vector3d(0, 5000, 2000);
  BallisticModel model = truth_model;
  model.lift_mm_s2.setZero();  // what the filter starts from
  const double dt = 1.0 / 60;
  const Eigen::Matrix3d r = Eigen::Matrix3d::Identity() * 100;
  Eigen::Matrix<double, 6, 6> p0 = Eigen::Matrix<double, 6, 6>::Zero();
  p0.diagonal() << 100, 100, 100, 1e6, 1e6, 1e6;
  double error[2] = {0, 0};
  for (int with_lift = 0; with_lift < 2; ++with_lift) {
    BallFilterOptions options;
    options.lift_prior_mm_s2 = with_lift ? 3000 : 0;
    BallFilter filter(model, options);
    BallState truth;
    truth << 9000, -1500, 110, -24000, 1500, 4000;
    filter.Init(0, truth, p0);
    std::mt19937 random(5);
    std::normal_distribution<double> normal(0.0, 10.0);
    for (int i = 1; i <= 24; ++i) {
      truth = truth_model.Propagate(truth, dt);
      filter.PredictTo(i * dt);
      filter.Update(
          truth.head<3>() + Eigen::Vector3d(normal(random), normal(random), normal(random)), r);
    }
    if (with_lift) {
      EXPECT_NEAR(filter.model().lift_mm_s2.y(), 5000, 1000);
      EXPECT_NEAR(filter.model().lift_mm_s2.z(), 2000, 1000);
      EXPECT_NEAR(filter.model().lift_mm_s2.x(), 0, 1000);
    } else {
      EXPECT_EQ(filter.model().lift_mm_s2.norm(), 0.0);
    }
    const BallState ahead = truth_model.Propagate(truth, 0.1);
    const BallState predicted = filter.model().Propagate(filter.state(), 0.1);
    error[with_lift] = (predicted.head<3>() - ahead.head<3>()).norm();
  }
  EXPECT_LT(error[1], 40.0);
  EXPECT_GT(error[0], 4 * error[1]);
}

}  // namespace
}  // namespace stereotrack
