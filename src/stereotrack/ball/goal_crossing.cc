#include "stereotrack/ball/goal_crossing.h"

namespace stereotrack {

namespace {

// The Jacobian's neighbours need only first-order accuracy: coarser steps (s), 12 of them per
// frame.
constexpr double kJacobianStep = 0.006;

}  // namespace

std::optional<Eigen::Vector3d> CrossingOf(const BallisticModel& model,
                                          const BallState& state,
                                          double horizon_s,
                                          double step_s) {
  if (state(0) <= 0 || state(3) >= 0) return std::nullopt;
  const double h = step_s > 0 ? step_s : model.max_step_s;
  BallState x = state;
  for (double t = 0; t < horizon_s; t += h) {
    const BallState next = model.Step(x, h);
    if (next(0) <= 0) {
      const double w = x(0) / (x(0) - next(0));
      const BallState at = x + w * (next - x);
      return Eigen::Vector3d(at(1), at(2), t + w * h);
    }
    if (next(3) >= 0) return std::nullopt;  // stopped or turned back
    x = next;
  }
  return std::nullopt;
}

std::optional<GoalCrossing> PredictGoalCrossing(const BallisticModel& model,
                                                const BallState& state,
                                                const Eigen::Matrix<double, 6, 6>& covariance,
                                                double horizon_s) {
  const std::optional<Eigen::Vector3d> centre = CrossingOf(model, state, horizon_s);
  if (!centre) return std::nullopt;
  Eigen::Matrix<double, 3, 6> jacobian;
  for (int i = 0; i < 6; ++i) {
    const double delta = i < 3 ? 1.0 : 10.0;
    BallState plus = state, minus = state;
    plus(i) += delta;
    minus(i) -= delta;
    // Within the horizon a little past the centre's crossing, both neighbours cross too unless
    // the state grazes a turning point; then the one-sided difference stands in.
    const auto p = CrossingOf(model, plus, horizon_s + 0.1, kJacobianStep);
    const auto m = CrossingOf(model, minus, horizon_s + 0.1, kJacobianStep);
    if (p && m) {
      jacobian.col(i) = (*p - *m) / (2 * delta);
    } else if (p || m) {
      // One-sided: against the centre at the same step, so the step's own error cancels.
      const auto coarse = CrossingOf(model, state, horizon_s + 0.1, kJacobianStep);
      if (!coarse) {
        jacobian.col(i).setZero();
      } else {
        jacobian.col(i) = p ? (*p - *coarse) / delta : (*coarse - *m) / delta;
      }
    } else {
      jacobian.col(i).setZero();
    }
  }
  GoalCrossing crossing;
  crossing.y_mm = centre->x();
  crossing.z_mm = centre->y();
  crossing.time_left_s = centre->z();
  crossing.covariance = jacobian * covariance * jacobian.transpose();
  return crossing;
}

}  // namespace stereotrack
