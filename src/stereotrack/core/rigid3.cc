#include "stereotrack/core/rigid3.h"

namespace stereotrack {

Rigid3d::Rigid3d(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation)
    : rotation(rotation.normalized()), translation(translation) {}

Rigid3d::Rigid3d(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation)
    : rotation(Eigen::Quaterniond(rotation).normalized()), translation(translation) {}

Rigid3d Rigid3d::Inverse() const {
  const Eigen::Quaterniond inverse = rotation.conjugate();
  return Rigid3d(inverse, -(inverse * translation));
}

Eigen::Matrix<double, 3, 4> Rigid3d::ToMatrix() const {
  Eigen::Matrix<double, 3, 4> matrix;
  matrix.leftCols<3>() = rotation.toRotationMatrix();
  matrix.col(3) = translation;
  return matrix;
}

Rigid3d operator*(const Rigid3d& a_from_b, const Rigid3d& b_from_c) {
  return Rigid3d(a_from_b.rotation * b_from_c.rotation, a_from_b * b_from_c.translation);
}

Eigen::Matrix3d EssentialMatrix(const Rigid3d& right_from_left) {
  const Eigen::Vector3d& t = right_from_left.translation;
  Eigen::Matrix3d skew;
  skew << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  return skew * right_from_left.rotation.toRotationMatrix();
}

std::array<double, 6> ToAngleAxisTranslation(const Rigid3d& pose) {
  const Eigen::AngleAxisd a(pose.rotation);
  const Eigen::Vector3d v = a.angle() * a.axis();
  return {v.x(), v.y(), v.z(), pose.translation.x(), pose.translation.y(), pose.translation.z()};
}

Rigid3d FromAngleAxisTranslation(const std::array<double, 6>& p) {
  const Eigen::Vector3d v(p[0], p[1], p[2]);
  const double angle = v.norm();
  const Eigen::Quaterniond q = angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle))
                                         : Eigen::Quaterniond::Identity();
  return Rigid3d(q, Eigen::Vector3d(p[3], p[4], p[5]));
}

}  // namespace stereotrack
