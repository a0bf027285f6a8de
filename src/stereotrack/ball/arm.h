#pragma once

// The goalkeeper's arm of goal.yaml: a rod turning in the goal plane about a pivot, limited in
// speed and acceleration. ArmModel answers where it must point and how long it needs;
// ArmSimulator moves it like the real one, for the evaluation's save rate.

#include "stereotrack/ball/goal_description.h"

namespace stereotrack {

class ArmModel {
 public:
  explicit ArmModel(const GoalDescription& goal);

  // The angle (degrees, 0 = +y, 90 = up) that points the rod at a point of the goal plane.
  double AngleTo(double y_mm, double z_mm) const;
  // True if the rod, pointed at the point, blocks a ball centred there.
  bool InReach(double y_mm, double z_mm) const;
  // Shortest time to turn from rest at `from_deg` to rest at `to_deg` (s).
  double TurnTime(double from_deg, double to_deg) const;
  // True if a ball centred at (y, z) touches the rod at angle `angle_deg`.
  bool Blocks(double angle_deg, double y_mm, double z_mm) const;

  double home_deg() const { return goal_.arm_home_deg; }
  const GoalDescription& goal() const { return goal_; }

 private:
  GoalDescription goal_;
};

class ArmSimulator {
 public:
  explicit ArmSimulator(const ArmModel& model);

  // Rest at the home angle.
  void Reset();
  // Turns for dt seconds towards `target_deg`, time-optimally within the limits.
  void Step(double dt, double target_deg);

  double angle_deg() const { return angle_deg_; }
  double speed_deg_s() const { return speed_deg_s_; }

 private:
  ArmModel model_;
  double angle_deg_ = 0;
  double speed_deg_s_ = 0;
};

}  // namespace stereotrack
