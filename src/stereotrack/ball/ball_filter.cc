#include "stereotrack/ball/ball_filter.h"

#include <Eigen/Cholesky>

#include "stereotrack/util/error.h"

namespace stereotrack {

void BallFilterOptions::Check() const {
  THROW_CHECK(acceleration_noise_mm_s2 > 0,
              "ball filter: acceleration_noise_mm_s2 must be positive, got {}",
              acceleration_noise_mm_s2);
  THROW_CHECK(lift_prior_mm_s2 >= 0 && lift_noise_mm_s2 >= 0,
              "ball filter: the lift's prior and noise must be >= 0");
}

BallFilter::BallFilter(const BallisticModel& model, const BallFilterOptions& options)
    : model_(model), options_(options) {
  options_.Check();
  full_covariance_ = Eigen::MatrixXd::Identity(Size(), Size());
}

void BallFilter::Init(double time_s,
                      const BallState& state,
                      const Eigen::Matrix<double, 6, 6>& covariance) {
  time_s_ = time_s;
  state_ = state;
  model_.lift_mm_s2.setZero();
  full_covariance_ = Eigen::MatrixXd::Zero(Size(), Size());
  full_covariance_.topLeftCorner<6, 6>() = covariance;
  if (Size() == 9) {
    full_covariance_.bottomRightCorner<3, 3>().diagonal().setConstant(options_.lift_prior_mm_s2 *
                                                                      options_.lift_prior_mm_s2);
  }
  covariance_ = covariance;
}

void BallFilter::PredictTo(double time_s) {
  const double dt = time_s - time_s_;
  CHECK(dt >= 0);
  if (dt == 0) return;
  const int n = Size();
  Eigen::MatrixXd f = Eigen::MatrixXd::Identity(n, n);
  f.topLeftCorner<6, 6>() = model_.Jacobian(state_, dt);
  if (n == 9) {
    // How the lift moves the state, by central differences (the lift itself stays).
    for (int k = 0; k < 3; ++k) {
      const double delta = 100;  // mm/s^2
      BallisticModel plus = model_, minus = model_;
      plus.lift_mm_s2(k) += delta;
      minus.lift_mm_s2(k) -= delta;
      f.block<6, 1>(0, 6 + k) =
          (plus.Propagate(state_, dt) - minus.Propagate(state_, dt)) / (2 * delta);
    }
  }
  state_ = model_.Propagate(state_, dt);
  const double q = options_.acceleration_noise_mm_s2 * options_.acceleration_noise_mm_s2;
  Eigen::MatrixXd noise = Eigen::MatrixXd::Zero(n, n);
  noise.topLeftCorner<3, 3>().diagonal().setConstant(q * dt * dt * dt / 3);
  noise.block<3, 3>(0, 3).diagonal().setConstant(q * dt * dt / 2);
  noise.block<3, 3>(3, 0).diagonal().setConstant(q * dt * dt / 2);
  noise.block<3, 3>(3, 3).diagonal().setConstant(q * dt);
  if (n == 9) {
    noise.bottomRightCorner<3, 3>().diagonal().setConstant(options_.lift_noise_mm_s2 *
                                                           options_.lift_noise_mm_s2 * dt);
  }
  full_covariance_ = f * full_covariance_ * f.transpose() + noise;
  covariance_ = full_covariance_.topLeftCorner<6, 6>();
  time_s_ = time_s;
}

double BallFilter::Mahalanobis(const Eigen::Vector3d& position,
                               const Eigen::Matrix3d& covariance) const {
  const Eigen::Vector3d innovation = position - state_.head<3>();
  const Eigen::Matrix3d s = covariance_.topLeftCorner<3, 3>() + covariance;
  return innovation.dot(s.ldlt().solve(innovation));
}

void BallFilter::Update(const Eigen::Vector3d& position, const Eigen::Matrix3d& covariance) {
  const int n = Size();
  const Eigen::Vector3d innovation = position - state_.head<3>();
  const Eigen::Matrix3d s = full_covariance_.topLeftCorner<3, 3>() + covariance;
  // K = P H^T S^-1 with H = [I 0].
  const Eigen::MatrixXd gain =
      s.ldlt().solve(full_covariance_.leftCols<3>().transpose()).transpose();
  const Eigen::VectorXd correction = gain * innovation;
  state_ += correction.head<6>();
  if (n == 9) model_.lift_mm_s2 += correction.tail<3>();
  // Joseph form keeps the covariance symmetric and positive.
  Eigen::MatrixXd i_kh = Eigen::MatrixXd::Identity(n, n);
  i_kh.leftCols<3>() -= gain;
  full_covariance_ =
      i_kh * full_covariance_ * i_kh.transpose() + gain * covariance * gain.transpose();
  covariance_ = full_covariance_.topLeftCorner<6, 6>();
}

}  // namespace stereotrack
