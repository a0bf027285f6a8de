#include "stereotrack/detect/binary_features.h"

#include <algorithm>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace stereotrack {

std::vector<cv::Point2f> BinaryFeatures::Points() const {
  std::vector<cv::Point2f> points;
  points.reserve(keypoints.size());
  for (const cv::KeyPoint& k : keypoints) points.push_back(k.pt);
  return points;
}

namespace {

// The strongest corners of each grid cell (an equal share), then the strongest of the rest up
// to `budget`.
std::vector<cv::KeyPoint> SpreadOverGrid(
    std::vector<cv::KeyPoint> corners, cv::Size size, int cols, int rows, int budget) {
  std::sort(corners.begin(), corners.end(), [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
    return a.response > b.response;
  });
  const int share = std::max(1, budget / (cols * rows));
  std::vector<int> in_cell(cols * rows, 0);
  std::vector<cv::KeyPoint> kept, rest;
  for (const cv::KeyPoint& k : corners) {
    const int cx = std::clamp(static_cast<int>(k.pt.x * cols / size.width), 0, cols - 1);
    const int cy = std::clamp(static_cast<int>(k.pt.y * rows / size.height), 0, rows - 1);
    (in_cell[cy * cols + cx]++ < share ? kept : rest).push_back(k);
  }
  for (size_t i = 0; i < rest.size() && static_cast<int>(kept.size()) < budget; ++i) {
    kept.push_back(rest[i]);
  }
  if (static_cast<int>(kept.size()) > budget) kept.resize(budget);
  return kept;
}

}  // namespace

cv::Mat GreyImage(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

BinaryFeatures DetectOrb(const cv::Mat& image, const BinaryFeatureOptions& options) {
  const cv::Mat grey = GreyImage(image);
  const bool grid = options.grid_cols > 0 && options.grid_rows > 0;
  const cv::Ptr<cv::ORB> orb =
      cv::ORB::create(grid ? 4 * options.max_features : options.max_features,
                      static_cast<float>(options.scale),
                      options.levels,
                      31,
                      0,
                      2,
                      cv::ORB::HARRIS_SCORE,
                      31,
                      grid ? options.grid_fast_threshold : options.fast_threshold);
  BinaryFeatures features;
  if (!grid) {
    orb->detectAndCompute(grey, cv::noArray(), features.keypoints, features.descriptors);
    return features;
  }
  orb->detect(grey, features.keypoints);
  features.keypoints = SpreadOverGrid(std::move(features.keypoints),
                                      grey.size(),
                                      options.grid_cols,
                                      options.grid_rows,
                                      options.max_features);
  orb->compute(grey, features.keypoints, features.descriptors);
  return features;
}

}  // namespace stereotrack
