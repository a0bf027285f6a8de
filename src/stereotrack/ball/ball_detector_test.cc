#include "stereotrack/ball/ball_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace stereotrack {
namespace {

constexpr int kWidth = 320, kHeight = 240;
// Drawn at 16x and shrunk, so the disc's edge is antialiased as a camera's would be.
constexpr int kSub = 16;

Camera PinholeCamera() {
  return Camera(kWidth, kHeight, {400, 400, 159.5, 119.5, 0, 0, 0, 0, 0, 0, 0, 0});
}

// Pixel (x, y) of the shrunk image covers [kSub x, kSub x + kSub) of the drawn one.
int Big(double px) { return static_cast<int>(std::lround((px + 0.5) * kSub - 0.5)); }

// A horizontal bar (a crossbar's image), 8 px high, whose top edge is at row bar_top.
void DrawBar(double bar_top, const cv::Scalar& colour, cv::Mat* big) {
  cv::rectangle(
      *big, cv::Point(0, Big(bar_top)), cv::Point(big->cols, Big(bar_top + 8)), colour, cv::FILLED);
}

cv::Mat Shrink(const cv::Mat& big) {
  cv::Mat small;
  cv::resize(big, small, cv::Size(kWidth, kHeight), 0, 0, cv::INTER_AREA);
  return small;
}

void DrawBall(const cv::Point2d& centre, double radius, cv::Mat* big) {
  cv::circle(*big,
             cv::Point(Big(centre.x), Big(centre.y)),
             static_cast<int>(radius * kSub),
             cv::Scalar(235, 235, 235),
             cv::FILLED);
}

struct Seen {
  bool found = false;
  double centre_error_px = 0;
  double centre_sigma_px = 0;
};

// A ball of 6 px at (160.3, 100.6) whose lower part meets a bar (in front of it when
// bar_in_front, else behind it), measured with and without skipping the background's edges.
Seen Measure(double bar_top, const cv::Scalar& bar_colour, bool bar_in_front, bool skip) {
  const cv::Point2d centre(160.3, 100.6);
  cv::Mat big(kHeight * kSub, kWidth * kSub, CV_8UC3, cv::Scalar(40, 120, 50));  // grass
  DrawBar(bar_top, bar_colour, &big);
  const cv::Mat background = Shrink(big);
  DrawBall(centre, 6, &big);
  if (bar_in_front) DrawBar(bar_top, bar_colour, &big);
  BallDetectorOptions options;
  options.skip_background_edges = skip;
  const std::vector<BallBlob> balls =
      FindBalls(Shrink(big), background, PinholeCamera(), cv::Rect(0, 0, kWidth, kHeight), options);
  Seen seen;
  if (balls.empty()) return seen;
  seen.found = true;
  seen.centre_error_px = (balls[0].centre_px - Eigen::Vector2d(centre.x, centre.y)).norm();
  seen.centre_sigma_px = balls[0].centre_sigma_px;
  return seen;
}

TEST(BallDetector, MeasuresABallOnGrassToATenthOfAPixel) {
  const Seen seen = Measure(200, cv::Scalar(200, 200, 200), false, true);
  ASSERT_TRUE(seen.found);
  EXPECT_LT(seen.centre_error_px, 0.1);
  // The fit's own standard deviation of the centre (the tracker assumes 0.1 px at least).
  EXPECT_GT(seen.centre_sigma_px, 0.01);
  EXPECT_LT(seen.centre_sigma_px, 0.1);
}

// Where the background itself has an edge, the silhouette's outline may be that edge: a bar in
// front of the ball cuts it flat, and a bar of the ball's colour behind it hides its lower rim.
// Those outline points are not the ball's and are left out of the fit; the centre's standard
// deviation grows with what is left out.
TEST(BallDetector, LeavesOutTheOutlineThatTheBackgroundsEdgesMake) {
  const cv::Scalar light_grey(215, 215, 215);
  const Seen whole = Measure(200, light_grey, false, true);
  for (const bool in_front : {true, false}) {
    SCOPED_TRACE(in_front ? "bar in front of the ball" : "bar of the ball's colour behind it");
    const Seen skipped = Measure(103, light_grey, in_front, true);
    const Seen fitted = Measure(103, light_grey, in_front, false);
    ASSERT_TRUE(skipped.found);
    EXPECT_LT(skipped.centre_error_px, 0.25);
    // What is left of the outline pins the centre less, and the fit says so.
    EXPECT_GT(skipped.centre_sigma_px, 2 * whole.centre_sigma_px);
    EXPECT_LT(skipped.centre_error_px, 3 * skipped.centre_sigma_px);
    // Fitted as outline, the bar's edge pulls the centre off (or loses the ball).
    EXPECT_TRUE(!fitted.found || fitted.centre_error_px > 0.5) << fitted.centre_error_px;
  }
}

}  // namespace
}  // namespace stereotrack
