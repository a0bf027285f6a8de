#pragma once

// The picture of calibration corner coverage: every corner of every kept view over the image
// (rejected views as grey crosses), with the cells that hold no corner shaded red.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "stereotrack/calib/calibration.h"
#include "stereotrack/calib/coverage.h"

namespace stereotrack {

// One camera's panel; `title` is written at its top.
cv::Mat DrawCoverage(const std::vector<CalibrationView>& views,
                     const std::vector<ViewReport>& reports,
                     cv::Size image_size,
                     const std::string& title);

}  // namespace stereotrack
