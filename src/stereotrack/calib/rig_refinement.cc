#include "stereotrack/calib/rig_refinement.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

// glog's CHECK (through Ceres) gives way to ours; nothing here uses glog's.
#undef CHECK
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

namespace stereotrack {
namespace {

constexpr double kDeg = 180 / M_PI;

// The rig's right camera as the fit moves it: right_from_left's rotation R, the right
// camera's centre C in the left frame and two unit directions u, v across C.
struct RightPose {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d centre;
  Eigen::Vector3d across_u, across_v;

  explicit RightPose(const StereoRig& rig) {
    const Rigid3d right_from_left = rig.right_from_left();
    rotation = right_from_left.rotation.toRotationMatrix();
    centre = rig.left_from_right().translation;
    const Eigen::Vector3d direction = centre.normalized();
    // Towards y (down) for a side-by-side rig, towards z for a vertical one.
    const Eigen::Vector3d first =
        std::abs(direction.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
    across_u = (first - first.dot(direction) * direction).normalized();
    across_v = direction.cross(across_u);
  }
};

// A right pixel as the fit sees it: its undistorted normalised coordinates, its distorted
// ones ((u - cx) / fx, (v - cy) / fy) and the undistortion's Jacobian there, so that a focal
// length scaled by s moves the undistorted point by J * distorted * (1 / s - 1) (first order).
struct RightPoint {
  Eigen::Vector2d undistorted = Eigen::Vector2d::Zero();
  Eigen::Vector2d distorted = Eigen::Vector2d::Zero();
  Eigen::Matrix2d jacobian = Eigen::Matrix2d::Identity();

  RightPoint(const Camera& camera, const Eigen::Vector2d& pixel) {
    undistorted = camera.UndistortPoint(pixel);
    distorted = {(pixel.x() - camera.cx()) / camera.fx(), (pixel.y() - camera.cy()) / camera.fy()};
    constexpr double kStep = 1e-4;
    jacobian.col(0) =
        (camera.UndistortPoint(pixel + Eigen::Vector2d(kStep * camera.fx(), 0)) - undistorted) /
        kStep;
    jacobian.col(1) =
        (camera.UndistortPoint(pixel + Eigen::Vector2d(0, kStep * camera.fy())) - undistorted) /
        kStep;
  }
};

// A match's Sampson distance (right image px) under the right camera turned by `omega`
// (rotation vector in its own frame), its centre moved by `turn` (radians towards u and v)
// and its focal length scaled by `scale`.
struct SampsonResidual {
  SampsonResidual(const RightPose& pose,
                  const Eigen::Vector2d& left,
                  const RightPoint& right,
                  double focal_px)
      : pose_(pose), left_(left), right_(right), focal_px_(focal_px) {}

  template <typename T>
  bool operator()(const T* omega, const T* turn, const T* scale, T* residual) const {
    using Vector3 = Eigen::Matrix<T, 3, 1>;
    Eigen::Matrix<T, 3, 3> rotation;
    for (int c = 0; c < 3; ++c) {
      const Vector3 column = pose_.rotation.col(c).cast<T>();
      Vector3 turned;
      ceres::AngleAxisRotatePoint(omega, column.data(), turned.data());
      rotation.col(c) = turned;
    }
    const Vector3 moved = pose_.centre.normalized().cast<T>() + turn[0] * pose_.across_u.cast<T>() +
                          turn[1] * pose_.across_v.cast<T>();
    const Vector3 translation = -(rotation * (moved.normalized() * T(pose_.centre.norm())));
    Eigen::Matrix<T, 3, 3> cross;
    cross << T(0), -translation.z(), translation.y(), translation.z(), T(0), -translation.x(),
        -translation.y(), translation.x(), T(0);
    const Eigen::Matrix<T, 3, 3> essential = cross * rotation;
    const Vector3 l(T(left_.x()), T(left_.y()), T(1));
    const Eigen::Matrix<T, 2, 1> moved_right =
        right_.undistorted.cast<T>() +
        right_.jacobian.cast<T>() * right_.distorted.cast<T>() * (T(1) / scale[0] - T(1));
    const Vector3 r(moved_right.x(), moved_right.y(), T(1));
    const Vector3 el = essential * l, er = essential.transpose() * r;
    const T denominator =
        sqrt(el.x() * el.x() + el.y() * el.y() + er.x() * er.x() + er.y() * er.y());
    residual[0] = T(focal_px_) * r.dot(el) / denominator;
    return true;
  }

  const RightPose& pose_;
  Eigen::Vector2d left_;
  const RightPoint& right_;
  double focal_px_;
};

// The rig with the right camera moved by the fit's parameters.
StereoRig Moved(const StereoRig& rig,
                const RightPose& pose,
                const std::array<double, 3>& omega,
                const std::array<double, 2>& turn,
                double scale) {
  Eigen::Matrix3d rotation;
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector3d column = pose.rotation.col(c);
    ceres::AngleAxisRotatePoint(omega.data(), column.data(), rotation.col(c).data());
  }
  const Eigen::Vector3d moved =
      (pose.centre.normalized() + turn[0] * pose.across_u + turn[1] * pose.across_v).normalized() *
      pose.centre.norm();
  const Rigid3d right_from_left(rotation, -(rotation * moved));
  Camera::Params params = rig.right().params();
  params[0] *= scale;
  params[1] *= scale;
  StereoRig moved_rig(rig.left(),
                      Camera(rig.right().width(), rig.right().height(), params),
                      right_from_left.Inverse());
  moved_rig.set_timing(rig.timing());
  return moved_rig;
}

struct Fit {
  std::array<double, 3> omega{};
  std::array<double, 2> turn{};
  double scale = 1;
};

// Solves over `use` (indices into the undistorted pairs); `loss_px` > 0: under a Cauchy loss.
// Returns the residuals of every pair and, where asked, the covariance of the free parameters.
std::vector<double> Solve(const RightPose& pose,
                          const std::vector<Eigen::Vector2d>& left,
                          const std::vector<RightPoint>& right,
                          const std::vector<int>& use,
                          double focal_px,
                          bool free_focal,
                          double loss_px,
                          Fit* fit,
                          Eigen::MatrixXd* covariance) {
  ceres::Problem problem;
  for (int i : use) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SampsonResidual, 1, 3, 2, 1>(
                                 new SampsonResidual(pose, left[i], right[i], focal_px)),
                             loss_px > 0 ? new ceres::CauchyLoss(loss_px) : nullptr,
                             fit->omega.data(),
                             fit->turn.data(),
                             &fit->scale);
  }
  if (!free_focal) problem.SetParameterBlockConstant(&fit->scale);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 50;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  std::vector<double> residuals(left.size());
  for (size_t i = 0; i < left.size(); ++i) {
    SampsonResidual(pose, left[i], right[i], focal_px)(
        fit->omega.data(), fit->turn.data(), &fit->scale, &residuals[i]);
  }
  if (covariance) {
    std::vector<double> values;
    ceres::CRSMatrix crs;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, &values, nullptr, &crs);
    // The free parameters' columns (a constant block's are zero).
    const int free = free_focal ? 6 : 5;
    Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(crs.num_rows, free);
    for (int row = 0; row < crs.num_rows; ++row) {
      for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k) {
        if (crs.cols[k] < free) jacobian(row, crs.cols[k]) = crs.values[k];
      }
    }
    double sum2 = 0;
    for (double v : values) sum2 += v * v;
    const double sigma2 = sum2 / std::max<int>(1, static_cast<int>(values.size()) - free);
    const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    *covariance = sigma2 * normal.completeOrthogonalDecomposition().pseudoInverse();
    // A direction the matches do not constrain at all: infinite.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(normal);
    if (svd.singularValues().minCoeff() <= 1e-12 * svd.singularValues().maxCoeff()) {
      covariance->diagonal().setConstant(INFINITY);
    }
  }
  return residuals;
}

// How many distinct views: a view whose matched left corners nearly all (80 %) sit within
// half a pixel of the last distinct view's is the same view again (a static scene).
int DistinctViews(const std::vector<RigMatch>& matches) {
  std::vector<std::vector<Eigen::Vector2d>> views;
  for (const RigMatch& m : matches) {
    if (m.view >= static_cast<int>(views.size())) views.resize(m.view + 1);
    views[m.view].push_back(m.left_px);
  }
  int distinct = 0;
  const std::vector<Eigen::Vector2d>* last = nullptr;
  for (const std::vector<Eigen::Vector2d>& view : views) {
    if (view.empty()) continue;
    int same = 0;
    if (last) {
      for (const Eigen::Vector2d& p : view) {
        same += std::any_of(last->begin(), last->end(), [&](const Eigen::Vector2d& q) {
          return (p - q).squaredNorm() <= 0.25;
        });
      }
    }
    if (!last || same < 0.8 * view.size()) {
      ++distinct;
      last = &view;
    }
  }
  return distinct;
}

double EpipolarRms(const StereoRig& rig,
                   const std::vector<RigMatch>& matches,
                   const std::vector<int>& use) {
  double sum2 = 0;
  for (int i : use) {
    sum2 += std::pow(rig.EpipolarDistancePx(matches[i].left_px, matches[i].right_px), 2);
  }
  return use.empty() ? 0 : std::sqrt(sum2 / use.size());
}

}  // namespace

void RigRefinementOptions::Check() const {
  THROW_CHECK(loss_px > 0 && min_views >= 1 && min_matches >= 10 && max_rotation_stddev_deg > 0 &&
                  max_direction_stddev_deg > 0 && max_focal_stddev > 0,
              "rig refine: expected a positive loss, at least one view and ten matches, and "
              "positive limits on the standard deviations");
}

RigRefinement RefineRig(const StereoRig& rig,
                        const std::vector<RigMatch>& matches,
                        const RigRefinementOptions& options) {
  options.Check();
  RigRefinement result;
  result.rig = rig;
  result.matches = static_cast<int>(matches.size());
  result.views = DistinctViews(matches);
  if (result.views < options.min_views) {
    result.refused = fmt::format(
        "{} distinct view{} of the scene (at least {} needed): the footage shows the same view "
        "in every frame, or too few frames; film the rig's view while something moves or the "
        "rig turns",
        result.views,
        result.views == 1 ? "" : "s",
        options.min_views);
    return result;
  }
  if (result.matches < options.min_matches) {
    result.refused = fmt::format(
        "{} matches between the images (at least {} needed): too little texture, or the rig is "
        "too far off for its epipolar band",
        result.matches,
        options.min_matches);
    return result;
  }
  std::vector<Eigen::Vector2d> left;
  std::vector<RightPoint> right;
  for (const RigMatch& m : matches) {
    left.push_back(rig.left().UndistortPoint(m.left_px));
    right.emplace_back(rig.right(), m.right_px);
  }
  const RightPose pose(rig);
  const double focal_px = 0.5 * (rig.right().fx() + rig.right().fy());
  std::vector<int> all(matches.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  Fit fit;
  const std::vector<double> robust =
      Solve(pose, left, right, all, focal_px, options.focal, options.loss_px, &fit, nullptr);
  std::vector<double> absolute(robust.size());
  for (size_t i = 0; i < robust.size(); ++i) absolute[i] = std::abs(robust[i]);
  const double sigma = std::max(1.4826 * Median(absolute), 0.02);
  std::vector<int> inliers;
  for (size_t i = 0; i < absolute.size(); ++i) {
    if (absolute[i] <= 3 * sigma) inliers.push_back(static_cast<int>(i));
  }
  result.inliers = static_cast<int>(inliers.size());
  if (result.inliers < options.min_matches) {
    result.refused =
        fmt::format("only {} of {} matches agree on one epipolar geometry (at least {} needed)",
                    result.inliers,
                    result.matches,
                    options.min_matches);
    return result;
  }
  Eigen::MatrixXd covariance;
  Solve(pose, left, right, inliers, focal_px, options.focal, 0, &fit, &covariance);
  const Eigen::VectorXd stddev = covariance.diagonal().cwiseSqrt();
  for (int k = 0; k < 3; ++k) {
    result.rotation_deg(k) = fit.omega[k] * kDeg;
    result.rotation_stddev_deg(k) = stddev(k) * kDeg;
  }
  for (int k = 0; k < 2; ++k) {
    result.direction_deg(k) = fit.turn[k] * kDeg;
    result.direction_stddev_deg(k) = stddev(3 + k) * kDeg;
  }
  result.focal_scale = fit.scale;
  result.focal_scale_stddev = options.focal ? stddev(5) : 0;
  const StereoRig refined = Moved(rig, pose, fit.omega, fit.turn, fit.scale);
  result.epipolar_rms_before_px = EpipolarRms(rig, matches, inliers);
  result.epipolar_rms_after_px = EpipolarRms(refined, matches, inliers);
  // What the matches cannot determine.
  const double worst_rotation = result.rotation_stddev_deg.maxCoeff();
  const double worst_direction = result.direction_stddev_deg.maxCoeff();
  if (!(worst_rotation <= options.max_rotation_stddev_deg) ||
      !(worst_direction <= options.max_direction_stddev_deg) ||
      !(result.focal_scale_stddev <= options.max_focal_stddev)) {
    result.refused = fmt::format(
        "the matches do not determine the rig: standard deviations {:.4f} deg for the right "
        "camera's rotation, {:.3f} deg for the baseline's direction{} (limits {} and {} deg): "
        "a turn of the camera and a move of the baseline look alike when everything seen lies "
        "at one depth or far away; film a scene with things near and far",
        worst_rotation,
        worst_direction,
        options.focal
            ? fmt::format(", {:.5f} for the focal length's factor", result.focal_scale_stddev)
            : std::string(),
        options.max_rotation_stddev_deg,
        options.max_direction_stddev_deg);
    return result;
  }
  result.rig = refined;
  return result;
}

StereoRig TurnRightCamera(const StereoRig& rig,
                          const Eigen::Vector3d& turn_deg,
                          double focal_scale) {
  const Eigen::Vector3d omega = turn_deg / kDeg;
  return Moved(rig, RightPose(rig), {omega.x(), omega.y(), omega.z()}, {0, 0}, focal_scale);
}

double RightRotationDifferenceDeg(const StereoRig& a, const StereoRig& b) {
  const Eigen::Quaterniond difference =
      a.left_from_right().rotation * b.left_from_right().rotation.inverse();
  return Eigen::AngleAxisd(difference).angle() * kDeg;
}

}  // namespace stereotrack
