#pragma once

// What `stereotrack calibrate-time --pipeline ball` measures: in each camera's images on their
// own (no stereo matching, which an unknown offset breaks), the centre of the ball in flight
// (the sphere fit's ray, ball_detector.h: one physical point, the same in both views), frame by
// frame, stamped with that camera's timestamps, for calib/temporal_calibration.h.

#include "stereotrack/ball/ball_tracker_options.h"
#include "stereotrack/calib/temporal_calibration.h"
#include "stereotrack/io/stereo_source.h"

namespace stereotrack {

struct BallTimeTracks {
  /// One track a camera: the moving ball's centre (raw pixels) and its frames' stamps.
  std::vector<ImageTrack> left;
  std::vector<ImageTrack> right;
  /// Frames read, and frames in which each camera saw a moving ball.
  int frames = 0;
  int found_left = 0;
  int found_right = 0;
};

// Reads every frame of `source`. Each camera learns its background from the first frames, then
// takes in every frame the blob that moved most from the nearest blob of the frame before (a
// kicked ball is the fastest thing in view; still objects and a resting ball move by less than
// options.still_px and are left out).
BallTimeTracks MeasureBallTimeTracks(StereoSource& source,
                                     const StereoRig& rig,
                                     const BallTrackerOptions& options = {});

}  // namespace stereotrack
