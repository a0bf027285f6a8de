#include "stereotrack/ball/ball_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

// One shot kicked at 0.1 s that crosses at 0.5 s at (500, 1200) mm, well inside the arm's
// reach; frames every 50 ms. The estimate predicts 10 mm and 3 ms off from 0.2 s on (300 mm off
// at 0.15 s) and commands the arm from `first_command_s` on.
BallEvaluation Score(double first_command_s) {
  TestFolder folder;
  std::ofstream truth(folder / "truth.csv");
  std::ofstream estimate(folder / "estimate.csv");
  truth << "frame,time_s,shot,found,vx_mm_s,cross_y_mm,cross_z_mm,cross_time_s\n";
  estimate << "frame,time_s,found,cross_y_mm,cross_z_mm,cross_time_s,arm_valid,arm_target_deg\n";
  const double target = std::atan2(200.0, 500.0) * 180 / M_PI;
  for (int f = 0; f <= 10; ++f) {
    const double t = 0.05 * f;
    truth << f << "," << t << ",0,1," << (t >= 0.1 ? -20000 : 0) << ",500,1200,0.5\n";
    estimate << f << "," << t << ",1,";
    if (t < 0.149) {
      estimate << ",,,0,\n";
    } else {
      const bool command = t >= first_command_s - 1e-9;
      estimate << (t < 0.199 ? 800 : 510) << ",1200,0.503," << (command ? 1 : 0) << ","
               << (command ? std::to_string(target) : "") << "\n";
    }
  }
  truth.close();
  estimate.close();
  return EvaluateBall(CsvTable::Read(folder / "truth.csv"),
                      CsvTable::Read(folder / "estimate.csv"),
                      GoalDescription());
}

TEST(EvaluateBall, ScoresPredictionsAndTheArm) {
  const BallEvaluation e = Score(0.2);
  ASSERT_EQ(e.shots.size(), 1u);
  const BallShotScore& shot = e.shots[0];
  EXPECT_NEAR(shot.kick_time_s, 0.1, 1e-12);
  EXPECT_TRUE(shot.inside_goal);
  // Horizons 300, 200, 150, 100, 50 ms: predictions from 0.2 s are 10 mm off; at 350 ms before
  // the crossing (0.15 s) there would be 300 mm, but 0.3 s before is 0.2 s.
  ASSERT_EQ(e.horizons.size(), 5u);
  EXPECT_NEAR(shot.point_error_mm[0], 10, 1e-9);
  EXPECT_NEAR(shot.time_error_s[3], 0.003, 1e-9);
  EXPECT_EQ(e.horizons[3].shots, 1);
  EXPECT_DOUBLE_EQ(e.horizons[3].within_20mm, 1.0);
  EXPECT_DOUBLE_EQ(e.horizons[3].time_within_5ms, 1.0);
  // 300 ms before: kicked only 100 ms before that; counted (>= 50 ms).
  EXPECT_EQ(e.horizons[0].shots, 1);
  EXPECT_TRUE(shot.usable_in_time);
  // The arm turns 112 degrees in 0.255 s; commanded from 0.2 s it is there at 0.5 s.
  EXPECT_TRUE(shot.arm_allowed);
  EXPECT_TRUE(shot.saved);
  EXPECT_DOUBLE_EQ(e.SaveRate(), 1.0);
}

TEST(EvaluateBall, LateCommandsMissTheSave) {
  const BallEvaluation e = Score(0.4);
  ASSERT_EQ(e.shots.size(), 1u);
  EXPECT_TRUE(e.shots[0].arm_allowed);
  EXPECT_FALSE(e.shots[0].saved);
  EXPECT_DOUBLE_EQ(e.SaveRate(), 0.0);
}

}  // namespace
}  // namespace stereotrack
