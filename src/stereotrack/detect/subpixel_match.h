#pragma once

// Where a matched corner lies in the right image to a fraction of a pixel. Corners found at full
// resolution sit on whole pixels, so a match's disparity is quantised to 1 px — about 30 mm at
// 2 m for a 160 mm baseline and 1000 px focal length. The left point is kept; the right one
// moves to the minimum of the sum of squared differences between the patch around the left
// point and patches around the right one, found on whole pixels (at most `max_steps` downhill
// steps) and then between them by the quadratic through the 3x3 values around it.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

namespace stereotrack {

struct SubpixelMatchOptions {
  /// The patch is (2 half_size + 1)^2 pixels.
  int half_size = 3;
  /// Whole-pixel steps towards a lower SSD before the quadratic fit.
  int max_steps = 2;
  /// Matches whose patches correlate less than this (normalised cross-correlation at the
  /// whole-pixel minimum) are rejected: a corner matched to a look-alike rarely reaches it.
  double min_ncc = 0.8;

  void Check() const;
};

// `left`, `right`: 8-bit grey. `left_px`: a whole-pixel point (it is rounded); `right_px`: its
// match. Nothing where a patch leaves either image, the SSD keeps falling after max_steps, the
// surface has no minimum (a flat patch), or the patches correlate less than min_ncc.
std::optional<Eigen::Vector2d> RefineMatch(const cv::Mat& left,
                                           const cv::Mat& right,
                                           const Eigen::Vector2d& left_px,
                                           const Eigen::Vector2d& right_px,
                                           const SubpixelMatchOptions& options = {});

}  // namespace stereotrack
