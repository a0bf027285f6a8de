#pragma once

// Marker corners from the marker's four border lines, more exact than a corner detector's
// window: along each side (its middle 70 %), the strongest intensity step across the side
// within a few pixels, placed to a fraction of a pixel by a parabola; those edge points
// undistorted, a line fitted through each side's (one pass dropping points far off it), and
// the corners where adjacent lines meet, distorted back into the raw image. A corner found by
// OpenCV's subpixel step on a marker seen obliquely can sit a pixel or two off; this is not
// pulled by the neighbouring face.

#include <array>
#include <opencv2/core.hpp>
#include <optional>

#include "stereotrack/core/camera.h"

namespace stereotrack {

struct MarkerEdgeOptions {
  /// Searched across each side, either way (px).
  double search_px = 2.5;
  /// Sides shorter than this (px) are left as detected.
  double min_side_px = 16;

  void Check() const;
};

// `grey`: the 8-bit image the corners were found in; `corners`: raw pixels, the detector's
// order. Nothing where a side has too few clear edge points (then keep the detector's).
std::optional<std::array<cv::Point2f, 4>> RefineMarkerCorners(
    const cv::Mat& grey,
    const Camera& camera,
    const std::array<cv::Point2f, 4>& corners,
    const MarkerEdgeOptions& options = {});

}  // namespace stereotrack
