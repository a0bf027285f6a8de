#include "stereotrack/estimate/line_geometry.h"

#include <Eigen/Geometry>
#include <cmath>

namespace stereotrack {

std::optional<Line3> IntersectPlanes(const Eigen::Vector3d& centre_a,
                                     const Eigen::Vector3d& normal_a,
                                     const Eigen::Vector3d& centre_b,
                                     const Eigen::Vector3d& normal_b,
                                     const Eigen::Vector3d& near,
                                     double min_angle_rad) {
  const Eigen::Vector3d na = normal_a.normalized();
  const Eigen::Vector3d nb = normal_b.normalized();
  const Eigen::Vector3d direction = na.cross(nb);
  if (direction.norm() < std::sin(min_angle_rad)) return std::nullopt;
  // The point closest to `near` on both planes: minimise |x - near|² subject to
  // na·x = na·ca and nb·x = nb·cb, a 2x2 system in the Lagrange multipliers.
  Eigen::Matrix2d a;
  a << 1, na.dot(nb), na.dot(nb), 1;
  const Eigen::Vector2d b(na.dot(centre_a - near), nb.dot(centre_b - near));
  const Eigen::Vector2d mu = a.inverse() * b;
  Line3 line;
  line.point = near + mu(0) * na + mu(1) * nb;
  line.direction = direction.normalized();
  return line;
}

std::optional<double> ClosestOnLine(const Line3& line,
                                    const Eigen::Vector3d& ray_origin,
                                    const Eigen::Vector3d& ray_direction) {
  const Eigen::Vector3d u = line.direction;
  const Eigen::Vector3d v = ray_direction.normalized();
  const Eigen::Vector3d w = line.point - ray_origin;
  const double b = u.dot(v);
  const double denominator = 1 - b * b;
  if (denominator < 1e-12) return std::nullopt;
  return (b * v.dot(w) - u.dot(w)) / denominator;
}

std::optional<double> RayEntersCylinder(const Line3& line,
                                        double radius,
                                        const Eigen::Vector3d& ray_origin,
                                        const Eigen::Vector3d& ray_direction) {
  const Eigen::Vector3d u = line.direction;
  const Eigen::Vector3d v = ray_direction.normalized();
  // Components perpendicular to the axis: |w⊥ + t v⊥|² = r².
  const Eigen::Vector3d w = ray_origin - line.point;
  const Eigen::Vector3d w_perp = w - w.dot(u) * u;
  const Eigen::Vector3d v_perp = v - v.dot(u) * u;
  const double a = v_perp.squaredNorm();
  const double b = 2 * w_perp.dot(v_perp);
  const double c = w_perp.squaredNorm() - radius * radius;
  if (a < 1e-12 || c <= 0) return std::nullopt;
  const double discriminant = b * b - 4 * a * c;
  if (discriminant < 0) return std::nullopt;
  const double t = (-b - std::sqrt(discriminant)) / (2 * a);
  if (t < 0) return std::nullopt;
  return (w + t * v).dot(u);
}

}  // namespace stereotrack
