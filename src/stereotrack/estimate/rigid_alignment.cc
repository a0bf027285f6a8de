#include "stereotrack/estimate/rigid_alignment.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

#include "stereotrack/estimate/ransac.h"

namespace stereotrack {
namespace {

struct Pair {
  Eigen::Vector3d a;
  Eigen::Vector3d b;
};

std::optional<Rigid3d> AlignPairs(const std::vector<Pair>& pairs) {
  std::vector<Eigen::Vector3d> a, b;
  for (const Pair& p : pairs) a.push_back(p.a), b.push_back(p.b);
  return AlignRigid(a, b);
}

struct RigidEstimator {
  using Sample = Pair;
  using Model = Rigid3d;
  static constexpr int kMinNumSamples = 3;
  std::vector<Rigid3d> Estimate(const std::vector<Pair>& minimal) const {
    const std::optional<Rigid3d> m = AlignPairs(minimal);
    return m ? std::vector<Rigid3d>{*m} : std::vector<Rigid3d>{};
  }
  double Residual(const Rigid3d& m, const Pair& p) const { return (m * p.a - p.b).norm(); }
  std::optional<Rigid3d> Refine(const std::vector<Pair>& inliers) const {
    return AlignPairs(inliers);
  }
};

}  // namespace

std::optional<Rigid3d> AlignRigid(const std::vector<Eigen::Vector3d>& a,
                                  const std::vector<Eigen::Vector3d>& b) {
  if (a.size() < 3 || a.size() != b.size()) return std::nullopt;
  const int n = static_cast<int>(a.size());
  Eigen::Matrix3Xd src(3, n), dst(3, n);
  for (int i = 0; i < n; ++i) src.col(i) = a[i], dst.col(i) = b[i];
  // Collinear (or coincident) points: the second spread is (nearly) zero.
  const Eigen::Matrix3Xd centred = src.colwise() - src.rowwise().mean();
  const Eigen::Vector3d spread = Eigen::JacobiSVD<Eigen::Matrix3Xd>(centred).singularValues();
  if (spread(1) < 1e-6 * std::max(1.0, spread(0))) return std::nullopt;
  const Eigen::Matrix4d t = Eigen::umeyama(src, dst, false);
  return Rigid3d(Eigen::Matrix3d(t.topLeftCorner<3, 3>()),
                 Eigen::Vector3d(t.topRightCorner<3, 1>()));
}

RigidAlignmentResult AlignRigidRobust(const std::vector<Eigen::Vector3d>& a,
                                      const std::vector<Eigen::Vector3d>& b,
                                      const RigidAlignmentOptions& options) {
  RigidAlignmentResult result;
  if (a.size() != b.size()) {
    result.message = fmt::format("{} points against {} partners", a.size(), b.size());
    return result;
  }
  if (a.size() < 3) {
    result.message =
        fmt::format("{} point pairs; at least 3 are needed (7 or more advised)", a.size());
    return result;
  }
  std::vector<Pair> pairs;
  for (size_t i = 0; i < a.size(); ++i) pairs.push_back({a[i], b[i]});
  if (!AlignPairs(pairs)) {
    result.message =
        "the points lie on a line: the rotation about it is not determined; touch points "
        "spread over the workspace, not along one line";
    return result;
  }
  RansacOptions ransac;
  ransac.max_residual = options.max_residual_mm;
  ransac.seed = options.seed;
  const RansacReport<Rigid3d> report = Ransac(RigidEstimator(), pairs, ransac);
  if (!report.success || report.num_inliers < 3) {
    result.message = fmt::format("fewer than 3 pairs agree within {} mm", options.max_residual_mm);
    return result;
  }
  result.success = true;
  result.b_from_a = report.model;
  result.inliers = report.inlier_mask;
  double sum = 0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    result.residuals_mm.push_back((report.model * pairs[i].a - pairs[i].b).norm());
    if (result.inliers[i]) sum += std::pow(result.residuals_mm.back(), 2);
    std::vector<Pair> others;
    for (size_t j = 0; j < pairs.size(); ++j) {
      if (j != i && result.inliers[j]) others.push_back(pairs[j]);
    }
    const std::optional<Rigid3d> without = AlignPairs(others);
    result.leave_one_out_mm.push_back(without ? (*without * pairs[i].a - pairs[i].b).norm()
                                              : std::nan(""));
  }
  result.rms_mm = std::sqrt(sum / report.num_inliers);
  return result;
}

}  // namespace stereotrack
