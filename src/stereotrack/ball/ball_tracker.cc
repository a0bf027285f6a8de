#include "stereotrack/ball/ball_tracker.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "stereotrack/estimate/triangulation.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// Velocity uncertainty (mm/s) a track starts from, before its second and third measurement.
constexpr double kStartVelocitySigma = 20000;

// The box around the points, grown by `margin` on every side.
cv::Rect BoxAround(const std::vector<Eigen::Vector2d>& points, double margin) {
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const Eigen::Vector2d& p : points) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  const double limit = 1e6;  // points far off the image
  auto clamp = [limit](double v) { return std::clamp(v, -limit, limit); };
  const int left = static_cast<int>(std::floor(clamp(x0 - margin)));
  const int top = static_cast<int>(std::floor(clamp(y0 - margin)));
  const int right = static_cast<int>(std::ceil(clamp(x1 + margin)));
  const int bottom = static_cast<int>(std::ceil(clamp(y1 + margin)));
  return cv::Rect(left, top, right - left + 1, bottom - top + 1);
}

}  // namespace

void BallTrackerOptions::Check() const {
  detector.Check();
  background.Check();
  filter.Check();
  kick.Check();
  THROW_CHECK(acquire_step >= 1 && acquire_step <= 8, "ball tracker: acquire_step must be 1..8");
  THROW_CHECK(centre_sigma_px > 0 && gate_chi2 > 0, "ball tracker: sigma and gate must be > 0");
  THROW_CHECK(max_missed_frames >= 0, "ball tracker: max_missed_frames must be >= 0");
  THROW_CHECK(min_depth_mm > 0 && max_depth_mm > min_depth_mm,
              "ball tracker: need 0 < min_depth_mm < max_depth_mm");
}

BallTracker::BallTracker(const StereoRig& rig,
                         const GoalDescription& goal,
                         const BallTrackerOptions& options)
    : rig_(rig),
      goal_(goal),
      options_(options),
      model_(BallisticModel::FromGoal(goal)),
      rig_from_goal_(goal.goal_from_rig.Inverse()),
      background_{BackgroundModel(options.background), BackgroundModel(options.background)},
      kicks_(model_, options.kick) {
  options_.Check();
  goal_.Check("goal");
}

void BallTracker::RelearnBackground() {
  for (BackgroundModel& model : background_) model.Relearn();
  EndTrack();
  kicks_.Clear();
}

void BallTracker::ResetTrack() {
  EndTrack();
  kicks_.Clear();
}

void BallTracker::StartTrack(const KickStart& start) {
  // From the first candidate with a loose velocity, then the other two as measurements: each
  // is used once, and the filter weighs them by their covariances.
  BallState state;
  state << start.triple[0].position, start.first_velocity;
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  covariance.topLeftCorner<3, 3>() = start.triple[0].covariance;
  covariance.bottomRightCorner<3, 3>().diagonal().setConstant(kStartVelocitySigma *
                                                              kStartVelocitySigma);
  filter_.emplace(model_, options_.filter);
  filter_->Init(start.times[0], state, covariance);
  for (int k = 1; k < 3; ++k) {
    filter_->PredictTo(start.times[k]);
    filter_->Update(start.triple[k].position, start.triple[k].covariance);
  }
  updates_ = 3;
}

bool BallTracker::Confirmed() const {
  if (!filter_ || updates_ < options_.trust_updates) return false;
  // Fast for a kick even at the low end of what the velocity's uncertainty allows.
  const Eigen::Vector3d v = filter_->state().tail<3>();
  const double speed = v.norm();
  if (speed <= 0) return false;
  const double sigma =
      std::sqrt(v.dot(filter_->covariance().bottomRightCorner<3, 3>() * v)) / speed;
  return speed - 3 * sigma >= options_.kick.min_speed_mm_s;
}

void BallTracker::EndTrack() {
  filter_.reset();
  previous_left_.clear();
  updates_ = 0;
  missed_ = 0;
}

double BallTracker::SeenAt(const StereoFrame& frame, RigSide side, double row) const {
  return rig_.timing().RowTime(side, frame.Stamp(side), row, rig_.image_size().height);
}

BallTracker::RightShift BallTracker::TrackedRightShift() const {
  const Rigid3d right_from_goal = rig_.right_from_left() * rig_from_goal_;
  const Eigen::Vector3d position = right_from_goal * filter_->state().head<3>();
  const Eigen::Vector3d velocity = right_from_goal.rotation * filter_->state().tail<3>();
  return [this, position, velocity](double lag_s) -> Eigen::Vector2d {
    const Eigen::Vector3d later = position + lag_s * velocity;
    if (position.z() <= 1 || later.z() <= 1) return Eigen::Vector2d::Zero();
    return rig_.right().Project(later) - rig_.right().Project(position);
  };
}

std::optional<BallTracker::Measurement> BallTracker::MatchRight(
    const StereoFrame& frame,
    const BallBlob& left,
    double min_depth_mm,
    double max_depth_mm,
    const RightShift& right_shift,
    const BallDetectorOptions& detector) const {
  const Rigid3d right_from_left = rig_.right_from_left();
  const Camera& right_camera = rig_.right();
  const double left_time = SeenAt(frame, RigSide::kLeft, left.centre_px.y());
  // Where the right camera sees the ball lies along the epipolar segment, moved by the ball's
  // image motion from the left's exposure to the right's (at about the same row).
  const double lag0_s = SeenAt(frame, RigSide::kRight, left.centre_px.y()) - left_time;
  const Eigen::Vector2d lag_shift = lag0_s != 0 ? right_shift(lag0_s) : Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> segment;
  const Eigen::Vector3d along = left.ray / left.ray.z();
  for (double depth : {min_depth_mm, std::sqrt(min_depth_mm * max_depth_mm), max_depth_mm}) {
    const Eigen::Vector3d p = right_from_left * (depth * along);
    if (p.z() > 1) segment.push_back(right_camera.Project(p) + lag_shift);
  }
  if (segment.size() < 2) return std::nullopt;
  const double focal = right_camera.fx();
  const double near_radius = focal * 0.5 * goal_.ball_diameter_mm / min_depth_mm;
  const double margin =
      std::min(near_radius, options_.detector.max_radius_px) + options_.epipolar_tolerance_px + 2;
  const cv::Rect window = BoxAround(segment, margin);
  const std::vector<BallBlob> blobs =
      FindBalls(frame.right, background_[1].image(), right_camera, window, detector, 1);
  std::optional<Measurement> best;
  double best_score = 1e18;
  for (const BallBlob& blob : blobs) {
    // The right ray as it would have been at the left's time.
    Eigen::Vector3d right_ray = blob.ray;
    const double lag_s = SeenAt(frame, RigSide::kRight, blob.centre_px.y()) - left_time;
    const Eigen::Vector2d shift = lag_s != 0 ? right_shift(lag_s) : Eigen::Vector2d::Zero();
    if (shift != Eigen::Vector2d::Zero()) {
      right_ray = right_camera.UndistortPoint(blob.centre_px - shift).homogeneous().normalized();
    }
    const auto point = TriangulateMidpoint(left.ray, right_ray, rig_.left_from_right());
    if (!point) continue;
    const double depth = point->point.z();
    if (depth < min_depth_mm || depth > max_depth_mm) continue;
    // The rays' miss in right-image pixels at that depth, and the sizes.
    const double miss_px = focal * point->gap_mm / depth;
    const double size_ratio = blob.radius_px / left.radius_px;
    if (miss_px > options_.epipolar_tolerance_px + 0.05 * left.radius_px) continue;
    if (std::abs(size_ratio - 1) > options_.size_tolerance) continue;
    // The ball's known size at the triangulated distance: a blob merged with its ghost or
    // another object is too large for its depth.
    const double distance = point->point.norm();
    const double radius = 0.5 * goal_.ball_diameter_mm;
    if (distance <= radius) continue;
    const double expected_px = focal * std::tan(std::asin(radius / distance));
    if (std::abs(left.radius_px / expected_px - 1) > options_.size_depth_tolerance) continue;
    const double score = miss_px + 3 * std::abs(size_ratio - 1);
    if (score >= best_score) continue;
    best_score = score;
    Measurement m;
    // The centres' noise, or what their fits say where that is more (a partial outline).
    const double sigma_px =
        std::max(options_.centre_sigma_px,
                 std::sqrt(0.5 * (left.centre_sigma_px * left.centre_sigma_px +
                                  blob.centre_sigma_px * blob.centre_sigma_px)));
    const Eigen::Matrix3d rig_cov =
        StereoPointCovariance(point->point, rig_.left().fx(), rig_.BaselineMm(), sigma_px);
    const Eigen::Matrix3d r = goal_.goal_from_rig.rotation.toRotationMatrix();
    m.goal_mm = goal_.goal_from_rig * point->point;
    m.covariance = r * rig_cov * r.transpose();
    m.left = left;
    m.right = blob;
    m.time_s = left_time;
    best = m;
  }
  return best;
}

std::vector<BallTracker::Measurement> BallTracker::Acquire(const StereoFrame& frame) {
  std::vector<Measurement> found;
  const cv::Rect whole(0, 0, frame.left.cols, frame.left.rows);
  // The whole outline is fitted here, the background's edges included: a kicked ball still
  // overlaps its ghost (the ball in the background), and measured from the rest of its outline
  // it was found a frame earlier but started the track from a worse triple (the 40-shot run:
  // one shot fewer within 5 cm 200 ms ahead).
  BallDetectorOptions detector = options_.detector;
  detector.skip_background_edges = false;
  std::vector<BallBlob> blobs = FindBalls(
      frame.left, background_[0].image(), rig_.left(), whole, detector, options_.acquire_step);
  const bool lagging = !frame.SeenTogether(rig_.timing());
  for (const BallBlob& left : blobs) {
    // Still objects: their depth jitters, their image does not.
    const bool still =
        std::any_of(previous_left_.begin(), previous_left_.end(), [&](const BallBlob& before) {
          return (before.centre_px - left.centre_px).norm() < options_.still_px &&
                 std::abs(before.radius_px - left.radius_px) < options_.still_px;
        });
    if (still) continue;
    // Without a track, the ball's image motion is its move from the nearest blob of the frame
    // before (a kicked ball is the fastest thing in view; a blob new in view has none).
    Eigen::Vector2d motion = Eigen::Vector2d::Zero();
    const double dt = SeenAt(frame, RigSide::kLeft, left.centre_px.y()) - previous_left_time_s_;
    if (lagging && dt > 0) {
      double nearest = 0.25 * frame.left.cols;
      for (const BallBlob& before : previous_left_) {
        const double moved = (left.centre_px - before.centre_px).norm();
        if (moved >= nearest) continue;
        nearest = moved;
        motion = (left.centre_px - before.centre_px) / dt;
      }
    }
    auto m = MatchRight(
        frame,
        left,
        options_.min_depth_mm,
        options_.max_depth_mm,
        [motion](double lag_s) -> Eigen::Vector2d { return motion * lag_s; },
        detector);
    if (m) found.push_back(*m);
  }
  previous_left_ = std::move(blobs);
  previous_left_time_s_ = SeenAt(frame, RigSide::kLeft, 0.5 * rig_.image_size().height);
  return found;
}

std::optional<BallTracker::Measurement> BallTracker::MeasureNear(const StereoFrame& frame,
                                                                 cv::Rect* window) {
  const Eigen::Vector3d predicted_rig = rig_from_goal_ * filter_->state().head<3>();
  if (predicted_rig.z() < options_.min_depth_mm) return std::nullopt;
  const Eigen::Matrix3d r = rig_from_goal_.rotation.toRotationMatrix();
  const Eigen::Matrix3d cov_rig = r * filter_->covariance().topLeftCorner<3, 3>() * r.transpose();
  const double sigma_mm =
      std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov_rig).eigenvalues().maxCoeff());
  const double focal = rig_.left().fx();
  const double depth = predicted_rig.z();
  const double radius_px = focal * 0.5 * goal_.ball_diameter_mm / depth;
  const double margin = 1.5 * radius_px + 4 * focal * sigma_mm / depth + 4;
  const Eigen::Vector2d centre = rig_.left().Project(predicted_rig);
  *window = BoxAround({centre}, margin);
  std::optional<Measurement> best;
  double best_chi2 = options_.gate_chi2;
  const double depth_spread = std::max(4 * std::sqrt(cov_rig(2, 2)), 0.2 * depth);
  const double near = std::max(options_.min_depth_mm, depth - depth_spread);
  const double far = std::min(options_.max_depth_mm, depth + depth_spread);
  const RightShift right_shift = TrackedRightShift();
  for (const BallBlob& left :
       FindBalls(frame.left, background_[0].image(), rig_.left(), *window, options_.detector, 1)) {
    auto m = MatchRight(frame, left, near, far, right_shift, options_.detector);
    if (!m) continue;
    const double chi2 = filter_->Mahalanobis(m->goal_mm, m->covariance);
    if (chi2 >= best_chi2) continue;
    best_chi2 = chi2;
    best = m;
  }
  return best;
}

void BallTracker::Report(const Measurement& m, BallResult* result) const {
  result->measured_mm = m.goal_mm;
  result->centre_px = {m.left.centre_px, m.right.centre_px};
  result->seen = {true, true};
  result->radius_px = m.left.radius_px;
}

BallResult BallTracker::Process(const StereoFrame& frame) {
  BallResult result;
  result.frame = frame.index;
  result.time_s = frame.time_s;
  result.message = CheckBallFrame(frame, rig_);
  if (!result.message.empty()) return result;
  if (!background_[0].ready()) {
    background_[0].Add(frame.left);
    background_[1].Add(frame.right);
    result.message = "learning the background";
    return result;
  }
  // The frame's time may step back (a restarted source): start over. (A rolling shutter's
  // measurement holds for its row's time, up to a readout after the frame's.)
  if (filter_ && frame.time_s + rig_.timing().readout_left_s < filter_->time_s()) EndTrack();
  cv::Rect keep_out[2];
  std::optional<Measurement> tracked;
  if (filter_) {
    filter_->PredictTo(std::max(frame.time_s, filter_->time_s()));
    // Under a rolling shutter the ball is seen at the time of its row: predict to there.
    const Eigen::Vector3d predicted = rig_from_goal_ * filter_->state().head<3>();
    if (rig_.timing().readout_left_s > 0 && predicted.z() > 1) {
      const double row =
          std::clamp(rig_.left().Project(predicted).y(), 0.0, rig_.image_size().height - 1.0);
      filter_->PredictTo(std::max(SeenAt(frame, RigSide::kLeft, row), filter_->time_s()));
    }
    cv::Rect window;
    tracked = MeasureNear(frame, &window);
    if (tracked) {
      if (tracked->time_s > filter_->time_s()) filter_->PredictTo(tracked->time_s);
      filter_->Update(tracked->goal_mm, tracked->covariance);
      ++updates_;
      missed_ = 0;
      result.found = true;
      Report(*tracked, &result);
      keep_out[0] = tracked->left.box;
      keep_out[1] = tracked->right.box;
    } else {
      const Eigen::Vector3d in_rig = rig_from_goal_ * filter_->state().head<3>();
      const Eigen::Vector2d px =
          in_rig.z() > 1 ? rig_.left().Project(in_rig) : Eigen::Vector2d(-1e9, -1e9);
      const bool in_view = px.x() >= 0 && px.y() >= 0 && px.x() < rig_.left().width() &&
                           px.y() < rig_.left().height();
      if (in_view) ++missed_;
      result.message = in_view ? "ball not found near its prediction" : "ball out of view";
      keep_out[0] = window;
    }
  }
  // Acquire without a track, and beside a track not yet confirmed as a shot: a far object
  // whose depth jitters (a head in the background) must not blind the tracker to the kick.
  if (!filter_ || !Confirmed()) {
    result.acquiring = !filter_;
    std::vector<Measurement> candidates = Acquire(frame);
    if (tracked) {
      // The tracked ball itself is not a new candidate.
      candidates.erase(std::remove_if(candidates.begin(),
                                      candidates.end(),
                                      [&](const Measurement& m) {
                                        return (m.left.centre_px - tracked->left.centre_px).norm() <
                                               2 * tracked->left.radius_px;
                                      }),
                       candidates.end());
    }
    std::vector<BallCandidate> points;
    for (const Measurement& m : candidates) points.push_back({m.goal_mm, m.covariance, m.time_s});
    const std::optional<KickStart> start = kicks_.Add(frame.time_s, points);
    if (start) {
      if (filter_) result.message = "track replaced by a kick";
      StartTrack(*start);
      missed_ = 0;
      ++tracks_;
      result.found = true;
      for (const Measurement& m : candidates) {
        if ((m.goal_mm - start->state.head<3>()).norm() < 1e-9) Report(m, &result);
      }
    } else if (!filter_) {
      result.message = candidates.empty() ? "no ball" : "no kicked ball yet";
    }
  } else {
    kicks_.Clear();
    previous_left_.clear();
  }
  for (int side = 0; side < 2; ++side) {
    const cv::Mat& image = side == 0 ? frame.left : frame.right;
    cv::Rect grown = keep_out[side];
    if (!grown.empty())
      grown = cv::Rect(grown.x - 8, grown.y - 8, grown.width + 16, grown.height + 16);
    background_[side].Add(image, grown);
  }
  if (!filter_) return result;
  result.tracking = true;
  result.track = tracks_ - 1;
  result.updates = updates_;
  result.missed = missed_;
  const BallState& state = filter_->state();
  PredictForGoal(goal_, filter_->model(), state, filter_->covariance(), false, &result);
  // The state holds for the filter's time, which a rolling shutter puts after the frame's.
  result.cross_time_s += filter_->time_s() - frame.time_s;
  result.arm.valid =
      Confirmed() && result.crossing &&
      std::max(result.cross_sigma.x(), result.cross_sigma.y()) < options_.trust_sigma_mm;
  // The end: past the goal line, lost in view too long, or stopped.
  const bool past_goal = state(0) < -0.5 * goal_.ball_diameter_mm;
  const bool lost = missed_ > options_.max_missed_frames;
  // Slower than any shot: a ball rolling out, or a track that took something else.
  const bool stopped = updates_ >= 6 && state.tail<3>().norm() < options_.kick.min_speed_mm_s / 2;
  const bool gone = !result.crossing && missed_ > 2;
  if (past_goal || lost || stopped || gone) {
    result.message = past_goal ? "track ended: past the goal line"
                     : lost    ? "track ended: ball lost"
                     : stopped ? "track ended: ball stopped"
                               : "track ended: ball no longer heading for the goal";
    EndTrack();
  }
  return result;
}

}  // namespace stereotrack
