#include "stereotrack/estimate/triangulation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace stereotrack {
namespace {

Rigid3d LeftFromRight() {
  return Rigid3d(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                 Eigen::Vector3d(120, 1, -2));
}

TEST(Triangulation, ExactRaysMeetAtThePoint) {
  const Rigid3d left_from_right = LeftFromRight();
  const Eigen::Vector3d point(-800, 300, 4000);
  const Eigen::Vector3d in_right = left_from_right.Inverse() * point;
  const auto result =
      TriangulateMidpoint(point.normalized(), in_right.normalized(), left_from_right);
  ASSERT_TRUE(result.has_value());
  EXPECT_LT((result->point - point).norm(), 1e-6);
  EXPECT_LT(result->gap_mm, 1e-6);
  // Parallel rays, and rays that meet behind the cameras, give nothing.
  EXPECT_FALSE(TriangulateMidpoint(Eigen::Vector3d::UnitZ(),
                                   left_from_right.rotation.inverse() * Eigen::Vector3d::UnitZ(),
                                   left_from_right)
                   .has_value());
  EXPECT_FALSE(TriangulateMidpoint(-point.normalized(), -in_right.normalized(), left_from_right)
                   .has_value());
}

// Pixel noise of sigma on both images: the spread of the triangulated points is what
// StereoPointCovariance says, depth included.
TEST(Triangulation, CovarianceMatchesTheSpread) {
  const double f = 640, sigma = 0.3;
  const Rigid3d left_from_right(Eigen::Quaterniond::Identity(), Eigen::Vector3d(120, 0, 0));
  const Eigen::Vector3d point(500, -200, 5000);
  const Eigen::Vector3d in_right = left_from_right.Inverse() * point;
  std::mt19937 random(1);
  std::normal_distribution<double> noise(0.0, sigma / f);
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d l(
        point.x() / point.z() + noise(random), point.y() / point.z() + noise(random), 1);
    const Eigen::Vector3d r(in_right.x() / in_right.z() + noise(random),
                            in_right.y() / in_right.z() + noise(random),
                            1);
    const auto result = TriangulateMidpoint(l.normalized(), r.normalized(), left_from_right);
    ASSERT_TRUE(result.has_value());
    sum += (result->point - point) * (result->point - point).transpose();
  }
  const Eigen::Matrix3d sampled = sum / n;
  const Eigen::Matrix3d predicted = StereoPointCovariance(point, f, 120, sigma);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(
        std::sqrt(sampled(k, k)), std::sqrt(predicted(k, k)), 0.1 * std::sqrt(predicted(k, k)))
        << "axis " << k;
  }
}

}  // namespace
}  // namespace stereotrack
