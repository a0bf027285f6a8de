#pragma once

// The picture of the pen pipeline at work, drawn over the left camera's raw frame: the pen's
// axis from the tip to the back of the yellow band with a tick at each band edge, the tip
// (filled while the pen is down), the trail of recent tips, and a status line. It takes plain
// values (no pipeline types).

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "stereotrack/core/camera.h"
#include "stereotrack/pen/pen_description.h"

namespace stereotrack {

struct PenOverlay {
  bool found = false;
  bool pen_down = false;
  /// Tip and unit axis (tip towards the back end) in the camera's frame (mm).
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Recent tips, oldest first, in the camera's frame; drawn where they project.
  std::vector<Eigen::Vector3d> trail;
  /// The status line (frame, time, rates).
  std::string status;
};

// A BGR copy of `image` (BGR or grey) with the overlay drawn on it.
cv::Mat DrawPenOverlay(const cv::Mat& image,
                       const Camera& camera,
                       const PenDescription& pen,
                       const PenOverlay& overlay);

}  // namespace stereotrack
