#include "stereotrack/calib/readout_calibration.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <optional>

#include "stereotrack/calib/track_interpolation.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

class BoardFitCost {
 public:
  BoardFitCost(const Camera& camera,
               const std::vector<cv::Point3f>& corners,
               const std::vector<StampedBoardView>& views,
               const ReadoutCalibrationOptions& options)
      : camera_matrix_(camera.CameraMatrix()),
        height_(camera.height()),
        corners_(corners),
        views_(views),
        options_(options),
        samples_(corners.size()) {
    for (const StampedBoardView& view : views) {
      sample_of_.emplace_back();
      for (size_t i = 0; i < view.ids.size(); ++i) {
        TrackSamples& s = samples_[view.ids[i]];
        sample_of_.back().push_back(static_cast<int>(s.stamp_s.size()));
        s.stamp_s.push_back(view.stamp_s);
        s.row.push_back(view.pixels[i].y());
        s.ideal.push_back(camera.UndistortPixel(view.pixels[i]));
      }
    }
    // Each view's corners that move at no readout and at the longest searched (then at any
    // between: the middle row's time stays between the samples around it); the views with
    // enough of them.
    for (size_t k = 0; k < views.size(); ++k) {
      std::vector<int> movable;
      for (size_t i = 0; i < views[k].ids.size(); ++i) {
        if (Moved(k, i, 0) && Moved(k, i, options.max_readout_s)) {
          movable.push_back(static_cast<int>(i));
        }
      }
      if (static_cast<int>(movable.size()) < options.min_corners) continue;
      used_.push_back(static_cast<int>(k));
      corners_used_.push_back(std::move(movable));
      rvec_.emplace_back();
      tvec_.emplace_back();
    }
  }

  int NumViews() const { return static_cast<int>(used_.size()); }

  // The board fit's residuals (px, x and y of every corner used of every view used) for a
  // readout.
  std::vector<double> Residuals(double readout_s) {
    std::vector<double> residuals;
    for (size_t u = 0; u < used_.size(); ++u) {
      const StampedBoardView& view = views_[used_[u]];
      std::vector<cv::Point3f> object;
      std::vector<cv::Point2f> moved;
      for (int i : corners_used_[u]) {
        object.push_back(corners_[view.ids[i]]);
        moved.push_back(*Moved(used_[u], i, readout_s));
      }
      const bool guess = !rvec_[u].empty();
      cv::solvePnP(object,
                   moved,
                   camera_matrix_,
                   cv::noArray(),
                   rvec_[u],
                   tvec_[u],
                   guess,
                   cv::SOLVEPNP_ITERATIVE);
      std::vector<cv::Point2f> projected;
      cv::projectPoints(object, rvec_[u], tvec_[u], camera_matrix_, cv::noArray(), projected);
      for (size_t i = 0; i < moved.size(); ++i) {
        residuals.push_back(projected[i].x - moved[i].x);
        residuals.push_back(projected[i].y - moved[i].y);
      }
    }
    return residuals;
  }

 private:
  // View k's corner i (ideal pixels) where it was at the view's middle row's time under
  // `readout_s`: moved by its track's motion between its own row's time and that time, the
  // motion from the polynomial through its samples in up to two views before and two after (not
  // its own, so that every readout leaves its own noise as it is; interpolating through it would
  // average the noise away the more the further from its time, and pull the readout up);
  // nullopt without a sample on each side within max_gap_s.
  std::optional<cv::Point2f> Moved(int k, int i, double readout_s) const {
    const StampedBoardView& view = views_[k];
    const double middle = view.stamp_s + 0.5 * readout_s;
    const TrackSamples& s = samples_[view.ids[i]];
    const int j = sample_of_[k][i];
    const int n = static_cast<int>(s.stamp_s.size());
    auto time = [&](int m) { return s.stamp_s[m] + s.row[m] * readout_s / height_; };
    double times[4];
    Eigen::Vector2d values[4];
    int count = 0, before = 0;
    for (int m = j - 1; m >= std::max(0, j - 2); --m) {
      if (s.stamp_s[m + 1] - s.stamp_s[m] > options_.max_gap_s) break;
      times[count] = time(m), values[count++] = s.ideal[m], ++before;
    }
    for (int m = j + 1; m <= std::min(n - 1, j + 2); ++m) {
      if (s.stamp_s[m] - s.stamp_s[m - 1] > options_.max_gap_s) break;
      times[count] = time(m), values[count++] = s.ideal[m];
    }
    if (before == 0 || count == before) return std::nullopt;
    const Eigen::Vector2d at = s.ideal[j] + PolynomialAt(times, values, count, middle) -
                               PolynomialAt(times, values, count, time(j));
    return cv::Point2f(at.x(), at.y());
  }

  cv::Matx33d camera_matrix_;
  double height_;
  const std::vector<cv::Point3f>& corners_;
  const std::vector<StampedBoardView>& views_;
  ReadoutCalibrationOptions options_;
  std::vector<TrackSamples> samples_;
  // sample_of_[k][i]: the index of view k's corner i among its corner's samples.
  std::vector<std::vector<int>> sample_of_;
  std::vector<int> used_;
  // corners_used_[u]: the corners (indices into its ids) of view used_[u] that are fitted.
  std::vector<std::vector<int>> corners_used_;
  std::vector<cv::Mat> rvec_;
  std::vector<cv::Mat> tvec_;
};

double SumOfSquares(const std::vector<double>& r) {
  double sum = 0;
  for (double v : r) sum += v * v;
  return sum;
}

}  // namespace

void ReadoutCalibrationOptions::Check() const {
  THROW_CHECK(max_readout_s > 0 && max_readout_s < 1,
              "calibrate-time: the largest readout must be in (0, 1) s, got {}",
              max_readout_s);
  THROW_CHECK(max_gap_s > 0 && min_views >= 1 && min_corners >= 4,
              "calibrate-time: the readout's gap and fewest views must be positive, the fewest "
              "corners at least 4");
}

ReadoutCalibrationResult CalibrateReadout(const Camera& camera,
                                          const std::vector<cv::Point3f>& corners,
                                          const std::vector<StampedBoardView>& views,
                                          const ReadoutCalibrationOptions& options) {
  options.Check();
  ReadoutCalibrationResult result;
  BoardFitCost cost(camera, corners, views, options);
  result.views = cost.NumViews();
  if (result.views < options.min_views) {
    result.message = fmt::format(
        "{} views share {} corners with a view before and after them ({} needed); wave the "
        "target slower, or longer, keeping it in view",
        result.views,
        options.min_corners,
        options.min_views);
    return result;
  }
  // A grid over the range in steps of 1 ms, then of 0.1 ms around the best, then the parabola
  // through the best and its two neighbours.
  auto search = [&](double from, double to, double step) {
    double best = from, best_cost = std::numeric_limits<double>::infinity();
    for (double r = from; r <= to + 1e-12; r += step) {
      const double c = SumOfSquares(cost.Residuals(r));
      if (c < best_cost) best_cost = c, best = r;
    }
    return best;
  };
  double r = search(0, options.max_readout_s, 0.001);
  const double fine = 0.0001;
  r = search(std::max(0.0, r - 0.001), std::min(options.max_readout_s, r + 0.001), fine);
  const double c0 = SumOfSquares(cost.Residuals(r));
  if (r - fine >= 0 && r + fine <= options.max_readout_s) {
    const double cm = SumOfSquares(cost.Residuals(r - fine));
    const double cp = SumOfSquares(cost.Residuals(r + fine));
    const double curvature = cm - 2 * c0 + cp;
    if (curvature > 0) r += std::clamp(0.5 * fine * (cm - cp) / curvature, -fine, fine);
  }
  // Gauss-Newton's variance of the one parameter: residual variance over the squared
  // derivatives, the derivatives by central differences.
  // (Within the range searched: corners were checked to move at its ends only.)
  const double h = 2e-4;
  const double above = std::min(options.max_readout_s, r + h), below = std::max(0.0, r - h);
  const std::vector<double> plus = cost.Residuals(above);
  const std::vector<double> minus = cost.Residuals(below);
  const std::vector<double> at = cost.Residuals(r);
  double jtj = 0;
  const double width = above - below;
  for (size_t i = 0; i < at.size(); ++i) {
    const double d = (plus[i] - minus[i]) / width;
    jtj += d * d;
  }
  const int dof = std::max(1, static_cast<int>(at.size()) - 6 * result.views - 1);
  const double variance = SumOfSquares(at) / dof;
  result.readout_s = r;
  result.sigma_s = jtj > 0 ? std::sqrt(variance / jtj) : std::numeric_limits<double>::infinity();
  result.rms_px = std::sqrt(SumOfSquares(at) / at.size());
  result.rms_global_px = std::sqrt(SumOfSquares(cost.Residuals(0)) / at.size());
  if (!(result.sigma_s < 0.25 * std::max(r, 0.005))) {
    result.message = fmt::format(
        "the readout is not determined by this footage ({:.1f} +- {:.1f} ms over {} views): move "
        "the board faster, turning it as well",
        1e3 * r,
        1e3 * result.sigma_s,
        result.views);
    return result;
  }
  result.success = true;
  return result;
}

}  // namespace stereotrack
