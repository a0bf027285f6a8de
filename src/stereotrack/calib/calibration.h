#pragma once

// Mono camera calibration from board views (Zhang's method, the cv::calibrateCamera overload with
// standard deviations implements it), with per-view errors, rejection of outlier views and the
// standard deviations of the intrinsics.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "stereotrack/calib/board.h"
#include "stereotrack/calib/board_detector.h"
#include "stereotrack/core/camera.h"
#include "stereotrack/core/rigid3.h"

namespace stereotrack {

// One view of a board: its corners in the board frame (mm) and in the image (px).
struct CalibrationView {
  std::string name;
  std::vector<cv::Point3f> object_points;
  std::vector<cv::Point2f> image_points;
};

// A view from a detection: the detected corners with their board positions (`corners`, by
// corner id: BoardDetector::CornerPositions()).
CalibrationView MakeView(const std::string& name,
                         const std::vector<cv::Point3f>& corners,
                         const BoardObservation& observation);

struct MonoCalibrationOptions {
  /// Rational distortion model (k4 k5 k6) on top of k1 k2 p1 p2 k3.
  bool rational_model = false;
  /// Keep k3 at zero (or at the initial guess).
  bool fix_k3 = false;
  /// Keep fx / fy at the initial ratio (1 without a guess).
  bool fix_aspect_ratio = false;
  /// Keep p1 = p2 = 0.
  bool zero_tangent_dist = false;
  /// Start from this camera instead of OpenCV's initialisation (CALIB_USE_INTRINSIC_GUESS).
  std::optional<Camera> initial_guess;
  /// Views whose RMS reprojection error exceeds this (px) are dropped, worst first, and the
  /// camera recalibrated without them; 0 keeps every view.
  double max_view_error_px = 1.0;
  /// Fewest views a calibration accepts.
  int min_views = 3;

  // Throws Error for negative thresholds or min_views < 1.
  void Check() const;
  // The cv::calibrateCamera flags these options mean.
  int OpenCvFlags() const;
};

struct ViewReport {
  std::string name;
  /// RMS reprojection error of the view (px) in the last calibration that used it, or in the
  /// calibration from which it was rejected.
  double rms_px = 0.0;
  int num_points = 0;
  bool rejected = false;
};

struct MonoCalibration {
  Camera camera;
  /// RMS reprojection error over all points of the kept views (px), as OpenCV reports it.
  double rms_px = 0.0;
  /// Every input view, in input order.
  std::vector<ViewReport> views;
  /// Standard deviations of fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6 (0 for fixed ones).
  Camera::Params std_dev{};
  /// Board poses of the kept views (cam_from_board), in input order of the kept views.
  std::vector<Rigid3d> cam_from_board;
  /// Standard deviations of the x and y residuals (px), as Bouguet's toolbox reports them.
  double residual_std_x_px = 0.0;
  double residual_std_y_px = 0.0;

  int NumKeptViews() const;
};

// The camera's distortion vector at the length OpenCV's solver keeps for the model: 1x8 for
// the rational model (zero-padded), else 1x5.
cv::Mat DistortionForModel(const Camera& camera, bool rational_model);

// Calibrates one camera. Throws Error if fewer than options.min_views views have enough
// points (naming how many were usable), or if OpenCV's solver fails.
MonoCalibration CalibrateMono(const std::vector<CalibrationView>& views,
                              cv::Size image_size,
                              const MonoCalibrationOptions& options = {});

// Runs `calibrate` on the views not yet rejected; while the worst view's error is above
// max_view_error_px (and more than min_views remain), rejects it and calibrates again.
// `calibrate` returns the per-view errors of the views it was given, in order.
// Used by the mono and the stereo calibration alike.
template <typename Calibrate>
void CalibrateRejectingOutliers(std::vector<ViewReport>* views,
                                double max_view_error_px,
                                int min_views,
                                Calibrate calibrate);

}  // namespace stereotrack

#include "stereotrack/calib/calibration_inl.h"
