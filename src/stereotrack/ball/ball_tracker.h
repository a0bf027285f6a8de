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
