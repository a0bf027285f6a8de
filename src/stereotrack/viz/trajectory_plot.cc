#include "stereotrack/viz/trajectory_plot.h"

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

const cv::Scalar kTruth(60, 160, 60);
const cv::Scalar kEstimate(40, 40, 220);

}  // namespace

cv::Mat DrawTrajectoryPlot(const std::vector<TrajectoryPoint>& points) {
  cv::Mat image(500, 1200, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect plan(60, 40, 520, 420);
  const cv::Rect time(660, 40, 500, 420);
  cv::rectangle(image, plan, kInk);
  cv::rectangle(image, time, kInk);
  Label(image, "top view: x (mm) across, z (mm) up", {60, 25});
  Label(image, "3D error (mm) over time (s)", {660, 25});
  if (points.empty()) {
    Label(image, "no matched frames", {plan.x + 20, plan.y + 40});
    return image;
  }
  double x0 = 1e300, x1 = -1e300, z0 = 1e300, z1 = -1e300, t0 = 1e300, t1 = -1e300, e1 = 0;
  for (const TrajectoryPoint& p : points) {
    for (const Eigen::Vector3d* v : {&p.truth, &p.estimate}) {
      x0 = std::min(x0, v->x());
      x1 = std::max(x1, v->x());
      z0 = std::min(z0, v->z());
      z1 = std::max(z1, v->z());
    }
    t0 = std::min(t0, p.time_s);
    t1 = std::max(t1, p.time_s);
    e1 = std::max(e1, (p.truth - p.estimate).norm());
  }
  const Axes top = MakeAxes(plan, x0, x1, z0, z1, true);
  const Axes err = MakeAxes(time, t0, t1, 0, e1, false);
  for (size_t i = 0; i < points.size(); ++i) {
    const TrajectoryPoint& p = points[i];
    cv::circle(image, top.Map(p.truth.x(), p.truth.z()), 5, kTruth, 1, cv::LINE_AA);
    cv::circle(
        image, top.Map(p.estimate.x(), p.estimate.z()), 2, kEstimate, cv::FILLED, cv::LINE_AA);
    const cv::Point e = err.Map(p.time_s, (p.truth - p.estimate).norm());
    if (i > 0) {
      const TrajectoryPoint& q = points[i - 1];
      cv::line(
          image, err.Map(q.time_s, (q.truth - q.estimate).norm()), e, kEstimate, 1, cv::LINE_AA);
    }
    cv::circle(image, e, 2, kEstimate, cv::FILLED, cv::LINE_AA);
  }
  Label(image, "truth", {plan.x + 10, plan.y + 20}, kTruth);
  Label(image, "estimate", {plan.x + 70, plan.y + 20}, kEstimate);
  Label(image,
        fmt::format("x {:.0f}..{:.0f}, z {:.0f}..{:.0f}", x0, x1, z0, z1),
        {plan.x, plan.y + plan.height + 20});
  Label(image,
        fmt::format("t {:.2f}..{:.2f} s, max error {:.3f} mm", t0, t1, e1),
        {time.x, time.y + time.height + 20});
  return image;
}

}  // namespace stereotrack
