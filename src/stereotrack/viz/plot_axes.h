#pragma once

// What the plots of viz/ share: data ranges mapped onto a panel, and labels.

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <string>

namespace stereotrack::viz_detail {

inline const cv::Scalar kInk(40, 40, 40);

// Maps data ranges onto a panel rectangle, equal scales when asked (for the ground plan).
struct Axes {
  cv::Rect panel;
  double x0, x1, y0, y1;
  cv::Point Map(double x, double y) const {
    return {panel.x + static_cast<int>((x - x0) / (x1 - x0) * panel.width),
            panel.y + panel.height - static_cast<int>((y - y0) / (y1 - y0) * panel.height)};
  }
};

inline Axes MakeAxes(cv::Rect panel, double x0, double x1, double y0, double y1, bool equal) {
  const double pad_x = std::max(1e-6, 0.05 * (x1 - x0));
  const double pad_y = std::max(1e-6, 0.05 * (y1 - y0));
  x0 -= pad_x;
  x1 += pad_x;
  y0 -= pad_y;
  y1 += pad_y;
  if (equal) {
    const double scale = std::max((x1 - x0) / panel.width, (y1 - y0) / panel.height);
    const double cx = 0.5 * (x0 + x1);
    const double cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * scale * panel.width;
    x1 = cx + 0.5 * scale * panel.width;
    y0 = cy - 0.5 * scale * panel.height;
    y1 = cy + 0.5 * scale * panel.height;
  }
  return {panel, x0, x1, y0, y1};
}

inline void Label(cv::Mat& image,
                  const std::string& text,
                  cv::Point at,
                  const cv::Scalar& colour = kInk) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, colour, 1, cv::LINE_AA);
}

}  // namespace stereotrack::viz_detail
