#include "stereotrack/imgproc/colour_lut.h"

#include <opencv2/imgproc.hpp>

#include "stereotrack/util/error.h"

namespace stereotrack {

ColourLut::ColourLut(const std::vector<HsvBox>& boxes) : table_(1 << 15, 0) {
  THROW_CHECK(boxes.size() <= 8, "colour lookup: at most 8 classes, got {}", boxes.size());
  // One pixel per cell, at the cell's centre, converted by OpenCV so the classes agree with
  // cv::cvtColor(COLOR_BGR2HSV) away from the cell borders.
  cv::Mat centres(1, 1 << 15, CV_8UC3);
  for (int i = 0; i < (1 << 15); ++i) {
    centres.at<cv::Vec3b>(0, i) = cv::Vec3b(static_cast<uint8_t>(((i >> 10) & 31) * 8 + 4),
                                            static_cast<uint8_t>(((i >> 5) & 31) * 8 + 4),
                                            static_cast<uint8_t>((i & 31) * 8 + 4));
  }
  cv::Mat hsv;
  cv::cvtColor(centres, hsv, cv::COLOR_BGR2HSV);
  for (int i = 0; i < (1 << 15); ++i) {
    const cv::Vec3b p = hsv.at<cv::Vec3b>(0, i);
    for (size_t b = 0; b < boxes.size(); ++b) {
      if (boxes[b].Contains(p[0], p[1], p[2])) table_[i] |= static_cast<uint8_t>(1 << b);
    }
  }
}

cv::Mat ColourLut::ClassifyGrid(const cv::Mat& bgr, int step) const {
  THROW_CHECK(bgr.type() == CV_8UC3, "colour lookup: expected an 8-bit BGR image");
  THROW_CHECK(step >= 1, "colour lookup: step must be >= 1, got {}", step);
  cv::Mat classes((bgr.rows + step - 1) / step, (bgr.cols + step - 1) / step, CV_8U);
  for (int gy = 0; gy < classes.rows; ++gy) {
    const uint8_t* row = bgr.ptr<uint8_t>(gy * step);
    uint8_t* out = classes.ptr<uint8_t>(gy);
    for (int gx = 0; gx < classes.cols; ++gx) out[gx] = Classes(row + 3 * gx * step);
  }
  return classes;
}

}  // namespace stereotrack
