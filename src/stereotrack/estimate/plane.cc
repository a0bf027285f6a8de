#include "stereotrack/estimate/plane.h"

#include <Eigen/Eigenvalues>

namespace stereotrack {

std::optional<Plane> PlaneThrough(const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c) {
  const Eigen::Vector3d normal = (b - a).cross(c - a);
  const double scale = (b - a).norm() * (c - a).norm();
  if (scale <= 0 || normal.norm() < 1e-9 * scale) return std::nullopt;
  Plane plane;
  plane.normal = normal.normalized();
  plane.d = -plane.normal.dot(a);
  return plane;
}

std::optional<Plane> FitPlane(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) return std::nullopt;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  // Collinear points: the two smallest spreads are both (nearly) zero.
  if (solver.eigenvalues()(1) <= 1e-12 * std::max(1.0, solver.eigenvalues()(2))) {
    return std::nullopt;
  }
  Plane plane;
  plane.normal = solver.eigenvectors().col(0);
  plane.d = -plane.normal.dot(centroid);
  return plane;
}

std::vector<Plane> PlaneEstimator::Estimate(const std::vector<Sample>& minimal) const {
  const std::optional<Plane> plane = PlaneThrough(minimal[0], minimal[1], minimal[2]);
  if (!plane) return {};
  return {*plane};
}

}  // namespace stereotrack
