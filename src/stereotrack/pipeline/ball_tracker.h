#pragma once

// The default ball method (issue "ball"): a slowly adapting background model per camera;
// detection on the raw frames, in a window the filter predicts while tracking (the whole frame,
// sampled every other pixel, to acquire); the right image searched only along the epipolar
// segment of the left detection; each ball measured as a sphere (ball_detector.h); only the
// centres undistorted; the midpoint of the two rays; an EKF with gravity, drag and bounces
// gated by its innovation; tracks started by the kick detector and ended when the ball is past
// the goal or lost for too long; the crossing and the arm command every frame.

#include <memory>
#include <optional>

#include "stereotrack/detect/ball_detector.h"
#include "stereotrack/imgproc/background_model.h"
#include "stereotrack/pipeline/ball_pipeline.h"
#include "stereotrack/track/ball_filter.h"
#include "stereotrack/track/kick_detector.h"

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

class BallTracker : public BallPipeline {
 public:
  BallTracker(const StereoRig& rig,
              const GoalDescription& goal,
              const BallTrackerOptions& options = {});

  BallResult Process(const StereoFrame& frame) override;
  void RelearnBackground() override;
  void ResetTrack() override;

 private:
  struct Measurement {
    Eigen::Vector3d goal_mm;
    Eigen::Matrix3d covariance;
    BallBlob left;
    BallBlob right;
  };

  // The right-image partner of a left blob with depth (rig frame) in [min, max] mm.
  std::optional<Measurement> MatchRight(const StereoFrame& frame,
                                        const BallBlob& left,
                                        double min_depth_mm,
                                        double max_depth_mm) const;
  std::vector<Measurement> Acquire(const StereoFrame& frame);
  std::optional<Measurement> MeasureNear(const StereoFrame& frame, cv::Rect* window);
  void Report(const Measurement& m, BallResult* result) const;
  void StartTrack(const KickStart& start);
  void EndTrack();
  // The track has enough measurements and a speed that, 3 sigma down, is still a kick's.
  bool Confirmed() const;

  StereoRig rig_;
  GoalDescription goal_;
  BallTrackerOptions options_;
  BallisticModel model_;
  Rigid3d rig_from_goal_;
  std::array<BackgroundModel, 2> background_;
  KickDetector kicks_;
  std::optional<BallFilter> filter_;
  std::vector<BallBlob> previous_left_;
  int tracks_ = 0;
  int updates_ = 0;
  int missed_ = 0;
};

}  // namespace stereotrack
