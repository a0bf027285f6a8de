#include "stereotrack/ball/ball_overlay.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stereotrack/viz/overlay_drawing.h"

namespace stereotrack {
namespace {

using viz_detail::BgrCanvas;
using viz_detail::Fixed;
using viz_detail::kShift;
using viz_detail::StatusLine;
using viz_detail::ToPoint;

constexpr double kPi = 3.14159265358979323846;

// The goal face as the keeper sees it (looking out, goal y to the left), in a box at the
// bottom right: the frame, the predicted crossing with its 2-sigma ellipse, the arm.
void DrawGoalInset(cv::Mat& canvas, const GoalDescription& goal, const BallOverlay& overlay) {
  const double w = 0.5 * goal.goal_width_mm, h = goal.goal_height_mm;
  const double scale = 300 / (2.4 * w);  // px per mm
  const cv::Rect box(canvas.cols - 320,
                     canvas.rows - 20 - static_cast<int>(1.6 * h * scale),
                     300,
                     static_cast<int>(1.6 * h * scale));
  if (box.x < 0 || box.y < 0) return;
  cv::Mat region = canvas(box);
  region = 0.5 * region;
  auto map = [&](double y, double z) {
    return cv::Point(box.x + static_cast<int>(box.width / 2 - y * scale),
                     box.y + box.height - static_cast<int>(z * scale) - 4);
  };
  cv::rectangle(canvas, map(w, h), map(-w, 0), cv::Scalar(255, 255, 255), 2);
  if (overlay.arm_target_deg) {
    const double a = *overlay.arm_target_deg * kPi / 180;
    const Eigen::Vector3d& pivot = goal.arm_pivot_mm;
    cv::line(canvas,
             map(pivot.y(), pivot.z()),
             map(pivot.y() + goal.arm_length_mm * std::cos(a),
                 pivot.z() + goal.arm_length_mm * std::sin(a)),
             cv::Scalar(0, 200, 255),
             3,
             cv::LINE_AA);
  }
  if (overlay.crossing) {
    const cv::Point c = map(overlay.crossing->x(), overlay.crossing->y());
    cv::ellipse(canvas,
                c,
                cv::Size(std::max(2, static_cast<int>(2 * overlay.crossing_sigma.x() * scale)),
                         std::max(2, static_cast<int>(2 * overlay.crossing_sigma.y() * scale))),
                0,
                0,
                360,
                cv::Scalar(0, 0, 255),
                1,
                cv::LINE_AA);
    cv::drawMarker(canvas, c, cv::Scalar(0, 0, 255), cv::MARKER_CROSS, 10, 2);
  }
}

}  // namespace

cv::Mat DrawBallOverlay(const cv::Mat& image,
                        const Camera& camera,
                        const GoalDescription& goal,
                        const BallOverlay& overlay) {
  cv::Mat canvas = BgrCanvas(image);
  const Rigid3d rig_from_goal = goal.goal_from_rig.Inverse();
  // A goal-frame point in the image, if it is in front of the camera.
  auto at = [&](const Eigen::Vector3d& p_goal) -> std::optional<cv::Point> {
    const Eigen::Vector3d p = rig_from_goal * p_goal;
    if (p.z() <= 1) return std::nullopt;
    return Fixed(ToPoint(camera.Project(p)));
  };
  auto line = [&](const Eigen::Vector3d& a,
                  const Eigen::Vector3d& b,
                  const cv::Scalar& colour,
                  int thickness) {
    const auto pa = at(a), pb = at(b);
    if (pa && pb) cv::line(canvas, *pa, *pb, colour, thickness, cv::LINE_AA, kShift);
  };
  // The goal: posts and bar in the plane x = 0.
  const double w = 0.5 * goal.goal_width_mm, h = goal.goal_height_mm;
  const cv::Scalar goal_colour(255, 255, 255);
  line({0, -w, 0}, {0, -w, h}, goal_colour, 2);
  line({0, -w, h}, {0, w, h}, goal_colour, 2);
  line({0, w, h}, {0, w, 0}, goal_colour, 2);
  const cv::Scalar trail_colour(255, 160, 0);
  for (size_t k = 1; k < overlay.trail.size(); ++k) {
    line(overlay.trail[k - 1], overlay.trail[k], trail_colour, 2);
  }
  if (overlay.measured_px) {
    cv::circle(canvas,
               Fixed(ToPoint(*overlay.measured_px)),
               static_cast<int>(std::max(overlay.radius_px, 3.0) * (1 << kShift)),
               cv::Scalar(0, 255, 0),
               2,
               cv::LINE_AA,
               kShift);
  }
  if (overlay.crossing) {
    // The 2-sigma ellipse on the goal plane, then the point.
    const cv::Scalar cross_colour(0, 0, 255);
    std::vector<Eigen::Vector3d> ring;
    for (int k = 0; k <= 32; ++k) {
      const double a = 2 * kPi * k / 32;
      ring.emplace_back(0,
                        overlay.crossing->x() + 2 * overlay.crossing_sigma.x() * std::cos(a),
                        overlay.crossing->y() + 2 * overlay.crossing_sigma.y() * std::sin(a));
    }
    for (size_t k = 1; k < ring.size(); ++k) line(ring[k - 1], ring[k], cross_colour, 1);
    if (const auto p = at({0, overlay.crossing->x(), overlay.crossing->y()})) {
      cv::drawMarker(canvas, *p / (1 << kShift), cross_colour, cv::MARKER_CROSS, 16, 2);
    }
  }
  if (overlay.arm_target_deg) {
    const double a = *overlay.arm_target_deg * kPi / 180;
    const Eigen::Vector3d tip =
        goal.arm_pivot_mm + goal.arm_length_mm * Eigen::Vector3d(0, std::cos(a), std::sin(a));
    line(goal.arm_pivot_mm, tip, cv::Scalar(0, 200, 255), 3);
  }
  DrawGoalInset(canvas, goal, overlay);
  StatusLine(canvas, overlay.status);
  return canvas;
}

}  // namespace stereotrack
