#include "stereotrack/estimate/row_offset.h"

#include <Eigen/Dense>
#include <cmath>

#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

namespace stereotrack {
namespace {

// The model's four regressors for a match.
Eigen::Vector4d Regressors(const Eigen::Vector2d& left_px,
                           double disparity_px,
                           const Eigen::Vector2d& centre) {
  return {1,
          (left_px.x() - centre.x()) / centre.x(),
          (left_px.y() - centre.y()) / centre.y(),
          disparity_px};
}

}  // namespace

double RowOffset::At(const Eigen::Vector2d& left_px, double disparity_px) const {
  return Eigen::Vector4d(offset_px, rotation_px, tilt_px, per_disparity)
      .dot(Regressors(left_px, disparity_px, centre));
}

void RowOffsetOptions::Check() const {
  THROW_CHECK(min_matches >= 8 && max_sigmas > 0 && iterations >= 1,
              "row offset: expected at least 8 matches, a positive sigma limit and iterations");
}

std::optional<RowOffsetFit> FitRowOffset(const std::vector<Eigen::Vector2d>& left_px,
                                         const std::vector<Eigen::Vector2d>& right_px,
                                         int width,
                                         int height,
                                         const RowOffsetOptions& options) {
  options.Check();
  CHECK(left_px.size() == right_px.size(), "row offset: as many left as right pixels");
  const int n = static_cast<int>(left_px.size());
  if (n < options.min_matches) return std::nullopt;
  const Eigen::Vector2d centre(0.5 * width, 0.5 * height);
  Eigen::MatrixXd a(n, 4);
  Eigen::VectorXd dy(n);
  for (int i = 0; i < n; ++i) {
    a.row(i) = Regressors(left_px[i], left_px[i].x() - right_px[i].x(), centre).transpose();
    dy(i) = right_px[i].y() - left_px[i].y();
  }
  // Start from the median offset, so that the first inliers are the bulk of the matches.
  std::vector<double> dys(dy.data(), dy.data() + n);
  Eigen::Vector4d c(Median(dys), 0, 0, 0);
  std::vector<bool> kept(n, true);
  double sigma = 0;
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  int inliers = 0;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    const Eigen::VectorXd residual = dy - a * c;
    std::vector<double> absolute(n);
    for (int i = 0; i < n; ++i) absolute[i] = std::abs(residual(i));
    sigma = std::max(1.4826 * Median(absolute), 1e-3);
    normal.setZero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    inliers = 0;
    for (int i = 0; i < n; ++i) {
      kept[i] = absolute[i] <= options.max_sigmas * sigma;
      if (!kept[i]) continue;
      normal += a.row(i).transpose() * a.row(i);
      rhs += a.row(i).transpose() * dy(i);
      ++inliers;
    }
    if (inliers < options.min_matches) return std::nullopt;
    const Eigen::LDLT<Eigen::Matrix4d> solver(normal);
    // All matches in one spot or at one disparity: the model is not determined.
    const Eigen::Vector4d diagonal = solver.vectorD();
    if (solver.info() != Eigen::Success || diagonal.minCoeff() <= 1e-9 * diagonal.maxCoeff()) {
      return std::nullopt;
    }
    c = solver.solve(rhs);
  }
  RowOffsetFit fit;
  fit.model = {c(0), c(1), c(2), c(3), centre};
  // The kept residuals' own RMS: the scatter reported and the covariance's scale.
  double sum2 = 0;
  for (int i = 0; i < n; ++i) {
    if (kept[i]) sum2 += std::pow(dy(i) - a.row(i).dot(c), 2);
  }
  const double rms = std::sqrt(sum2 / std::max(inliers - 4, 1));
  fit.stddev = (normal.inverse().diagonal() * rms * rms).cwiseSqrt();
  fit.sigma_px = rms;
  fit.inliers = inliers;
  double low = INFINITY, high = -INFINITY;
  for (int i = 0; i < n; ++i) {
    low = std::min(low, a(i, 3));
    high = std::max(high, a(i, 3));
  }
  for (const double x : {0.0, double(width)}) {
    for (const double y : {0.0, double(height)}) {
      for (const double d : {low, high}) {
        fit.max_abs_px = std::max(fit.max_abs_px, std::abs(fit.model.At({x, y}, d)));
      }
    }
  }
  return fit;
}

}  // namespace stereotrack
