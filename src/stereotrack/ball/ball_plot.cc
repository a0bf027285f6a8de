#include "stereotrack/ball/ball_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "stereotrack/viz/plot_axes.h"

namespace stereotrack {
namespace {

using viz_detail::Axes;
using viz_detail::kInk;
using viz_detail::Label;
using viz_detail::MakeAxes;

// One colour per shot, cycling.
cv::Scalar ShotColour(size_t shot) {
  static const cv::Scalar kColours[] = {
      {200, 90, 30}, {40, 40, 220}, {30, 150, 30}, {160, 40, 160}, {0, 140, 220}, {120, 120, 0}};
  return kColours[shot % std::size(kColours)];
}

void Polyline(cv::Mat& image,
              const Axes& axes,
              const std::vector<cv::Point2d>& points,
              const cv::Scalar& colour,
              int thickness) {
  for (size_t k = 1; k < points.size(); ++k) {
    cv::line(image,
             axes.Map(points[k - 1].x, points[k - 1].y),
             axes.Map(points[k].x, points[k].y),
             colour,
             thickness,
             cv::LINE_AA);
  }
}

}  // namespace

cv::Mat DrawBallPlot(const std::vector<BallPlotShot>& shots, const GoalDescription& goal) {
  cv::Mat image(520, 1200, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect plan(60, 40, 520, 420);
  const cv::Rect face(640, 40, 520, 420);
  cv::rectangle(image, plan, kInk);
  cv::rectangle(image, face, kInk);
  Label(image, "from above: distance from the goal line (mm) across, along it up", {60, 25});
  Label(image, "goal face: true crossing (circle), predicted 100 ms before (x)", {640, 25});
  const double half_width = 0.5 * goal.goal_width_mm;
  double far_x = 1000;
  for (const BallPlotShot& shot : shots) {
    for (const Eigen::Vector3d& p : shot.truth) far_x = std::max(far_x, p.x());
  }
  const Axes top = MakeAxes(plan, 0, far_x, -1.6 * half_width, 1.6 * half_width, true);
  const Axes front =
      MakeAxes(face, -1.3 * half_width, 1.3 * half_width, 0, 1.6 * goal.goal_height_mm, true);
  // The goal: its line from above, its frame from the front.
  cv::line(image, top.Map(0, -half_width), top.Map(0, half_width), kInk, 3);
  cv::rectangle(
      image, front.Map(-half_width, goal.goal_height_mm), front.Map(half_width, 0), kInk, 2);
  cv::line(image, front.Map(-1.3 * half_width, 0), front.Map(1.3 * half_width, 0), kInk, 1);
  const double radius_px = 0.5 * goal.ball_diameter_mm / (front.x1 - front.x0) * face.width;
  for (size_t s = 0; s < shots.size(); ++s) {
    const BallPlotShot& shot = shots[s];
    const cv::Scalar colour = ShotColour(s);
    std::vector<cv::Point2d> truth, tracked;
    for (const Eigen::Vector3d& p : shot.truth) truth.emplace_back(p.x(), p.y());
    for (const Eigen::Vector3d& p : shot.tracked) tracked.emplace_back(p.x(), p.y());
    Polyline(image, top, truth, cv::Scalar(190, 190, 190), 5);
    Polyline(image, top, tracked, colour, 1);
    if (!shot.truth.empty()) {
      Label(image,
            fmt::format("{}", s + 1),
            top.Map(shot.truth.front().x(), shot.truth.front().y()),
            colour);
    }
    const cv::Point at = front.Map(shot.crossing.x(), shot.crossing.y());
    cv::circle(image, at, std::max(3, static_cast<int>(radius_px)), colour, 1, cv::LINE_AA);
    Label(image, fmt::format("{}", s + 1), at + cv::Point(8, -8), colour);
    if (shot.predicted) {
      const cv::Point p = front.Map(shot.predicted->x(), shot.predicted->y());
      cv::drawMarker(image, p, colour, cv::MARKER_CROSS, 12, 2, cv::LINE_AA);
      Label(image,
            fmt::format("shot {}: {:.0f} mm off", s + 1, (*shot.predicted - shot.crossing).norm()),
            {face.x + 10, face.y + face.height - 12 - 18 * static_cast<int>(shots.size() - 1 - s)},
            colour);
    }
  }
  Label(image, "grey: true flight; thin: tracked", {60, 490});
  return image;
}

}  // namespace stereotrack
