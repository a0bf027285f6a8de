#include "stereotrack/calib/moving_board_calibration.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "stereotrack/calib/readout_calibration.h"
#include "stereotrack/calib/track_interpolation.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One corner as one camera saw it, each sample at the time of the row it was seen in.
struct RowTimedTrack {
  std::vector<double> time_s;
  std::vector<Eigen::Vector2d> pixel;
};

std::vector<RowTimedTrack> RowTimedTracks(const std::vector<StampedBoardView>& views,
                                          size_t num_corners,
                                          RigSide side,
                                          const RigTiming& timing,
                                          int image_height) {
  std::vector<RowTimedTrack> tracks(num_corners);
  for (const StampedBoardView& view : views) {
    for (size_t i = 0; i < view.ids.size(); ++i) {
      RowTimedTrack& track = tracks[view.ids[i]];
      const double t = timing.RowTime(side, view.stamp_s, view.pixels[i].y(), image_height);
      if (!track.time_s.empty() && t <= track.time_s.back()) continue;  // a repeated stamp
      track.time_s.push_back(t);
      track.pixel.push_back(view.pixels[i]);
    }
  }
  return tracks;
}

// The median image speed (px/s) of each view's corners against the views just before and after
// it (within max_gap_s); infinity for a view with neither.
std::vector<double> ViewSpeeds(const std::vector<StampedBoardView>& views,
                               size_t num_corners,
                               double max_gap_s) {
  std::vector<double> speeds(views.size(), kInfinity);
  std::vector<int> index(num_corners, -1);
  for (size_t k = 0; k < views.size(); ++k) {
    std::vector<double> moved;
    for (const size_t j : {k - 1, k + 1}) {
      if (j >= views.size()) continue;  // k - 1 of the first view wraps round
      const double dt = std::abs(views[j].stamp_s - views[k].stamp_s);
      if (dt <= 0 || dt > max_gap_s) continue;
      std::fill(index.begin(), index.end(), -1);
      for (size_t i = 0; i < views[j].ids.size(); ++i) index[views[j].ids[i]] = i;
      for (size_t i = 0; i < views[k].ids.size(); ++i) {
        if (const int m = index[views[k].ids[i]]; m >= 0) {
          moved.push_back((views[k].pixels[i] - views[j].pixels[m]).norm() / dt);
        }
      }
    }
    if (moved.empty()) continue;
    std::nth_element(moved.begin(), moved.begin() + moved.size() / 2, moved.end());
    speeds[k] = moved[moved.size() / 2];
  }
  return speeds;
}

// Of the candidates (time, speed), the slowest in each of `stretches` equal stretches of the
// candidates' time span; indices rising.
std::vector<int> StillestPerStretch(const std::vector<double>& times,
                                    const std::vector<double>& speeds,
                                    int stretches) {
  if (times.empty()) return {};
  const auto [first, last] = std::minmax_element(times.begin(), times.end());
  const double span = std::max(*last - *first, 1e-9);
  std::vector<int> best(stretches, -1);
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(speeds[k])) continue;
    const int s = std::min(stretches - 1, static_cast<int>((times[k] - *first) / span * stretches));
    if (best[s] < 0 || speeds[k] < speeds[best[s]]) best[s] = static_cast<int>(k);
  }
  best.erase(std::remove(best.begin(), best.end(), -1), best.end());
  return best;
}

// For each left view, the right view nearest it in time within half the left camera's median
// frame step, or -1.
std::vector<int> Partners(const std::vector<StampedBoardView>& left,
                          const std::vector<StampedBoardView>& right) {
  std::vector<double> steps;
  for (size_t k = 1; k < left.size(); ++k) steps.push_back(left[k].stamp_s - left[k - 1].stamp_s);
  std::vector<int> partner(left.size(), -1);
  if (steps.empty() || right.empty()) return partner;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double half = 0.5 * steps[steps.size() / 2];
  size_t r = 0;
  for (size_t k = 0; k < left.size(); ++k) {
    while (r + 1 < right.size() && std::abs(right[r + 1].stamp_s - left[k].stamp_s) <
                                       std::abs(right[r].stamp_s - left[k].stamp_s)) {
      ++r;
    }
    if (std::abs(right[r].stamp_s - left[k].stamp_s) < half) partner[k] = static_cast<int>(r);
  }
  return partner;
}

CalibrationView RawView(const StampedBoardView& view, const std::vector<cv::Point3f>& corners) {
  CalibrationView out{view.name, {}, {}};
  for (size_t i = 0; i < view.ids.size(); ++i) {
    out.object_points.push_back(corners[view.ids[i]]);
    out.image_points.emplace_back(view.pixels[i].x(), view.pixels[i].y());
  }
  return out;
}

// Where corner `id` was at time t in one camera, from its track; nullopt without samples on
// both sides within max_gap_s.
std::optional<cv::Point2f> CornerAt(const std::vector<RowTimedTrack>& tracks,
                                    int id,
                                    double t,
                                    double max_gap_s) {
  const RowTimedTrack& track = tracks[id];
  const std::optional<Eigen::Vector2d> p =
      InterpolateTrack(track.time_s, track.pixel, t, max_gap_s);
  if (!p) return std::nullopt;
  return cv::Point2f(p->x(), p->y());
}

// The corner ids that both views saw, in the left view's order.
std::vector<int> SharedIds(const StampedBoardView& left,
                           const StampedBoardView& right,
                           size_t num_corners) {
  std::vector<bool> in_right(num_corners, false);
  for (const int id : right.ids) in_right[id] = true;
  std::vector<int> shared;
  for (const int id : left.ids) {
    if (in_right[id]) shared.push_back(id);
  }
  return shared;
}

StereoCalibrationView RawPair(const StampedBoardView& left,
                              const StampedBoardView& right,
                              const std::vector<cv::Point3f>& corners) {
  StereoCalibrationView pair{left.name + " + " + right.name, {}, {}, {}};
  std::vector<int> left_index(corners.size(), -1), right_index(corners.size(), -1);
  for (size_t i = 0; i < left.ids.size(); ++i) left_index[left.ids[i]] = i;
  for (size_t i = 0; i < right.ids.size(); ++i) right_index[right.ids[i]] = i;
  for (const int id : SharedIds(left, right, corners.size())) {
    const Eigen::Vector2d& l = left.pixels[left_index[id]];
    const Eigen::Vector2d& r = right.pixels[right_index[id]];
    pair.object_points.push_back(corners[id]);
    pair.left_points.emplace_back(l.x(), l.y());
    pair.right_points.emplace_back(r.x(), r.y());
  }
  return pair;
}

// The views chosen for calibration: per camera, and the pairs (left view, right view).
struct Selection {
  std::vector<int> left;
  std::vector<int> right;
  std::vector<std::pair<int, int>> pairs;
};

Selection SelectStillViews(const std::vector<StampedBoardView>& left,
                           const std::vector<StampedBoardView>& right,
                           size_t n,
                           const MovingBoardCalibrationOptions& o) {
  const std::vector<double> left_speed = ViewSpeeds(left, n, o.max_gap_s);
  const std::vector<double> right_speed = ViewSpeeds(right, n, o.max_gap_s);
  auto stamps = [](const std::vector<StampedBoardView>& views) {
    std::vector<double> t;
    for (const StampedBoardView& v : views) t.push_back(v.stamp_s);
    return t;
  };
  Selection selection;
  selection.left = StillestPerStretch(stamps(left), left_speed, o.max_views);
  selection.right = StillestPerStretch(stamps(right), right_speed, o.max_views);
  const std::vector<int> partner = Partners(left, right);
  std::vector<double> pair_times, pair_speeds;
  std::vector<std::pair<int, int>> candidates;
  for (size_t k = 0; k < left.size(); ++k) {
    if (partner[k] < 0) continue;
    candidates.emplace_back(k, partner[k]);
    pair_times.push_back(left[k].stamp_s);
    pair_speeds.push_back(std::max(left_speed[k], right_speed[partner[k]]));
  }
  for (const int c : StillestPerStretch(pair_times, pair_speeds, o.max_views)) {
    selection.pairs.push_back(candidates[c]);
  }
  return selection;
}

// Each camera's readout (when asked) and then the offset, on `rig`; throws Error where the
// video does not determine them.
void EstimateTiming(const std::vector<cv::Point3f>& corners,
                    const std::vector<StampedBoardView>& left,
                    const std::vector<StampedBoardView>& right,
                    const StereoRig& rig,
                    const MovingBoardCalibrationOptions& o,
                    MovingBoardCalibration* result) {
  TemporalCalibrationOptions time_options;
  time_options.max_offset_s = o.max_offset_s;
  if (o.rolling) {
    ReadoutCalibrationOptions readout_options;
    readout_options.max_readout_s = o.max_readout_s;
    readout_options.max_gap_s = o.max_gap_s;
    for (const RigSide side : {RigSide::kLeft, RigSide::kRight}) {
      const ReadoutCalibrationResult r = CalibrateReadout(
          rig.camera(side), corners, side == RigSide::kLeft ? left : right, readout_options);
      THROW_CHECK(r.success,
                  "the {} camera's readout: {}",
                  side == RigSide::kLeft ? "left" : "right",
                  r.message);
      (side == RigSide::kLeft ? time_options.readout_left_s : time_options.readout_right_s) =
          r.readout_s;
      (side == RigSide::kLeft ? result->readout_left_sigma_s : result->readout_right_sigma_s) =
          r.sigma_s;
    }
  }
  result->time = CalibrateTime(
      rig, CornerTracks(left, corners.size()), CornerTracks(right, corners.size()), time_options);
  THROW_CHECK(result->time.success, "the time offset: {}", result->time.message);
}

// The selected views with every corner moved along its track to one instant under `timing`:
// each camera's own views to their middle row's time, both views of a pair to the left one's.
// A view with a corner that cannot be moved (at the video's ends, or across a gap in it) is
// left out: what remains of it may be a row or two of the board, from which no pose follows.
void MoveViews(const std::vector<cv::Point3f>& corners,
               const std::vector<StampedBoardView>& left,
               const std::vector<StampedBoardView>& right,
               const Selection& selection,
               const RigTiming& timing,
               int height,
               const MovingBoardCalibrationOptions& options,
               MovingBoardCalibration* result) {
  const std::vector<RowTimedTrack> left_tracks =
      RowTimedTracks(left, corners.size(), RigSide::kLeft, timing, height);
  const std::vector<RowTimedTrack> right_tracks =
      RowTimedTracks(right, corners.size(), RigSide::kRight, timing, height);
  auto middle = [&](const StampedBoardView& view, RigSide side) {
    return timing.RowTime(side, view.stamp_s, 0.5 * height, height);
  };
  auto moved_view = [&](const StampedBoardView& view, RigSide side) {
    const std::vector<RowTimedTrack>& own = side == RigSide::kLeft ? left_tracks : right_tracks;
    CalibrationView out{view.name, {}, {}};
    for (const int id : view.ids) {
      const auto p = CornerAt(own, id, middle(view, side), options.max_gap_s);
      if (!p) return std::optional<CalibrationView>();
      out.object_points.push_back(corners[id]);
      out.image_points.push_back(*p);
    }
    return std::optional<CalibrationView>(std::move(out));
  };
  result->left_views.clear();
  result->right_views.clear();
  result->stereo_views.clear();
  for (const int k : selection.left) {
    if (auto view = moved_view(left[k], RigSide::kLeft)) result->left_views.push_back(*view);
  }
  for (const int k : selection.right) {
    if (auto view = moved_view(right[k], RigSide::kRight)) result->right_views.push_back(*view);
  }
  for (const auto& [l, r] : selection.pairs) {
    const double t = middle(left[l], RigSide::kLeft);
    // The corners both views saw, as RawPair pairs them.
    const StereoCalibrationView seen = RawPair(left[l], right[r], corners);
    StereoCalibrationView pair{seen.name, seen.object_points, {}, {}};
    for (const int id : SharedIds(left[l], right[r], corners.size())) {
      const auto in_left = CornerAt(left_tracks, id, t, options.max_gap_s);
      const auto in_right = CornerAt(right_tracks, id, t, options.max_gap_s);
      if (!in_left || !in_right) break;
      pair.left_points.push_back(*in_left);
      pair.right_points.push_back(*in_right);
    }
    if (pair.left_points.size() == pair.object_points.size()) {
      result->stereo_views.push_back(std::move(pair));
    }
  }
}

}  // namespace

void MovingBoardCalibrationOptions::Check() const {
  calibration.Check();
  THROW_CHECK(
      max_views >= 3, "moving-board calibration: max_views must be >= 3, got {}", max_views);
  THROW_CHECK(passes >= 1, "moving-board calibration: passes must be >= 1, got {}", passes);
  THROW_CHECK(max_gap_s > 0 && max_offset_s > 0 && max_readout_s > 0,
              "moving-board calibration: max_gap_s, max_offset_s and max_readout_s must be "
              "positive");
}

MovingBoardCalibration CalibrateMovingBoard(const std::vector<cv::Point3f>& corners,
                                            const std::vector<StampedBoardView>& left,
                                            const std::vector<StampedBoardView>& right,
                                            cv::Size image_size,
                                            const MovingBoardCalibrationOptions& options) {
  options.Check();
  const Selection selection = SelectStillViews(left, right, corners.size(), options);
  THROW_CHECK(
      selection.left.size() >= 3 && selection.right.size() >= 3 && selection.pairs.size() >= 3,
      "too few views of the board with a view just before or after them (left {}, right "
      "{}, pairs {}; a video is needed, not photographs, and at least 3 of each)",
      selection.left.size(),
      selection.right.size(),
      selection.pairs.size());

  // 1. The stillest views as they are.
  MovingBoardCalibration result;
  {
    std::vector<CalibrationView> raw_left, raw_right;
    std::vector<StereoCalibrationView> raw_pairs;
    for (const int k : selection.left) raw_left.push_back(RawView(left[k], corners));
    for (const int k : selection.right) raw_right.push_back(RawView(right[k], corners));
    for (const auto& [l, r] : selection.pairs) {
      raw_pairs.push_back(RawPair(left[l], right[r], corners));
    }
    try {
      result.stereo =
          CalibrateStereo(raw_left, raw_right, raw_pairs, image_size, options.calibration);
    } catch (const Error& e) {
      ThrowError("from the stillest views as they were seen: {}", e.what());
    }
  }
  const Rigid3d first_left_from_right = result.stereo.rig.left_from_right();

  // 2. The timing on that rig; 3. the views moved to one instant, calibrated again; 2 again.
  for (int pass = 0; pass < options.passes; ++pass) {
    EstimateTiming(corners, left, right, result.stereo.rig, options, &result);
    MoveViews(
        corners, left, right, selection, result.time.timing, image_size.height, options, &result);
    try {
      result.stereo = CalibrateStereo(result.left_views,
                                      result.right_views,
                                      result.stereo_views,
                                      image_size,
                                      options.calibration);
    } catch (const Error& e) {
      ThrowError("from the views moved to one instant: {}", e.what());
    }
  }
  EstimateTiming(corners, left, right, result.stereo.rig, options, &result);
  result.stereo.rig.set_timing(result.time.timing);

  const Rigid3d& final_left_from_right = result.stereo.rig.left_from_right();
  result.rotation_change_deg =
      final_left_from_right.rotation.angularDistance(first_left_from_right.rotation) * 180 / M_PI;
  result.translation_change_mm =
      (final_left_from_right.translation - first_left_from_right.translation).norm();
  return result;
}

}  // namespace stereotrack
