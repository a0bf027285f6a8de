#include "stereotrack/pen/pen_time_calibration.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <tuple>

#include "stereotrack/calib/temporal_calibration.h"
#include "stereotrack/pen/pen_tracker.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// One trial timing tracked: each frame's squared inconsistency (mm^2: the left and right tips'
// disagreement along the axis squared plus the per-edge estimates' spread squared; the cap
// where not found or beyond it), their mean, and the RMS over the frames found.
struct Trial {
  double offset_s = 0;
  double readout_s = 0;
  double score = 0;
  int found = 0;
  double rms_mm = 0;
};

// The footage seen from the other side: each frame's left and right images (and stamps)
// swapped, for the rig with its cameras swapped (`Mirrored`).
std::vector<StereoFrame> Swapped(const std::vector<StereoFrame>& frames) {
  std::vector<StereoFrame> swapped;
  for (const StereoFrame& frame : frames) {
    StereoFrame s = frame;
    std::swap(s.left, s.right);
    std::swap(s.left_name, s.right_name);
    s.time_s = frame.Stamp(RigSide::kRight);
    s.right_time_s = frame.time_s;
    swapped.push_back(std::move(s));
  }
  return swapped;
}

StereoRig Mirrored(const StereoRig& rig) {
  StereoRig mirrored(rig.right(), rig.left(), rig.right_from_left());
  RigTiming timing = rig.timing();
  std::swap(timing.readout_left_s, timing.readout_right_s);
  timing.time_offset_s = -timing.time_offset_s;
  timing.clock_drift_ppm = -timing.clock_drift_ppm;
  mirrored.set_timing(timing);
  return mirrored;
}

// The footage with each left image paired with the next frame's right image (and its stamp).
std::vector<StereoFrame> RightFromNext(const std::vector<StereoFrame>& frames) {
  std::vector<StereoFrame> shifted;
  for (size_t i = 0; i + 1 < frames.size(); ++i) {
    shifted.push_back(frames[i].WithRightOf(frames[i + 1]));
  }
  return shifted;
}

Trial TrackUnder(const StereoRig& rig,
                 const PenDescription& pen,
                 const std::vector<StereoFrame>& frames,
                 double offset_s,
                 double readout_s,
                 double cap_mm) {
  StereoRig trial_rig = rig;
  RigTiming timing = rig.timing();
  timing.time_offset_s = offset_s;
  timing.readout_left_s = timing.readout_right_s = readout_s;
  trial_rig.set_timing(timing);
  PenTracker tracker(trial_rig, pen);
  Trial trial;
  trial.offset_s = offset_s;
  trial.readout_s = readout_s;
  const double cap = cap_mm * cap_mm;
  double sum = 0, found_sum = 0;
  for (const StereoFrame& frame : frames) {
    const PenResult result = tracker.Process(frame);
    if (!result.found) {
      sum += cap;
      continue;
    }
    const double squares = result.stereo_disagreement_mm * result.stereo_disagreement_mm +
                           result.tip_spread_mm * result.tip_spread_mm;
    sum += std::min(squares, cap);
    found_sum += squares;
    ++trial.found;
  }
  trial.score = frames.empty() ? cap : sum / frames.size();
  trial.rms_mm = trial.found > 0 ? std::sqrt(found_sum / trial.found) : NAN;
  return trial;
}

// Every (offset, readout) tracked, two at a time on OpenCV's thread pool. A right camera that
// exposes before the left (a negative offset) is tracked as what it also is, one that exposes
// after the left by the offset plus a frame (each left image with the next right one): the
// tracker then moves the right image back between two it has seen instead of on beyond the
// last, which with a negative offset pulled the estimate towards 0 (-16 ms found as -14.2).
std::vector<Trial> TrackAll(const StereoRig& rig,
                            const PenDescription& pen,
                            const std::vector<StereoFrame>& frames,
                            const std::vector<StereoFrame>& right_from_next,
                            const std::vector<std::pair<double, double>>& timings,
                            double cap_mm) {
  std::vector<Trial> trials(timings.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(timings.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      const auto [offset_s, readout_s] = timings[i];
      trials[i] = TrackUnder(
          rig, pen, offset_s < 0 ? right_from_next : frames, offset_s, readout_s, cap_mm);
    }
  });
  return trials;
}

size_t BestIndex(const std::vector<Trial>& trials) {
  return std::min_element(trials.begin(),
                          trials.end(),
                          [](const Trial& a, const Trial& b) { return a.score < b.score; }) -
         trials.begin();
}

std::vector<double> Steps(double from, double to, double step) {
  std::vector<double> values;
  for (double v = from; v <= to + 1e-12; v += step) values.push_back(v);
  return values;
}

// The minimum of the parabola fitted (least squares) to the scores at `values` within two steps
// of the best, and the parabola's curvature (score per unit^2); the best value and 0 when the
// fit does not curve upwards or its minimum lies outside those points.
std::pair<double, double> ParabolaMinimum(const std::vector<double>& values,
                                          const std::vector<Trial>& trials) {
  const size_t best = BestIndex(trials);
  const size_t first = best >= 2 ? best - 2 : 0;
  const size_t last = std::min(values.size() - 1, best + 2);
  if (last - first < 2) return {values[best], 0};
  Eigen::MatrixXd a(last - first + 1, 3);
  Eigen::VectorXd b(last - first + 1);
  for (size_t i = first; i <= last; ++i) {
    const double x = values[i] - values[best];
    a.row(i - first) << x * x, x, 1;
    b(i - first) = trials[i].score;
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  if (!(c(0) > 0)) return {values[best], 0};
  const double vertex = -c(1) / (2 * c(0));
  if (vertex < values[first] - values[best] || vertex > values[last] - values[best]) {
    return {values[best], 0};
  }
  return {values[best] + vertex, c(0)};
}

}  // namespace

void PenTimeCalibrationOptions::Check() const {
  THROW_CHECK(max_offset_s > 0 && max_offset_s < 1,
              "pen time calibration: max_offset_s must be in (0, 1) s, got {}",
              max_offset_s);
  THROW_CHECK(max_readout_s > 0 && max_readout_s < 1 && readout_s >= 0 && readout_s < 1,
              "pen time calibration: readouts must be in [0, 1) s");
  THROW_CHECK(cap_mm > 0 && min_frames >= 10,
              "pen time calibration: expected cap_mm > 0 and min_frames >= 10");
}

PenTimeCalibrationResult CalibratePenTime(const StereoRig& rig,
                                          const PenDescription& pen,
                                          const std::vector<StereoFrame>& frames,
                                          const PenTimeCalibrationOptions& options) {
  options.Check();
  PenTimeCalibrationResult result;
  result.frames = static_cast<int>(frames.size());
  const double cap = options.cap_mm;
  const std::vector<StereoFrame> right_from_next = RightFromNext(frames);
  const StereoRig mirrored = Mirrored(rig);
  const std::vector<StereoFrame> swapped = Swapped(frames);
  const std::vector<StereoFrame> swapped_from_next = RightFromNext(swapped);
  auto track = [&](const std::vector<double>& offsets, const std::vector<double>& readouts) {
    std::vector<std::pair<double, double>> timings;
    for (double r : readouts) {
      for (double o : offsets) timings.emplace_back(o, std::clamp(r, 0.0, options.max_readout_s));
    }
    result.trials += static_cast<int>(timings.size());
    // Each timing tracked both ways round, the right camera's images moved to the left's times
    // and, with the cameras swapped, the left's to the right's, and the two scores averaged:
    // the tracker's interpolation between a camera's frames errs the same way relative to the
    // motion whichever camera it moves (on a turning stroke a parabola through three frames
    // lags), so one way round the minimum is pulled one way (16 ms found as 15.2-15.5) and the
    // other way round the other.
    std::vector<std::pair<double, double>> swapped_timings;
    for (const auto& [o, r] : timings) swapped_timings.emplace_back(-o, r);
    std::vector<Trial> trials = TrackAll(rig, pen, frames, right_from_next, timings, cap);
    const std::vector<Trial> other =
        TrackAll(mirrored, pen, swapped, swapped_from_next, swapped_timings, cap);
    for (size_t i = 0; i < trials.size(); ++i) {
      trials[i].score = 0.5 * (trials[i].score + other[i].score);
    }
    return trials;
  };
  const Trial before = track({0.0}, {options.readout_s}).front();
  result.rms_before_mm = before.rms_mm;
  result.frames_before = before.found;

  // A coarse grid (with the readout's, when rolling), then fine ones around the best: the
  // offset's at the best readout, and the readout's at the best offset.
  const std::vector<double> coarse_readouts =
      options.rolling ? Steps(0, options.max_readout_s, 0.005) : std::vector{options.readout_s};
  const std::vector<double> coarse_offsets =
      Steps(-options.max_offset_s, options.max_offset_s, 0.002);
  const std::vector<Trial> coarse = track(coarse_offsets, coarse_readouts);
  const Trial& start = coarse[BestIndex(coarse)];
  double readout = start.readout_s;
  const std::vector<double> offsets =
      Steps(start.offset_s - 0.002, start.offset_s + 0.002, 0.00025);
  const std::vector<Trial> fine = track(offsets, {readout});
  const auto [offset, offset_curvature] = ParabolaMinimum(offsets, fine);
  double readout_curvature = 0;
  if (options.rolling) {
    const std::vector<double> readouts =
        Steps(std::max(0.0, readout - 0.004), readout + 0.004, 0.0005);
    const std::vector<Trial> fine_readout = track({offset}, readouts);
    std::tie(readout, readout_curvature) = ParabolaMinimum(readouts, fine_readout);
  }
  const Trial after = track({offset}, {readout}).front();
  result.timing = rig.timing();
  result.timing.time_offset_s = offset;
  result.timing.readout_left_s = result.timing.readout_right_s = readout;
  result.rms_after_mm = after.rms_mm;
  result.frames_found = after.found;
  // The score is a mean of squares over the frames: near its minimum S0 + a (x - x0)^2, so x's
  // variance is S0 / (N a) for N frames of independent errors.
  auto sigma = [&](double curvature) {
    return curvature > 0 ? std::sqrt(after.score / (std::max(1, after.found) * curvature))
                         : INFINITY;
  };
  result.offset_sigma_s = sigma(offset_curvature);
  result.readout_sigma_s = options.rolling ? sigma(readout_curvature) : 0;
  if (after.found < options.min_frames) {
    result.message = fmt::format(
        "the pen is found in {} of {} frames at best (at least {} needed): film the pen "
        "writing, in view of both cameras",
        after.found,
        frames.size(),
        options.min_frames);
    return result;
  }
  // A flat score, or a period's worth of uncertainty, is no estimate.
  if (!(result.offset_sigma_s < 0.004)) {
    result.message = fmt::format(
        "the footage does not determine the offset ({:.2f} +- {:.2f} ms): film the pen "
        "writing, moving across the views more than here",
        1e3 * offset,
        1e3 * result.offset_sigma_s);
    return result;
  }
  if (options.rolling && !(result.readout_sigma_s < 0.25 * std::max(readout, 0.005))) {
    result.message = ReadoutNotDetermined(readout, result.readout_sigma_s);
    return result;
  }
  result.success = true;
  return result;
}

}  // namespace stereotrack
