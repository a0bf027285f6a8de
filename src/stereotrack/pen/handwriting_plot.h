#pragma once

// The handwriting as captured, drawn over the truth: the tips of both, seen square-on to the
// writing surface (the plane through the true pen-down tips), ink where the pen was down.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace stereotrack {

struct HandwritingPoint {
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();
  bool pen_down = false;
  /// False where the estimate has no tip for this frame.
  bool known = true;
};

// A BGR image 1000 px wide; truth and estimate frame by frame, the same length.
cv::Mat DrawHandwritingPlot(const std::vector<HandwritingPoint>& truth,
                            const std::vector<HandwritingPoint>& estimate);

}  // namespace stereotrack
