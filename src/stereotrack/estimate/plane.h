#pragma once

// Planes n·x + d = 0 (|n| = 1): the exact plane through three points, the least-squares plane
// of many, and the RANSAC estimator built from both.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace stereotrack {

struct Plane {
  /// Unit normal.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Offset: n·x + d = 0 on the plane (mm).
  double d = 0;

  double SignedDistance(const Eigen::Vector3d& x) const { return normal.dot(x) + d; }
};

// The plane through three points; nullopt if they are (nearly) collinear.
std::optional<Plane> PlaneThrough(const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c);

// Total least squares (the centroid and the direction of least spread); nullopt for fewer than
// three points or (nearly) collinear ones.
std::optional<Plane> FitPlane(const std::vector<Eigen::Vector3d>& points);

// For Ransac(): residual = absolute distance to the plane (mm).
struct PlaneEstimator {
  using Sample = Eigen::Vector3d;
  using Model = Plane;
  static constexpr int kMinNumSamples = 3;

  std::vector<Plane> Estimate(const std::vector<Sample>& minimal) const;
  double Residual(const Plane& plane, const Sample& point) const {
    return std::abs(plane.SignedDistance(point));
  }
  std::optional<Plane> Refine(const std::vector<Sample>& inliers) const {
    return FitPlane(inliers);
  }
};

}  // namespace stereotrack
