#include "stereotrack/ball/goal_description.h"

#include <cmath>

#include "stereotrack/util/error.h"

namespace stereotrack {

void GoalDescription::Check(const std::string& source) const {
  THROW_CHECK(goal_width_mm > 0 && goal_height_mm > 0,
              "{}: goal_width_mm and goal_height_mm must be positive",
              source);
  THROW_CHECK(ball_diameter_mm > 0 && ball_mass_kg > 0 && ball_drag_coefficient >= 0,
              "{}: the ball needs a positive ball_diameter_mm and ball_mass_kg and a "
              "non-negative ball_drag_coefficient",
              source);
  THROW_CHECK(ball_restitution >= 0 && ball_restitution <= 1 && ball_bounce_friction >= 0 &&
                  ball_bounce_friction <= 1,
              "{}: ball_restitution and ball_bounce_friction must be within 0..1",
              source);
  THROW_CHECK(arm_length_mm > 0 && arm_max_speed_deg_s > 0 && arm_max_accel_deg_s2 > 0,
              "{}: arm_length_mm, arm_max_speed_deg_s and arm_max_accel_deg_s2 must be positive",
              source);
  THROW_CHECK(std::abs(arm_pivot_mm.x()) < 1e-6,
              "{}: arm_pivot_mm must lie in the goal plane (x = 0), got x = {}",
              source,
              arm_pivot_mm.x());
  const Eigen::Vector3d mouth_in_rig =
      goal_from_rig.Inverse() * Eigen::Vector3d(0, 0, 0.5 * goal_height_mm);
  const Eigen::Vector3d field_in_rig =
      goal_from_rig.Inverse() * Eigen::Vector3d(5000, 0, 0.5 * goal_height_mm);
  THROW_CHECK(field_in_rig.z() > 0 && field_in_rig.z() > mouth_in_rig.z(),
              "{}: goal_from_rig puts the field behind the cameras (a point 5 m in front of the "
              "goal is at depth {:.0f} mm in the rig frame); the cameras must look into the field",
              source,
              field_in_rig.z());
}

double GoalDescription::DragPerMm() const {
  constexpr double kAirDensity = 1.2;  // kg/m^3
  const double radius_m = 0.5e-3 * ball_diameter_mm;
  const double area_m2 = M_PI * radius_m * radius_m;
  return 0.5 * kAirDensity * ball_drag_coefficient * area_m2 / ball_mass_kg / 1000.0;
}

}  // namespace stereotrack
