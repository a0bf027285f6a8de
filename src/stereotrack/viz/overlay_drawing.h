#pragma once

// What the overlays of viz/ share: a BGR canvas from a frame, subpixel points, the status line.

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>
#include <string>

namespace stereotrack::viz_detail {

inline cv::Point2f ToPoint(const Eigen::Vector2d& p) {
  return cv::Point2f(static_cast<float>(p.x()), static_cast<float>(p.y()));
}

// Subpixel drawing: OpenCV's shift of 4 fractional bits.
constexpr int kShift = 4;
inline cv::Point Fixed(const cv::Point2f& p) {
  return cv::Point(cvRound(p.x * (1 << kShift)), cvRound(p.y * (1 << kShift)));
}

// A BGR copy of a BGR or grey frame.
inline cv::Mat BgrCanvas(const cv::Mat& image) {
  cv::Mat canvas;
  if (image.channels() == 1) {
    cv::cvtColor(image, canvas, cv::COLOR_GRAY2BGR);
  } else {
    canvas = image.clone();
  }
  return canvas;
}

// White text outlined in black at the top left, legible on any scene.
inline void StatusLine(cv::Mat& canvas, const std::string& text) {
  for (const auto& [colour, thickness] :
       {std::pair{cv::Scalar(0, 0, 0), 4}, std::pair{cv::Scalar(255, 255, 255), 1}}) {
    cv::putText(canvas,
                text,
                cv::Point(12, 30),
                cv::FONT_HERSHEY_SIMPLEX,
                0.8,
                colour,
                thickness,
                cv::LINE_AA);
  }
}

}  // namespace stereotrack::viz_detail
