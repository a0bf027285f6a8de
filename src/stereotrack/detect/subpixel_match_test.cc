#include "stereotrack/detect/subpixel_match.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

// A smooth random texture (blurred noise), so that a subpixel shift is well defined.
cv::Mat Texture(uint64_t seed) {
  cv::Mat noise(200, 200, CV_32F);
  Random random(seed);
  for (int y = 0; y < noise.rows; ++y) {
    for (int x = 0; x < noise.cols; ++x)
      noise.at<float>(y, x) = static_cast<float>(random.Uniform(0, 255));
  }
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.5);
  cv::Mat image;
  cv::normalize(noise, image, 0, 255, cv::NORM_MINMAX, CV_8U);
  return image;
}

TEST(SubpixelMatch, RecoversAShiftToATenthOfAPixel) {
  const cv::Mat left = Texture(3);
  for (const cv::Point2d shift :
       {cv::Point2d(-7.3, 0.0), cv::Point2d(12.45, -0.35), cv::Point2d(3.8, 1.2)}) {
    // right(x) = left(x - shift): a left point p appears at p + shift.
    const cv::Mat warp = (cv::Mat_<double>(2, 3) << 1, 0, shift.x, 0, 1, shift.y);
    cv::Mat right;
    cv::warpAffine(left, right, warp, left.size(), cv::INTER_CUBIC);
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(80, 90), Eigen::Vector2d(120, 60)}) {
      const Eigen::Vector2d truth = p + Eigen::Vector2d(shift.x, shift.y);
      // Start from the whole pixel one off the truth.
      const Eigen::Vector2d start(std::round(truth.x()) + 1, std::round(truth.y()));
      const std::optional<Eigen::Vector2d> refined = RefineMatch(left, right, p, start);
      ASSERT_TRUE(refined) << shift;
      EXPECT_NEAR(refined->x(), truth.x(), 0.1) << shift;
      EXPECT_NEAR(refined->y(), truth.y(), 0.1) << shift;
    }
  }
}

TEST(SubpixelMatch, NothingAtTheBorderOrOnAFlatPatch) {
  const cv::Mat textured = Texture(4);
  EXPECT_FALSE(RefineMatch(textured, textured, {1, 50}, {1, 50}));
  const cv::Mat flat(100, 100, CV_8U, cv::Scalar(128));
  EXPECT_FALSE(RefineMatch(flat, flat, {50, 50}, {50, 50}));
}

}  // namespace
}  // namespace stereotrack
