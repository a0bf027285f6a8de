#pragma once

// Stereo calibration: each camera on its own from all of its views (so a view seen by one
// camera only still helps its intrinsics), then the pose between them from the views both
// cameras saw (cv::stereoCalibrateExtended), with outlier views rejected as in the mono case.

#include <vector>

#include "stereotrack/calib/calibration.h"
#include "stereotrack/core/stereo_rig.h"

namespace stereotrack {

// A board view seen by both cameras: the corners found in both images.
struct StereoCalibrationView {
  std::string name;
  std::vector<cv::Point3f> object_points;
  std::vector<cv::Point2f> left_points;
  std::vector<cv::Point2f> right_points;
};

// The corners that both observations share (by corner id; `corners` as for MakeView).
StereoCalibrationView MakeStereoView(const std::string& name,
                                     const std::vector<cv::Point3f>& corners,
                                     const BoardObservation& left,
                                     const BoardObservation& right);

struct StereoCalibrationOptions {
  /// Model and rejection for each camera's own calibration.
  MonoCalibrationOptions mono;
  /// Refine the intrinsics jointly with the pose (CALIB_USE_INTRINSIC_GUESS) instead of
  /// keeping the mono results fixed (CALIB_FIX_INTRINSIC).
  bool refine_intrinsics = false;
  /// Stereo views whose RMS error exceeds this (px) are dropped, worst first; 0 keeps all.
  double max_view_error_px = 1.0;

  void Check() const;
};

struct StereoCalibration {
  StereoRig rig;
  /// RMS reprojection error of the stereo solve over both images (px).
  double rms_px = 0.0;
  /// Mean distance of a corner to the epipolar line of its partner, per image (px).
  double epipolar_px = 0.0;
  /// The stereo views, in input order.
  std::vector<ViewReport> views;
  MonoCalibration left;
  MonoCalibration right;
};

// Throws Error if either camera or the stereo solve has fewer usable views than needed.
StereoCalibration CalibrateStereo(const std::vector<CalibrationView>& left_views,
                                  const std::vector<CalibrationView>& right_views,
                                  const std::vector<StereoCalibrationView>& stereo_views,
                                  cv::Size image_size,
                                  const StereoCalibrationOptions& options = {});

// Mean per-image epipolar distance of the views' corner pairs under `rig` (px).
double MeanEpipolarErrorPx(const StereoRig& rig,
                           const std::vector<StereoCalibrationView>& views,
                           const std::vector<ViewReport>& reports);

}  // namespace stereotrack
