#pragma once

// The reference goalkeeper system as its text describes it (issue "ball"), for benchmarks and
// accuracy tables: both frames remapped (rectified) in full, smoothed, every channel
// histogram-equalised, converted to YCrCb; a background = the mean of the first 5 frames so
// processed; absolute difference, threshold 35, elliptic 3x3 erode and dilate; contours of the
// Cr foreground with their enclosing circles and Hough circles on the Y foreground, the best
// fit of size and fill chosen; the right image processed only when the left has a ball;
// cv::triangulatePoints; cv::KalmanFilter on position and velocity with gravity as the control
// input and dt from the frame times, predicting through missed frames.

#include <array>
#include <opencv2/video/tracking.hpp>
#include <optional>

#include "stereotrack/ball/ball_pipeline.h"
#include "stereotrack/core/rectification.h"

namespace stereotrack {

class BallBaseline : public BallPipeline {
 public:
  BallBaseline(const StereoRig& rig, const GoalDescription& goal);

  BallResult Process(const StereoFrame& frame) override;
  void RelearnBackground() override;
  void ResetTrack() override;

 private:
  struct Circle {
    cv::Point2f centre;
    float radius = 0;
    double score = 0;
  };

  cv::Mat Preprocess(const cv::Mat& raw, int side) const;
  std::optional<Circle> Detect(const cv::Mat& ycrcb, int side) const;
  void ResetFilter(const Eigen::Vector3d& position, double time_s);

  StereoRig rig_;
  GoalDescription goal_;
  Rectification rectification_;
  RectifyMaps maps_;
  int learned_ = 0;
  std::array<cv::Mat, 2> sum_;
  std::array<cv::Mat, 2> background_;
  cv::KalmanFilter kalman_;
  bool tracking_ = false;
  double last_time_s_ = 0;
  int updates_ = 0;
  int missed_ = 0;
  int tracks_ = 0;
};

}  // namespace stereotrack
