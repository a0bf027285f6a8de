#include "stereotrack/estimate/triangulation.h"

#include <Eigen/Geometry>

namespace stereotrack {

std::optional<TriangulatedPoint> TriangulateMidpoint(const Eigen::Vector3d& ray_left,
                                                     const Eigen::Vector3d& ray_right,
                                                     const Rigid3d& left_from_right) {
  // Minimise |s a - (c + t b)| over s, t: a, b unit rays in the left frame, c the right centre.
  const Eigen::Vector3d a = ray_left.normalized();
  const Eigen::Vector3d b = (left_from_right.rotation * ray_right).normalized();
  const Eigen::Vector3d c = left_from_right.translation;
  const double ab = a.dot(b);
  const double denominator = 1 - ab * ab;
  if (denominator < 1e-12) return std::nullopt;
  const double s = (a.dot(c) - ab * b.dot(c)) / denominator;
  const double t = (ab * a.dot(c) - b.dot(c)) / denominator;
  if (s <= 0 || t <= 0) return std::nullopt;
  const Eigen::Vector3d on_left = s * a;
  const Eigen::Vector3d on_right = c + t * b;
  return TriangulatedPoint{0.5 * (on_left + on_right), (on_left - on_right).norm()};
}

Eigen::Matrix3d StereoPointCovariance(const Eigen::Vector3d& point,
                                      double focal_px,
                                      double baseline_mm,
                                      double sigma_px) {
  // X = B / 2 + u B / d, Y = v B / d, Z = f B / d, with u, v the mean image position of both
  // cameras (from the baseline's midpoint) and d = f B / Z.
  const double z = point.z();
  const double d = focal_px * baseline_mm / z;
  const double u = focal_px * (point.x() - 0.5 * baseline_mm) / z;
  const double v = focal_px * point.y() / z;
  Eigen::Matrix3d jacobian;  // d(X, Y, Z) / d(u, v, d)
  jacobian << baseline_mm / d, 0, -u * baseline_mm / (d * d), 0, baseline_mm / d,
      -v * baseline_mm / (d * d), 0, 0, -focal_px * baseline_mm / (d * d);
  // The midpoint sees u and v as the mean of both images (half the variance), and d as their
  // difference (twice it); mean and difference are uncorrelated.
  const double s2 = sigma_px * sigma_px;
  const Eigen::Vector3d variance(0.5 * s2, 0.5 * s2, 2 * s2);
  return jacobian * variance.asDiagonal() * jacobian.transpose();
}

}  // namespace stereotrack
