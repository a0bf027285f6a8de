#pragma once

// Brute-force matching of binary descriptors by Hamming distance (our own kernels; OpenCV's
// BFMatcher is the baseline), each query tried against the train descriptors its candidate
// list allows (an epipolar band, a disparity range) or against all; then the distance limit,
// Lowe's ratio test among the candidates, and the cross-check (the train descriptor's best
// query among those that could match it must be this one).

#include <opencv2/core.hpp>
#include <vector>

#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/detect/hamming_distance.h"

namespace stereotrack {

struct HammingMatch {
  int query = 0;
  int train = 0;
  int distance = 0;
};

struct HammingMatchOptions {
  /// Matches farther apart than this are dropped (bits).
  int max_distance = 64;
  /// Best below ratio x second best (among the query's candidates); 1 or more: off.
  double ratio = 0.8;
  bool cross_check = true;
  HammingKernel kernel = BestHammingKernel();
};

// `query` and `train`: CV_8U, one descriptor per row, the same width (a multiple of 32 bytes).
// `candidates`: per query row, the train rows it may match (nullptr: all). Matches in query
// order. Throws Error for descriptors of another type or width.
std::vector<HammingMatch> MatchHamming(const cv::Mat& query,
                                       const cv::Mat& train,
                                       const std::vector<std::vector<int>>* candidates,
                                       const HammingMatchOptions& options = {});

// Candidates for a rectified pair (epipolar lines are rows): right keypoints within `max_dy`
// rows of the left one and at a disparity xl - xr in [min_disparity, max_disparity].
std::vector<std::vector<int>> RowBandCandidates(const std::vector<cv::Point2f>& left,
                                                const std::vector<cv::Point2f>& right,
                                                double max_dy,
                                                double min_disparity,
                                                double max_disparity);

// Candidates for a calibrated pair that is not rectified: right keypoints within `band_px` of
// the left keypoint's epipolar line (both undistorted point by point; the band is measured in
// the right image's ideal pixels) and on the part of that line where the point would lie
// between `min_depth_mm` and `max_depth_mm` in front of the left camera.
std::vector<std::vector<int>> EpipolarBandCandidates(const std::vector<cv::Point2f>& left,
                                                     const std::vector<cv::Point2f>& right,
                                                     const StereoRig& rig,
                                                     double band_px,
                                                     double min_depth_mm,
                                                     double max_depth_mm);

// The same for points already undistorted (normalised coordinates x / z, y / z of each camera),
// as UndistortAll gives them.
std::vector<std::vector<int>> EpipolarBandCandidates(const std::vector<Eigen::Vector2d>& left,
                                                     const std::vector<Eigen::Vector2d>& right,
                                                     const StereoRig& rig,
                                                     double band_px,
                                                     double min_depth_mm,
                                                     double max_depth_mm);

// Normalised undistorted coordinates of each pixel (Camera::UndistortPoint).
std::vector<Eigen::Vector2d> UndistortAll(const Camera& camera,
                                          const std::vector<cv::Point2f>& pixels);

}  // namespace stereotrack
