#pragma once

// Extended Kalman filter of a ball in flight: state position + velocity in the goal frame, and
// optionally a constant lift (BallFilterOptions::lift_prior_mm_s2), motion by BallisticModel
// (gravity is the known input, drag and bounces are modelled), white acceleration noise for
// what the model leaves out (wind, a lift's change), 3D position measurements with their
// covariance. dt comes from the frames' timestamps, so missed frames are simply longer
// predictions.

#include <Eigen/Core>

#include "stereotrack/ball/ballistic_model.h"

namespace stereotrack {

struct BallFilterOptions {
  /// Spectral density of the unmodelled acceleration, as a standard deviation over one second
  /// (mm/s^2): Q = q^2 [dt^3/3, dt^2/2; dt^2/2, dt] per axis.
  double acceleration_noise_mm_s2 = 100;
  /// With a positive lift_prior_mm_s2 the filter also estimates a constant extra acceleration
  /// (the Magnus lift of a spinning ball, which bends a shot by metres per second squared): its
  /// prior standard deviation per axis, and how fast it may drift (mm/s^2 over one second).
  /// 0: no lift state.
  double lift_prior_mm_s2 = 0;
  double lift_noise_mm_s2 = 300;

  void Check() const;
};

class BallFilter {
 public:
  BallFilter(const BallisticModel& model, const BallFilterOptions& options);

  // Starts from a state and its covariance at time `time_s`.
  void Init(double time_s, const BallState& state, const Eigen::Matrix<double, 6, 6>& covariance);
  // Moves the estimate to `time_s` (not earlier than the current time).
  void PredictTo(double time_s);
  // The normalised innovation squared (chi-square, 3 dof) a position measurement would have.
  double Mahalanobis(const Eigen::Vector3d& position, const Eigen::Matrix3d& covariance) const;
  // Corrects with a measured position (mm, goal frame) of covariance `covariance`.
  void Update(const Eigen::Vector3d& position, const Eigen::Matrix3d& covariance);

  double time_s() const { return time_s_; }
  const BallState& state() const { return state_; }
  // Of the position and velocity (the lift's part left out).
  const Eigen::Matrix<double, 6, 6>& covariance() const { return covariance_; }
  // The flight model with the lift estimated so far: what predictions should use.
  const BallisticModel& model() const { return model_; }

 private:
  // The filter's own state size: 6, or 9 with the lift.
  int Size() const { return options_.lift_prior_mm_s2 > 0 ? 9 : 6; }

  BallisticModel model_;
  BallFilterOptions options_;
  double time_s_ = 0;
  BallState state_ = BallState::Zero();
  Eigen::Matrix<double, 6, 6> covariance_ = Eigen::Matrix<double, 6, 6>::Identity();
  /// Covariance of (position, velocity[, lift]).
  Eigen::MatrixXd full_covariance_ = Eigen::MatrixXd::Identity(6, 6);
};

}  // namespace stereotrack
