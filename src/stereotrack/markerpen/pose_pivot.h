#pragma once

// Pivot calibration of a tracked body's tip: while the tip rests in a dimple and the body turns
// about it, every pose cam_from_body_i = (R_i, p_i) maps the unknown tip t (body frame) to the
// one still point X (camera frame): R_i t + p_i = X. Stacked, a linear least-squares problem
// in (t, X) — the algebraic pivot solution — here inside RANSAC (3 poses per sample) so that
// a few bad poses do not pull it. As a check, the body origins p_i lie on a sphere about X of
// radius |t|: a RANSAC sphere fit of the origins gives X and |t| independently.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "stereotrack/core/rigid3.h"

namespace stereotrack {

struct PosePivotOptions {
  /// A pose is an inlier within this distance of X (mm).
  double max_residual_mm = 1.0;
  /// Below this spread of the rotations (deg, largest angle from their mean) the tip is not
  /// determined: no result, a message.
  double min_rotation_deg = 15;
  uint64_t seed = 1;
};

struct PosePivotResult {
  bool success = false;
  /// Why not, where not.
  std::string message;
  /// The tip in the body frame and the still point in the camera frame (mm).
  Eigen::Vector3d tip_in_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d pivot_in_camera = Eigen::Vector3d::Zero();
  /// RMS of |R_i t + p_i - X| over the inliers (mm), their count, the rotations' spread (deg).
  double rms_mm = 0;
  int inliers = 0;
  double rotation_spread_deg = 0;
  /// The sphere fit of the origins: its centre and radius (mm), and RMS distance to it.
  Eigen::Vector3d sphere_centre = Eigen::Vector3d::Zero();
  double sphere_radius_mm = 0;
  double sphere_rms_mm = 0;
};

PosePivotResult CalibratePosePivot(const std::vector<Rigid3d>& cam_from_body,
                                   const PosePivotOptions& options = {});

}  // namespace stereotrack
