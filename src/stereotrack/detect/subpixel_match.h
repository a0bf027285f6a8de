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

#include "stereotrack/core/stereo_rig.h"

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

struct EpipolarSearchOptions {
  /// The patch is (2 half_size + 1)^2 pixels.
  int half_size = 3;
  /// The best correlation along the line must reach this, and beat the best one more than
  /// exclusion_px from it by min_margin (a repeated texture gives two peaks: nothing).
  double min_ncc = 0.9;
  double min_margin = 0.05;
  int exclusion_px = 3;

  void Check() const;
};

// Where the left corner `left_px` lies in the right image, for a corner the descriptors did
// not match: the whole pixel of best normalised cross-correlation among the projections of its
// ray between min_depth_mm and max_depth_mm (one sample per pixel along the epipolar curve,
// distortion included; no rectification). Nothing where no sample is clearly best.
std::optional<Eigen::Vector2d> SearchEpipolarLine(const cv::Mat& left,
                                                  const cv::Mat& right,
                                                  const StereoRig& rig,
                                                  const Eigen::Vector2d& left_px,
                                                  double min_depth_mm,
                                                  double max_depth_mm,
                                                  const EpipolarSearchOptions& options = {});

}  // namespace stereotrack
