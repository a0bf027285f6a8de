#include "stereotrack/viz/coverage_image.h"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

namespace stereotrack {
namespace {

cv::Scalar ViewColour(size_t view) {
  // Distinct hues, one per view.
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((view * 37) % 180, 220, 200));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {double(c[0]), double(c[1]), double(c[2])};
}

}  // namespace

cv::Mat DrawCoverage(const std::vector<CalibrationView>& views,
                     const std::vector<ViewReport>& reports,
                     cv::Size image_size,
                     const std::string& title) {
  const CoverageGrid grid = CornerCoverage(views, reports, image_size);
  cv::Mat canvas(image_size, CV_8UC3, cv::Scalar(255, 255, 255));
  const double cell_w = double(image_size.width) / grid.cells.width;
  const double cell_h = double(image_size.height) / grid.cells.height;
  for (int y = 0; y < grid.cells.height; ++y) {
    for (int x = 0; x < grid.cells.width; ++x) {
      const cv::Rect cell(cv::Point(int(x * cell_w), int(y * cell_h)),
                          cv::Point(int((x + 1) * cell_w), int((y + 1) * cell_h)));
      if (grid.counts[y * grid.cells.width + x] == 0) {
        canvas(cell).setTo(cv::Scalar(200, 200, 255));
      }
      cv::rectangle(canvas, cell, cv::Scalar(220, 220, 220), 1);
    }
  }
  for (size_t v = 0; v < views.size(); ++v) {
    const bool rejected = !reports.empty() && reports[v].rejected;
    for (const cv::Point2f& p : views[v].image_points) {
      if (rejected) {
        cv::drawMarker(canvas, p, cv::Scalar(150, 150, 150), cv::MARKER_CROSS, 7, 1);
      } else {
        cv::circle(canvas, p, 3, ViewColour(v), cv::FILLED, cv::LINE_AA);
      }
    }
  }
  const std::string text =
      fmt::format("{}: {:.0f}% of cells covered", title, 100.0 * grid.Fraction());
  cv::putText(canvas,
              text,
              cv::Point(8, 22),
              cv::FONT_HERSHEY_SIMPLEX,
              0.6,
              cv::Scalar(0, 0, 0),
              2,
              cv::LINE_AA);
  return canvas;
}

}  // namespace stereotrack
