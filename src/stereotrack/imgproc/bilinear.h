#pragma once

// Bilinear sampling of an 8-bit BGR image at a subpixel position (pixel centres at integer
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

}  // namespace stereotrack
