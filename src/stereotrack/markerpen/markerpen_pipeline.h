#pragma once

// The marker pen's 6-DoF pose from one camera (issue "marker pen"), behind one interface so the
// command, the benchmark and the tests run the default method and the reference baseline the
// same way.
//
// Default method: markers detected (OpenCV's ArUco, subpixel corners) in a window around the
// pen as the previous frame saw it, or the whole frame to acquire; each marker's corners
// moved onto its border lines (RefineMarkerCorners; markers where that fails are left out when
// two others remain: their corners sit up to 2 px off); a first pose from the
// previous frame, or from the single marker whose planar pose (IPPE, both of its solutions
// tried) reprojects all corners best; then one pose over every corner of every marker seen
// (Levenberg-Marquardt), corners far off it dropped once and the pose refitted; its
// covariance from the residuals; the tip from the model's tip offset.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/frame.h"
#include "stereotrack/core/rigid3.h"
#include "stereotrack/markerpen/marker_pen_model.h"

namespace stereotrack {

struct MarkerPenResult {
  int frame = 0;
  double time_s = 0;
  bool found = false;
  /// Why not found.
  std::string message;
  Rigid3d cam_from_pen;
  /// The tip in the camera frame (mm).
  Eigen::Vector3d tip_mm = Eigen::Vector3d::Zero();
  /// Markers of the model seen, corners used in the pose, their RMS reprojection error (px).
  int markers = 0;
  int corners_used = 0;
  double rms_px = 0;
  /// Standard deviation of the tip along camera x, y, z (mm), from the pose's covariance.
  Eigen::Vector3d tip_sigma_mm = Eigen::Vector3d::Zero();
  /// The whole frame was searched.
  bool acquired = false;
  /// Two cameras (MarkerPenRigTracker): the corners of each marker both saw, as each saw it at
  /// the frame's time (raw pixels; first camera, second), for the rig's epipolar health.
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> corner_matches;
};

struct MarkerPenOptions {
  /// Corners farther than max(this x the median residual, min_outlier_px) off the first joint
  /// pose are dropped.
  double outlier_factor = 3;
  /// With corners from the step fit (0.02-0.05 px), 1 px let a newly seen, oblique marker's
  /// corners 0.3-0.5 px off pull the pose (two cameras at 1 m, seed 3: 0.25 degrees in that
  /// frame; over 20 frames 0.070 -> 0.042 degrees with 0.3).
  double min_outlier_px = 0.3;
  /// The search window around the pen's last image extent: grown by this share on each side.
  double window_margin = 0.3;
  /// Corners from the markers' border lines (RefineMarkerCorners) rather than OpenCV's
  /// subpixel corners alone.
  bool edge_refinement = true;
  /// Each border line refined on its pixels by a blurred step (MarkerEdgeOptions::step_fit;
  /// the top README's "Border lines from their pixels" has the figures).
  bool step_edges = true;
  /// While tracking, the window is thresholded at one size chosen from the markers' size at the
  /// last pose (1.5 cells, 5-23 px) instead of OpenCV's three; where that finds fewer than two
  /// markers the whole frame is searched at all three, as in acquisition.
  bool one_threshold_while_tracking = true;
  /// The whole frame (acquisition) is thresholded first at this one size (odd, px), and at
  /// OpenCV's three (3, 13, 23) only where that finds fewer than two markers; 0: at the three
  /// at once. 7 px suits cells of about 5 px, markers of 30 px (0.6 m with the default camera);
  /// measured on the whole frame at 0.35-1 m, in dim light and in a hand, it finds 95-105 % of
  /// the markers the three find, in a third of the time.
  int acquisition_threshold_px = 7;
  /// The cameras' rolling-shutter readout, top row to bottom row (s; 0: global shutter). A
  /// corner in row v was seen v / height x readout after the frame's time; it is moved back
  /// along the pen's motion over the last two poses before the pose is fitted, so the pose holds
  /// for the frame's time (its first row).
  double readout_s = 0;

  void Check() const;
};

class MarkerPenPipeline {
 public:
  virtual ~MarkerPenPipeline() = default;
  // One frame (8-bit BGR or grey, the camera's size: another size throws Error).
  virtual MarkerPenResult Process(const Frame& frame) = 0;
  virtual void Reset() = 0;
};

// Throws Error naming the frame unless it has the camera's size.
void CheckFrameSize(const Frame& frame, const Camera& camera);

// `method`: "default", "baseline" (MarkerPenBaseline: the reference as written) or
// "baseline-ape" (its approximate pose estimation, without the dense refinement). Throws Error
// for another name.
std::unique_ptr<MarkerPenPipeline> CreateMarkerPenPipeline(const std::string& method,
                                                           const Camera& camera,
                                                           const MarkerPenModel& model,
                                                           const MarkerPenOptions& options = {});

}  // namespace stereotrack
