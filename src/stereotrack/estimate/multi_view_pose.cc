#include "stereotrack/estimate/multi_view_pose.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <cmath>
#include <stdexcept>

#include "stereotrack/core/opencv_camera_model.h"

namespace stereotrack {
namespace {

// One point in one view: its pixel under view_from_reference * reference_from_object.
struct ViewPointResidual {
  ViewPointResidual(const Camera::Params& params,
                    const Rigid3d& view_from_reference,
                    const Eigen::Vector3d& object,
                    const Eigen::Vector2d& observed)
      : params_(params),
        rotation_(view_from_reference.rotation.toRotationMatrix()),
        translation_(view_from_reference.translation),
        object_(object),
        observed_(observed) {}

  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    const T in_object[3] = {T(object_.x()), T(object_.y()), T(object_.z())};
    T in_reference[3];
    ceres::AngleAxisRotatePoint(pose, in_object, in_reference);
    for (int k = 0; k < 3; ++k) in_reference[k] += pose[3 + k];
    T in_view[3];
    for (int r = 0; r < 3; ++r) {
      in_view[r] = T(translation_[r]);
      for (int c = 0; c < 3; ++c) in_view[r] += T(rotation_(r, c)) * in_reference[c];
    }
    T params[Camera::Params().size()];
    for (size_t k = 0; k < params_.size(); ++k) params[k] = T(params_[k]);
    T pixel[2];
    OpenCvCameraModel::ImgFromCam(params, in_view, pixel);
    residual[0] = pixel[0] - T(observed_.x());
    residual[1] = pixel[1] - T(observed_.y());
    return true;
  }

  Camera::Params params_;
  Eigen::Matrix3d rotation_;
  Eigen::Vector3d translation_;
  Eigen::Vector3d object_;
  Eigen::Vector2d observed_;
};

}  // namespace

double MultiViewRms(const std::vector<PoseView>& views, const Rigid3d& reference_from_object) {
  double sum = 0;
  int n = 0;
  for (const PoseView& view : views) {
    const Rigid3d view_from_object = view.view_from_reference * reference_from_object;
    for (size_t i = 0; i < view.object.size(); ++i) {
      const Eigen::Vector3d x = view_from_object * view.object[i];
      if (x.z() <= 0) return INFINITY;
      sum += (view.camera.Project(x) - view.image[i]).squaredNorm();
      ++n;
    }
  }
  return n > 0 ? std::sqrt(sum / n) : INFINITY;
}

MultiViewPose RefineMultiViewPose(const std::vector<PoseView>& views, const Rigid3d& start) {
  std::array<double, 6> pose = ToAngleAxisTranslation(start);
  ceres::Problem problem;
  int points = 0;
  for (const PoseView& view : views) {
    // (Not CHECK: Ceres brings glog's macro of that name.)
    if (view.object.size() != view.image.size()) {
      throw std::invalid_argument("multi-view pose: a view's points and pixels differ in number");
    }
    for (size_t i = 0; i < view.object.size(); ++i) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<ViewPointResidual, 2, 6>(new ViewPointResidual(
              view.camera.params(), view.view_from_reference, view.object[i], view.image[i])),
          nullptr,
          pose.data());
      ++points;
    }
  }
  MultiViewPose result;
  result.reference_from_object = start;
  result.covariance.diagonal().setConstant(INFINITY);
  if (points == 0) return result;
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 30;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  result.reference_from_object = FromAngleAxisTranslation(pose);
  // Residuals and the Jacobian at the solution.
  std::vector<double> residuals;
  ceres::CRSMatrix crs;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, &residuals, nullptr, &crs);
  double sum = 0;
  size_t r = 0;
  for (const PoseView& view : views) {
    std::vector<double>& errors = result.residuals.emplace_back();
    for (size_t i = 0; i < view.object.size(); ++i, r += 2) {
      errors.push_back(std::hypot(residuals[r], residuals[r + 1]));
      sum += residuals[r] * residuals[r] + residuals[r + 1] * residuals[r + 1];
    }
  }
  result.rms_px = std::sqrt(sum / points);
  if (points < 4) return result;
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int row = 0; row < crs.num_rows; ++row) {
    for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k)
      jacobian(row, crs.cols[k]) = crs.values[k];
  }
  const double sigma2 = sum / std::max(1, 2 * points - 6);
  result.covariance = sigma2 * (jacobian.transpose() * jacobian).inverse();
  return result;
}

Eigen::Vector3d PointSigma(const MultiViewPose& pose, const Eigen::Vector3d& x_in_object) {
  if (!std::isfinite(pose.covariance(0, 0))) return Eigen::Vector3d::Constant(INFINITY);
  const std::array<double, 6> p = ToAngleAxisTranslation(pose.reference_from_object);
  // The point's Jacobian in (rotation vector, translation) by central differences.
  Eigen::Matrix<double, 3, 6> d;
  for (int k = 0; k < 6; ++k) {
    std::array<double, 6> plus = p, minus = p;
    const double h = k < 3 ? 1e-6 : 1e-3;
    plus[k] += h;
    minus[k] -= h;
    d.col(k) = (FromAngleAxisTranslation(plus) * x_in_object -
                FromAngleAxisTranslation(minus) * x_in_object) /
               (2 * h);
  }
  const Eigen::Matrix3d covariance = d * pose.covariance * d.transpose();
  return covariance.diagonal().cwiseMax(0).cwiseSqrt();
}

}  // namespace stereotrack
