#include "stereotrack/core/rigid3.h"

#include <gtest/gtest.h>

namespace stereotrack {
namespace {

Rigid3d SomePose(double angle, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  return Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized())), t);
}

TEST(Rigid3d, ComposesLeftToRight) {
  const Rigid3d a_from_b = SomePose(0.3, {1, 2, 3}, {10, -5, 2});
  const Rigid3d b_from_c = SomePose(-1.1, {0, 1, 0.2}, {-1, 4, 100});
  const Eigen::Vector3d x_in_c(3, -7, 250);
  const Eigen::Vector3d direct = a_from_b * (b_from_c * x_in_c);
  EXPECT_LT(((a_from_b * b_from_c) * x_in_c - direct).norm(), 1e-12);
}

TEST(Rigid3d, InverseUndoes) {
  const Rigid3d a_from_b = SomePose(2.0, {-1, 0.5, 3}, {100, 20, -30});
  const Eigen::Vector3d x(1, 2, 3);
  EXPECT_LT((a_from_b.Inverse() * (a_from_b * x) - x).norm(), 1e-12);
  const Rigid3d identity = a_from_b * a_from_b.Inverse();
  EXPECT_LT(identity.translation.norm(), 1e-12);
  EXPECT_NEAR(std::abs(identity.rotation.w()), 1.0, 1e-12);
}

TEST(Rigid3d, MatrixMatchesQuaternion) {
  const Rigid3d pose = SomePose(0.7, {0, 0, 1}, {1, 2, 3});
  const Eigen::Vector3d x(4, 5, 6);
  EXPECT_LT((pose.ToMatrix() * x.homogeneous() - pose * x).norm(), 1e-12);
  const Rigid3d from_matrix(pose.ToMatrix().leftCols<3>().eval(), pose.translation);
  EXPECT_LT((from_matrix * x - pose * x).norm(), 1e-12);
}

}  // namespace
}  // namespace stereotrack
