#pragma once

// The picture `stereotrack eval --plot` writes: estimate against truth seen from above (x
// across, z up the page: the rig's ground plan), and the 3D error over time.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace stereotrack {

struct TrajectoryPoint {
  double time_s = 0;
  Eigen::Vector3d truth;
  Eigen::Vector3d estimate;
};

// A 1200x500 BGR image with both panels; an empty input gives a panel that says so.
cv::Mat DrawTrajectoryPlot(const std::vector<TrajectoryPoint>& points);

}  // namespace stereotrack
