#include "stereotrack/ball/ballistic_model.h"

#include <algorithm>
#include <cmath>

namespace stereotrack {
namespace {

// A ball meeting the ground slower than this (mm/s) rolls instead of bouncing.
constexpr double kRollingSpeed = 300;

}  // namespace

BallisticModel BallisticModel::FromGoal(const GoalDescription& goal) {
  BallisticModel model;
  model.drag_per_mm = goal.DragPerMm();
  model.radius_mm = 0.5 * goal.ball_diameter_mm;
  model.restitution = goal.ball_restitution;
  model.bounce_friction = goal.ball_bounce_friction;
  return model;
}

Eigen::Vector3d BallisticModel::Acceleration(const Eigen::Vector3d& velocity) const {
  return Eigen::Vector3d(0, 0, -gravity_mm_s2) - drag_per_mm * velocity.norm() * velocity +
         lift_mm_s2;
}

BallState BallisticModel::Step(const BallState& state, double h) const {
  const Eigen::Vector3d v = state.tail<3>();
  const Eigen::Vector3d a1 = Acceleration(v);
  const Eigen::Vector3d v2 = v + 0.5 * h * a1;
  const Eigen::Vector3d a2 = Acceleration(v2);
  const Eigen::Vector3d v3 = v + 0.5 * h * a2;
  const Eigen::Vector3d a3 = Acceleration(v3);
  const Eigen::Vector3d v4 = v + h * a3;
  const Eigen::Vector3d a4 = Acceleration(v4);
  BallState next;
  next.head<3>() = state.head<3>() + h / 6 * (v + 2 * v2 + 2 * v3 + v4);
  next.tail<3>() = v + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  if (next(2) < radius_mm && next(5) < 0) {
    next(2) = radius_mm;
    if (next(5) > -kRollingSpeed) {  // too slow to bounce: it rolls
      next(5) = 0;
    } else {
      next(5) *= -restitution;
      next(3) *= bounce_friction;
      next(4) *= bounce_friction;
    }
  }
  return next;
}

BallState BallisticModel::Propagate(const BallState& state, double dt) const {
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / max_step_s)));
  const double h = dt / steps;
  BallState x = state;
  for (int i = 0; i < steps; ++i) x = Step(x, h);
  return x;
}

Eigen::Matrix<double, 6, 6> BallisticModel::Jacobian(const BallState& state, double dt) const {
  Eigen::Matrix<double, 6, 6> jacobian;
  for (int i = 0; i < 6; ++i) {
    const double delta = i < 3 ? 1.0 : 10.0;  // mm, mm/s
    BallState plus = state, minus = state;
    plus(i) += delta;
    minus(i) -= delta;
    jacobian.col(i) = (Propagate(plus, dt) - Propagate(minus, dt)) / (2 * delta);
  }
  return jacobian;
}

}  // namespace stereotrack
