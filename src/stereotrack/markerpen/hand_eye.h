#pragma once

// Camera-to-robot calibration from full poses (OpenCV's robot-world hand-eye,
// cv::calibrateRobotWorldHandEye, Shah's method): the marker pen held in the gripper, a static
// camera; for each station the pen's pose in the camera and the gripper's pose in the robot
// base. Unknown and constant: where the camera stands in the base, and where the pen sits in
// the gripper:  cam_from_pen_i * pen_from_gripper = cam_from_base * base_from_gripper_i.

#include <optional>
#include <string>
#include <vector>

#include "stereotrack/core/rigid3.h"

namespace stereotrack {

struct HandEyeResult {
  bool success = false;
  std::string message;
  Rigid3d cam_from_base;
  Rigid3d pen_from_gripper;
  /// RMS over the stations of the translation (mm) and rotation (deg) left in the relation.
  double rms_mm = 0;
  double rms_deg = 0;
};

// At least 3 stations with rotations about different axes; fewer: no result, a message.
HandEyeResult RobotWorldHandEye(const std::vector<Rigid3d>& cam_from_pen,
                                const std::vector<Rigid3d>& base_from_gripper);

}  // namespace stereotrack
