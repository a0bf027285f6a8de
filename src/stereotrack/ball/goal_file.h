#pragma once

// goal.yaml (OpenCV FileStorage YAML): keys `goal_from_rig` (4x4, mm), `goal_width_mm`,
// `goal_height_mm`, `ball_diameter_mm`, `arm_pivot_mm` (3-vector in the goal frame),
// `arm_length_mm`, `arm_max_speed_deg_s`, `arm_max_accel_deg_s2`; optional `ball_mass_kg`,
// `ball_drag_coefficient`, `ball_restitution`, `ball_bounce_friction`, `arm_home_deg`
// (defaults: GoalDescription). README shows an example.

#include <string>

#include "stereotrack/ball/goal_description.h"

namespace stereotrack {

// Throws Error naming the file and key for a missing key, a goal_from_rig that is not a rigid
// transform, or values GoalDescription::Check rejects.
GoalDescription ReadGoalFile(const std::string& path);

// Writes all keys, atomically (a failed write leaves an existing file as it was).
void WriteGoalFile(const std::string& path, const GoalDescription& goal);

}  // namespace stereotrack
