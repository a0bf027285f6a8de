#include "stereotrack/imgproc/colour_lut.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

// Two boxes of the kind a tape colour is (the stereo pen's default green and yellow).
struct TwoTapes {
  HsvBox green{{45, 100, 50}, {90, 255, 255}};
  HsvBox yellow{{20, 100, 50}, {30, 255, 255}};
};

TEST(ColourLut, AgreesWithOpenCvHsvAwayFromBoxBorders) {
  const TwoTapes pen;
  const ColourLut lut({pen.green, pen.yellow});
  Random random(3);
  int compared = 0, agreed = 0;
  cv::Mat pixel(1, 1, CV_8UC3), hsv;
  for (int i = 0; i < 20000; ++i) {
    const cv::Vec3b bgr(static_cast<uint8_t>(random.UniformInt(0, 255)),
                        static_cast<uint8_t>(random.UniformInt(0, 255)),
                        static_cast<uint8_t>(random.UniformInt(0, 255)));
    pixel.at<cv::Vec3b>(0, 0) = bgr;
    cv::cvtColor(pixel, hsv, cv::COLOR_BGR2HSV);
    const cv::Vec3b p = hsv.at<cv::Vec3b>(0, 0);
    const int expected = (pen.green.Contains(p[0], p[1], p[2]) ? 1 : 0) |
                         (pen.yellow.Contains(p[0], p[1], p[2]) ? 2 : 0);
    ++compared;
    agreed += lut.Classes(&bgr[0]) == expected;
  }
  // Only colours within half a cell (4 DN) of a box border can disagree.
  EXPECT_GT(agreed, 0.97 * compared);
  const cv::Vec3b green(40, 160, 41), yellow(25, 180, 220), paper(200, 205, 210);
  EXPECT_EQ(lut.Classes(&green[0]), 1);
  EXPECT_EQ(lut.Classes(&yellow[0]), 2);
  EXPECT_EQ(lut.Classes(&paper[0]), 0);
}

TEST(ColourLut, GridSamplesEveryStepthPixel) {
  const TwoTapes pen;
  const ColourLut lut({pen.green, pen.yellow});
  cv::Mat image(10, 9, CV_8UC3, cv::Scalar(200, 205, 210));
  image.at<cv::Vec3b>(8, 4) = cv::Vec3b(40, 160, 41);
  image.at<cv::Vec3b>(8, 5) = cv::Vec3b(25, 180, 220);
  const cv::Mat grid = lut.ClassifyGrid(image, 4);
  ASSERT_EQ(grid.size(), cv::Size(3, 3));
  EXPECT_EQ(grid.at<uint8_t>(2, 1), 1);
  EXPECT_EQ(cv::countNonZero(grid), 1);
}

}  // namespace
}  // namespace stereotrack
