#pragma once

// The default ball method (issue "ball"): a slowly adapting background model per camera;
// detection on the raw frames, in a window the filter predicts while tracking (the whole frame,
// sampled every other pixel, to acquire); the right image searched only along the epipolar
// segment of the left detection; each ball measured as a sphere (ball_detector.h); only the
// centres undistorted; the midpoint of the two rays; an EKF with gravity, drag and bounces
// gated by its innovation; tracks started by the kick detector and ended when the ball is past
// the goal or lost for too long; the crossing and the arm command every frame.
//
// Camera timing (the rig's RigTiming and each frame's per-camera stamps): a measurement is taken
// at the time the left camera exposed the ball's row. The right camera saw the ball at its own
// time (an offset, a rolling shutter's row), so its centre is first moved along the ball's
// image motion to the left's time: the filter's velocity projected into the right image while
// tracking, the left image's frame-to-frame motion while acquiring (the two cameras a baseline
// apart see a far ball move alike). A synchronised global-shutter rig moves nothing.

#include <functional>
#include <memory>
#include <optional>

#include "stereotrack/ball/ball_filter.h"
#include "stereotrack/ball/ball_pipeline.h"
#include "stereotrack/ball/ball_tracker_options.h"
#include "stereotrack/ball/kick_detector.h"

namespace stereotrack {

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
    /// When the left camera exposed the ball's row (s): the time the measurement holds for.
    double time_s = 0;
  };

  // When `side` exposed image row `row` of `frame`.
  double SeenAt(const StereoFrame& frame, RigSide side, double row) const;
  // How far the ball's right image moves over a lag (s), in px.
  using RightShift = std::function<Eigen::Vector2d(double)>;
  // The right-image partner of a left blob with depth (rig frame) in [min, max] mm. Each right
  // centre is moved back by `right_shift` over the time from the left camera's exposure to the
  // right's before it is triangulated. The right image is searched with `detector`.
  std::optional<Measurement> MatchRight(const StereoFrame& frame,
                                        const BallBlob& left,
                                        double min_depth_mm,
                                        double max_depth_mm,
                                        const RightShift& right_shift,
                                        const BallDetectorOptions& detector) const;
  // The tracked ball's right-image motion: its straight-line flight from the filter's state,
  // projected (exact for the few milliseconds of a lag, where a speed in px/s is not: an
  // approaching ball's image speeds up). Widening the match's tolerance and covariance by the
  // filter's velocity uncertainty was tried and lost shots (README).
  RightShift TrackedRightShift() const;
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
  /// When the left camera exposed the frame previous_left_ came from.
  double previous_left_time_s_ = 0;
  int tracks_ = 0;
  int updates_ = 0;
  int missed_ = 0;
};

}  // namespace stereotrack
