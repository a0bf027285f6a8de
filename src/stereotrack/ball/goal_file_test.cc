#include "stereotrack/ball/goal_file.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>

#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// A rig 0.5 m behind the goal line, 1.3 m up, looking into the field.
Rigid3d GoalFromRig() {
  Eigen::Matrix3d goal_from_cam;
  goal_from_cam << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // columns: camera x, y, z in the goal frame
  return Rigid3d(goal_from_cam, Eigen::Vector3d(-500, 60, 1300));
}

TEST(GoalFile, RoundTrip) {
  TestFolder folder;
  GoalDescription goal;
  goal.goal_from_rig = GoalFromRig();
  goal.goal_width_mm = 5000;
  goal.arm_pivot_mm = Eigen::Vector3d(0, 200, 900);
  goal.arm_home_deg = 90;
  WriteGoalFile(folder / "goal.yaml", goal);
  const GoalDescription read = ReadGoalFile(folder / "goal.yaml");
  EXPECT_LT((read.goal_from_rig.ToMatrix() - goal.goal_from_rig.ToMatrix()).norm(), 1e-9);
  EXPECT_EQ(read.goal_width_mm, 5000);
  EXPECT_EQ(read.arm_pivot_mm, goal.arm_pivot_mm);
  EXPECT_EQ(read.arm_home_deg, 90);
  // 0.5 * 1.2 kg/m^3 * 0.25 * pi (0.11 m)^2 / 0.43 kg, per mm.
  EXPECT_NEAR(read.DragPerMm(), 1.326e-5, 0.001e-5);
}

// The keys the issue names, and nothing else, make a valid file (the rest default).
TEST(GoalFile, ReadsTheMinimalKeysAndNamesWhatIsWrong) {
  TestFolder folder;
  auto write = [&](const std::string& matrix) {
    std::ofstream(folder / "goal.yaml")
        << "%YAML:1.0\n---\ngoal_from_rig: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n"
           "   data: ["
        << matrix
        << "]\ngoal_width_mm: 7320.\ngoal_height_mm: 2440.\nball_diameter_mm: 220.\n"
           "arm_pivot_mm: [0., 0., 1000.]\narm_length_mm: 1300.\narm_max_speed_deg_s: 720.\n"
           "arm_max_accel_deg_s2: 7200.\n";
  };
  write("0, 0, 1, -500, -1, 0, 0, 0, 0, -1, 0, 1300, 0, 0, 0, 1");
  const GoalDescription goal = ReadGoalFile(folder / "goal.yaml");
  EXPECT_EQ(goal.arm_length_mm, 1300);
  EXPECT_EQ(goal.ball_mass_kg, GoalDescription().ball_mass_kg);
  // Cameras looking away from the field: the goal is behind them.
  write("0, 0, -1, -500, 1, 0, 0, 0, 0, -1, 0, 1300, 0, 0, 0, 1");
  try {
    ReadGoalFile(folder / "goal.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("behind the cameras"), std::string::npos) << e.what();
  }
  // Not a rotation.
  write("2, 0, 1, -500, -1, 0, 0, 0, 0, -1, 0, 1300, 0, 0, 0, 1");
  EXPECT_THROW(ReadGoalFile(folder / "goal.yaml"), Error);
  EXPECT_THROW(ReadGoalFile(folder / "missing.yaml"), Error);
}

}  // namespace
}  // namespace stereotrack
