#include "stereotrack/detect/binary_features.h"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace stereotrack {

std::vector<cv::Point2f> BinaryFeatures::Points() const {
  std::vector<cv::Point2f> points;
  points.reserve(keypoints.size());
  for (const cv::KeyPoint& k : keypoints) points.push_back(k.pt);
  return points;
}

BinaryFeatures DetectOrb(const cv::Mat& image, const BinaryFeatureOptions& options) {
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  const cv::Ptr<cv::ORB> orb = cv::ORB::create(options.max_features,
                                               static_cast<float>(options.scale),
                                               options.levels,
                                               31,
                                               0,
                                               2,
                                               cv::ORB::HARRIS_SCORE,
                                               31,
                                               options.fast_threshold);
  BinaryFeatures features;
  orb->detectAndCompute(grey, cv::noArray(), features.keypoints, features.descriptors);
  return features;
}

}  // namespace stereotrack
