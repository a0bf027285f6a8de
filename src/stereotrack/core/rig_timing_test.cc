#include "stereotrack/core/rig_timing.h"

#include <gtest/gtest.h>

#include "stereotrack/core/frame.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

TEST(RigTiming, RowTimesFollowTheLineDelayModel) {
  RigTiming timing;
  EXPECT_TRUE(timing.Synchronised());
  EXPECT_EQ(timing.RowTime(RigSide::kRight, 2.0, 700, 720), 2.0);
  timing.time_offset_s = 0.013;
  timing.readout_left_s = 0.025;
  timing.readout_right_s = 0.020;
  EXPECT_FALSE(timing.Synchronised());
  // Row v of a frame stamped t: t + offset + v * readout / height.
  EXPECT_DOUBLE_EQ(timing.RowTime(RigSide::kLeft, 1.0, 0, 720), 1.0);
  EXPECT_DOUBLE_EQ(timing.RowTime(RigSide::kLeft, 1.0, 360, 720), 1.0125);
  EXPECT_DOUBLE_EQ(timing.RowTime(RigSide::kRight, 1.0, 0, 720), 1.013);
  EXPECT_DOUBLE_EQ(timing.RowTime(RigSide::kRight, 1.0, 720, 720), 1.033);
}

TEST(RigTiming, ADriftingClockGrowsTheOffsetWithTheStamps) {
  RigTiming timing;
  timing.clock_drift_ppm = 100;
  EXPECT_FALSE(timing.Synchronised());
  EXPECT_TRUE(timing.ExposesAtStamp(RigSide::kLeft));
  EXPECT_FALSE(timing.ExposesAtStamp(RigSide::kRight));
  timing.time_offset_s = 0.013;
  // 100 ppm: 1 ms more offset after 10 s of stamps; the left camera keeps its stamps.
  EXPECT_DOUBLE_EQ(timing.RowTime(RigSide::kRight, 0.0, 0, 720), 0.013);
  EXPECT_DOUBLE_EQ(timing.RowTime(RigSide::kRight, 10.0, 0, 720), 10.014);
  EXPECT_DOUBLE_EQ(timing.RowTime(RigSide::kLeft, 10.0, 0, 720), 10.0);
  timing.clock_drift_ppm = 2e4;
  EXPECT_THROW(timing.Check("rig.yaml"), Error);
}

TEST(RigTiming, OutOfRangeValuesNameTheSourceAndTheKey) {
  RigTiming timing;
  timing.readout_right_s = -0.001;
  try {
    timing.Check("rig.yaml");
    FAIL() << "a negative readout passed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rig.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("readout_right_s"), std::string::npos);
  }
  timing.readout_right_s = 0;
  timing.time_offset_s = 1.5;
  EXPECT_THROW(timing.Check("rig.yaml"), Error);
}

TEST(StereoFrame, EachCameraKeepsItsOwnStamp) {
  StereoFrame frame;
  frame.time_s = 0.5;
  EXPECT_EQ(frame.Stamp(RigSide::kRight), 0.5);
  EXPECT_TRUE(frame.SeenTogether(RigTiming()));
  frame.right_time_s = 0.512;
  EXPECT_EQ(frame.Stamp(RigSide::kLeft), 0.5);
  EXPECT_EQ(frame.Stamp(RigSide::kRight), 0.512);
  EXPECT_FALSE(frame.SeenTogether(RigTiming()));
}

}  // namespace
}  // namespace stereotrack
