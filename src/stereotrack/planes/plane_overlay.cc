#include "stereotrack/planes/plane_overlay.h"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "stereotrack/viz/overlay_drawing.h"

namespace stereotrack {
namespace {

using viz_detail::Fixed;
using viz_detail::kShift;
using viz_detail::ToPoint;

// The outline's hull corners in the image, those in front of the camera.
std::vector<cv::Point> Projected(const Camera& camera,
                                 const std::vector<Eigen::Vector3d>& corners) {
  std::vector<cv::Point> pixels;
  for (const Eigen::Vector3d& x : corners) {
    if (x.z() > 1) pixels.push_back(Fixed(ToPoint(camera.Project(x))));
  }
  return pixels;
}

// Draws `picture` into `canvas` where the rectangle `corners` (mm) is seen.
void DrawPicture(const Camera& camera,
                 const std::vector<Eigen::Vector3d>& corners,
                 const cv::Mat& picture,
                 cv::Mat* canvas) {
  std::vector<cv::Point2f> to;
  for (const Eigen::Vector3d& x : corners) {
    if (x.z() <= 1) return;
    to.push_back(ToPoint(camera.Project(x)));
  }
  const float w = static_cast<float>(picture.cols), h = static_cast<float>(picture.rows);
  const std::vector<cv::Point2f> from = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  const cv::Mat homography = cv::getPerspectiveTransform(from, to);
  cv::Mat warped, mask;
  cv::warpPerspective(picture, warped, homography, canvas->size());
  cv::warpPerspective(cv::Mat(picture.size(), CV_8U, cv::Scalar(255)),
                      mask,
                      homography,
                      canvas->size(),
                      cv::INTER_NEAREST);
  warped.copyTo(*canvas, mask);
}

}  // namespace

cv::Scalar PlaneColour(int id) {
  static const cv::Scalar kColours[] = {{60, 180, 255},
                                        {255, 140, 40},
                                        {80, 220, 80},
                                        {220, 80, 220},
                                        {40, 220, 255},
                                        {255, 255, 80},
                                        {120, 120, 255},
                                        {200, 200, 200}};
  return kColours[((id % 8) + 8) % 8];
}

std::optional<std::vector<Eigen::Vector3d>> ExtentRectangle(const PlaneOutline& outline) {
  if (outline.hull_mm.size() < 3) return std::nullopt;
  const Eigen::Vector3d n = outline.normal.normalized();
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  const Eigen::Vector3d origin = outline.hull_mm[0];
  std::vector<cv::Point2f> on_plane;
  for (const Eigen::Vector3d& x : outline.hull_mm) {
    on_plane.emplace_back(static_cast<float>((x - origin).dot(u)),
                          static_cast<float>((x - origin).dot(v)));
  }
  const cv::RotatedRect box = cv::minAreaRect(on_plane);
  cv::Point2f c[4];
  box.points(c);
  // Start on a longer side, so a picture is laid along the extent's length.
  const int start = cv::norm(c[1] - c[0]) >= cv::norm(c[2] - c[1]) ? 0 : 1;
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2f& p = c[(start + k) % 4];
    corners.push_back(origin + p.x * u + p.y * v);
  }
  return corners;
}

cv::Mat DrawPlaneOverlay(const cv::Mat& left, const Camera& camera, const PlaneOverlay& overlay) {
  cv::Mat canvas = viz_detail::BgrCanvas(left);
  if (!overlay.picture.empty() && !overlay.planes.empty()) {
    if (const auto corners = ExtentRectangle(overlay.planes[0])) {
      DrawPicture(camera, *corners, overlay.picture, &canvas);
    }
  }
  for (size_t i = 0; i < overlay.points_px.size(); ++i) {
    const int plane = i < overlay.point_planes.size() ? overlay.point_planes[i] : -1;
    const cv::Scalar colour =
        plane >= 0 ? PlaneColour(overlay.planes[plane].id) : cv::Scalar(150, 150, 150);
    cv::circle(
        canvas, Fixed(ToPoint(overlay.points_px[i])), 3 << kShift, colour, 1, cv::LINE_AA, kShift);
  }
  for (const PlaneOutline& outline : overlay.planes) {
    const std::vector<cv::Point> hull = Projected(camera, outline.hull_mm);
    if (hull.size() < 3) continue;
    cv::polylines(canvas, hull, true, PlaneColour(outline.id), 2, cv::LINE_AA, kShift);
    cv::Point2f centre(0, 0);
    for (const cv::Point& p : hull) centre += cv::Point2f(p) / static_cast<float>(1 << kShift);
    centre /= static_cast<float>(hull.size());
    cv::putText(canvas,
                outline.label,
                centre,
                cv::FONT_HERSHEY_SIMPLEX,
                0.6,
                cv::Scalar(0, 0, 0),
                4,
                cv::LINE_AA);
    cv::putText(canvas,
                outline.label,
                centre,
                cv::FONT_HERSHEY_SIMPLEX,
                0.6,
                PlaneColour(outline.id),
                1,
                cv::LINE_AA);
  }
  if (!overlay.status.empty()) viz_detail::StatusLine(canvas, overlay.status);
  return canvas;
}

}  // namespace stereotrack
