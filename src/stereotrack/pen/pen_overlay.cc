#include "stereotrack/pen/pen_overlay.h"

#include <opencv2/imgproc.hpp>

#include "stereotrack/viz/overlay_drawing.h"

namespace stereotrack {
namespace {

using viz_detail::BgrCanvas;
using viz_detail::Fixed;
using viz_detail::kShift;
using viz_detail::StatusLine;
using viz_detail::ToPoint;

}  // namespace

cv::Mat DrawPenOverlay(const cv::Mat& image,
                       const Camera& camera,
                       const PenDescription& pen,
                       const PenOverlay& overlay) {
  cv::Mat canvas = BgrCanvas(image);
  const cv::Scalar trail_colour(255, 160, 0), axis_colour(255, 0, 255), tip_colour(0, 0, 255);
  // The trail: consecutive tips in front of the camera, joined.
  for (size_t i = 1; i < overlay.trail.size(); ++i) {
    const Eigen::Vector3d& a = overlay.trail[i - 1];
    const Eigen::Vector3d& b = overlay.trail[i];
    if (a.z() <= 0 || b.z() <= 0) continue;
    cv::line(canvas,
             Fixed(ToPoint(camera.Project(a))),
             Fixed(ToPoint(camera.Project(b))),
             trail_colour,
             2,
             cv::LINE_AA,
             kShift);
  }
  if (overlay.found && overlay.tip.z() > 0) {
    auto at = [&](double mm) { return ToPoint(camera.Project(overlay.tip + mm * overlay.axis)); };
    cv::line(
        canvas, Fixed(at(0)), Fixed(at(pen.yellow_end_mm)), axis_colour, 1, cv::LINE_AA, kShift);
    const Eigen::Vector3d side = overlay.axis.cross(Eigen::Vector3d::UnitZ()).normalized();
    for (double edge : pen.Edges()) {
      const Eigen::Vector3d c = overlay.tip + edge * overlay.axis;
      const double half = 0.5 * pen.diameter_mm;
      cv::line(canvas,
               Fixed(ToPoint(camera.Project(c - half * side))),
               Fixed(ToPoint(camera.Project(c + half * side))),
               axis_colour,
               1,
               cv::LINE_AA,
               kShift);
    }
    cv::circle(canvas,
               Fixed(at(0)),
               5 << kShift,
               tip_colour,
               overlay.pen_down ? cv::FILLED : 2,
               cv::LINE_AA,
               kShift);
  }
  const std::string status =
      overlay.status + (overlay.found ? (overlay.pen_down ? "  pen down" : "  pen up") : "  lost");
  StatusLine(canvas, status);
  return canvas;
}

}  // namespace stereotrack
