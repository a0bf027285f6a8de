#pragma once

// Pivot calibration of a tip on an axis: while the tip rests on one point and the pen turns,
// each frame gives a point A_i on the axis where the tip is thought to be and the axis
// direction a_i (towards the back end). The true tip lies delta further along -a_i
// (delta = the tip offset), and it stays at one point X: A_i - delta·a_i = X for every frame, a
// linear least-squares problem in (X, delta). The axis must turn (by tens of degrees) for
// delta to be determined.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace stereotrack {

struct AxisPivotResult {
  /// The still tip (mm, the frame the inputs are in).
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  /// Tip offset along -axis (mm): the true tip is A_i - offset·a_i.
  double offset_mm = 0;
  /// RMS distance of the corrected tips from the pivot (mm), frames used after rejecting
  /// outliers, and the spread of the axis directions (degrees, RMS angle from their mean).
  double rms_mm = 0;
  int frames_used = 0;
  double axis_spread_deg = 0;
};

// nullopt for fewer than 3 frames or axes that turn less than min_spread_deg. Frames whose
// residual exceeds max(4 x the median, 0.5 mm) are dropped once and the rest refitted.
std::optional<AxisPivotResult> CalibrateAxisPivot(const std::vector<Eigen::Vector3d>& tips,
                                                  const std::vector<Eigen::Vector3d>& axes,
                                                  double min_spread_deg = 10.0);

}  // namespace stereotrack
