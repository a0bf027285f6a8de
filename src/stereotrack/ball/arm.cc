#include "stereotrack/ball/arm.h"

#include <algorithm>
#include <cmath>

namespace stereotrack {
namespace {

// The angle difference to - from wrapped into (-180, 180].
double Wrap(double degrees) {
  double d = std::fmod(degrees + 180.0, 360.0);
  if (d < 0) d += 360.0;
  return d - 180.0;
}

}  // namespace

ArmModel::ArmModel(const GoalDescription& goal) : goal_(goal) {}

double ArmModel::AngleTo(double y_mm, double z_mm) const {
  return std::atan2(z_mm - goal_.arm_pivot_mm.z(), y_mm - goal_.arm_pivot_mm.y()) * 180 / M_PI;
}

bool ArmModel::InReach(double y_mm, double z_mm) const {
  const double distance = std::hypot(y_mm - goal_.arm_pivot_mm.y(), z_mm - goal_.arm_pivot_mm.z());
  return distance <= goal_.arm_length_mm + 0.5 * goal_.ball_diameter_mm;
}

double ArmModel::TurnTime(double from_deg, double to_deg) const {
  const double distance = std::abs(Wrap(to_deg - from_deg));
  const double v = goal_.arm_max_speed_deg_s;
  const double a = goal_.arm_max_accel_deg_s2;
  if (distance <= v * v / a) return 2 * std::sqrt(distance / a);  // triangle profile
  return distance / v + v / a;                                    // trapezoid
}

bool ArmModel::Blocks(double angle_deg, double y_mm, double z_mm) const {
  const double angle = angle_deg * M_PI / 180;
  const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d point(y_mm - goal_.arm_pivot_mm.y(), z_mm - goal_.arm_pivot_mm.z());
  const double along = std::clamp(point.dot(direction), 0.0, goal_.arm_length_mm);
  return (point - along * direction).norm() <= 0.5 * goal_.ball_diameter_mm;
}

ArmSimulator::ArmSimulator(const ArmModel& model) : model_(model) { Reset(); }

void ArmSimulator::Reset() {
  angle_deg_ = model_.home_deg();
  speed_deg_s_ = 0;
}

void ArmSimulator::Step(double dt, double target_deg) {
  const double v_max = model_.goal().arm_max_speed_deg_s;
  const double a_max = model_.goal().arm_max_accel_deg_s2;
  // Small sub-steps of bang-bang control: brake when the stopping distance reaches the target.
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / 0.0005)));
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    const double error = Wrap(target_deg - angle_deg_);
    const double stopping = speed_deg_s_ * speed_deg_s_ / (2 * a_max);
    double desired;
    if (std::abs(error) < 1e-3 && std::abs(speed_deg_s_) < a_max * h) {
      angle_deg_ = target_deg;
      speed_deg_s_ = 0;
      continue;
    }
    if (error * speed_deg_s_ > 0 && stopping >= std::abs(error)) {
      desired = 0;  // brake
    } else {
      desired = error > 0 ? v_max : -v_max;
    }
    // Near the target, the speed that stops exactly there from where this step ends.
    const double ahead = error * speed_deg_s_ > 0 ? std::abs(speed_deg_s_) * h : 0.0;
    const double exact = std::sqrt(2 * a_max * std::max(std::abs(error) - ahead, 0.0));
    if (std::abs(desired) > exact) desired = error > 0 ? exact : -exact;
    const double change = std::clamp(desired - speed_deg_s_, -a_max * h, a_max * h);
    const double previous = speed_deg_s_;
    speed_deg_s_ += change;
    angle_deg_ += 0.5 * (previous + speed_deg_s_) * h;
  }
}

}  // namespace stereotrack
