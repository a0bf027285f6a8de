#pragma once

// The settings of the default ball method (ball_tracker.h), apart so that CreateBallPipeline
// (ball_pipeline.h) can take them.

#include "stereotrack/ball/ball_detector.h"
#include "stereotrack/ball/ball_filter.h"
#include "stereotrack/ball/kick_detector.h"
#include "stereotrack/imgproc/background_model.h"

namespace stereotrack {

struct BallTrackerOptions {
  BallDetectorOptions detector;
  BackgroundModelOptions background;
  BallFilterOptions filter;
  KickDetectorOptions kick;
  /// Sampling step of the whole-frame search (px).
  int acquire_step = 2;
  /// Standard deviation of a measured centre (px), for the measurement covariance.
  double centre_sigma_px = 0.1;
  /// While acquiring, a blob within this of one in the previous left image (centre and radius,
  /// px) is a still object (a ball on its spot, a ghost in the background) and starts nothing.
  double still_px = 0.75;
  /// Innovation gate (chi-square, 3 dof).
  double gate_chi2 = 30;
  /// A track ends after this many frames in a row without an accepted measurement while the
  /// ball should be in view.
  int max_missed_frames = 8;
  /// Depths (mm, rig frame) at which a ball can be detected.
  double min_depth_mm = 500;
  double max_depth_mm = 25000;
  /// Left and right detections pair up when their rays pass within this (px, right image) and
  /// their sizes agree within this ratio.
  double epipolar_tolerance_px = 2.5;
  double size_tolerance = 0.35;
  /// The left radius must agree within this ratio with the ball's size seen at the
  /// triangulated distance (measured: 1 % spread at 8..12 m on simulated shots).
  double size_depth_tolerance = 0.15;
  /// Commands come only from confirmed tracks (this many measurements, a kick's speed even 3
  /// sigma down) with a crossing known to within this (mm, standard deviation in y and z).
  int trust_updates = 4;
  double trust_sigma_mm = 250;

  void Check() const;
};

}  // namespace stereotrack
