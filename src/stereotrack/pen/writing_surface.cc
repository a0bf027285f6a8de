#include "stereotrack/pen/writing_surface.h"

#include <fmt/format.h>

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
  if (options_.fixed_plane) {
    plane_ = options_.fixed_plane;
    plane_->normal.normalize();
    if (plane_->d < 0) plane_->normal = -plane_->normal, plane_->d = -plane_->d;
  }
}

namespace {

// RANSAC's plane of `points` if its inliers cover an area, not a line: enough of them (a
// fifth, and at least five) lie min_spread_mm or more off their principal line. Oriented with
// the rig origin on its positive side.
std::optional<Plane> FitAreaPlane(const std::vector<Eigen::Vector3d>& points,
                                  const WritingSurfaceOptions& options,
                                  int* num_inliers) {
  RansacOptions ransac;
  ransac.max_residual = options.inlier_mm;
  ransac.seed = options.seed;
  const RansacReport<Plane> report = Ransac(PlaneEstimator(), points, ransac);
  if (!report.success) return std::nullopt;
  std::vector<Eigen::Vector3d> inliers;
  for (size_t i = 0; i < points.size(); ++i) {
    if (report.inlier_mask[i]) inliers.push_back(points[i]);
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : inliers) centroid += p;
  centroid /= static_cast<double>(inliers.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : inliers) scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  const Eigen::Vector3d principal = solver.eigenvectors().col(2);
  int off_line = 0;
  for (const Eigen::Vector3d& p : inliers) {
    off_line += (p - centroid).cross(principal).norm() >= options.min_spread_mm;
  }
  if (off_line < std::max(5, static_cast<int>(inliers.size()) / 5)) return std::nullopt;
  Plane plane = report.model;
  if (plane.d < 0) plane.normal = -plane.normal, plane.d = -plane.d;
  *num_inliers = report.num_inliers;
  return plane;
}

}  // namespace

void WritingSurface::Refit() {
  if (options_.fixed_plane) return;
  // The surface is the lowest plane the tip keeps to: a long hover can hold more tips than the
  // writing did, so while enough tips lie below the best plane, look for one among them.
  std::vector<Eigen::Vector3d> points(tips_.begin(), tips_.end());
  int inliers = 0;
  std::optional<Plane> plane = FitAreaPlane(points, options_, &inliers);
  if (!plane) return;
  const int enough = std::max(3, options_.min_points / 3);
  for (int level = 0; level < 5; ++level) {
    std::vector<Eigen::Vector3d> below;
    for (const Eigen::Vector3d& p : points) {
      if (plane->SignedDistance(p) < -3 * options_.inlier_mm) below.push_back(p);
    }
    if (static_cast<int>(below.size()) < enough) break;
    int below_inliers = 0;
    const std::optional<Plane> lower = FitAreaPlane(below, options_, &below_inliers);
    if (!lower || below_inliers < enough) break;
    plane = lower;
    points = std::move(below);
  }
  plane_ = plane;
}

std::string WritingSurface::WhyNoPlane() const {
  if (plane_) return {};
  if (static_cast<int>(tips_.size()) < options_.min_points) {
    return fmt::format("{} tips tracked, {} needed", tips_.size(), options_.min_points);
  }
  return fmt::format(
      "the tips do not lie on a plane that spans an area (a fifth of them {} mm or more off "
      "their line); one straight stroke does not fix one",
      options_.min_spread_mm);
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
