#pragma once

// The goal frame from a calibration board laid flat on the ground at the goal line and seen by
// the rig's left camera (`stereotrack goal`). The board's frame (OpenCV's: x along the first
// corner row, y along the columns, z into the board) lies on the ground with x along the goal
// line to the goal's left (goal +y) and y into the field (goal +x), so z points down; the
// board's origin (its first inner corner) sits at `origin_in_goal_mm` in the goal frame.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "stereotrack/calib/board_detector.h"
#include "stereotrack/core/camera.h"
#include "stereotrack/core/rigid3.h"

namespace stereotrack {

struct GoalFromBoardResult {
  /// The whole board was found in the image.
  bool board_found = false;
  /// Its pose was solved (solvePnP over its corners); the values below are set only then.
  bool pose_solved = false;
  /// goal_from_rig (mm): the rig frame is the left camera's.
  Rigid3d goal_from_rig;
  /// Corners used, and their reprojection RMS under the solved pose (px).
  int corners = 0;
  double reprojection_rms_px = 0;
};

// Finds the board in the left camera's image (BGR or grey, raw: `left` carries the distortion)
// and returns the goal frame it defines.
GoalFromBoardResult GoalFromBoard(const Camera& left,
                                  const BoardDetector& detector,
                                  const cv::Mat& image,
                                  const Eigen::Vector3d& origin_in_goal_mm);

}  // namespace stereotrack
