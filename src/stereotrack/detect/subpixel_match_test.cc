#include "stereotrack/detect/subpixel_match.h"

#include <gtest/gtest.h>

#include <cmath>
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

// A rectified rig of two 200x200 cameras 100 mm apart (f 500 px): disparity = 50000 / depth.
StereoRig RectifiedRig() {
  const Camera camera(200, 200, {500, 500, 100, 100, 0, 0, 0, 0, 0, 0, 0, 0});
  return StereoRig(camera, camera, Rigid3d(Eigen::Quaterniond::Identity(), {100, 0, 0}));
}

TEST(EpipolarSearch, FindsTheShiftedTextureAlongTheLine) {
  const cv::Mat left = Texture(5);
  // Depth 2000 mm: a disparity of 25 px, the right image the left moved 25 px to the left.
  const cv::Mat warp = (cv::Mat_<double>(2, 3) << 1, 0, -25, 0, 1, 0);
  cv::Mat right;
  cv::warpAffine(left, right, warp, left.size(), cv::INTER_CUBIC);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(120, 80), Eigen::Vector2d(150, 130)}) {
    const std::optional<Eigen::Vector2d> found =
        SearchEpipolarLine(left, right, RectifiedRig(), p, 800, 10000);
    ASSERT_TRUE(found) << p.transpose();
    EXPECT_NEAR(found->x(), p.x() - 25, 1.0);
    EXPECT_NEAR(found->y(), p.y(), 1e-9);
    // Outside the depths given, the true place is not searched: what is found there (if
    // anything) is not it.
    const std::optional<Eigen::Vector2d> near =
        SearchEpipolarLine(left, right, RectifiedRig(), p, 300, 1000);
    if (near) {
      EXPECT_GT(std::abs(near->x() - (p.x() - 25)), 2.0);
    }
  }
}

TEST(EpipolarSearch, NothingOnARepeatedTexture) {
  // Vertical stripes every 8 px: along a row every eighth pixel fits as well as the true one.
  cv::Mat stripes(200, 200, CV_8U);
  for (int y = 0; y < stripes.rows; ++y) {
    for (int x = 0; x < stripes.cols; ++x) {
      stripes.at<uchar>(y, x) = static_cast<uchar>(128 + 100 * std::sin(2 * M_PI * x / 8.0));
    }
  }
  EXPECT_FALSE(SearchEpipolarLine(stripes, stripes, RectifiedRig(), {120, 100}, 800, 10000));
}

}  // namespace
}  // namespace stereotrack
