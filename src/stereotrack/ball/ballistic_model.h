#pragma once

// The flight of a ball: gravity, quadratic air drag and a constant lift (a = g - k |v| v + l)
// and bounces on the ground
// plane z = 0 of the goal frame, integrated with fixed RK4 steps. The state is position (mm)
// and velocity (mm/s) in the goal frame.

#include <Eigen/Core>

#include "stereotrack/ball/goal_description.h"

namespace stereotrack {

using BallState = Eigen::Matrix<double, 6, 1>;  ///< x y z vx vy vz (mm, mm/s)

struct BallisticModel {
  /// Gravity along -z (mm/s^2).
  double gravity_mm_s2 = 9810;
  /// k in a = g - k |v| v (1/mm); 0 for no drag.
  double drag_per_mm = 0;
  /// The ball bounces when its centre comes within this height of the ground (mm).
  double radius_mm = 110;
  double restitution = 0.6;
  double bounce_friction = 0.8;
  /// Longest integration step (s).
  double max_step_s = 0.002;
  /// A constant extra acceleration (mm/s^2): the Magnus lift of a spinning ball, as the filter
  /// estimates it (zero: none).
  Eigen::Vector3d lift_mm_s2 = Eigen::Vector3d::Zero();

  static BallisticModel FromGoal(const GoalDescription& goal);

  Eigen::Vector3d Acceleration(const Eigen::Vector3d& velocity) const;
  // The state `dt` seconds later (dt >= 0).
  BallState Propagate(const BallState& state, double dt) const;
  // d Propagate / d state by central differences (6x6).
  Eigen::Matrix<double, 6, 6> Jacobian(const BallState& state, double dt) const;

  // One RK4 step of length h, with the bounce applied at its end.
  BallState Step(const BallState& state, double h) const;
};

}  // namespace stereotrack
