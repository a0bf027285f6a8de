#pragma once

// The vertical disparity left in a rectified pair: how far (px) the right image's row of a
// match lies below the left's, as a smooth function of where the match is. A pair rectified
// with an imperfect calibration (Middlebury's "imperfect" scenes: calib.txt's dyavg, dymax)
// keeps a small rotation of the right camera and a baseline not quite along the rows, which
// give an offset, a rotation of the rows (x), a tilt (y) and a part that grows with the
// disparity (the baseline's vertical component). Where texture is weak a fraction of a pixel
// in a predicted right pixel is the whole signal, so the pipelines estimate this from their
// matches and correct every right pixel they predict or triangulate from.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace stereotrack {

struct RowOffset {
  /// dy = offset + rotation * (x - cx) / cx + tilt * (y - cy) / cy + per_disparity * d (px),
  /// for the left pixel (x, y), the image's centre (cx, cy) and the disparity d = xl - xr: the
  /// first three in px at the image's edge, the last in px per px of disparity.
  double offset_px = 0;
  double rotation_px = 0;
  double tilt_px = 0;
  double per_disparity = 0;
  /// The image's centre (half its size).
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();

  // yr - yl expected for a match at `left_px` with disparity `disparity_px` (px).
  double At(const Eigen::Vector2d& left_px, double disparity_px) const;
};

struct RowOffsetFit {
  RowOffset model;
  /// Standard deviations of the four coefficients (same order and units as RowOffset's).
  Eigen::Vector4d stddev = Eigen::Vector4d::Zero();
  /// The kept matches' RMS about the model (px), and how many it kept.
  double sigma_px = 0;
  int inliers = 0;
  /// The most the model moves a row anywhere in the image over the matches' disparities (px).
  double max_abs_px = 0;
};

struct RowOffsetOptions {
  /// Fewer matches than this: no fit.
  int min_matches = 60;
  /// Matches further than this many robust sigmas from the model are left out (refit).
  double max_sigmas = 3;
  int iterations = 8;

  void Check() const;
};

// The model of the matches' (left, right pixel pairs of a rectified image of `width` x
// `height`) vertical disparity, robust to mismatches; nullopt with too few matches or when
// their disparities and positions cannot determine it (all in one spot).
std::optional<RowOffsetFit> FitRowOffset(const std::vector<Eigen::Vector2d>& left_px,
                                         const std::vector<Eigen::Vector2d>& right_px,
                                         int width,
                                         int height,
                                         const RowOffsetOptions& options = {});

}  // namespace stereotrack
