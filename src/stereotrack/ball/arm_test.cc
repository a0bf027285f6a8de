#include "stereotrack/ball/arm.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stereotrack {
namespace {

TEST(Arm, AnglesAndReach) {
  const ArmModel arm{GoalDescription()};  // pivot (0, 0, 1000), 1300 mm
  EXPECT_NEAR(arm.AngleTo(1000, 1000), 0, 1e-9);
  EXPECT_NEAR(arm.AngleTo(0, 2000), 90, 1e-9);
  EXPECT_NEAR(arm.AngleTo(-1000, 0), -135, 1e-9);
  EXPECT_TRUE(arm.InReach(1400, 1000));  // 1300 + ball radius 110
  EXPECT_FALSE(arm.InReach(1420, 1000));
  EXPECT_TRUE(arm.Blocks(0, 800, 1100));  // 100 mm off the rod, ball radius 110
  EXPECT_FALSE(arm.Blocks(0, 800, 1120));
  EXPECT_FALSE(arm.Blocks(180, 800, 1000));  // pointing the other way
}

// The simulated arm needs the time the model promises, both for a short turn (it never gets
// to full speed) and a long one, and stops on the target.
TEST(Arm, SimulatorMatchesTurnTime) {
  const ArmModel arm{GoalDescription()};  // 720 deg/s, 7200 deg/s^2: full speed after 36 deg
  for (double target : {-60.0, 0.0, 90.0, 150.0}) {
    ArmSimulator simulator(arm);
    const double expected = arm.TurnTime(arm.home_deg(), target);
    double t = 0;
    while (std::abs(simulator.angle_deg() - target) > 0.1 && t < 2) {
      simulator.Step(0.001, target);
      t += 0.001;
    }
    EXPECT_NEAR(t, expected, 0.006) << "target " << target;
    for (int i = 0; i < 100; ++i) simulator.Step(0.001, target);
    EXPECT_NEAR(simulator.angle_deg(), target, 0.05);
    EXPECT_NEAR(simulator.speed_deg_s(), 0, 1.0);
  }
  // Turning 180 degrees: 0.1 s up to speed, 0.15 s at speed, 0.1 s braking.
  EXPECT_NEAR(arm.TurnTime(-90, 90), 0.35, 1e-9);
  EXPECT_NEAR(arm.TurnTime(-90, -54), 2 * std::sqrt(36.0 / 7200), 1e-9);
}

}  // namespace
}  // namespace stereotrack
