#include "stereotrack/pen/pen_acquisition.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace stereotrack {
namespace {

// A flat drawing of the banded pen (no shading) on paper, along `direction` from `tip`.
void DrawPen(cv::Mat& image, cv::Point2d tip, cv::Point2d direction, double px_per_mm) {
  const PenDescription pen;
  const cv::Point2d across(-direction.y, direction.x);
  auto strip = [&](double from_mm, double to_mm, const cv::Scalar& colour) {
    const double half = 0.5 * pen.diameter_mm * px_per_mm;
    const cv::Point2d a = tip + direction * (from_mm * px_per_mm);
    const cv::Point2d b = tip + direction * (to_mm * px_per_mm);
    const std::vector<cv::Point> corners = {
        a + half * across, b + half * across, b - half * across, a - half * across};
    cv::fillConvexPoly(image, corners, colour, cv::LINE_AA);
  };
  strip(18, 140, cv::Scalar(20, 20, 22));
  strip(pen.green_start_mm, pen.green_end_mm, cv::Scalar(40, 160, 41));
  strip(pen.yellow_start_mm, pen.yellow_end_mm, cv::Scalar(25, 180, 220));
}

TEST(PenAcquisition, PairsTheBandsOfThePenAndNotADistractorFarAway) {
  cv::Mat image(720, 1280, CV_8UC3, cv::Scalar(200, 205, 210));
  const cv::Point2d direction = cv::Point2d(0.6, -0.8);
  DrawPen(image, cv::Point2d(500, 500), direction, 2.8);
  // A green note far from any yellow.
  cv::rectangle(image, cv::Rect(1000, 100, 120, 90), cv::Scalar(40, 160, 41), cv::FILLED);
  const PenDescription pen;
  const ColourLut lut({pen.green, pen.yellow});
  const std::vector<PenImageSeed> seeds = FindPenSeeds(image, lut, pen);
  ASSERT_EQ(seeds.size(), 1u);
  const PenImageSeed& seed = seeds[0];
  // The green band's centre, the axis direction, the width and the band lengths.
  const cv::Point2d green = cv::Point2d(500, 500) + direction * (32.5 * 2.8);
  EXPECT_NEAR(seed.origin.x(), green.x, 3.0);
  EXPECT_NEAR(seed.origin.y(), green.y, 3.0);
  EXPECT_NEAR(seed.direction.x(), direction.x, 0.03);
  EXPECT_NEAR(seed.direction.y(), direction.y, 0.03);
  EXPECT_NEAR(seed.half_width_px, 14.0, 2.5);
  EXPECT_NEAR(seed.edges_t[1] - seed.edges_t[0], 15 * 2.8, 6.0);
  EXPECT_NEAR(seed.edges_t[2], (48 - 32.5) * 2.8, 6.0);
}

TEST(PenAcquisition, CellsTouchingAtCornersJoinOneBlob) {
  // Each band is a checkerboard of 4x4 px squares on the grid's cells: no two of its cells are
  // side by side, so only 8-connectivity makes one blob of each (4-connectivity would leave
  // single cells, below min_cells).
  cv::Mat image(400, 400, CV_8UC3, cv::Scalar(200, 205, 210));
  for (int y = 20; y < 25; ++y) {
    for (int x = 20; x < 46; ++x) {
      if ((x + y) % 2 || (x >= 32 && x < 34)) continue;
      const cv::Scalar colour = x < 32 ? cv::Scalar(40, 160, 41) : cv::Scalar(25, 180, 220);
      cv::rectangle(image, cv::Rect(4 * x, 4 * y, 4, 4), colour, cv::FILLED);
    }
  }
  const PenDescription pen;
  const ColourLut lut({pen.green, pen.yellow});
  const std::vector<PenImageSeed> seeds = FindPenSeeds(image, lut, pen);
  ASSERT_EQ(seeds.size(), 1u);
  EXPECT_NEAR(seeds[0].direction.x(), 1.0, 0.05);
}

}  // namespace
}  // namespace stereotrack
