#include "stereotrack/ball/kick_detector.h"

#include <Eigen/Cholesky>

#include "stereotrack/util/error.h"

namespace stereotrack {

void KickDetectorOptions::Check() const {
  THROW_CHECK(min_speed_mm_s > 0 && max_speed_mm_s > min_speed_mm_s,
              "kick detector: need 0 < min_speed_mm_s < max_speed_mm_s");
  THROW_CHECK(chi2 > 0 && min_motion_chi2 >= 0 && max_gap_s > 0 && velocity_sigma_mm_s >= 0,
              "kick detector: chi2 and max_gap_s must be positive, velocity_sigma_mm_s >= 0");
}

KickDetector::KickDetector(const BallisticModel& model, const KickDetectorOptions& options)
    : model_(model), options_(options) {
  options_.Check();
}

bool KickDetector::Moved(const BallCandidate& a, const BallCandidate& b) const {
  const Eigen::Vector3d d = b.position - a.position;
  return d.dot((a.covariance + b.covariance).ldlt().solve(d)) > options_.min_motion_chi2;
}

std::optional<KickStart> KickDetector::Add(double time_s,
                                           const std::vector<BallCandidate>& candidates) {
  while (!frames_.empty() && time_s - frames_.back().time_s > options_.max_gap_s) frames_.clear();
  frames_.push_back({time_s, candidates});
  for (BallCandidate& c : frames_.back().candidates) c.time_s = c.time_s.value_or(time_s);
  while (frames_.size() > 3) frames_.pop_front();
  if (frames_.size() < 3) return std::nullopt;
  const FrameCandidates& f0 = frames_[0];
  const FrameCandidates& f1 = frames_[1];
  const FrameCandidates& f2 = frames_[2];
  std::optional<KickStart> best;
  double best_significance = 0;
  for (const BallCandidate& c0 : f0.candidates) {
    for (const BallCandidate& c1 : f1.candidates) {
      const double dt1 = *c1.time_s - *c0.time_s;
      if (dt1 <= 0) continue;
      const Eigen::Vector3d v01 = (c1.position - c0.position) / dt1;
      const double speed = v01.norm();
      if (speed < options_.min_speed_mm_s || speed > options_.max_speed_mm_s) continue;

      // Where c0 -> c1 sends the ball at f2's time (the model's drag and gravity over dt2,
      // from the mid-interval velocity).
      BallState s1;
      s1 << c1.position, v01 + 0.5 * dt1 * model_.Acceleration(v01);
      for (const BallCandidate& c2 : f2.candidates) {
        const double dt2 = *c2.time_s - *c1.time_s;
        if (dt2 <= 0 || !Moved(c0, c2)) continue;
        const double k = dt2 / dt1;
        const BallState predicted = model_.Propagate(s1, dt2);
        const Eigen::Vector3d miss = c2.position - predicted.head<3>();
        const Eigen::Matrix3d s =
            c2.covariance + (1 + k) * (1 + k) * c1.covariance + k * k * c0.covariance;
        const double chi2 = miss.dot(s.ldlt().solve(miss));
        if (chi2 >= options_.chi2) continue;
        // How many sigmas the speed over the triple stands above zero: a far object's depth
        // jitter makes a large but insignificant speed.
        const double dt02 = *c2.time_s - *c0.time_s;
        const Eigen::Vector3d v02_raw = (c2.position - c0.position) / dt02;
        const Eigen::Vector3d along = v02_raw.normalized();
        const double sigma_along =
            std::sqrt(along.dot((c0.covariance + c2.covariance) * along)) / dt02;
        const double significance = v02_raw.norm() / sigma_along;
        if (significance < options_.min_speed_sigmas || significance <= best_significance) continue;
        best_significance = significance;
        KickStart start;
        start.time_s = *c2.time_s;
        // Velocity at f2 from the two-interval difference and the model's acceleration.
        const Eigen::Vector3d v02 = (c2.position - c0.position) / dt02;
        start.state << c2.position, v02 + 0.5 * dt02 * model_.Acceleration(v02);
        start.covariance.setZero();
        start.covariance.topLeftCorner<3, 3>() = c2.covariance;
        const Eigen::Matrix3d velocity_cov = (c2.covariance + c0.covariance) / (dt02 * dt02);
        start.covariance.bottomRightCorner<3, 3>() =
            velocity_cov + Eigen::Matrix3d::Identity() * options_.velocity_sigma_mm_s *
                               options_.velocity_sigma_mm_s;
        start.covariance.topRightCorner<3, 3>() = c2.covariance / dt02;
        start.covariance.bottomLeftCorner<3, 3>() = c2.covariance / dt02;
        start.triple = {c0, c1, c2};
        start.times = {*c0.time_s, *c1.time_s, *c2.time_s};
        start.first_velocity = v01;
        best = start;
      }
    }
  }
  if (best) frames_.clear();
  return best;
}

}  // namespace stereotrack
