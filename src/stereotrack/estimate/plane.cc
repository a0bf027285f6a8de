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

namespace {

// The plane of least weighted squared distance to the points (weight(i) for points(i)).
template <typename PointAt, typename WeightAt>
std::optional<Plane> FitWeighted(size_t n, PointAt point, WeightAt weight) {
  if (n < 3) return std::nullopt;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double total = 0;
  for (size_t i = 0; i < n; ++i) {
    centroid += weight(i) * point(i);
    total += weight(i);
  }
  if (!(total > 0)) return std::nullopt;
  centroid /= total;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d r = point(i) - centroid;
    scatter += weight(i) * r * r.transpose();
  }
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

}  // namespace

std::optional<Plane> FitPlane(const std::vector<Eigen::Vector3d>& points) {
  return FitWeighted(
      points.size(), [&](size_t i) { return points[i]; }, [](size_t) { return 1.0; });
}

std::optional<Plane> FitPlane(const std::vector<UncertainPoint>& points) {
  return FitWeighted(
      points.size(),
      [&](size_t i) { return points[i].x; },
      [&](size_t i) { return 1.0 / (points[i].sigma_mm * points[i].sigma_mm); });
}

std::optional<Plane> FitPlane(const std::vector<UncertainPoint>& points,
                              const std::vector<int>& indices) {
  return FitWeighted(
      indices.size(),
      [&](size_t k) { return points[indices[k]].x; },
      [&](size_t k) {
        const double sigma = points[indices[k]].sigma_mm;
        return 1.0 / (sigma * sigma);
      });
}

std::optional<Plane> FitPlaneTukey(const std::vector<UncertainPoint>& points,
                                   const std::vector<int>& indices,
                                   double c,
                                   int iterations) {
  std::optional<Plane> plane = FitPlane(points, indices);
  std::vector<double> biweight(indices.size());
  for (int round = 0; plane && round < iterations; ++round) {
    for (size_t k = 0; k < indices.size(); ++k) {
      const UncertainPoint& p = points[indices[k]];
      const double u = plane->SignedDistance(p.x) / (p.sigma_mm * c);
      biweight[k] = u * u < 1 ? (1 - u * u) * (1 - u * u) : 0;
    }
    const std::optional<Plane> next = FitWeighted(
        indices.size(),
        [&](size_t k) { return points[indices[k]].x; },
        [&](size_t k) {
          const double sigma = points[indices[k]].sigma_mm;
          return biweight[k] / (sigma * sigma);
        });
    if (!next) break;  // too few points left with weight: keep the last fit
    plane = next;
  }
  return plane;
}

Plane FacingOrigin(Plane plane) {
  if (plane.d < 0) {
    plane.normal = -plane.normal;
    plane.d = -plane.d;
  }
  return plane;
}

std::vector<Plane> PlaneEstimator::Estimate(const std::vector<Sample>& minimal) const {
  const std::optional<Plane> plane = PlaneThrough(minimal[0], minimal[1], minimal[2]);
  if (!plane) return {};
  return {*plane};
}

std::vector<Plane> UncertainPlaneEstimator::Estimate(const std::vector<Sample>& minimal) const {
  const std::optional<Plane> plane = PlaneThrough(minimal[0].x, minimal[1].x, minimal[2].x);
  if (!plane) return {};
  return {*plane};
}

}  // namespace stereotrack
