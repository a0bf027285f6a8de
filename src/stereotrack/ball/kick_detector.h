#pragma once

// Starts ball tracks: keeps the 3D candidates of the last three frames and reports a ball once
// three of them, one per frame, move like a kicked ball: fast enough (a ball resting on its
// spot, or the ghost it leaves in a background model, never moves), not impossibly fast, and
// on a path the ballistic model explains within the measurements' covariances.

#include <Eigen/Core>
#include <array>
#include <deque>
#include <optional>
#include <vector>

#include "stereotrack/ball/ballistic_model.h"

namespace stereotrack {

struct BallCandidate {
  /// Goal frame (mm) and its covariance (mm^2).
  Eigen::Vector3d position;
  Eigen::Matrix3d covariance;
  /// When it was seen, where that differs from its frame's time (a rolling shutter exposes
  /// each row at its own time); absent: the frame's time.
  std::optional<double> time_s;
};

struct KickDetectorOptions {
  /// Speed range of a kicked ball (mm/s).
  double min_speed_mm_s = 4000;
  double max_speed_mm_s = 45000;
  /// Chi-square (3 dof) bound on how far the third candidate is from where the first two send
  /// the ball.
  double chi2 = 16.3;
  /// From the first to the third candidate the ball must move this far beyond their
  /// measurement noise (chi-square, 3 dof): the depth noise of a far still object alone would
  /// pass the speed test. (Over one frame, a ball 5 m out flying at the cameras moves only
  /// 3 sigma in depth.)
  double min_motion_chi2 = 16;
  /// The speed from the first to the third candidate must stand this many standard deviations
  /// (along the motion) above zero; of several triples the most significant starts the track.
  double min_speed_sigmas = 2;
  /// Longest time between frames of one triple (s): older candidates are forgotten.
  double max_gap_s = 0.1;
  /// Added uncertainty of the started velocity (mm/s, per axis): the first frames after a kick
  /// are the least reliable (the ball still overlaps its ghost, or the foot).
  double velocity_sigma_mm_s = 3000;

  void Check() const;
};

struct KickStart {
  /// The third frame's time, and a state there from finite differences (for a quick look).
  double time_s = 0;
  BallState state;
  Eigen::Matrix<double, 6, 6> covariance;
  /// The triple itself, oldest first, for a filter to start from the first and take in the
  /// other two as measurements (each used once).
  std::array<BallCandidate, 3> triple;
  std::array<double, 3> times{};
  /// The velocity between the first two (mm/s), to linearise that start about.
  Eigen::Vector3d first_velocity = Eigen::Vector3d::Zero();
};

class KickDetector {
 public:
  KickDetector(const BallisticModel& model, const KickDetectorOptions& options);

  // Adds one frame's candidates (seen at `time_s`, or at their own times); returns the start of
  // a track if this frame completes a triple (the one whose speed is most significant), and
  // then forgets all candidates.
  std::optional<KickStart> Add(double time_s, const std::vector<BallCandidate>& candidates);
  void Clear() { frames_.clear(); }

 private:
  struct FrameCandidates {
    double time_s;
    std::vector<BallCandidate> candidates;
  };

  // True if b is further from a than their noise explains.
  bool Moved(const BallCandidate& a, const BallCandidate& b) const;

  BallisticModel model_;
  KickDetectorOptions options_;
  std::deque<FrameCandidates> frames_;
};

}  // namespace stereotrack
