#include "stereotrack/pipeline/writing_surface.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "stereotrack/estimate/ransac.h"
#include "stereotrack/util/error.h"

namespace stereotrack {

void WritingSurfaceOptions::Check() const {
  THROW_CHECK(min_points >= 3 && refit_every >= 1 && max_points >= min_points,
              "writing surface: expected min_points >= 3, refit_every >= 1, max_points >= "
              "min_points");
  THROW_CHECK(inlier_mm > 0 && 0 <= down_mm && down_mm <= up_mm && max_held >= 0,
              "writing surface: expected inlier_mm > 0 and 0 <= down_mm <= up_mm");
}

WritingSurface::WritingSurface(const WritingSurfaceOptions& options) : options_(options) {
  options_.Check();
}

void WritingSurface::Refit() {
  RansacOptions ransac;
  ransac.max_residual = options_.inlier_mm;
  ransac.seed = options_.seed;
  const std::vector<Eigen::Vector3d> points(tips_.begin(), tips_.end());
  const RansacReport<Plane> report = Ransac(PlaneEstimator(), points, ransac);
  if (!report.success) return;
  // The inliers must cover an area, not a line.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < points.size(); ++i) {
    if (report.inlier_mask[i]) centroid += points[i];
  }
  centroid /= report.num_inliers;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < points.size(); ++i) {
    if (report.inlier_mask[i]) scatter += (points[i] - centroid) * (points[i] - centroid).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter / report.num_inliers);
  if (std::sqrt(std::max(0.0, solver.eigenvalues()(1))) < options_.min_spread_mm) return;
  Plane plane = report.model;
  // Normal towards the cameras (the rig origin is on the positive side).
  if (plane.d < 0) plane.normal = -plane.normal, plane.d = -plane.d;
  plane_ = plane;
}

HandwritingRow WritingSurface::Describe(const PenResult& result) {
  HandwritingRow row;
  row.pen = result;
  if (!plane_ || !result.found) {
    if (!result.found) down_ = false;
    return row;
  }
  const Eigen::Vector3d n = plane_->normal;
  Eigen::Vector3d y = Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(n) * n;
  y.normalize();
  const Eigen::Vector3d x = y.cross(n);
  row.surface_known = true;
  row.height_mm = plane_->SignedDistance(result.tip_mm);
  const Eigen::Vector3d& a = result.axis;
  row.altitude_deg = std::asin(std::clamp(a.dot(n), -1.0, 1.0)) * 180 / M_PI;
  double azimuth = std::atan2(a.dot(x), a.dot(y)) * 180 / M_PI;
  if (azimuth < 0) azimuth += 360;
  row.azimuth_deg = azimuth;
  if (down_ && row.height_mm > options_.up_mm) down_ = false;
  if (!down_ && row.height_mm < options_.down_mm) {
    down_ = true;
    ++strokes_;
  }
  row.pen_down = down_;
  row.stroke = down_ ? strokes_ - 1 : -1;
  row.on_surface_mm = Eigen::Vector2d(result.tip_mm.dot(x), result.tip_mm.dot(y));
  return row;
}

std::vector<HandwritingRow> WritingSurface::Add(const PenResult& result) {
  if (result.found) {
    tips_.push_back(result.tip_mm);
    if (static_cast<int>(tips_.size()) > options_.max_points) tips_.pop_front();
    ++since_fit_;
    const bool due = plane_ ? since_fit_ >= options_.refit_every
                            : static_cast<int>(tips_.size()) >= options_.min_points;
    if (due) {
      Refit();
      since_fit_ = 0;
    }
  }
  held_.push_back(result);
  std::vector<HandwritingRow> ready;
  if (plane_ || static_cast<int>(held_.size()) > options_.max_held) {
    for (const PenResult& r : held_) ready.push_back(Describe(r));
    held_.clear();
  }
  return ready;
}

std::vector<HandwritingRow> WritingSurface::Flush() {
  if (!plane_ && !tips_.empty()) Refit();
  std::vector<HandwritingRow> ready;
  for (const PenResult& r : held_) ready.push_back(Describe(r));
  held_.clear();
  return ready;
}

}  // namespace stereotrack
