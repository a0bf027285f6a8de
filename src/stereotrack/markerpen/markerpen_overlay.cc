#include "stereotrack/markerpen/markerpen_overlay.h"

#include <opencv2/imgproc.hpp>

#include "stereotrack/viz/overlay_drawing.h"

namespace stereotrack {

cv::Mat DrawMarkerPenOverlay(const cv::Mat& image,
                             const Camera& camera,
                             const MarkerPenOverlay& o) {
  using viz_detail::Fixed;
  using viz_detail::kShift;
  using viz_detail::ToPoint;
  cv::Mat canvas = viz_detail::BgrCanvas(image);
  if (o.found) {
    auto pixel = [&](const Eigen::Vector3d& x_in_pen) {
      return Fixed(ToPoint(camera.Project(o.cam_from_pen * x_in_pen)));
    };
    const cv::Point centre = pixel(Eigen::Vector3d::Zero());
    const cv::Scalar colours[3] = {{0, 0, 255}, {0, 200, 0}, {255, 80, 0}};
    for (int k = 0; k < 3; ++k) {
      cv::line(canvas,
               centre,
               pixel(o.axis_length_mm * Eigen::Vector3d::Unit(k)),
               colours[k],
               3,
               cv::LINE_AA,
               kShift);
    }
    const cv::Point tip = pixel(o.tip_in_pen);
    cv::line(canvas, centre, tip, cv::Scalar(0, 255, 255), 2, cv::LINE_AA, kShift);
    cv::circle(canvas, tip, 6 << kShift, cv::Scalar(0, 255, 255), 2, cv::LINE_AA, kShift);
  }
  if (!o.status.empty()) viz_detail::StatusLine(canvas, o.status);
  return canvas;
}

}  // namespace stereotrack
