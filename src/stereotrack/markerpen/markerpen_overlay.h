#pragma once

// The marker pen overlay on the camera image: the pen frame's axes at its centre (x red, y
// green, z blue), the line from the centre to the tip and the tip itself, and a status line.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/rigid3.h"

namespace stereotrack {

struct MarkerPenOverlay {
  bool found = false;
  Rigid3d cam_from_pen;
  /// The tip in the pen frame (mm).
  Eigen::Vector3d tip_in_pen = Eigen::Vector3d::Zero();
  double axis_length_mm = 30;
  std::string status;
};

cv::Mat DrawMarkerPenOverlay(const cv::Mat& image, const Camera& camera, const MarkerPenOverlay& o);

}  // namespace stereotrack
