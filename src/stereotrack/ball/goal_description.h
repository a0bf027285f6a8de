#pragma once

// The goal, the ball and the goalkeeper's arm as `goal.yaml` describes them (issue "ball").
//
// Goal frame: origin at the middle of the goal line on the ground, x into the field (normal to
// the goal mouth), y along the goal line to the left as seen from the goal, z up. The mouth is
// x = 0, |y| <= width / 2, 0 <= z <= height.
//
// The arm: a rod turning in the goal plane (x = 0) about `arm_pivot_mm`; angle 0 points along
// +y, 90 degrees up (+z). It blocks the ball when the crossing point lies within the rod's
// length plus the ball's radius of the pivot and the rod points at it.

#include <Eigen/Core>
#include <string>

#include "stereotrack/core/rigid3.h"

namespace stereotrack {

struct GoalDescription {
  /// x_goal = goal_from_rig * x_rig (mm).
  Rigid3d goal_from_rig;
  double goal_width_mm = 7320;
  double goal_height_mm = 2440;
  /// The ball: size, and what its flight model needs (size-5 football on grass).
  double ball_diameter_mm = 220;
  double ball_mass_kg = 0.43;
  double ball_drag_coefficient = 0.25;
  /// Vertical speed kept in a bounce, and horizontal speed kept in it.
  double ball_restitution = 0.6;
  double ball_bounce_friction = 0.8;
  /// The arm (see above).
  Eigen::Vector3d arm_pivot_mm = Eigen::Vector3d(0, 0, 1000);
  double arm_length_mm = 1300;
  double arm_max_speed_deg_s = 720;
  double arm_max_accel_deg_s2 = 7200;
  /// Where the arm rests between shots (degrees; -90 hangs down).
  double arm_home_deg = -90;

  // Throws Error naming `source` unless sizes and the arm's limits are positive, the pivot lies
  // in the goal plane, and the cameras are in front of the goal line's far side (the goal is not
  // behind them: the mouth's centre has positive depth in the rig frame).
  void Check(const std::string& source) const;

  // Quadratic drag per unit length, k in a = g - k |v| v (1/mm), from size, mass and drag
  // coefficient at sea-level air density.
  double DragPerMm() const;
};

}  // namespace stereotrack
