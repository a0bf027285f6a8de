// The ball issue's figures on 40 simulated shots (seed 31, 15..30 m/s from 6..11 m, default
// realism): `simulate ball`, `ball`, `eval` end to end. README's table has the same figures on
// 200 shots (scripts/ball-eval). Label `long` (about 5 minutes on 2 cores).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_binary.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

TEST(BallLong, FortyShotsMeetTheIssuesFigures) {
  TestFolder folder;
  const std::string scene = folder / "scene";
  const RunResult simulated =
      RunStereotrack("simulate ball --shots 40 --seed 31 --rest-s 0.1 --gap-s 0.15 --out " + scene);
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  const std::string csv = folder / "balls.csv";
  const RunResult tracked = RunStereotrack("ball --input " + scene + " --out " + csv);
  ASSERT_EQ(tracked.exit_code, 0) << tracked.err;
  const RunResult scored =
      RunStereotrack("eval --truth " + scene + "/truth.csv --estimate " + csv + " --json");
  ASSERT_EQ(scored.exit_code, 0) << scored.err;
  const nlohmann::json summary = nlohmann::json::parse(scored.out);
  const nlohmann::json& ball = summary["ball"];
  ASSERT_EQ(ball["shots"].get<int>(), 40);
  EXPECT_EQ(summary["false_detections"].get<int>(), 0);
  for (const nlohmann::json& h : ball["horizons"]) {
    const double before = h["before_crossing_s"].get<double>();
    if (before == 0.1) {
      EXPECT_GE(h["within_20mm"].get<double>(), 0.95) << h.dump();
      EXPECT_GE(h["time_within_5ms"].get<double>(), 0.95) << h.dump();
    }
    if (before == 0.2) {
      EXPECT_GE(h["within_50mm"].get<double>(), 0.95) << h.dump();
    }
  }
  EXPECT_GE(ball["usable_share"].get<double>(), 0.95);
  ASSERT_GT(ball["arm_allowed"].get<int>(), 0);
  EXPECT_GE(ball["save_rate"].get<double>(), 0.98);
}

}  // namespace
}  // namespace stereotrack
