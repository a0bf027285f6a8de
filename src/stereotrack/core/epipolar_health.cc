#include "stereotrack/core/epipolar_health.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

namespace stereotrack {

double SignedEpipolarResidualPx(const StereoRig& rig,
                                const Eigen::Matrix3d& essential,
                                const Eigen::Vector2d& left_undistorted,
                                const Eigen::Vector2d& right_undistorted) {
  const Eigen::Vector3d line = essential * left_undistorted.homogeneous();
  // The line's normal turned to point down the image, so that positive is below it.
  const double sign = line.y() < 0 ? -1 : 1;
  return sign * rig.right().fy() * right_undistorted.homogeneous().dot(line) /
         line.head<2>().norm();
}

EpipolarHealth::EpipolarHealth(const StereoRig& rig, int cols, int rows, int per_region)
    : rig_(rig),
      essential_(rig.EssentialMatrix()),
      cols_(cols),
      rows_(rows),
      per_region_(per_region),
      regions_(cols * rows),
      next_(cols * rows, 0) {
  THROW_CHECK(cols >= 1 && rows >= 1 && per_region >= 1,
              "epipolar health: expected at least one region and one residual per region");
}

double EpipolarHealth::Add(const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px) {
  const double residual = SignedEpipolarResidualPx(
      rig_, essential_, rig_.left().UndistortPoint(left_px), rig_.right().UndistortPoint(right_px));
  AddResidual(left_px, residual);
  return residual;
}

void EpipolarHealth::AddResidual(const Eigen::Vector2d& left_px, double residual) {
  const int cx =
      std::clamp(static_cast<int>(left_px.x() * cols_ / rig_.image_size().width), 0, cols_ - 1);
  const int cy =
      std::clamp(static_cast<int>(left_px.y() * rows_ / rig_.image_size().height), 0, rows_ - 1);
  std::vector<double>& region = regions_[cy * cols_ + cx];
  size_t& next = next_[cy * cols_ + cx];
  if (static_cast<int>(region.size()) < per_region_) {
    region.push_back(residual);
  } else {
    region[next] = residual;
    next = (next + 1) % region.size();
  }
  ++total_;
  sum2_ += residual * residual;
}

EpipolarHealthReport EpipolarHealth::Report() const {
  EpipolarHealthReport report;
  report.matches = static_cast<int>(total_);
  report.rms_px = total_ > 0 ? std::sqrt(sum2_ / total_) : 0;
  report.cols = cols_;
  report.rows = rows_;
  std::vector<double> all;
  for (const std::vector<double>& region : regions_) {
    report.region_median_px.push_back(region.empty() ? 0 : Median(region));
    report.region_matches.push_back(static_cast<int>(region.size()));
    all.insert(all.end(), region.begin(), region.end());
  }
  report.median_px = all.empty() ? 0 : Median(all);
  return report;
}

std::string EpipolarHealth::Warning(double limit_px) const {
  const EpipolarHealthReport report = Report();
  double worst = report.median_px;
  for (size_t k = 0; k < report.region_median_px.size(); ++k) {
    if (report.region_matches[k] >= 20 && std::abs(report.region_median_px[k]) > std::abs(worst)) {
      worst = report.region_median_px[k];
    }
  }
  if (report.matches < 5 || std::abs(worst) <= limit_px) return {};
  double low = INFINITY, high = -INFINITY;
  for (size_t k = 0; k < report.region_median_px.size(); ++k) {
    if (report.region_matches[k] == 0) continue;
    low = std::min(low, report.region_median_px[k]);
    high = std::max(high, report.region_median_px[k]);
  }
  return fmt::format(
      "the matches lie off their epipolar lines: median {:+.2f} px, {:+.2f} to {:+.2f} px by "
      "region of the image (RMS {:.2f} px over {}); as if the right camera had turned about "
      "{:.2f} deg since the calibration: `stereotrack rig refine` (or planes and pen "
      "--self-calibrate) re-estimates it",
      report.median_px,
      low,
      high,
      report.rms_px,
      report.matches,
      std::atan(std::abs(worst) / rig_.right().fy()) * 180 / M_PI);
}

}  // namespace stereotrack
