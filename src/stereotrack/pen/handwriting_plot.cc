#include "stereotrack/pen/handwriting_plot.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "stereotrack/viz/plot_axes.h"

namespace stereotrack {
namespace {

using viz_detail::Axes;
using viz_detail::kInk;
using viz_detail::Label;
using viz_detail::MakeAxes;

// The writing surface's in-plane axes (the two largest principal directions of the true
// pen-down tips) and centre.
struct SurfaceAxes {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  Eigen::Vector2d Project(const Eigen::Vector3d& p) const {
    return {(p - centre).dot(u), (p - centre).dot(v)};
  }
};

SurfaceAxes FitSurface(const std::vector<HandwritingPoint>& truth) {
  SurfaceAxes axes;
  std::vector<Eigen::Vector3d> down;
  for (const HandwritingPoint& p : truth) {
    if (p.pen_down && p.known) down.push_back(p.tip);
  }
  if (down.size() < 3) return axes;
  for (const Eigen::Vector3d& p : down) axes.centre += p;
  axes.centre /= static_cast<double>(down.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : down)
    scatter += (p - axes.centre) * (p - axes.centre).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  axes.u = solver.eigenvectors().col(2);  // eigenvalues ascending
  axes.v = solver.eigenvectors().col(1);
  // Seen from the cameras (the rig's origin), with the writing running left to right: the
  // normal towards the cameras, u from the first true pen-down tip towards the last, v = n x u.
  Eigen::Vector3d normal = solver.eigenvectors().col(0);
  if (normal.dot(-axes.centre) < 0) normal = -normal;
  if (axes.Project(down.back()).x() < axes.Project(down.front()).x()) axes.u = -axes.u;
  axes.v = normal.cross(axes.u);
  return axes;
}

void DrawStrokes(cv::Mat& image,
                 const Axes& axes,
                 const SurfaceAxes& surface,
                 const std::vector<HandwritingPoint>& points,
                 const cv::Scalar& colour,
                 int thickness) {
  for (size_t k = 1; k < points.size(); ++k) {
    const HandwritingPoint& a = points[k - 1];
    const HandwritingPoint& b = points[k];
    if (!(a.pen_down && b.pen_down && a.known && b.known)) continue;
    const Eigen::Vector2d pa = surface.Project(a.tip);
    const Eigen::Vector2d pb = surface.Project(b.tip);
    cv::line(
        image, axes.Map(pa.x(), pa.y()), axes.Map(pb.x(), pb.y()), colour, thickness, cv::LINE_AA);
  }
}

}  // namespace

cv::Mat DrawHandwritingPlot(const std::vector<HandwritingPoint>& truth,
                            const std::vector<HandwritingPoint>& estimate) {
  const SurfaceAxes surface = FitSurface(truth);
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  bool first = true;
  for (const HandwritingPoint& p : truth) {
    if (!p.pen_down) continue;
    const Eigen::Vector2d q = surface.Project(p.tip);
    x0 = first ? q.x() : std::min(x0, q.x());
    x1 = first ? q.x() : std::max(x1, q.x());
    y0 = first ? q.y() : std::min(y0, q.y());
    y1 = first ? q.y() : std::max(y1, q.y());
    first = false;
  }
  const int width = 1000;
  const double aspect = std::clamp((y1 - y0) / std::max(x1 - x0, 1e-6), 0.2, 1.0);
  const int height = static_cast<int>(width * aspect) + 80;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect panel(20, 40, width - 40, height - 60);
  const Axes axes = MakeAxes(panel, x0, x1, y0, y1, true);
  DrawStrokes(image, axes, surface, truth, cv::Scalar(200, 200, 200), 6);
  DrawStrokes(image, axes, surface, estimate, cv::Scalar(180, 60, 20), 1);
  Label(image, "handwriting on the surface: grey the truth, blue as captured (pen down)", {20, 25});
  const int bar_px = static_cast<int>(10.0 / (axes.x1 - axes.x0) * panel.width);
  cv::line(image, {width - 150, height - 12}, {width - 150 + bar_px, height - 12}, kInk, 2);
  Label(image, "10 mm", {width - 142 + bar_px, height - 8});
  return image;
}

}  // namespace stereotrack
