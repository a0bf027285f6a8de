#pragma once

// Binary features for stereo matching: OpenCV's ORB (FAST corners, oriented BRIEF, 32 bytes),
// by default at full resolution only, since a corner found on a coarser pyramid level is
// placed to that level's pixel (1.2^level px): on the Aloe pair, 98 % of level-0 matches are
// within 1 px of the true disparity and 73 % of level-4 ones.

#include <opencv2/core.hpp>
#include <vector>

namespace stereotrack {

struct BinaryFeatureOptions {
  int max_features = 2000;
  /// Pyramid levels (1: the full-resolution image only) and their scale step.
  int levels = 1;
  double scale = 1.2;
  int fast_threshold = 20;
  /// Spread over the image: the corners are kept per cell of a grid_cols x grid_rows grid (the
  /// strongest of each cell, an equal share each, the rest of the budget to the strongest
  /// left), found with the lower `grid_fast_threshold` so that faint surfaces (a carpet, a
  /// painted wall) get corners beside the high-contrast objects. 0 columns: no grid, the
  /// strongest corners anywhere.
  int grid_cols = 0;
  int grid_rows = 0;
  int grid_fast_threshold = 7;
};

struct BinaryFeatures {
  std::vector<cv::KeyPoint> keypoints;
  /// One 32-byte descriptor per row (CV_8U), row k for keypoints[k].
  cv::Mat descriptors;

  std::vector<cv::Point2f> Points() const;
};

// `image`: 8-bit grey or BGR.
BinaryFeatures DetectOrb(const cv::Mat& image, const BinaryFeatureOptions& options = {});

// The 8-bit grey image the detectors work on: `image` itself where it has one channel, else
// converted from BGR.
cv::Mat GreyImage(const cv::Mat& image);

}  // namespace stereotrack
