#include "stereotrack/pen/pen_tracker.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core/utility.hpp>

#include "stereotrack/estimate/line_geometry.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

namespace stereotrack {

struct PenTracker::Solution {
  Eigen::Vector3d tip;
  Eigen::Vector3d axis;
  double spread_mm = 0;
  int edges_used = 0;
  double disagreement_mm = 0;
  std::array<PenImageSeed, 2> seeds;
  /// The tip where each image's edges alone put it (rig frame).
  std::array<Eigen::Vector3d, 2> tip_by_view;
  /// Each band edge's axis point where each image's pixels of it alone put it (rig frame), for
  /// the edges that image measured (`edge_seen`).
  std::array<std::array<Eigen::Vector3d, 4>, 2> edge_by_view;
  std::array<std::array<bool, 4>, 2> edge_seen{};
};

namespace {

constexpr double kDegToRad = M_PI / 180.0;

// Whether a measurement found the pen far from its seed: the axis moved across itself by more
// than half the silhouette search window, or a band edge along it by most of the window (the
// edge walk starts that far inside the predicted edge).
bool FarFromSeed(const PenImageSeed& before, const PenImageSeed& after) {
  const Eigen::Vector2d across(-before.direction.y(), before.direction.x());
  if (std::abs((after.origin - before.origin).dot(across)) > 0.5 * before.search_px) return true;
  for (int k = 0; k < 4; ++k) {
    if (std::abs(after.edges_t[k] - before.edges_t[k]) > 0.8 * before.search_px) return true;
  }
  return false;
}

std::string CheckFrame(const StereoFrame& frame, cv::Size size) {
  for (const cv::Mat* image : {&frame.left, &frame.right}) {
    const char* side = image == &frame.left ? "left" : "right";
    if (image->empty()) return fmt::format("missing {} frame", side);
    if (image->type() != CV_8UC3) return fmt::format("{} frame is not 8-bit BGR", side);
    if (image->size() != size) {
      return fmt::format("{} frame is {}x{}, the rig's images are {}x{}",
                         side,
                         image->cols,
                         image->rows,
                         size.width,
                         size.height);
    }
  }
  return {};
}

}  // namespace

void PenTrackerOptions::Check() const {
  THROW_CHECK(min_plane_angle_deg > 0 && min_plane_angle_deg < 90,
              "pen tracker: min_plane_angle_deg must be in (0, 90)");
  THROW_CHECK(
      max_edge_deviation_mm > 0 && max_stereo_disagreement_mm > 0 && max_tip_spread_mm > 0,
      "pen tracker: edge deviation, stereo disagreement and spread limits must be positive");
  THROW_CHECK(0 < min_depth_mm && min_depth_mm < max_depth_mm,
              "pen tracker: expected 0 < min_depth_mm < max_depth_mm");
  THROW_CHECK(acquisition.grid_step >= 1 && measure.edge_profiles >= 1,
              "pen tracker: grid step and edge profiles must be >= 1");
}

PenTracker::PenTracker(const StereoRig& rig,
                       const PenDescription& pen,
                       const PenTrackerOptions& options)
    : rig_(rig), pen_(pen), options_(options), lut_({pen.green, pen.yellow}) {
  options_.Check();
  pen_.Check("pen description");
}

void PenTracker::Reset() {
  ForgetTrack();
  for (PenImageMotion& motion : image_motion_) motion.Clear();
  observed_frame_ = {-1, -1};
}

void PenTracker::ForgetTrack() {
  last_.reset();
  before_last_.reset();
}

double PenTracker::SeenAt(const StereoFrame& frame, int side, double row) const {
  const RigSide rig_side = side == 0 ? RigSide::kLeft : RigSide::kRight;
  return rig_.timing().RowTime(rig_side, frame.Stamp(rig_side), row, rig_.image_size().height);
}

PenImageMeasurement PenTracker::AtFrameTime(const StereoFrame& frame,
                                            int side,
                                            const PenImageMeasurement& measurement) const {
  if (frame.SeenTogether(rig_.timing())) return measurement;
  const Camera& camera = side == 0 ? rig_.left() : rig_.right();
  return ShiftMeasurement(measurement, camera, [&](int edge, double row) -> Eigen::Vector2d {
    return image_motion_[side].EdgeShift(edge, SeenAt(frame, side, row), frame.time_s);
  });
}

void PenTracker::Observe(const StereoFrame& frame,
                         int side,
                         const PenImageMeasurement& measurement) {
  image_motion_[side].Observe(measurement,
                              side == 0 ? rig_.left() : rig_.right(),
                              SeenAt(frame, side, PenImageMotion::MeanRow(measurement)));
  observed_frame_[side] = frame.index;
}

std::optional<PenTracker::Solution> PenTracker::Solve(const PenImageMeasurement& left,
                                                      const PenImageMeasurement& right) const {
  const Rigid3d& left_from_right = rig_.left_from_right();
  const Eigen::Vector3d right_centre = left_from_right.translation;
  const std::optional<Line3> axis = IntersectPlanes(Eigen::Vector3d::Zero(),
                                                    left.axis_line,
                                                    right_centre,
                                                    left_from_right.rotation * right.axis_line,
                                                    Eigen::Vector3d::Zero(),
                                                    options_.min_plane_angle_deg * kDegToRad);
  if (!axis) return std::nullopt;
  Line3 line = *axis;
  // Orient the axis from the tip towards the back end, as the left image says.
  const Eigen::Vector2d a = rig_.left().Project(line.point);
  const Eigen::Vector2d b = rig_.left().Project(line.point + 10 * line.direction);
  if ((b - a).dot(left.seed.direction) < 0) line.direction = -line.direction;

  const double radius = 0.5 * pen_.diameter_mm;
  const std::array<double, 4> edges_mm = pen_.Edges();
  std::vector<double> estimates;
  std::vector<int> sides;
  std::array<std::array<std::vector<double>, 4>, 2> along;  // u of each side's edge pixels
  for (int side = 0; side < 2; ++side) {
    const PenImageMeasurement& m = side == 0 ? left : right;
    const Camera& camera = side == 0 ? rig_.left() : rig_.right();
    const Eigen::Vector3d origin = side == 0 ? Eigen::Vector3d::Zero() : right_centre;
    for (int k = 0; k < 4; ++k) {
      for (const Eigen::Vector2d& pixel : m.edge_pixels[k]) {
        Eigen::Vector3d ray = camera.Unproject(pixel);
        if (side == 1) ray = left_from_right.rotation * ray;
        std::optional<double> u = RayEntersCylinder(line, radius, origin, ray);
        if (!u) u = ClosestOnLine(line, origin, ray);
        if (!u) continue;
        estimates.push_back(*u - edges_mm[k]);
        sides.push_back(side);
        along[side][k].push_back(*u);
      }
    }
  }
  if (estimates.size() < 2) return std::nullopt;
  const double median = Median(estimates);
  double sum[2] = {0, 0};
  int count[2] = {0, 0};
  for (size_t i = 0; i < estimates.size(); ++i) {
    if (std::abs(estimates[i] - median) > options_.max_edge_deviation_mm) continue;
    sum[sides[i]] += estimates[i];
    ++count[sides[i]];
  }
  Solution solution;
  solution.axis = line.direction;
  solution.seeds = {left.seed, right.seed};
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < 4; ++k) {
      if (along[side][k].empty()) continue;
      solution.edge_seen[side][k] = true;
      solution.edge_by_view[side][k] = line.point + Median(along[side][k]) * line.direction;
    }
  }
  if (count[0] == 0 || count[1] == 0) {
    // The images disagree by more than an edge may (a knocked rig does that): no pen, but
    // each image's own median for the epipolar health.
    std::array<std::vector<double>, 2> own;
    for (size_t i = 0; i < estimates.size(); ++i) own[sides[i]].push_back(estimates[i]);
    if (own[0].empty() || own[1].empty()) return std::nullopt;
    for (int side = 0; side < 2; ++side) {
      solution.tip_by_view[side] =
          line.point + (Median(own[side]) - pen_.tip_offset_mm) * line.direction;
    }
    solution.tip = 0.5 * (solution.tip_by_view[0] + solution.tip_by_view[1]);
    solution.disagreement_mm = std::abs(Median(own[0]) - Median(own[1]));
    solution.spread_mm = INFINITY;
    return solution;
  }
  const double tip_u = (sum[0] + sum[1]) / (count[0] + count[1]);
  double squares = 0;
  for (size_t i = 0; i < estimates.size(); ++i) {
    if (std::abs(estimates[i] - median) <= options_.max_edge_deviation_mm) {
      squares += (estimates[i] - tip_u) * (estimates[i] - tip_u);
    }
  }
  solution.tip = line.point + (tip_u - pen_.tip_offset_mm) * line.direction;
  solution.edges_used = count[0] + count[1];
  solution.spread_mm = std::sqrt(squares / solution.edges_used);
  solution.disagreement_mm = std::abs(sum[0] / count[0] - sum[1] / count[1]);
  for (int side = 0; side < 2; ++side) {
    solution.tip_by_view[side] =
        line.point + (sum[side] / count[side] - pen_.tip_offset_mm) * line.direction;
  }
  return solution;
}

bool PenTracker::Plausible(const Solution& solution) const {
  return solution.disagreement_mm <= options_.max_stereo_disagreement_mm &&
         solution.spread_mm <= options_.max_tip_spread_mm &&
         solution.tip.z() >= options_.min_depth_mm && solution.tip.z() <= options_.max_depth_mm;
}

std::array<Eigen::Vector2d, 2> PenTracker::InEachView(
    const std::array<Eigen::Vector3d, 2>& by_view) const {
  return {rig_.left().Project(by_view[0]),
          rig_.right().Project(rig_.right_from_left() * by_view[1])};
}

PenImageSeed PenTracker::SeedFromPose(int side,
                                      const Eigen::Vector3d& tip,
                                      const Eigen::Vector3d& axis,
                                      double half_width_px) const {
  const Camera& camera = side == 0 ? rig_.left() : rig_.right();
  const Rigid3d cam_from_rig = side == 0 ? Rigid3d() : rig_.right_from_left();
  auto project = [&](double from_tip_mm) {
    return camera.Project(cam_from_rig * (tip + from_tip_mm * axis));
  };
  PenImageSeed seed;
  seed.origin = project(0);
  const Eigen::Vector2d back = project(pen_.yellow_end_mm);
  seed.direction = (back - seed.origin).normalized();
  seed.half_width_px = half_width_px;
  seed.search_px = std::max(3.0, 0.3 * half_width_px);
  // A band edge is seen where its circle comes nearest the camera: the axis point pushed
  // out by the radius towards the camera centre (several pixels from the axis point itself
  // when the pen is seen at a slant).
  const Eigen::Vector3d centre =
      side == 0 ? Eigen::Vector3d::Zero() : rig_.left_from_right().translation;
  const std::array<double, 4> edges_mm = pen_.Edges();
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d on_axis = tip + edges_mm[k] * axis;
    Eigen::Vector3d towards = centre - on_axis;
    towards -= towards.dot(axis) * axis;
    const Eigen::Vector3d front = on_axis + 0.5 * pen_.diameter_mm * towards.normalized();
    seed.edges_t[k] = (camera.Project(cam_from_rig * front) - seed.origin).dot(seed.direction);
  }
  return seed;
}

std::optional<PenTracker::Solution> PenTracker::Track(const StereoFrame& frame,
                                                      double time_s,
                                                      std::optional<Solution>* pair) {
  if (!last_) return std::nullopt;
  // Constant velocity of the tip and the axis from the last two frames.
  Eigen::Vector3d tip = last_->tip, axis = last_->axis;
  // Without a velocity yet, the pen may have moved anywhere near: search as widely as after
  // acquisition.
  bool predicted = false;
  if (before_last_ && last_->time_s > before_last_->time_s) {
    const double w = (time_s - last_->time_s) / (last_->time_s - before_last_->time_s);
    if (w > 0 && w < 4) {
      tip += w * (last_->tip - before_last_->tip);
      axis = (axis + w * (last_->axis - before_last_->axis)).normalized();
      predicted = true;
    }
  }
  const bool together = frame.SeenTogether(rig_.timing());
  std::array<PenImageMeasurement, 2> measured;
  ForEachCamera([&](int side) {
    const cv::Mat& image = side == 0 ? frame.left : frame.right;
    const Camera& camera = side == 0 ? rig_.left() : rig_.right();
    PenImageSeed seed = SeedFromPose(side, tip, axis, last_->half_width_px[side]);
    if (!together) {
      // Where this camera saw the pen: moved along its image motion to its exposure.
      seed.origin += image_motion_[side].velocity_px_s() *
                     (SeenAt(frame, side, seed.origin.y()) - frame.time_s);
    }
    if (!predicted || (!together && !image_motion_[side].has_velocity())) {
      seed.search_px = std::max(4.0, 0.6 * seed.half_width_px);
    }
    measured[side] = MeasurePen(image, camera, lut_, seed, options_.measure);
    // A prediction that was far off (a sudden stroke or landing) leaves the edges near the
    // borders of their search windows: measure again from where they were found.
    if (measured[side].found && FarFromSeed(seed, measured[side].seed)) {
      measured[side] = MeasurePen(image, camera, lut_, measured[side].seed, options_.measure);
    }
    if (measured[side].found && !together) Observe(frame, side, measured[side]);
  });
  if (!measured[0].found || !measured[1].found) return std::nullopt;
  *pair = Solve(AtFrameTime(frame, 0, measured[0]), AtFrameTime(frame, 1, measured[1]));
  if (*pair && Plausible(**pair)) return *pair;
  return std::nullopt;
}

void PenTracker::ForEachCamera(const std::function<void(int)>& work) const {
  if (!options_.parallel_cameras) {
    work(0);
    work(1);
    return;
  }
  cv::parallel_for_(
      cv::Range(0, 2),
      [&](const cv::Range& range) {
        for (int side = range.start; side < range.end; ++side) work(side);
      },
      2);
}

std::optional<PenTracker::Solution> PenTracker::Acquire(const StereoFrame& frame,
                                                        std::optional<Solution>* pair) {
  std::array<std::vector<PenImageMeasurement>, 2> candidates;
  ForEachCamera([&](int side) {
    const cv::Mat& image = side == 0 ? frame.left : frame.right;
    const Camera& camera = side == 0 ? rig_.left() : rig_.right();
    for (const PenImageSeed& seed : FindPenSeeds(image, lut_, pen_, options_.acquisition)) {
      // Twice: the blob seed is coarse, the second pass starts from the first's edges.
      PenImageMeasurement m = MeasurePen(image, camera, lut_, seed, options_.measure);
      if (m.found) m = MeasurePen(image, camera, lut_, m.seed, options_.measure);
      if (m.found) candidates[side].push_back(std::move(m));
    }
    // The candidate nearest to where this camera last saw the pen carries its image motion on
    // (unless a track already took this frame's measurement).
    if (candidates[side].empty() || observed_frame_[side] == frame.index ||
        frame.SeenTogether(rig_.timing())) {
      return;
    }
    const auto nearest =
        std::min_element(candidates[side].begin(),
                         candidates[side].end(),
                         [&](const PenImageMeasurement& a, const PenImageMeasurement& b) {
                           const Camera& camera = side == 0 ? rig_.left() : rig_.right();
                           return image_motion_[side].DistanceTo(a, camera) <
                                  image_motion_[side].DistanceTo(b, camera);
                         });
    Observe(frame, side, *nearest);
  });
  std::optional<Solution> best;
  double best_score = 1e300;
  for (const PenImageMeasurement& left_measured : candidates[0]) {
    const PenImageMeasurement left = AtFrameTime(frame, 0, left_measured);
    for (const PenImageMeasurement& right_measured : candidates[1]) {
      const std::optional<Solution> s = Solve(left, AtFrameTime(frame, 1, right_measured));
      if (candidates[0].size() == 1 && candidates[1].size() == 1) *pair = s;
      if (!s || !Plausible(*s)) continue;
      const double score = s->disagreement_mm + s->spread_mm;
      if (score < best_score) best_score = score, best = s;
    }
  }
  return best;
}

PenResult PenTracker::Process(const StereoFrame& frame) {
  PenResult result;
  result.frame = frame.index;
  result.time_s = frame.time_s;
  result.message = CheckFrame(frame, rig_.image_size());
  if (!result.message.empty()) return result;
  std::optional<Solution> pair;
  std::optional<Solution> solution = Track(frame, frame.time_s, &pair);
  if (!solution) {
    ForgetTrack();
    std::optional<Solution> acquired_pair;
    solution = Acquire(frame, &acquired_pair);
    if (solution || acquired_pair) pair = solution ? solution : acquired_pair;
    result.acquired = true;
  }
  if (pair) {
    result.measured_in_both = true;
    result.tip_px_by_view = InEachView(pair->tip_by_view);
    for (int k = 0; k < 4; ++k) {
      if (!pair->edge_seen[0][k] || !pair->edge_seen[1][k]) continue;
      const std::array<Eigen::Vector2d, 2> px =
          InEachView({pair->edge_by_view[0][k], pair->edge_by_view[1][k]});
      result.edge_px_by_view.push_back({k, px[0], px[1]});
    }
  }
  if (!solution) {
    result.message = "pen not found";
    return result;
  }
  before_last_ = last_;
  last_ = State{frame.time_s,
                solution->tip,
                solution->axis,
                {solution->seeds[0].half_width_px, solution->seeds[1].half_width_px}};
  // An image taken at another time than the frame's that could not be moved to it (its
  // camera's image motion is not known before a second frame) may put the tip millimetres off
  // however well the two images agree (3 mm on the first frame of rendered handwriting 12 ms
  // apart): it seeds the track and is not reported.
  for (int side = 0; side < 2; ++side) {
    const RigSide rig_side = side == 0 ? RigSide::kLeft : RigSide::kRight;
    const bool at_frame_time =
        rig_.timing().ExposesAtStamp(rig_side) && frame.Stamp(rig_side) == frame.time_s;
    if (!at_frame_time && !image_motion_[side].has_velocity()) {
      result.message = fmt::format(
          "pen seen but not reported: the {} camera's image was taken at another time, and "
          "the pen's motion to the frame's time is known from the second frame on",
          side == 0 ? "left" : "right");
      return result;
    }
  }
  result.found = true;
  result.tip_mm = solution->tip;
  result.axis = solution->axis;
  result.tip_spread_mm = solution->spread_mm;
  result.edges_used = solution->edges_used;
  result.stereo_disagreement_mm = solution->disagreement_mm;
  result.image_seeds = solution->seeds;
  return result;
}

}  // namespace stereotrack
