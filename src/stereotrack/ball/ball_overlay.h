#pragma once

// The picture of the ball tracker at work, drawn over the left camera's raw frame: the goal's
// frame, the measured ball (its outline circle), the trail of the filter's positions, the
// predicted crossing on the goal plane with its 2-sigma ellipse, the arm's target (where the
// camera sees the goal plane, and in an inset of the goal face at the bottom right, since a
// goalkeeper's cameras stand at the goal), and a status line. Plain values in the goal frame (no
// pipeline types).

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "stereotrack/ball/goal_description.h"
#include "stereotrack/core/camera.h"

namespace stereotrack {

struct BallOverlay {
  /// The ball measured in this frame: centre and radius in the left image (px).
  std::optional<Eigen::Vector2d> measured_px;
  double radius_px = 0;
  /// Recent filtered positions, oldest first (goal frame, mm).
  std::vector<Eigen::Vector3d> trail;
  /// The predicted crossing (goal-plane y, z, mm) and its sigmas, while there is one.
  std::optional<Eigen::Vector2d> crossing;
  Eigen::Vector2d crossing_sigma = Eigen::Vector2d::Zero();
  /// The arm's commanded angle (degrees; 0 along +y, 90 up), while commanded.
  std::optional<double> arm_target_deg;
  std::string status;
};

// A BGR copy of `image` with the overlay; `camera` is the left camera, `goal` holds
// goal_from_rig (rig = left camera frame).
cv::Mat DrawBallOverlay(const cv::Mat& image,
                        const Camera& camera,
                        const GoalDescription& goal,
                        const BallOverlay& overlay);

}  // namespace stereotrack
