#pragma once

// The residuals of RefineRig (rig_refinement.cc, its only user): the right camera as the fit
// moves it, a match's Sampson distance and a known distance's misfit under it, for Ceres's
// automatic derivatives.

#include <ceres/rotation.h>

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/stereo_rig.h"

namespace stereotrack::internal {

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

// The right camera under the fit's parameters: turned by `omega` (a rotation vector in its own
// frame), its centre moved by `turn` (radians towards u and v on the sphere about the left
// camera, the baseline's length kept). `rotation` is right_from_left's, `centre` the right
// camera's centre in the left frame.
template <typename T>
struct MovedRight {
  Eigen::Matrix<T, 3, 3> rotation;
  Eigen::Matrix<T, 3, 1> centre;

  MovedRight(const RightPose& pose, const T* omega, const T* turn) {
    using Vector3 = Eigen::Matrix<T, 3, 1>;
    for (int c = 0; c < 3; ++c) {
      const Vector3 column = pose.rotation.col(c).cast<T>();
      Vector3 turned;
      ceres::AngleAxisRotatePoint(omega, column.data(), turned.data());
      rotation.col(c) = turned;
    }
    const Vector3 moved = pose.centre.normalized().cast<T>() + turn[0] * pose.across_u.cast<T>() +
                          turn[1] * pose.across_v.cast<T>();
    centre = moved.normalized() * T(pose.centre.norm());
  }
};

// A right point's undistorted normalised coordinates, homogeneous, under a focal length scaled
// by `scale`.
template <typename T>
Eigen::Matrix<T, 3, 1> RightRay(const RightPoint& right, const T& scale) {
  const Eigen::Matrix<T, 2, 1> moved = right.undistorted.cast<T>() + right.jacobian.cast<T>() *
                                                                         right.distorted.cast<T>() *
                                                                         (T(1) / scale - T(1));
  return {moved.x(), moved.y(), T(1)};
}

// A match's Sampson distance (right image px) under the moved right camera (MovedRight) and
// its focal length scaled by `scale`, times `weight`.
struct SampsonResidual {
  SampsonResidual(const RightPose& pose,
                  const Eigen::Vector2d& left,
                  const RightPoint& right,
                  double focal_px,
                  double weight = 1)
      : pose_(pose), left_(left), right_(right), focal_px_(focal_px), weight_(weight) {}

  template <typename T>
  bool operator()(const T* omega, const T* turn, const T* scale, T* residual) const {
    using Vector3 = Eigen::Matrix<T, 3, 1>;
    const MovedRight<T> moved(pose_, omega, turn);
    const Eigen::Matrix<T, 3, 3>& rotation = moved.rotation;
    const Vector3 translation = -(rotation * moved.centre);
    Eigen::Matrix<T, 3, 3> cross;
    cross << T(0), -translation.z(), translation.y(), translation.z(), T(0), -translation.x(),
        -translation.y(), translation.x(), T(0);
    const Eigen::Matrix<T, 3, 3> essential = cross * rotation;
    const Vector3 l(T(left_.x()), T(left_.y()), T(1));
    const Vector3 r = RightRay(right_, scale[0]);
    const Vector3 el = essential * l, er = essential.transpose() * r;
    const T denominator =
        sqrt(el.x() * el.x() + el.y() * el.y() + er.x() * er.x() + er.y() * er.y());
    residual[0] = T(weight_ * focal_px_) * r.dot(el) / denominator;
    return true;
  }

  const RightPose& pose_;
  Eigen::Vector2d left_;
  const RightPoint& right_;
  double focal_px_;
  double weight_;
};

// Two matches triangulated under the moved right camera (midpoint of the rays): their distance
// minus the known one (mm), times `weight`. The baseline's length sets the scale, so a turn
// that moves the points in depth (about the y axis of a side-by-side rig, which the epipolar
// lines hardly show) changes the distance.
struct DistanceResidual {
  DistanceResidual(const RightPose& pose,
                   std::array<const Eigen::Vector2d*, 2> left,
                   std::array<const RightPoint*, 2> right,
                   double mm,
                   double weight)
      : pose_(pose), left_(left), right_(right), mm_(mm), weight_(weight) {}

  template <typename T>
  bool operator()(const T* omega, const T* turn, const T* scale, T* residual) const {
    using Vector3 = Eigen::Matrix<T, 3, 1>;
    const MovedRight<T> moved(pose_, omega, turn);
    const Vector3& centre = moved.centre;
    std::array<Vector3, 2> points;
    for (int k = 0; k < 2; ++k) {
      const Vector3 a(T(left_[k]->x()), T(left_[k]->y()), T(1));
      const Vector3 b = moved.rotation.transpose() * RightRay(*right_[k], scale[0]);
      // s a = centre + t b, in the least-squares sense.
      const T aa = a.dot(a), ab = a.dot(b), bb = b.dot(b), ac = a.dot(centre), bc = b.dot(centre);
      const T det = ab * ab - aa * bb;
      // Parallel rays (a point at infinity) say nothing of a distance.
      using std::abs;
      if (abs(det) < T(1e-12)) {
        residual[0] = T(0);
        return true;
      }
      const T s = (ab * bc - bb * ac) / det;
      const T t = (aa * bc - ab * ac) / det;
      points[k] = T(0.5) * (s * a + centre + t * b);
    }
    residual[0] = T(weight_) * ((points[0] - points[1]).norm() - T(mm_));
    return true;
  }

  const RightPose& pose_;
  std::array<const Eigen::Vector2d*, 2> left_;
  std::array<const RightPoint*, 2> right_;
  double mm_;
  double weight_;
};

}  // namespace stereotrack::internal
