#pragma once

// Marker corners from the marker's four border lines, more exact than a corner detector's
// window: along each side (its middle 70 %), the strongest intensity step across the side
// within a few pixels, placed to a fraction of a pixel by a parabola; a line through each
// side's points (one pass dropping points far off it); then that line refined on the pixels
// themselves, every pixel of the side's band fitted by a blurred step (the step's two levels,
// its blur, the line's angle and offset); the lines undistorted and the corners where adjacent
// lines meet, distorted back into the raw image. A corner found by OpenCV's subpixel step on a
// marker seen obliquely can sit a pixel or two off; this is not pulled by the neighbouring
// face. The gradient's peak, sampled bilinearly, is pulled towards pixel centres by up to a
// tenth of a pixel, the same along a side that runs near a row or column: on the marker pen at
// 1 m (noise-free renderings, 8x8 samples a pixel; RMS by fifths of the markers from the
// shortest side) its corners were 0.07-0.23 px off, the step fit's 0.01-0.09.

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
  /// Refine each side's line on its pixels by a blurred step (above); false keeps the line
  /// through the gradient's peaks.
  bool step_fit = true;
  /// The marker's cells along a side (its bits and the black border's two), and the half-width
  /// of the band of pixels the step is fitted over, in cells across the side (the marker's
  /// depth from it over its cells; at most search_px): the next edge inside the border is a
  /// cell away, on an oblique marker far less than a cell along the side.
  int cells_per_side = 6;
  double step_band_cells = 0.6;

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
