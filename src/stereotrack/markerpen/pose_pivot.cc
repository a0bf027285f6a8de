#include "stereotrack/markerpen/pose_pivot.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <optional>

#include "stereotrack/estimate/ransac.h"

namespace stereotrack {
namespace {

struct Pivot {
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
};

// Least squares of R_i t - X = -p_i; nothing where the system is (nearly) singular.
std::optional<Pivot> SolvePivot(const std::vector<Rigid3d>& poses) {
  const int n = static_cast<int>(poses.size());
  Eigen::MatrixXd a(3 * n, 6);
  Eigen::VectorXd b(3 * n);
  for (int i = 0; i < n; ++i) {
    a.block<3, 3>(3 * i, 0) = poses[i].rotation.toRotationMatrix();
    a.block<3, 3>(3 * i, 3) = -Eigen::Matrix3d::Identity();
    b.segment<3>(3 * i) = -poses[i].translation;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  if (s(5) < 1e-3 * s(0)) return std::nullopt;
  const Eigen::VectorXd x = svd.solve(b);
  return Pivot{x.head<3>(), x.tail<3>()};
}

struct PivotEstimator {
  using Sample = Rigid3d;
  using Model = Pivot;
  static constexpr int kMinNumSamples = 3;
  std::vector<Pivot> Estimate(const std::vector<Rigid3d>& minimal) const {
    const std::optional<Pivot> p = SolvePivot(minimal);
    return p ? std::vector<Pivot>{*p} : std::vector<Pivot>{};
  }
  double Residual(const Pivot& p, const Rigid3d& pose) const {
    return (pose * p.tip - p.pivot).norm();
  }
  std::optional<Pivot> Refine(const std::vector<Rigid3d>& inliers) const {
    return SolvePivot(inliers);
  }
};

struct Sphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
};

// |p - c|^2 = r^2 as the linear 2 p·c + (r^2 - |c|^2) = |p|^2.
std::optional<Sphere> FitSphere(const std::vector<Eigen::Vector3d>& points) {
  const int n = static_cast<int>(points.size());
  if (n < 4) return std::nullopt;
  Eigen::MatrixXd a(n, 4);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    a.row(i) << 2 * points[i].transpose(), 1.0;
    b(i) = points[i].squaredNorm();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  if (svd.singularValues()(3) < 1e-9 * svd.singularValues()(0)) return std::nullopt;
  const Eigen::Vector4d x = svd.solve(b);
  const double r2 = x(3) + x.head<3>().squaredNorm();
  if (!(r2 > 0)) return std::nullopt;
  return Sphere{x.head<3>(), std::sqrt(r2)};
}

struct SphereEstimator {
  using Sample = Eigen::Vector3d;
  using Model = Sphere;
  static constexpr int kMinNumSamples = 4;
  std::vector<Sphere> Estimate(const std::vector<Eigen::Vector3d>& minimal) const {
    const std::optional<Sphere> s = FitSphere(minimal);
    return s ? std::vector<Sphere>{*s} : std::vector<Sphere>{};
  }
  double Residual(const Sphere& s, const Eigen::Vector3d& p) const {
    return std::abs((p - s.centre).norm() - s.radius);
  }
  std::optional<Sphere> Refine(const std::vector<Eigen::Vector3d>& inliers) const {
    return FitSphere(inliers);
  }
};

// The largest angle (deg) of any rotation from their chordal mean.
double RotationSpreadDeg(const std::vector<Rigid3d>& poses) {
  Eigen::Matrix4d outer = Eigen::Matrix4d::Zero();
  for (const Rigid3d& p : poses) outer += p.rotation.coeffs() * p.rotation.coeffs().transpose();
  const Eigen::Vector4d q =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(outer).eigenvectors().col(3);
  const Eigen::Quaterniond mean(q(3), q(0), q(1), q(2));
  double spread = 0;
  for (const Rigid3d& p : poses) spread = std::max(spread, p.rotation.angularDistance(mean));
  return spread * 180 / M_PI;
}

}  // namespace

PosePivotResult CalibratePosePivot(const std::vector<Rigid3d>& poses,
                                   const PosePivotOptions& options) {
  PosePivotResult result;
  if (poses.size() < 6) {
    result.message = fmt::format("{} poses; a pivot calibration needs at least 6", poses.size());
    return result;
  }
  result.rotation_spread_deg = RotationSpreadDeg(poses);
  if (result.rotation_spread_deg < options.min_rotation_deg) {
    result.message = fmt::format(
        "the pen turned only {:.1f} degrees about the tip (at least {:.0f} needed): the tip is "
        "not determined; tilt the pen further in every direction while the tip stays put",
        result.rotation_spread_deg,
        options.min_rotation_deg);
    return result;
  }
  RansacOptions ransac;
  ransac.max_residual = options.max_residual_mm;
  ransac.seed = options.seed;
  const RansacReport<Pivot> report = Ransac(PivotEstimator(), poses, ransac);
  if (!report.success || report.num_inliers < 6) {
    result.message = fmt::format("no still point: fewer than 6 poses agree within {} mm",
                                 options.max_residual_mm);
    return result;
  }
  result.success = true;
  result.tip_in_body = report.model.tip;
  result.pivot_in_camera = report.model.pivot;
  result.inliers = report.num_inliers;
  double sum = 0;
  std::vector<Eigen::Vector3d> origins;
  for (size_t i = 0; i < poses.size(); ++i) {
    if (!report.inlier_mask[i]) continue;
    sum += (poses[i] * report.model.tip - report.model.pivot).squaredNorm();
    origins.push_back(poses[i].translation);
  }
  result.rms_mm = std::sqrt(sum / report.num_inliers);
  const RansacReport<Sphere> sphere = Ransac(SphereEstimator(), origins, ransac);
  if (sphere.success) {
    result.sphere_centre = sphere.model.centre;
    result.sphere_radius_mm = sphere.model.radius;
    double s = 0;
    for (const Eigen::Vector3d& p : origins) {
      s += std::pow((p - sphere.model.centre).norm() - sphere.model.radius, 2);
    }
    result.sphere_rms_mm = std::sqrt(s / origins.size());
  }
  return result;
}

}  // namespace stereotrack
