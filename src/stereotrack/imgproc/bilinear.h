#pragma once

// Bilinear sampling of an 8-bit BGR or grey image at a subpixel position (pixel centres at integer
// coordinates), for profiles across and along edges.

#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>

namespace stereotrack {

// Writes the interpolated B, G, R at (x, y) into `bgr`; false (and nothing written) where the
// 2x2 neighbourhood leaves the image.
inline bool SampleBgr(const cv::Mat& image, double x, double y, float bgr[3]) {
  const int x0 = static_cast<int>(std::floor(x));
  const int y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= image.cols || y0 + 1 >= image.rows) return false;
  const float fx = static_cast<float>(x - x0);
  const float fy = static_cast<float>(y - y0);
  const uint8_t* top = image.ptr<uint8_t>(y0) + 3 * x0;
  const uint8_t* bottom = top + image.step[0];
  for (int c = 0; c < 3; ++c) {
    const float upper = top[c] + fx * (top[c + 3] - top[c]);
    const float lower = bottom[c] + fx * (bottom[c + 3] - bottom[c]);
    bgr[c] = upper + fy * (lower - upper);
  }
  return true;
}

// The interpolated value of an 8-bit grey image at (x, y); false where the 2x2 neighbourhood
// leaves the image.
inline bool SampleGrey(const cv::Mat& image, double x, double y, float* value) {
  const int x0 = static_cast<int>(std::floor(x));
  const int y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= image.cols || y0 + 1 >= image.rows) return false;
  const float fx = static_cast<float>(x - x0);
  const float fy = static_cast<float>(y - y0);
  const uint8_t* top = image.ptr<uint8_t>(y0) + x0;
  const uint8_t* bottom = top + image.step[0];
  const float upper = top[0] + fx * (top[1] - top[0]);
  const float lower = bottom[0] + fx * (bottom[1] - bottom[0]);
  *value = upper + fy * (lower - upper);
  return true;
}

}  // namespace stereotrack
