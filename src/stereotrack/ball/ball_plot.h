#pragma once

// The picture of a run of the ball tracker against the truth: each shot's flight seen from
// above (distance from the goal line across, along the line up the page) and the goal face as
// the keeper sees it, with the true crossing point and the crossing the tracker predicted
// 100 ms before it. Goal frame, mm.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "stereotrack/ball/goal_description.h"

namespace stereotrack {

struct BallPlotShot {
  /// The true flight, kick to crossing (x out of the goal, y along the line, z up).
  std::vector<Eigen::Vector3d> truth;
  /// The tracker's filtered positions over the same frames.
  std::vector<Eigen::Vector3d> tracked;
  /// True crossing point (y, z).
  Eigen::Vector2d crossing = Eigen::Vector2d::Zero();
  /// The latest prediction 100 ms before the crossing, if there was one.
  std::optional<Eigen::Vector2d> predicted;
};

// A 1200x520 BGR image with both panels.
cv::Mat DrawBallPlot(const std::vector<BallPlotShot>& shots, const GoalDescription& goal);

}  // namespace stereotrack
