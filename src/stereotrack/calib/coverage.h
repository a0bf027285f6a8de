#pragma once

// How well the calibration corners cover the image: poorly covered corners and edges are the
// usual cause of a bad calibration, since distortion there is then extrapolated.

#include <opencv2/core.hpp>
#include <vector>

#include "stereotrack/calib/calibration.h"

namespace stereotrack {

struct CoverageGrid {
  /// Grid of cells laid over the image.
  cv::Size cells;
  /// Corners per cell, row-major.
  std::vector<int> counts;

  // Fraction of cells holding at least one corner.
  double Fraction() const;
};

// Counts the corners of the views (those not rejected in `reports`, when given) per cell.
CoverageGrid CornerCoverage(const std::vector<CalibrationView>& views,
                            const std::vector<ViewReport>& reports,
                            cv::Size image_size,
                            cv::Size cells = {8, 6});

}  // namespace stereotrack
