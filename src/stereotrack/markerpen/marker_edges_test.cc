// Marker corners from the border lines on synthetic markers of known corners: a black border a
// cell wide round a white inside (a marker of 6 cells a side), each pixel the mean of 16x16
// point samples over its area (as a sensor integrates it; cv::fillPoly on a finer raster, tried
// first, fills its polygons 1/32 of a pixel too wide), at random angles and subpixel
// places, blurred by a lens or not, with noise. The step fit against the gradient's peaks.

#include "stereotrack/markerpen/marker_edges.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

constexpr int kSize = 96;

struct SyntheticMarker {
  cv::Mat grey;
  std::array<cv::Point2f, 4> corners;  // the truth, clockwise in the image from the top left
};

// A marker of side `side_px` turned by `angle_deg` about (centre_x, centre_y).
SyntheticMarker DrawMarker(double side_px,
                           double angle_deg,
                           double centre_x,
                           double centre_y,
                           double blur_px,
                           double noise_dn,
                           uint64_t seed) {
  const double c = std::cos(angle_deg * M_PI / 180), s = std::sin(angle_deg * M_PI / 180);
  const double half = 0.5 * side_px, inner = half * 4 / 6;
  // Each pixel the mean of 16 x 16 point samples over its area (its centre at integers).
  constexpr int kSamples = 16;
  cv::Mat area(kSize, kSize, CV_32F);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      double sum = 0;
      for (int i = 0; i < kSamples; ++i) {
        for (int j = 0; j < kSamples; ++j) {
          const double px = x - 0.5 + (j + 0.5) / kSamples - centre_x;
          const double py = y - 0.5 + (i + 0.5) / kSamples - centre_y;
          const double u = std::abs(c * px + s * py), v = std::abs(-s * px + c * py);
          sum += u <= half && v <= half && (u > inner || v > inner) ? 30 : 220;
        }
      }
      area.at<float>(y, x) = static_cast<float>(sum / (kSamples * kSamples));
    }
  }
  SyntheticMarker marker;
  const double u[4] = {-half, half, half, -half}, v[4] = {-half, -half, half, half};
  for (int k = 0; k < 4; ++k) {
    marker.corners[k] = cv::Point2f(static_cast<float>(centre_x + c * u[k] - s * v[k]),
                                    static_cast<float>(centre_y + s * u[k] + c * v[k]));
  }
  if (blur_px > 0) cv::GaussianBlur(area, area, cv::Size(0, 0), blur_px);
  Random random(seed);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) area.at<float>(y, x) += noise_dn * random.Gaussian();
  }
  area.convertTo(marker.grey, CV_8UC1);
  return marker;
}

// RMS distance (px) of the refined corners from the truth over `trials` random markers, the
// detector's corners given 0.5 px off; every marker must be refined.
double CornerRms(bool step_fit, double blur_px, int trials) {
  const Camera camera(kSize, kSize, {500, 500, 47.5, 47.5, 0, 0, 0, 0, 0, 0, 0, 0});
  MarkerEdgeOptions options;
  options.step_fit = step_fit;
  Random random(7);
  double squares = 0;
  int count = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const SyntheticMarker marker = DrawMarker(random.Uniform(20, 40),
                                              random.Uniform(0, 90),
                                              47.5 + random.Uniform(-1, 1),
                                              47.5 + random.Uniform(-1, 1),
                                              blur_px,
                                              1.5,
                                              trial);
    std::array<cv::Point2f, 4> detected = marker.corners;
    for (cv::Point2f& p : detected) {
      const double a = random.Uniform(0, 2 * M_PI);
      p += cv::Point2f(0.5 * std::cos(a), 0.5 * std::sin(a));
    }
    const auto refined = RefineMarkerCorners(marker.grey, camera, detected, options);
    EXPECT_TRUE(refined.has_value()) << "trial " << trial;
    if (!refined) continue;
    for (int k = 0; k < 4; ++k) {
      const cv::Point2f d = (*refined)[k] - marker.corners[k];
      squares += d.dot(d);
      ++count;
    }
  }
  return std::sqrt(squares / std::max(count, 1));
}

// A sensor's own pixel area alone (no lens blur): the gradient's peaks, sampled bilinearly, are
// pulled towards pixel centres; the step fitted to the pixels is not.
TEST(MarkerEdges, TheStepFitPlacesSharpCornersBetterThanTheGradientsPeaks) {
  const double peaks = CornerRms(false, 0, 40);
  const double step = CornerRms(true, 0, 40);
  std::cout << "sharp: peaks " << peaks << " px, step fit " << step << " px\n";
  // Measured: 0.084 and 0.025 px.
  EXPECT_LE(step, 0.04);
  EXPECT_LT(step, 0.5 * peaks);
}

// A lens's blur of a pixel: the fit takes the blur as a parameter and is still the better, but
// the border's inner edge, blurred into the band a cell away, pulls each side outwards by some
// 0.02 px (the corners 0.03 px; noise-free: radial mean 0.031 px, across 0.005).
TEST(MarkerEdges, TheStepFitHoldsUnderALensBlur) {
  const double peaks = CornerRms(false, 1.0, 40);
  const double step = CornerRms(true, 1.0, 40);
  std::cout << "blurred 1 px: peaks " << peaks << " px, step fit " << step << " px\n";
  // Measured: 0.088 and 0.050 px.
  EXPECT_LE(step, 0.07);
  EXPECT_LT(step, 0.8 * peaks);
}

}  // namespace
}  // namespace stereotrack
