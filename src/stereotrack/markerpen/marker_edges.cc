#include "stereotrack/markerpen/marker_edges.h"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "stereotrack/imgproc/bilinear.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// A line a x + b y + c = 0 with (a, b) unit, through points (total least squares).
std::optional<Eigen::Vector3d> FitLine(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 4) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p / static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  const Eigen::Vector2d normal = solver.eigenvectors().col(0);
  return Eigen::Vector3d(normal.x(), normal.y(), -normal.dot(mean));
}

// The edge point nearest the strongest step of the profile across the side at `at` (raw
// pixels), along `across` (unit); nothing where the step is faint or at the search's end.
std::optional<Eigen::Vector2d> EdgePoint(const cv::Mat& grey,
                                         const Eigen::Vector2d& at,
                                         const Eigen::Vector2d& across,
                                         double search_px) {
  constexpr double kStep = 0.5;
  const int n = static_cast<int>(std::round(search_px / kStep));
  std::vector<float> values(2 * n + 3);
  for (int k = -n - 1; k <= n + 1; ++k) {
    const Eigen::Vector2d p = at + k * kStep * across;
    if (!SampleGrey(grey, p.x(), p.y(), &values[k + n + 1])) return std::nullopt;
  }
  int best = -1;
  float strongest = 0;
  std::vector<float> step(2 * n + 1);
  for (int k = 0; k < 2 * n + 1; ++k) {
    step[k] = std::abs(values[k + 2] - values[k]);
    if (step[k] > strongest) strongest = step[k], best = k;
  }
  if (best <= 0 || best >= 2 * n || strongest < 20) return std::nullopt;
  const double a = step[best - 1], b = step[best], c = step[best + 1];
  const double curvature = a - 2 * b + c;
  const double offset = curvature < 0 ? 0.5 * (a - c) / curvature : 0.0;
  return at + ((best - n) + offset) * kStep * across;
}

}  // namespace

void MarkerEdgeOptions::Check() const {
  THROW_CHECK(search_px >= 1 && min_side_px > 0,
              "marker edges: expected search_px >= 1 and min_side_px > 0");
}

std::optional<std::array<cv::Point2f, 4>> RefineMarkerCorners(
    const cv::Mat& grey,
    const Camera& camera,
    const std::array<cv::Point2f, 4>& corners,
    const MarkerEdgeOptions& options) {
  CHECK(grey.type() == CV_8UC1, "RefineMarkerCorners needs 8-bit grey");
  std::array<Eigen::Vector3d, 4> lines;  // in ideal (undistorted) pixels
  for (int side = 0; side < 4; ++side) {
    const Eigen::Vector2d a(corners[side].x, corners[side].y);
    const Eigen::Vector2d b(corners[(side + 1) % 4].x, corners[(side + 1) % 4].y);
    const double length = (b - a).norm();
    if (length < options.min_side_px) return std::nullopt;
    const Eigen::Vector2d along = (b - a) / length;
    const Eigen::Vector2d across(-along.y(), along.x());
    std::vector<Eigen::Vector2d> points;
    for (double t = 0.15 * length; t <= 0.85 * length; t += 1.0) {
      const std::optional<Eigen::Vector2d> edge =
          EdgePoint(grey, a + t * along, across, options.search_px);
      if (edge) points.push_back(camera.UndistortPixel(*edge));
    }
    std::optional<Eigen::Vector3d> line = FitLine(points);
    if (!line) return std::nullopt;
    // Once more without the points more than 0.5 px off the first line.
    std::vector<Eigen::Vector2d> close;
    for (const Eigen::Vector2d& p : points) {
      if (std::abs(line->head<2>().dot(p) + line->z()) <= 0.5) close.push_back(p);
    }
    if (close.size() < 0.5 * points.size()) return std::nullopt;
    line = FitLine(close);
    if (!line) return std::nullopt;
    lines[side] = *line;
  }
  std::array<cv::Point2f, 4> refined;
  for (int k = 0; k < 4; ++k) {
    // Corner k lies on side k - 1 (ending there) and side k (starting there).
    const Eigen::Vector3d meet = lines[(k + 3) % 4].cross(lines[k]);
    if (std::abs(meet.z()) < 1e-12) return std::nullopt;
    const Eigen::Vector2d ideal = meet.hnormalized();
    // Back to raw pixels: the ideal pixel's ray, projected with the distortion.
    const Eigen::Vector3d ray(
        (ideal.x() - camera.cx()) / camera.fx(), (ideal.y() - camera.cy()) / camera.fy(), 1.0);
    const Eigen::Vector2d raw = camera.Project(ray);
    if ((raw - Eigen::Vector2d(corners[k].x, corners[k].y)).norm() > 3 * options.search_px) {
      return std::nullopt;
    }
    refined[k] = cv::Point2f(static_cast<float>(raw.x()), static_cast<float>(raw.y()));
  }
  return refined;
}

}  // namespace stereotrack
