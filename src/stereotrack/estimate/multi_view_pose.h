#pragma once

// The pose of an object with known points seen by one or more calibrated cameras at once (a
// rig): the object's pose in the reference camera's frame that minimises the reprojection
// error over every view (Levenberg-Marquardt, Ceres, automatic derivatives through the
// camera's distortion), with its covariance.

#include <Eigen/Core>
#include <vector>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/rigid3.h"

namespace stereotrack {

struct PoseView {
  Camera camera;
  /// This camera from the reference camera (identity for the reference itself).
  Rigid3d view_from_reference;
  /// Object points (object frame, mm) and where this camera sees them (raw pixels).
  std::vector<Eigen::Vector3d> object;
  std::vector<Eigen::Vector2d> image;
};

struct MultiViewPose {
  Rigid3d reference_from_object;
  /// Per view, per point: the reprojection error (px).
  std::vector<std::vector<double>> residuals;
  /// RMS of all residuals (px).
  double rms_px = 0;
  /// Covariance of (rotation vector, translation) of reference_from_object, with the image
  /// noise variance estimated from the residuals (infinite where fewer than 4 points).
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
};

// From `start` (within the basin of the minimum, e.g. a planar marker's pose). Views without
// points are allowed; a view whose object and image sizes differ is a bug (invalid_argument).
MultiViewPose RefineMultiViewPose(const std::vector<PoseView>& views, const Rigid3d& start);

// The RMS reprojection error (px) of all points of `views` under reference_from_object
// (infinite where a point falls behind its camera, or there are none).
double MultiViewRms(const std::vector<PoseView>& views, const Rigid3d& reference_from_object);

// Standard deviation (mm) along the reference camera's axes of the object point `x_in_object`
// under the pose's covariance.
Eigen::Vector3d PointSigma(const MultiViewPose& pose, const Eigen::Vector3d& x_in_object);

}  // namespace stereotrack
