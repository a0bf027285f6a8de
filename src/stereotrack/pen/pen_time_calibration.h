#pragma once

// Temporal calibration from footage of the pen writing (`calibrate-time --pipeline pen`): the
// right camera's time offset (and, when asked, one rolling-shutter readout for both cameras).
//
// The epipolar fit of calib/temporal_calibration needs one physical point seen by both
// cameras; a pen's band edge is not one (each camera sees the near rim of the band: on a
// rendered pen 16 ms late that fit said 29 ms). So the tracker itself is the model: the footage
// is tracked under trial timings, and the timing under which the two cameras agree best wins.
// A wrong offset moves each right image along the pen's motion, so the tip that the right
// image's band edges give slides along the axis from the left's, and the per-edge estimates
// spread (and frames are lost when they disagree beyond the tracker's limits). Each trial
// scores the frames by that disagreement squared plus the spread squared, capped at `cap_mm`
// squared (a frame not found counts the cap). A grid over +-max_offset_s in 2 ms steps
// (readouts in 5 ms steps when rolling), then 0.25 ms steps around the best, whose parabola
// gives the estimate and, from its curvature, the standard deviation. Tried first and dropped:
// scoring how flat the tips lie on the paper; the frames lifting off it biased the offset by
// 1.8 ms on handwriting 16 ms late, against 0.1 ms from the disagreement.

#include <string>
#include <vector>

#include "stereotrack/core/frame.h"
#include "stereotrack/core/rig_timing.h"
#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/pen/pen_description.h"

namespace stereotrack {

struct PenTimeCalibrationOptions {
  /// Search the offset within +-max_offset_s (s); a whole frame period covers any pairing.
  double max_offset_s = 0.04;
  /// Also estimate one readout for both cameras, within [0, max_readout_s] (s); without it,
  /// both cameras read out in `readout_s`.
  bool rolling = false;
  double max_readout_s = 0.04;
  double readout_s = 0;
  /// A frame's squared inconsistency counts at most cap_mm^2 (the tracker's own limit on the
  /// disagreement, 0.5 mm, by default).
  double cap_mm = 0.5;
  /// Fewest frames found at the estimate.
  int min_frames = 60;

  void Check() const;
};

struct PenTimeCalibrationResult {
  bool success = false;
  /// Why not, when not.
  std::string message;
  /// The estimate (time_offset_s, and both readouts when rolling), with standard deviations.
  RigTiming timing;
  double offset_sigma_s = 0;
  double readout_sigma_s = 0;
  /// RMS inconsistency (mm) over the frames found, at offset 0 (the given readout) and at the
  /// estimate, and how many were found at each.
  double rms_before_mm = 0;
  double rms_after_mm = 0;
  int frames_before = 0;
  int frames_found = 0;
  int frames = 0;
  /// Trial timings tracked.
  int trials = 0;
};

// Tracks `frames` (the footage, in order) with the default pen tracker under trial timings of
// `rig` (its other timing values kept). Throws Error for bad options.
PenTimeCalibrationResult CalibratePenTime(const StereoRig& rig,
                                          const PenDescription& pen,
                                          const std::vector<StereoFrame>& frames,
                                          const PenTimeCalibrationOptions& options = {});

}  // namespace stereotrack
