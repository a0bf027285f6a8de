#pragma once

// Colour classes by lookup: every BGR colour, quantised to 5 bits per channel, maps to a bit
// set of the HSV boxes that contain it (OpenCV's own HSV conversion of the cell's centre), so a
// pixel is classified with one table read and no per-pixel HSV conversion.

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "stereotrack/imgproc/hsv_box.h"

namespace stereotrack {

class ColourLut {
 public:
  // Class i (0..7) sets bit i. Throws Error for more than 8 boxes.
  explicit ColourLut(const std::vector<HsvBox>& boxes);

  uint8_t Classes(const uint8_t* bgr) const {
    return table_[((bgr[0] >> 3) << 10) | ((bgr[1] >> 3) << 5) | (bgr[2] >> 3)];
  }

  // Classes of every `step`-th pixel of every `step`-th row of an 8-bit BGR image, as a
  // CV_8U image of ceil(width / step) x ceil(height / step).
  cv::Mat ClassifyGrid(const cv::Mat& bgr, int step) const;

 private:
  std::vector<uint8_t> table_;
};

}  // namespace stereotrack
