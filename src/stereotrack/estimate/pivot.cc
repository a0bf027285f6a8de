#include "stereotrack/estimate/pivot.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// Least squares of [I a_i] (X, delta) = A_i over the chosen frames; returns (X, delta).
Eigen::Vector4d Solve(const std::vector<Eigen::Vector3d>& tips,
                      const std::vector<Eigen::Vector3d>& axes,
                      const std::vector<int>& chosen) {
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  for (int i : chosen) {
    Eigen::Matrix<double, 3, 4> j;
    j << Eigen::Matrix3d::Identity(), axes[i];
    normal += j.transpose() * j;
    rhs += j.transpose() * tips[i];
  }
  return normal.ldlt().solve(rhs);
}

}  // namespace

std::optional<AxisPivotResult> CalibrateAxisPivot(const std::vector<Eigen::Vector3d>& tips,
                                                  const std::vector<Eigen::Vector3d>& axes,
                                                  double min_spread_deg) {
  CHECK(tips.size() == axes.size(), "{} tips for {} axes", tips.size(), axes.size());
  if (tips.size() < 3) return std::nullopt;
  Eigen::Vector3d mean_axis = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& a : axes) mean_axis += a.normalized();
  mean_axis.normalize();
  double squares = 0;
  for (const Eigen::Vector3d& a : axes) {
    const double angle = std::acos(std::clamp(a.normalized().dot(mean_axis), -1.0, 1.0));
    squares += angle * angle;
  }
  AxisPivotResult result;
  result.axis_spread_deg = std::sqrt(squares / axes.size()) * 180 / M_PI;
  if (result.axis_spread_deg < min_spread_deg) return std::nullopt;
  std::vector<int> chosen(tips.size());
  for (size_t i = 0; i < tips.size(); ++i) chosen[i] = static_cast<int>(i);
  // The sign: A_i = X + delta·a_i.
  auto residual = [&](const Eigen::Vector4d& x, int i) {
    return (tips[i] - x.head<3>() - x(3) * axes[i]).norm();
  };
  Eigen::Vector4d x = Solve(tips, axes, chosen);
  std::vector<double> residuals;
  for (int i : chosen) residuals.push_back(residual(x, i));
  std::vector<double> sorted = residuals;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double limit = std::max(0.5, 4 * sorted[sorted.size() / 2]);
  std::vector<int> kept;
  for (size_t i = 0; i < chosen.size(); ++i) {
    if (residuals[i] <= limit) kept.push_back(chosen[i]);
  }
  if (kept.size() < 3) return std::nullopt;
  x = Solve(tips, axes, kept);
  double sum = 0;
  for (int i : kept) sum += residual(x, i) * residual(x, i);
  result.pivot = x.head<3>();
  result.offset_mm = x(3);
  result.rms_mm = std::sqrt(sum / kept.size());
  result.frames_used = static_cast<int>(kept.size());
  return result;
}

}  // namespace stereotrack
