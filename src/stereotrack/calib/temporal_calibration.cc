#include "stereotrack/calib/temporal_calibration.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>

#include "stereotrack/calib/track_interpolation.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

TrackSamples Undistorted(const Camera& camera, const ImageTrack& track) {
  TrackSamples s;
  for (size_t i = 0; i < track.pixel.size(); ++i) {
    s.stamp_s.push_back(track.stamp_s[i]);
    s.row.push_back(track.pixel[i].y());
    s.ideal.push_back(camera.UndistortPixel(track.pixel[i]));
  }
  return s;
}

class EpipolarCost {
 public:
  EpipolarCost(const StereoRig& rig,
               const std::vector<ImageTrack>& left,
               const std::vector<ImageTrack>& right,
               const TemporalCalibrationOptions& options)
      : rig_(rig), options_(options), f_(rig.FundamentalMatrix()) {
    for (size_t k = 0; k < left.size(); ++k) {
      left_.push_back(Undistorted(rig.left(), left[k]));
      right_.push_back(Undistorted(rig.right(), right[k]));
    }
  }

  // Signed epipolar distances (px, right image) of every left point that pairs under the timing
  // (offset, readouts), each tagged with its index so that two evaluations line up.
  // A drift (ppm) grows the offset with the right stamps: offset_s holds at stamp 0.
  std::vector<std::pair<int, double>> Residuals(double offset_s,
                                                double drift_ppm,
                                                double readout_left_s,
                                                double readout_right_s) const {
    const double height = rig_.image_size().height;
    std::vector<std::pair<int, double>> residuals;
    int index = 0;
    for (size_t k = 0; k < left_.size(); ++k) {
      const TrackSamples& l = left_[k];
      const TrackSamples& r = right_[k];
      std::vector<double> right_times(r.stamp_s.size());
      for (size_t j = 0; j < r.stamp_s.size(); ++j) {
        right_times[j] =
            r.stamp_s[j] * (1 + 1e-6 * drift_ppm) + offset_s + r.row[j] * readout_right_s / height;
      }
      std::vector<double> left_times(l.stamp_s.size());
      for (size_t i = 0; i < l.stamp_s.size(); ++i) {
        left_times[i] = l.stamp_s[i] + l.row[i] * readout_left_s / height;
      }
      // Both ways: each left point with the right track at its time, and each right point with
      // the left track at its time, so that the interpolation's own error (an approaching
      // ball's image speeds up) pulls the two halves apart instead of biasing the offset.
      for (size_t i = 0; i < l.stamp_s.size(); ++i, ++index) {
        const std::optional<Eigen::Vector2d> partner =
            InterpolateTrack(right_times, r.ideal, left_times[i], options_.max_gap_s);
        if (partner) residuals.emplace_back(index, Distance(l.ideal[i], *partner));
      }
      for (size_t j = 0; j < r.stamp_s.size(); ++j, ++index) {
        const std::optional<Eigen::Vector2d> partner =
            InterpolateTrack(left_times, l.ideal, right_times[j], options_.max_gap_s);
        if (partner) residuals.emplace_back(index, Distance(*partner, r.ideal[j]));
      }
    }
    return residuals;
  }

  // RMS of the inliers (|r| < kInlierPx).
  // Signed distance (px) of a right ideal pixel from the epipolar line of a left one.
  double Distance(const Eigen::Vector2d& left, const Eigen::Vector2d& right) const {
    const Eigen::Vector3d line = f_ * left.homogeneous();
    return right.homogeneous().dot(line) / line.head<2>().norm();
  }

  static double Rms(const std::vector<std::pair<int, double>>& residuals) {
    double sum = 0;
    int n = 0;
    for (const auto& [index, r] : residuals) {
      if (std::abs(r) < kInlierPx) sum += r * r, ++n;
    }
    return n > 0 ? std::sqrt(sum / n) : std::numeric_limits<double>::infinity();
  }
  // Cauchy's robust cost, mean per point: a wrong blob taken for the target (a ghost, a shadow)
  // far off its epipolar line counts little.
  static double RobustCost(const std::vector<std::pair<int, double>>& residuals) {
    double sum = 0;
    for (const auto& [index, r] : residuals) sum += std::log1p((r / kScalePx) * (r / kScalePx));
    return sum / residuals.size();
  }
  static constexpr double kScalePx = 1.0;
  static constexpr double kInlierPx = 3.0;

 private:
  const StereoRig& rig_;
  TemporalCalibrationOptions options_;
  Eigen::Matrix3d f_;
  std::vector<TrackSamples> left_;
  std::vector<TrackSamples> right_;
};

}  // namespace

void TemporalCalibrationOptions::Check() const {
  THROW_CHECK(max_offset_s > 0 && max_offset_s < 1 && max_readout_s > 0 && max_readout_s < 1,
              "calibrate-time: the offset and readout ranges must be in (0, 1) s");
  THROW_CHECK(
      readout_left_s >= 0 && readout_left_s < 1 && readout_right_s >= 0 && readout_right_s < 1,
      "calibrate-time: the readouts must be in [0, 1) s");
  THROW_CHECK(max_drift_ppm > 0 && max_drift_ppm <= 1e4 && std::abs(clock_drift_ppm) <= 1e4,
              "calibrate-time: the drift range must be in (0, 10000] ppm, a given drift at most "
              "10000 ppm either way");
  THROW_CHECK(max_gap_s > 0 && min_points >= 3 && min_speed_across_px_s >= 0,
              "calibrate-time: max gap, fewest points and least speed must be positive");
}

std::string ReadoutNotDetermined(double readout_s, double sigma_s) {
  return fmt::format(
      "the readout is not determined by this footage ({:.1f} +- {:.1f} ms): cameras whose "
      "epipolar lines run along the rows see a shared readout alike; take it from the "
      "camera's data sheet and leave out --rolling",
      1e3 * readout_s,
      1e3 * sigma_s);
}

TemporalCalibrationResult CalibrateTime(const StereoRig& rig,
                                        const std::vector<ImageTrack>& left,
                                        const std::vector<ImageTrack>& right,
                                        const TemporalCalibrationOptions& options) {
  options.Check();
  THROW_CHECK(left.size() == right.size(),
              "calibrate-time: {} left tracks but {} right ones",
              left.size(),
              right.size());
  const EpipolarCost cost(rig, left, right, options);
  // The drift is estimated about the middle of the right stamps, where the offset and the
  // drift are uncorrelated.
  double first_stamp = std::numeric_limits<double>::infinity(), last_stamp = -first_stamp;
  for (const ImageTrack& track : right) {
    for (double stamp : track.stamp_s) {
      first_stamp = std::min(first_stamp, stamp);
      last_stamp = std::max(last_stamp, stamp);
    }
  }
  const double middle = std::isfinite(first_stamp) ? 0.5 * (first_stamp + last_stamp) : 0.0;
  const double half_span = std::isfinite(first_stamp) ? 0.5 * (last_stamp - first_stamp) : 0.0;
  // The residuals at (offset in the middle, readout, drift): with --rolling one trial readout
  // for both cameras, else the readouts given.
  const double given_drift_ppm = options.drift ? 0.0 : options.clock_drift_ppm;
  auto residuals = [&](double middle_offset_s, double readout_s, double drift_ppm) {
    const double offset_s = middle_offset_s - 1e-6 * drift_ppm * middle;
    return options.rolling
               ? cost.Residuals(offset_s, drift_ppm, readout_s, readout_s)
               : cost.Residuals(
                     offset_s, drift_ppm, options.readout_left_s, options.readout_right_s);
  };
  TemporalCalibrationResult result;
  result.rms_before_px = EpipolarCost::Rms(residuals(0, 0, given_drift_ppm));

  // The basin: a search over the offsets (and readouts) in steps of half a millisecond.
  const double step = 0.0005;
  double best_offset = 0, best_readout = 0;
  double best_rms = std::numeric_limits<double>::infinity();
  const double last_readout = options.rolling ? options.max_readout_s : 0.0;
  for (double readout = 0; readout <= last_readout + 1e-12; readout += 2 * step) {
    for (double offset = -options.max_offset_s; offset <= options.max_offset_s + 1e-12;
         offset += step) {
      const std::vector<std::pair<int, double>> r = residuals(offset, readout, given_drift_ppm);
      if (static_cast<int>(r.size()) < options.min_points) continue;
      const double robust = EpipolarCost::RobustCost(r);
      if (robust < best_rms) best_rms = robust, best_offset = offset, best_readout = readout;
    }
  }
  if (!std::isfinite(best_rms)) {
    result.message = fmt::format(
        "too few points that both cameras saw at nearby times (fewer than {}); film longer, or "
        "the motion both cameras measure",
        options.min_points);
    return result;
  }

  // Gauss-Newton on (offset[, readout][, drift]) with central differences, over the inliers
  // that pair at every trial value. Each parameter's step moves the right times by about 0.1 ms.
  std::vector<int> active = {0};
  if (options.rolling) active.push_back(1);
  if (options.drift) {
    THROW_CHECK(half_span > 0, "calibrate-time: a drift needs footage that spans some time");
    active.push_back(2);
  }
  const int n_params = static_cast<int>(active.size());
  const Eigen::Vector3d steps(1e-4, 1e-4, 1e-4 / (1e-6 * std::max(half_span, 1e-3)));
  Eigen::Vector3d x(best_offset, best_readout, given_drift_ppm);
  Eigen::MatrixXd jtj;
  double variance = 0;
  int used = 0;
  for (int iteration = 0; iteration < 10; ++iteration) {
    const std::vector<std::pair<int, double>> r0 = residuals(x[0], x[1], x[2]);
    std::vector<std::vector<std::pair<int, double>>> plus(n_params), minus(n_params);
    for (int p = 0; p < n_params; ++p) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[active[p]] = steps[active[p]];
      plus[p] = residuals(x[0] + d[0], x[1] + d[1], x[2] + d[2]);
      minus[p] = residuals(x[0] - d[0], x[1] - d[1], x[2] - d[2]);
    }
    // Points present in every evaluation.
    std::vector<double> r;
    std::vector<Eigen::Vector3d> gradient;
    for (const auto& [index, value] : r0) {
      Eigen::Vector3d g = Eigen::Vector3d::Zero();
      bool everywhere = true;
      for (int p = 0; p < n_params && everywhere; ++p) {
        auto find = [index = index](const std::vector<std::pair<int, double>>& v) {
          const auto it = std::lower_bound(v.begin(), v.end(), std::make_pair(index, -1e300));
          return it != v.end() && it->first == index ? std::optional(it->second) : std::nullopt;
        };
        const std::optional<double> a = find(plus[p]), b = find(minus[p]);
        if (!a || !b)
          everywhere = false;
        else
          g[p] = (*a - *b) / (2 * steps[active[p]]);
      }
      if (!everywhere || std::abs(value) >= EpipolarCost::kInlierPx) continue;
      r.push_back(value);
      gradient.push_back(g);
    }
    used = static_cast<int>(r.size());
    if (used < options.min_points) break;
    jtj = Eigen::MatrixXd::Zero(n_params, n_params);
    Eigen::VectorXd jtr = Eigen::VectorXd::Zero(n_params);
    double sum = 0;
    for (int i = 0; i < used; ++i) {
      const Eigen::VectorXd g = gradient[i].head(n_params);
      jtj += g * g.transpose();
      jtr += g * r[i];
      sum += r[i] * r[i];
    }
    variance = sum / std::max(1, used - n_params);
    const Eigen::VectorXd delta = -jtj.ldlt().solve(jtr);
    for (int p = 0; p < n_params; ++p) x[active[p]] += delta[p];
    x[0] = std::clamp(x[0], -options.max_offset_s, options.max_offset_s);
    x[1] = std::clamp(x[1], 0.0, options.max_readout_s);
    if (options.drift) x[2] = std::clamp(x[2], -options.max_drift_ppm, options.max_drift_ppm);
    // Converged when no parameter moves the right times by more than 0.1 us.
    double moved = 0;
    for (int p = 0; p < n_params; ++p)
      moved = std::max(moved, std::abs(delta[p]) / steps[active[p]] * 1e-4);
    if (moved < 1e-7) break;
  }
  result.points = used;
  if (used < options.min_points || jtj.size() == 0) {
    result.message = fmt::format(
        "too few points pair up around the estimate ({} of {} needed)", used, options.min_points);
    return result;
  }
  result.speed_across_px_s = std::sqrt(jtj(0, 0) / used);
  if (result.speed_across_px_s < options.min_speed_across_px_s) {
    result.message = fmt::format(
        "too little motion across the epipolar lines ({:.1f} px/s RMS, {} needed): the offset is "
        "not determined; move the target up and down as well as sideways",
        result.speed_across_px_s,
        options.min_speed_across_px_s);
    return result;
  }
  const Eigen::MatrixXd covariance = variance * jtj.inverse();
  // The offset at stamp 0 (the rig file's), its sigma in the middle of the footage.
  result.timing.time_offset_s = x[0] - 1e-6 * x[2] * middle;
  result.offset_sigma_s = std::sqrt(covariance(0, 0));
  result.timing.clock_drift_ppm = x[2];
  if (options.drift) {
    result.drift_sigma_ppm = std::sqrt(covariance(n_params - 1, n_params - 1));
  }
  result.timing.readout_left_s = options.rolling ? x[1] : options.readout_left_s;
  result.timing.readout_right_s = options.rolling ? x[1] : options.readout_right_s;
  if (options.rolling) {
    result.readout_sigma_s = std::sqrt(covariance(1, 1));  // rolling: the second parameter
    // Equal readouts delay the same rows of both images alike: a rig whose epipolar lines run
    // along the rows (a ZED, a rectified pair) cannot see them.
    if (result.readout_sigma_s > 0.25 * std::max(x[1], 0.005)) {
      result.message = ReadoutNotDetermined(x[1], result.readout_sigma_s);
      return result;
    }
  }
  result.rms_after_px = EpipolarCost::Rms(residuals(x[0], x[1], x[2]));
  result.success = true;
  return result;
}

}  // namespace stereotrack
