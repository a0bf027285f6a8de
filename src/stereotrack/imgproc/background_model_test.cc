#include "stereotrack/imgproc/background_model.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace stereotrack {
namespace {

TEST(BackgroundModel, LearnsTheMeanAndFindsAnObject) {
  BackgroundModelOptions options;
  options.learn_frames = 4;
  BackgroundModel model(options);
  for (int i = 0; i < 4; ++i) {
    model.Add(cv::Mat(60, 80, CV_8UC3, cv::Scalar(100 + 2 * i, 50, 20)));
    EXPECT_EQ(model.ready(), i == 3);
  }
  EXPECT_EQ(model.image().at<cv::Vec3b>(10, 10), cv::Vec3b(103, 50, 20));
  cv::Mat frame(60, 80, CV_8UC3, cv::Scalar(103, 50, 20));
  cv::circle(frame, {40, 30}, 6, cv::Scalar(103, 50, 60), -1);  // red differs by 40
  const cv::Mat full = ForegroundMask(frame, model.image(), cv::Rect(0, 0, 80, 60), 30);
  EXPECT_EQ(full.size(), cv::Size(80, 60));
  EXPECT_NEAR(cv::countNonZero(full), M_PI * 36, 15);
  EXPECT_EQ(cv::countNonZero(ForegroundMask(frame, model.image(), cv::Rect(0, 0, 80, 60), 45)), 0);
  const cv::Mat coarse = ForegroundMask(frame, model.image(), cv::Rect(20, 10, 41, 41), 30, 2);
  EXPECT_EQ(coarse.size(), cv::Size(21, 21));
  EXPECT_EQ(coarse.at<uint8_t>(10, 10), 255);  // pixel (40, 30)
  EXPECT_EQ(coarse.at<uint8_t>(0, 0), 0);
}

// The running average follows a slow change, band by band, except where it is told the object
// is; Relearn starts over.
TEST(BackgroundModel, RefreshesRowsButNotTheObject) {
  BackgroundModelOptions options;
  options.learn_frames = 1;
  options.update_rate = 0.5;
  options.band_rows = 20;
  BackgroundModel model(options);
  model.Add(cv::Mat(60, 80, CV_8UC3, cv::Scalar(100, 100, 100)));
  const cv::Mat brighter(60, 80, CV_8UC3, cv::Scalar(140, 140, 140));
  const cv::Rect object(30, 5, 10, 10);
  for (int i = 0; i < 3 * 8; ++i) model.Add(brighter, object);  // 8 refreshes of every row
  EXPECT_NEAR(model.image().at<cv::Vec3b>(50, 70)[0], 140, 1);
  EXPECT_EQ(model.image().at<cv::Vec3b>(10, 35)[0], 100);
  model.Relearn();
  EXPECT_FALSE(model.ready());
  model.Add(cv::Mat(60, 80, CV_8UC3, cv::Scalar(7, 7, 7)));
  EXPECT_EQ(model.image().at<cv::Vec3b>(10, 35)[0], 7);
}

}  // namespace
}  // namespace stereotrack
