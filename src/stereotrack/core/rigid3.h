#pragma once

// A rigid transform named by what it maps (DESIGN.md): `a_from_b * x_in_b = x_in_a`.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace stereotrack {

struct Rigid3d {
  /// Rotation a_from_b (unit quaternion).
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  /// Translation a_from_b: the origin of b expressed in a (mm).
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Rigid3d() = default;
  Rigid3d(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation);
  // From a rotation matrix (re-orthonormalised through the quaternion) and a translation.
  Rigid3d(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

  // b_from_a.
  Rigid3d Inverse() const;
  // [R | t] as a 3x4 matrix.
  Eigen::Matrix<double, 3, 4> ToMatrix() const;

  Eigen::Vector3d operator*(const Eigen::Vector3d& x_in_b) const {
    return rotation * x_in_b + translation;
  }
};

// The six numbers of a pose as optimisers take them: the rotation vector (axis times angle,
// radians) then the translation; and back.
std::array<double, 6> ToAngleAxisTranslation(const Rigid3d& pose);
Rigid3d FromAngleAxisTranslation(const std::array<double, 6>& parameters);

// a_from_c = a_from_b * b_from_c.
Rigid3d operator*(const Rigid3d& a_from_b, const Rigid3d& b_from_c);

// The essential matrix of two views, E = [t]x R from right_from_left: x_right^T E x_left = 0
// for normalised coordinates (OpenCV's convention).
Eigen::Matrix3d EssentialMatrix(const Rigid3d& right_from_left);

}  // namespace stereotrack
