#pragma once

// Triangulation of one point seen by a calibrated stereo rig, from its two viewing rays, and
// the covariance of the result for a given pixel noise.

#include <Eigen/Core>
#include <optional>

#include "stereotrack/core/rigid3.h"

namespace stereotrack {

struct TriangulatedPoint {
  /// The midpoint of the shortest segment between the rays (left camera frame, mm).
  Eigen::Vector3d point;
  /// That segment's length (mm): how far the rays miss each other.
  double gap_mm = 0;
};

// Rays: unit directions in each camera's frame. Nothing if the rays are (nearly) parallel or
// meet behind a camera.
std::optional<TriangulatedPoint> TriangulateMidpoint(const Eigen::Vector3d& ray_left,
                                                     const Eigen::Vector3d& ray_right,
                                                     const Rigid3d& left_from_right);

// Covariance (mm^2, left camera frame) of a point at `point` triangulated from centres known to
// `sigma_px` in each image, for a rig of focal length `focal_px` and baseline `baseline_mm`
// (first order, as for a rectified pair: the disparity carries both images' noise, the
// lateral position their mean).
Eigen::Matrix3d StereoPointCovariance(const Eigen::Vector3d& point,
                                      double focal_px,
                                      double baseline_mm,
                                      double sigma_px);

}  // namespace stereotrack
