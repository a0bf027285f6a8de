#pragma once

// Extended Kalman filter of a ball in flight: state position + velocity in the goal frame,
// motion by BallisticModel (gravity is the known input, drag and bounces are modelled), white
// acceleration noise for what the model leaves out (spin, wind), 3D position measurements with
// their covariance. dt comes from the frames' timestamps, so missed frames are simply longer
// predictions.

#include <Eigen/Core>

#include "stereotrack/track/ballistic_model.h"

namespace stereotrack {

struct BallFilterOptions {
  /// Spectral density of the unmodelled acceleration, as a standard deviation over one second
  /// (mm/s^2): Q = q^2 [dt^3/3, dt^2/2; dt^2/2, dt] per axis.
  double acceleration_noise_mm_s2 = 100;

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
  const Eigen::Matrix<double, 6, 6>& covariance() const { return covariance_; }
  const BallisticModel& model() const { return model_; }

 private:
  BallisticModel model_;
  BallFilterOptions options_;
  double time_s_ = 0;
  BallState state_ = BallState::Zero();
  Eigen::Matrix<double, 6, 6> covariance_ = Eigen::Matrix<double, 6, 6>::Identity();
};

}  // namespace stereotrack
