#pragma once

// The pose steps both marker-pen methods share: the 2D-3D correspondences of the markers seen,
// a planar pose per marker, a joint pose over all corners, and its covariance.

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/rigid3.h"
#include "stereotrack/detect/aruco.h"
#include "stereotrack/markerpen/marker_pen_model.h"

namespace stereotrack {

struct MarkerCorrespondences {
  /// Per marker of the model seen: its index in the model and first point below.
  std::vector<int> markers;
  std::vector<cv::Point3d> object;  ///< pen frame, mm
  std::vector<cv::Point2d> image;   ///< raw pixels
};

// Markers found in `window` of `grey`, in whole-image pixels; with `edge_refinement` each
// marker's corners moved onto its border lines where they are clear (RefineMarkerCorners), and
// where two or more markers are refined so, the others (seen too obliquely or too small for
// clear lines, whose corners are the least exact) left out. `threshold_window_px` as
// ArucoDetector::Detect takes it; `step_fit` as MarkerEdgeOptions has it.
MarkerDetections DetectMarkers(const ArucoDetector& detector,
                               const cv::Mat& grey,
                               const cv::Rect& window,
                               const Camera& camera,
                               bool edge_refinement,
                               int threshold_window_px = 0,
                               bool step_fit = true);

// The detections of markers the model carries (others ignored), shifted by `offset` (a window's
// corner).
MarkerCorrespondences Correspond(const MarkerDetections& detections,
                                 const MarkerPenModel& model,
                                 cv::Point2f offset = {0, 0});

// Both planar (IPPE) poses of marker `k` of `c` (pen frame to camera).
std::vector<Rigid3d> MarkerPoses(const MarkerCorrespondences& c, int k, const Camera& camera);

// RMS reprojection error (px) of all points of `c` under `cam_from_pen`.
double ReprojectionRms(const MarkerCorrespondences& c,
                       const Camera& camera,
                       const Rigid3d& cam_from_pen);

// Levenberg-Marquardt over all points from `start`; with `residuals`, each point's error (px).
Rigid3d RefinePose(const MarkerCorrespondences& c,
                   const Camera& camera,
                   const Rigid3d& start,
                   std::vector<double>* residuals = nullptr);

// The points of `c` whose residual is at most `limit` px.
MarkerCorrespondences Inliers(const MarkerCorrespondences& c,
                              const std::vector<double>& residuals,
                              double limit);

// Standard deviation (mm) along camera x, y, z of the pen point `x_in_pen` under the pose's
// covariance (Gauss-Newton, sigma^2 from the residuals).
Eigen::Vector3d PointSigma(const MarkerCorrespondences& c,
                           const Camera& camera,
                           const Rigid3d& cam_from_pen,
                           const Eigen::Vector3d& x_in_pen);

}  // namespace stereotrack
