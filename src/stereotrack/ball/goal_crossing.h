#pragma once

// Where and when a ball's flight, as the filter knows it, crosses the goal plane x = 0, with
// the uncertainty carried over from the state's covariance (first order: the crossing's
// Jacobian by central differences).

#include <Eigen/Core>
#include <optional>

#include "stereotrack/ball/ballistic_model.h"

namespace stereotrack {

struct GoalCrossing {
  /// Crossing point of the ball's centre (goal frame, mm).
  double y_mm = 0;
  double z_mm = 0;
  /// Seconds from the state's time to the crossing.
  double time_left_s = 0;
  /// Covariance of (y, z, time_left) (mm^2, mm*s, s^2).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

// The crossing within `horizon_s`, or nothing if the ball moves away from the goal or does not
// get there in time.
std::optional<GoalCrossing> PredictGoalCrossing(const BallisticModel& model,
                                                const BallState& state,
                                                const Eigen::Matrix<double, 6, 6>& covariance,
                                                double horizon_s = 2.0);

// The crossing of one state (no covariance) as (y, z, time), integrated in steps of `step_s`
// (0: the model's max_step_s), for the Jacobian and for tests.
std::optional<Eigen::Vector3d> CrossingOf(const BallisticModel& model,
                                          const BallState& state,
                                          double horizon_s,
                                          double step_s = 0);

}  // namespace stereotrack
