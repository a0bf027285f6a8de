#include "stereotrack/track/ball_filter.h"

#include <Eigen/Cholesky>

#include "stereotrack/util/error.h"

namespace stereotrack {

void BallFilterOptions::Check() const {
  THROW_CHECK(acceleration_noise_mm_s2 > 0,
              "ball filter: acceleration_noise_mm_s2 must be positive, got {}",
              acceleration_noise_mm_s2);
}

BallFilter::BallFilter(const BallisticModel& model, const BallFilterOptions& options)
    : model_(model), options_(options) {
  options_.Check();
}

void BallFilter::Init(double time_s,
                      const BallState& state,
                      const Eigen::Matrix<double, 6, 6>& covariance) {
  time_s_ = time_s;
  state_ = state;
  covariance_ = covariance;
}

void BallFilter::PredictTo(double time_s) {
  const double dt = time_s - time_s_;
  CHECK(dt >= 0);
  if (dt == 0) return;
  const Eigen::Matrix<double, 6, 6> f = model_.Jacobian(state_, dt);
  state_ = model_.Propagate(state_, dt);
  const double q = options_.acceleration_noise_mm_s2 * options_.acceleration_noise_mm_s2;
  Eigen::Matrix<double, 6, 6> noise = Eigen::Matrix<double, 6, 6>::Zero();
  noise.topLeftCorner<3, 3>().diagonal().setConstant(q * dt * dt * dt / 3);
  noise.topRightCorner<3, 3>().diagonal().setConstant(q * dt * dt / 2);
  noise.bottomLeftCorner<3, 3>().diagonal().setConstant(q * dt * dt / 2);
  noise.bottomRightCorner<3, 3>().diagonal().setConstant(q * dt);
  covariance_ = f * covariance_ * f.transpose() + noise;
  time_s_ = time_s;
}

double BallFilter::Mahalanobis(const Eigen::Vector3d& position,
                               const Eigen::Matrix3d& covariance) const {
  const Eigen::Vector3d innovation = position - state_.head<3>();
  const Eigen::Matrix3d s = covariance_.topLeftCorner<3, 3>() + covariance;
  return innovation.dot(s.ldlt().solve(innovation));
}

void BallFilter::Update(const Eigen::Vector3d& position, const Eigen::Matrix3d& covariance) {
  const Eigen::Vector3d innovation = position - state_.head<3>();
  const Eigen::Matrix3d s = covariance_.topLeftCorner<3, 3>() + covariance;
  // K = P H^T S^-1 with H = [I 0].
  const Eigen::Matrix<double, 6, 3> gain =
      s.ldlt().solve(covariance_.leftCols<3>().transpose()).transpose();
  state_ += gain * innovation;
  // Joseph form keeps the covariance symmetric and positive.
  Eigen::Matrix<double, 6, 6> i_kh = Eigen::Matrix<double, 6, 6>::Identity();
  i_kh.leftCols<3>() -= gain;
  covariance_ = i_kh * covariance_ * i_kh.transpose() + gain * covariance * gain.transpose();
}

}  // namespace stereotrack
