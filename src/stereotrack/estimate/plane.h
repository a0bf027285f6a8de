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

// A point with the standard deviation of its position along the worst direction (mm): stereo
// points grow less certain with the square of their depth.
struct UncertainPoint {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double sigma_mm = 1;
};

// Weighted total least squares (weights 1 / sigma^2); nullopt as FitPlane.
std::optional<Plane> FitPlane(const std::vector<UncertainPoint>& points);
// The same over points[indices].
std::optional<Plane> FitPlane(const std::vector<UncertainPoint>& points,
                              const std::vector<int>& indices);

// The same over points[indices], robust to the few that lie a few sigmas off: Tukey's biweight
// by iteratively reweighted least squares from the weighted fit (each point's weight
// 1 / sigma^2 times (1 - (r / c)^2)^2 for its residual r in sigmas, 0 beyond c), `iterations`
// times. c = 4.685 keeps 95 % of least squares' efficiency for normal residuals. nullopt as
// FitPlane.
std::optional<Plane> FitPlaneTukey(const std::vector<UncertainPoint>& points,
                                   const std::vector<int>& indices,
                                   double c = 4.685,
                                   int iterations = 5);

// The same plane with its normal towards the origin (d >= 0).
Plane FacingOrigin(Plane plane);

// For Ransac(): residual = distance to the plane in units of the point's sigma, so one
// threshold (in sigmas) fits near and far points alike.
struct UncertainPlaneEstimator {
  using Sample = UncertainPoint;
  using Model = Plane;
  static constexpr int kMinNumSamples = 3;

  std::vector<Plane> Estimate(const std::vector<Sample>& minimal) const;
  double Residual(const Plane& plane, const Sample& point) const {
    return std::abs(plane.SignedDistance(point.x)) / point.sigma_mm;
  }
  std::optional<Plane> Refine(const std::vector<Sample>& inliers) const {
    return FitPlane(inliers);
  }
};

}  // namespace stereotrack
