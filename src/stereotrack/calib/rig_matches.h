#pragma once

// Natural features matched between a stereo pair's images for RefineRig: ORB corners spread
// over each image, matched by descriptor within a wide band about the rig's epipolar lines (a
// rig knocked by a few tenths of a degree puts them a few pixels off), each right point then
// refined to a fraction of a pixel.

#include <opencv2/core.hpp>
#include <vector>

#include "stereotrack/calib/rig_refinement.h"
#include "stereotrack/detect/binary_features.h"
#include "stereotrack/detect/hamming_matcher.h"

namespace stereotrack {

struct RigMatchOptions {
  BinaryFeatureOptions features{.max_features = 1800, .grid_cols = 8, .grid_rows = 6};
  HammingMatchOptions matching;
  /// Half-width of the band about the rig's epipolar lines (px).
  double band_px = 12;
  /// Depths searched (mm along the left camera's axis).
  double min_depth_mm = 200;
  double max_depth_mm = 50000;

  void Check() const;
};

// The matches of one pair (8-bit grey or BGR images of the rig's size), as view `view`.
std::vector<RigMatch> MatchForRig(const cv::Mat& left,
                                  const cv::Mat& right,
                                  const StereoRig& rig,
                                  int view,
                                  const RigMatchOptions& options = {});

// The same from corners already found (options.features unused): 8-bit grey images and each
// one's ORB corners, as a pipeline has them.
std::vector<RigMatch> MatchForRig(const cv::Mat& left_grey,
                                  const cv::Mat& right_grey,
                                  const BinaryFeatures& left_corners,
                                  const BinaryFeatures& right_corners,
                                  const StereoRig& rig,
                                  int view,
                                  const RigMatchOptions& options = {});

}  // namespace stereotrack
