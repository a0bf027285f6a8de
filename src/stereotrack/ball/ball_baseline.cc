#include "stereotrack/ball/ball_baseline.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

namespace stereotrack {
namespace {

constexpr int kLearnFrames = 5;
constexpr int kThreshold = 35;
constexpr int kMaxMissed = 10;
constexpr double kGravity = 9810;  // mm/s^2

}  // namespace

BallBaseline::BallBaseline(const StereoRig& rig, const GoalDescription& goal)
    : rig_(rig),
      goal_(goal),
      rectification_(Rectify(rig)),
      maps_(MakeRectifyMaps(rig, rectification_)),
      kalman_(6, 3, 3, CV_64F) {
  goal_.Check("goal");
}

void BallBaseline::RelearnBackground() {
  learned_ = 0;
  tracking_ = false;
}

void BallBaseline::ResetTrack() { tracking_ = false; }

cv::Mat BallBaseline::Preprocess(const cv::Mat& raw, int side) const {
  cv::Mat rectified, smooth, ycrcb;
  cv::remap(raw,
            rectified,
            side == 0 ? maps_.left_map1 : maps_.right_map1,
            side == 0 ? maps_.left_map2 : maps_.right_map2,
            cv::INTER_LINEAR);
  cv::GaussianBlur(rectified, smooth, cv::Size(3, 3), 0);
  std::vector<cv::Mat> channels;
  cv::split(smooth, channels);
  for (cv::Mat& channel : channels) cv::equalizeHist(channel, channel);
  cv::merge(channels, smooth);
  cv::cvtColor(smooth, ycrcb, cv::COLOR_BGR2YCrCb);
  return ycrcb;
}

std::optional<BallBaseline::Circle> BallBaseline::Detect(const cv::Mat& ycrcb, int side) const {
  cv::Mat difference;
  cv::absdiff(ycrcb, background_[side], difference);
  std::vector<cv::Mat> channels;
  cv::split(difference, channels);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3));
  auto foreground = [&](const cv::Mat& channel) {
    cv::Mat mask;
    cv::threshold(channel, mask, kThreshold, 255, cv::THRESH_BINARY);
    cv::erode(mask, mask, kernel);
    cv::dilate(mask, mask, kernel);
    return mask;
  };
  const cv::Mat y_mask = foreground(channels[0]);
  const cv::Mat cr_mask = foreground(channels[1]);
  const double f = rectification_.p1(0, 0);
  const double min_r = f * 0.5 * goal_.ball_diameter_mm / 25000;
  const double max_r = f * 0.5 * goal_.ball_diameter_mm / 500;
  std::optional<Circle> best;
  auto consider = [&](const cv::Point2f& centre, float radius, const cv::Mat& mask) {
    if (radius < min_r || radius > max_r) return;
    // Fill of the circle with foreground: how ball-like the blob is.
    const cv::Rect box = cv::Rect(cv::Point(cvFloor(centre.x - radius), cvFloor(centre.y - radius)),
                                  cv::Point(cvCeil(centre.x + radius), cvCeil(centre.y + radius))) &
                         cv::Rect(0, 0, mask.cols, mask.rows);
    if (box.empty()) return;
    const double fill = cv::countNonZero(mask(box)) / (M_PI * radius * radius);
    const double score = std::min(fill, 1.0);
    if (score < 0.4 || (best && best->score >= score)) return;
    best = Circle{centre, radius, score};
  };
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(cr_mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  for (const auto& contour : contours) {
    cv::Point2f centre;
    float radius = 0;
    cv::minEnclosingCircle(contour, centre, radius);
    consider(centre, radius, cr_mask);
  }
  cv::Mat y_foreground;
  cv::extractChannel(ycrcb, y_foreground, 0);
  y_foreground.setTo(0, y_mask == 0);
  std::vector<cv::Vec3f> circles;
  cv::HoughCircles(y_foreground,
                   circles,
                   cv::HOUGH_GRADIENT,
                   1,
                   20,
                   100,
                   20,
                   std::max(1, static_cast<int>(min_r)),
                   static_cast<int>(max_r));
  for (const cv::Vec3f& c : circles) consider({c[0], c[1]}, c[2], y_mask);
  return best;
}

void BallBaseline::ResetFilter(const Eigen::Vector3d& position, double time_s) {
  kalman_.statePost = (cv::Mat_<double>(6, 1) << position.x(), position.y(), position.z(), 0, 0, 0);
  kalman_.errorCovPost = cv::Mat::diag((cv::Mat_<double>(6, 1) << 1e4, 1e4, 1e4, 1e9, 1e9, 1e9));
  kalman_.measurementMatrix = cv::Mat::eye(3, 6, CV_64F);
  kalman_.measurementNoiseCov = cv::Mat::eye(3, 3, CV_64F) * 100.0 * 100.0;
  tracking_ = true;
  last_time_s_ = time_s;
  updates_ = 1;
  missed_ = 0;
  ++tracks_;
}

BallResult BallBaseline::Process(const StereoFrame& frame) {
  BallResult result;
  result.frame = frame.index;
  result.time_s = frame.time_s;
  result.message = CheckBallFrame(frame, rig_);
  if (!result.message.empty()) return result;
  const cv::Mat left = Preprocess(frame.left, 0);
  if (learned_ < kLearnFrames) {
    const cv::Mat right = Preprocess(frame.right, 1);
    for (int side = 0; side < 2; ++side) {
      if (learned_ == 0) sum_[side] = cv::Mat::zeros(left.size(), CV_32FC3);
      cv::accumulate(side == 0 ? left : right, sum_[side]);
    }
    if (++learned_ == kLearnFrames) {
      for (int side = 0; side < 2; ++side)
        sum_[side].convertTo(background_[side], CV_8UC3, 1.0 / kLearnFrames);
    }
    result.message = "learning the background";
    return result;
  }
  // Predict: constant velocity with gravity (goal frame) as the control input.
  if (tracking_) {
    const double dt = frame.time_s - last_time_s_;
    kalman_.transitionMatrix = cv::Mat::eye(6, 6, CV_64F);
    for (int k = 0; k < 3; ++k) kalman_.transitionMatrix.at<double>(k, k + 3) = dt;
    kalman_.controlMatrix = cv::Mat::zeros(6, 3, CV_64F);
    for (int k = 0; k < 3; ++k) {
      kalman_.controlMatrix.at<double>(k, k) = 0.5 * dt * dt;
      kalman_.controlMatrix.at<double>(k + 3, k) = dt;
    }
    kalman_.processNoiseCov = cv::Mat::eye(6, 6, CV_64F) * 1e4;
    kalman_.predict((cv::Mat_<double>(3, 1) << 0, 0, -kGravity));
    last_time_s_ = frame.time_s;
  }
  const std::optional<Circle> in_left = Detect(left, 0);
  std::optional<Circle> in_right;
  if (in_left) in_right = Detect(Preprocess(frame.right, 1), 1);
  bool measured = false;
  if (in_left && in_right && std::abs(in_left->centre.y - in_right->centre.y) < 5 &&
      in_left->centre.x > in_right->centre.x) {
    cv::Mat point4;
    const cv::Mat p1(rectification_.p1), p2(rectification_.p2);
    cv::triangulatePoints(p1,
                          p2,
                          cv::Mat(cv::Matx21d(in_left->centre.x, in_left->centre.y)),
                          cv::Mat(cv::Matx21d(in_right->centre.x, in_right->centre.y)),
                          point4);
    point4.convertTo(point4, CV_64F);
    const Eigen::Vector3d rectified(point4.at<double>(0) / point4.at<double>(3),
                                    point4.at<double>(1) / point4.at<double>(3),
                                    point4.at<double>(2) / point4.at<double>(3));
    Eigen::Matrix3d r1;
    cv::cv2eigen(cv::Mat(rectification_.r1), r1);
    const Eigen::Vector3d in_goal = goal_.goal_from_rig * (r1.transpose() * rectified);
    measured = rectified.z() > 0;
    if (measured) {
      result.found = true;
      result.measured_mm = in_goal;
      result.seen = {true, true};
      result.radius_px = in_left->radius;
      if (!tracking_) {
        ResetFilter(in_goal, frame.time_s);
      } else {
        kalman_.correct((cv::Mat_<double>(3, 1) << in_goal.x(), in_goal.y(), in_goal.z()));
        ++updates_;
        missed_ = 0;
      }
    }
  }
  if (!measured) {
    result.message = in_left ? "no ball in the right image" : "no ball";
    if (tracking_ && ++missed_ > kMaxMissed) tracking_ = false;
  }
  if (!tracking_) return result;
  // OpenCV's predict() copies its prediction into statePost, so statePost is the latest
  // estimate whether or not a measurement corrected it.
  BallState state;
  Eigen::Matrix<double, 6, 6> covariance;
  for (int k = 0; k < 6; ++k) state(k) = kalman_.statePost.at<double>(k);
  cv::cv2eigen(kalman_.errorCovPost, covariance);
  result.tracking = true;
  result.track = tracks_ - 1;
  result.updates = updates_;
  result.missed = missed_;
  BallisticModel no_drag;
  no_drag.radius_mm = 0.5 * goal_.ball_diameter_mm;
  PredictForGoal(goal_, no_drag, state, covariance, updates_ >= 3, &result);
  if (state(0) < -0.5 * goal_.ball_diameter_mm) tracking_ = false;
  return result;
}

}  // namespace stereotrack
