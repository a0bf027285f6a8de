#include "stereotrack/pen/pen_image_motion.h"

#include <algorithm>
#include <tuple>

#include "stereotrack/calib/track_interpolation.h"

namespace stereotrack {

std::array<std::optional<Eigen::Vector2d>, 4> PenImageMotion::EdgePoints(
    const PenImageMeasurement& m, const Camera& camera) {
  // The axis line in (ideal) pixels: l·(x, y, 1) = 0 with x = (u - cx) / fx, y = (v - cy) / fy.
  const Eigen::Vector3d& l = m.axis_line;
  const Eigen::Vector3d line(
      l.x() / camera.fx(),
      l.y() / camera.fy(),
      l.z() - l.x() * camera.cx() / camera.fx() - l.y() * camera.cy() / camera.fy());
  const double norm = line.head<2>().norm();
  std::array<std::optional<Eigen::Vector2d>, 4> points;
  for (int k = 0; k < 4; ++k) {
    if (m.edge_pixels[k].empty()) continue;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : m.edge_pixels[k]) mean += p;
    mean /= static_cast<double>(m.edge_pixels[k].size());
    points[k] =
        norm > 0
            ? Eigen::Vector2d(mean - line.dot(mean.homogeneous()) / (norm * norm) * line.head<2>())
            : mean;
  }
  return points;
}

double PenImageMotion::MeanRow(const PenImageMeasurement& m) {
  double sum = 0;
  int count = 0;
  for (const auto& pixels : m.edge_pixels) {
    for (const Eigen::Vector2d& p : pixels) sum += p.y(), ++count;
  }
  return count > 0 ? sum / count : m.seed.origin.y();
}

void PenImageMotion::Observe(const PenImageMeasurement& measurement,
                             const Camera& camera,
                             double seen_s,
                             double max_gap_s) {
  if (!history_.empty() &&
      (seen_s <= history_.back().seen_s || seen_s - history_.back().seen_s > max_gap_s)) {
    history_.clear();
  }
  history_.push_back({seen_s, EdgePoints(measurement, camera)});
  while (history_.size() > kObservations) history_.pop_front();
}

std::vector<std::pair<double, Eigen::Vector2d>> PenImageMotion::CommonPoints(int edge) const {
  std::vector<std::pair<double, Eigen::Vector2d>> points;
  for (const Observation& o : history_) points.emplace_back(o.seen_s, Eigen::Vector2d::Zero());
  int common = 0;
  for (int k = 0; k < 4; ++k) {
    if (edge >= 0 && k != edge) continue;
    const bool everywhere =
        std::all_of(history_.begin(), history_.end(), [k](const Observation& o) {
          return o.edges[k].has_value();
        });
    if (!everywhere) continue;
    for (size_t i = 0; i < history_.size(); ++i) points[i].second += *history_[i].edges[k];
    ++common;
  }
  if (common == 0) return {};
  for (auto& [time_s, point] : points) point /= common;
  return points;
}

namespace {

// How far the points (time, point; oldest first) move from one time to another: along the
// parabola through the last three where both times lie between the second last and half a step
// past the last, else along the line through the last two; zero with fewer than two points.
// On rendered handwriting 16 ms early (150 frames), the parabola's half-step extrapolation
// took the tip RMS from 0.41 to 0.34 mm (from 2.0 to 0.64 mm where the tablet's tilt steps in
// whole degrees); further out it throws tips far off.
Eigen::Vector2d PolynomialShift(const std::vector<std::pair<double, Eigen::Vector2d>>& points,
                                double from_s,
                                double to_s) {
  const size_t n = points.size();
  if (n < 2 || from_s == to_s) return Eigen::Vector2d::Zero();
  const double step = points[n - 1].first - points[n - 2].first;
  auto near = [&](double t) {
    return t >= points[n - 2].first - 1e-9 && t <= points[n - 1].first + 0.5 * step;
  };
  const size_t used = n >= 3 && near(from_s) && near(to_s) ? 3 : 2;
  double times[3];
  Eigen::Vector2d values[3];
  for (size_t i = 0; i < used; ++i) std::tie(times[i], values[i]) = points[n - used + i];
  const int count = static_cast<int>(used);
  return PolynomialAt(times, values, count, to_s) - PolynomialAt(times, values, count, from_s);
}

}  // namespace

Eigen::Vector2d PenImageMotion::Shift(double from_s, double to_s) const {
  return PolynomialShift(CommonPoints(), from_s, to_s);
}

Eigen::Vector2d PenImageMotion::EdgeShift(int edge, double from_s, double to_s) const {
  const std::vector<std::pair<double, Eigen::Vector2d>> own = CommonPoints(edge);
  return own.empty() ? Shift(from_s, to_s) : PolynomialShift(own, from_s, to_s);
}

Eigen::Vector2d PenImageMotion::velocity_px_s() const {
  if (history_.size() < 2) return Eigen::Vector2d::Zero();
  const double t = history_.back().seen_s;
  const double dt = 1e-3;
  return (Shift(t - dt, t + dt)) / (2 * dt);
}

double PenImageMotion::DistanceTo(const PenImageMeasurement& measurement,
                                  const Camera& camera) const {
  if (history_.empty()) return 1e300;
  const std::array<std::optional<Eigen::Vector2d>, 4> edges = EdgePoints(measurement, camera);
  double sum = 0;
  int common = 0;
  for (int k = 0; k < 4; ++k) {
    if (!edges[k] || !history_.back().edges[k]) continue;
    sum += (*edges[k] - *history_.back().edges[k]).norm();
    ++common;
  }
  return common > 0 ? sum / common : 1e300;
}

PenImageMeasurement ShiftMeasurement(
    const PenImageMeasurement& m,
    const Camera& camera,
    const std::function<Eigen::Vector2d(int edge, double row)>& shift) {
  PenImageMeasurement shifted = m;
  for (int k = 0; k < 4; ++k) {
    for (Eigen::Vector2d& p : shifted.edge_pixels[k]) p += shift(k, p.y());
  }
  // The axis line in ideal pixels (x = (u - cx) / fx, y = (v - cy) / fy) through the outermost
  // crossings after their shifts, back to normalised coordinates with its sign kept.
  const std::array<std::optional<Eigen::Vector2d>, 4> crossings =
      PenImageMotion::EdgePoints(m, camera);
  int first = -1, last = -1;
  for (int k = 0; k < 4; ++k) {
    if (!crossings[k]) continue;
    if (first < 0) first = k;
    last = k;
  }
  if (first < 0) return shifted;
  const Eigen::Vector2d a = *crossings[first] + shift(first, crossings[first]->y());
  const Eigen::Vector2d b = *crossings[last] + shift(last, crossings[last]->y());
  const double fx = camera.fx(), fy = camera.fy();
  constexpr double kMinSpanPx = 10;
  if ((*crossings[last] - *crossings[first]).norm() < kMinSpanPx) {
    // Points x on l·(x, y, 1) = 0 moved by d: l·(x' - d, 1) = 0.
    const Eigen::Vector2d d = 0.5 * (a - *crossings[first] + b - *crossings[last]);
    shifted.axis_line.z() -= m.axis_line.x() * d.x() / fx + m.axis_line.y() * d.y() / fy;
    return shifted;
  }
  const Eigen::Vector3d in_pixels = a.homogeneous().cross(b.homogeneous());
  Eigen::Vector3d line(in_pixels.x() * fx,
                       in_pixels.y() * fy,
                       in_pixels.x() * camera.cx() + in_pixels.y() * camera.cy() + in_pixels.z());
  line /= line.head<2>().norm();
  if (line.head<2>().dot(m.axis_line.head<2>()) < 0) line = -line;
  shifted.axis_line = line;
  return shifted;
}

}  // namespace stereotrack
