#pragma once

// Temporal calibration of a stereo rig (`stereotrack calibrate-time`): the right camera's time
// offset, and optionally one rolling-shutter readout for both cameras, from footage of
// something moving that both cameras measure. Each camera gives tracks of image points (the same
// physical point in both, e.g. where a pen's band edge crosses its axis), stamped by its driver.
// For trial values, every left point is paired with the right track at the same exposure time
// (cubic interpolation through the right samples around it, never extrapolated) and the two
// are scored by their epipolar distance; the offset (and readout) that makes the cameras agree
// is found by a search over a whole frame period under Cauchy's robust loss (1 px: a ghost or a
// shadow taken for the target counts little), then Gauss-Newton over the points within 3 px. The
// uncertainty is the Gauss-Newton covariance scaled by the residuals' own variance. Kalibr (line
// delay) and Oth et al. 2013 (rolling-shutter calibration) estimate the same quantities from a
// calibration target.
//
// With `drift`, the offset may grow with the stamps (a right clock that runs fast or slow while
// its driver reports nominal times): a third parameter, estimated about the footage's middle.
//
// Only motion across the epipolar lines carries the offset (a point sliding along its epipolar
// line looks the same at any offset); footage without enough of it is refused, not guessed.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "stereotrack/core/rig_timing.h"
#include "stereotrack/core/stereo_rig.h"

namespace stereotrack {

// One physical point over time as one camera saw it: raw pixels and the stamps of their frames.
struct ImageTrack {
  std::vector<double> stamp_s;
  std::vector<Eigen::Vector2d> pixel;
};

struct TemporalCalibrationOptions {
  /// Search the offset within +-max_offset_s (s); a whole frame period covers any pairing.
  double max_offset_s = 0.04;
  /// Also estimate one readout for both cameras, within [0, max_readout_s] (s); without it,
  /// the cameras read out in `readout_left_s` and `readout_right_s` (0: global shutters).
  bool rolling = false;
  double max_readout_s = 0.04;
  double readout_left_s = 0;
  double readout_right_s = 0;
  /// Also estimate the right clock's drift (ppm; the offset grows with the stamps), within
  /// +-max_drift_ppm.
  bool drift = false;
  double max_drift_ppm = 2000;
  /// Without `drift`, the drift the clocks are known to have (ppm; 0: one rate).
  double clock_drift_ppm = 0;
  /// Right samples further apart than this around a left point leave it unpaired (s).
  double max_gap_s = 0.2;
  /// Fewest paired points, and smallest spread of the offset's derivative (px/s, the RMS speed
  /// across the epipolar lines) that determine the offset.
  int min_points = 30;
  double min_speed_across_px_s = 5;

  void Check() const;
};

struct TemporalCalibrationResult {
  bool success = false;
  /// Why not, when not.
  std::string message;
  /// The estimate (time_offset_s, both readouts when rolling, clock_drift_ppm with drift),
  /// with standard deviations (the offset's where the footage's stamps are in the middle).
  RigTiming timing;
  double offset_sigma_s = 0;
  double readout_sigma_s = 0;
  double drift_sigma_ppm = 0;
  /// Epipolar RMS (px, right image) of the points within 3 px of their lines, at offset 0 (the
  /// given readout) and with the estimate.
  double rms_before_px = 0;
  double rms_after_px = 0;
  /// Paired inliers used, and their RMS image speed across the epipolar lines (px/s).
  int points = 0;
  double speed_across_px_s = 0;
};

// Why a readout estimated with `sigma_s` is refused (a shared readout on a rig whose epipolar
// lines run along the rows), for every pipeline's calibrate-time.
std::string ReadoutNotDetermined(double readout_s, double sigma_s);

// `left[k]` and `right[k]` are the same physical point's tracks in the two cameras.
TemporalCalibrationResult CalibrateTime(const StereoRig& rig,
                                        const std::vector<ImageTrack>& left,
                                        const std::vector<ImageTrack>& right,
                                        const TemporalCalibrationOptions& options = {});

}  // namespace stereotrack
