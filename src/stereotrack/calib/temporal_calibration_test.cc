#include "stereotrack/calib/temporal_calibration.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

// A rig like the pen's: two 1280x720 cameras 60 mm apart, turned in a little.
StereoRig TestRig() {
  const Camera camera(1280, 720, {1000, 1000, 639.5, 359.5, -0.1, 0.02, 0, 0, 0, 0, 0, 0});
  const Rigid3d right_from_left(
      Eigen::AngleAxisd(-0.08, Eigen::Vector3d::UnitY()).toRotationMatrix(),
      Eigen::Vector3d(-60, 0.5, 2));
  return StereoRig(camera, camera, right_from_left.Inverse());
}

// Four points of a body writing loops 320 mm away (a handwriting-like path: loops at about
// 2 Hz, 60 mm/s), filmed at 30 fps for `seconds` by cameras that expose as `truth` says, each
// stamping its frames with the nominal time plus `jitter_s`.
void Film(const StereoRig& rig,
          const RigTiming& truth,
          double seconds,
          double noise_px,
          double jitter_s,
          std::vector<ImageTrack>* left,
          std::vector<ImageTrack>* right) {
  Random random(5);
  auto position = [](int k, double t) {
    return Eigen::Vector3d(20 * std::sin(2 * M_PI * 1.9 * t) + 8 * t + 10 * k,
                           12 * std::sin(2 * M_PI * 2.7 * t + 0.5) - 15 * k,
                           320 + 5 * std::sin(2 * M_PI * 0.7 * t));
  };
  left->assign(4, {});
  right->assign(4, {});
  const int height = rig.image_size().height;
  for (int frame = 0; frame < seconds * 30; ++frame) {
    const double nominal = frame / 30.0;
    for (int side = 0; side < 2; ++side) {
      const RigSide rig_side = side == 0 ? RigSide::kLeft : RigSide::kRight;
      const Rigid3d cam_from_rig = side == 0 ? Rigid3d() : rig.right_from_left();
      const double stamp = nominal + jitter_s * random.Gaussian();
      for (int k = 0; k < 4; ++k) {
        // The row the point is seen in sets its time: iterate time and row together.
        double t = nominal + truth.Offset(rig_side, nominal);
        Eigen::Vector2d pixel;
        for (int pass = 0; pass < 4; ++pass) {
          pixel = rig.camera(rig_side).Project(cam_from_rig * position(k, t));
          t = truth.RowTime(rig_side, nominal, pixel.y(), height);
        }
        ImageTrack& track = (side == 0 ? *left : *right)[k];
        track.stamp_s.push_back(stamp);
        track.pixel.push_back(pixel +
                              noise_px * Eigen::Vector2d(random.Gaussian(), random.Gaussian()));
      }
    }
  }
}

TEST(TemporalCalibration, FindsAnyOffsetUpToAFramePeriodWithinAThirdOfAMillisecond) {
  const StereoRig rig = TestRig();
  for (double offset : {-0.0131, 0.0, 0.0083, 0.0167, 0.0329}) {
    RigTiming truth;
    truth.time_offset_s = offset;
    std::vector<ImageTrack> left, right;
    Film(rig, truth, 10, 0.05, 0, &left, &right);
    const TemporalCalibrationResult r = CalibrateTime(rig, left, right);
    ASSERT_TRUE(r.success) << offset << ": " << r.message;
    EXPECT_NEAR(r.timing.time_offset_s, offset, 0.0003) << offset;
    EXPECT_LT(r.offset_sigma_s, 0.0003);
    EXPECT_LT(r.rms_after_px, 0.2);
    if (offset != 0) {
      EXPECT_GT(r.rms_before_px, 3 * r.rms_after_px);
    }
    RecordProperty(fmt::format("offset_{:.4f}", offset),
                   fmt::format("{:.5f} +- {:.5f} s, RMS {:.3f} -> {:.3f} px",
                               r.timing.time_offset_s,
                               r.offset_sigma_s,
                               r.rms_before_px,
                               r.rms_after_px));
  }
}

TEST(TemporalCalibration, FindsTheReadoutOfRollingShuttersWithinTenPercent) {
  const StereoRig rig = TestRig();
  RigTiming truth;
  truth.time_offset_s = 0.0121;
  truth.readout_left_s = truth.readout_right_s = 0.025;
  std::vector<ImageTrack> left, right;
  Film(rig, truth, 10, 0.05, 0, &left, &right);
  TemporalCalibrationOptions options;
  options.rolling = true;
  const TemporalCalibrationResult r = CalibrateTime(rig, left, right, options);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.timing.time_offset_s, 0.0121, 0.0003);
  EXPECT_NEAR(r.timing.readout_left_s, 0.025, 0.0025);
  EXPECT_GT(r.readout_sigma_s, 0);
}

// A right clock 300 ppm fast whose driver reports nominal times: over 20 s the offset grows by
// 6 ms, which one constant offset cannot follow.
TEST(TemporalCalibration, FollowsAnOffsetThatGrowsWithADriftingClock) {
  const StereoRig rig = TestRig();
  RigTiming truth;
  truth.time_offset_s = 0.008;
  truth.clock_drift_ppm = 300;
  std::vector<ImageTrack> left, right;
  Film(rig, truth, 20, 0.05, 0, &left, &right);
  TemporalCalibrationOptions options;
  options.drift = true;
  const TemporalCalibrationResult r = CalibrateTime(rig, left, right, options);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.timing.time_offset_s, 0.008, 0.0003);
  EXPECT_NEAR(r.timing.clock_drift_ppm, 300, 15);
  EXPECT_GT(r.drift_sigma_ppm, 0);
  EXPECT_LT(r.drift_sigma_ppm, 15);
  EXPECT_LT(r.rms_after_px, 0.2);
  // One constant offset: the footage's middle (8 + 3 ms), off by 3 ms at either end.
  const TemporalCalibrationResult constant = CalibrateTime(rig, left, right);
  ASSERT_TRUE(constant.success) << constant.message;
  EXPECT_NEAR(constant.timing.time_offset_s, 0.011, 0.001);
  EXPECT_GT(constant.rms_after_px, 2 * r.rms_after_px);
  RecordProperty("drift",
                 fmt::format("{:.5f} s + {:.1f} +- {:.1f} ppm, RMS {:.3f} px; constant {:.5f} s, "
                             "RMS {:.3f} px",
                             r.timing.time_offset_s,
                             r.timing.clock_drift_ppm,
                             r.drift_sigma_ppm,
                             r.rms_after_px,
                             constant.timing.time_offset_s,
                             constant.rms_after_px));
}

TEST(TemporalCalibration, RefusesFootageThatCannotDetermineTheOffset) {
  const StereoRig rig = TestRig();
  // Too short: a handful of frames.
  std::vector<ImageTrack> left, right;
  Film(rig, RigTiming(), 0.1, 0.05, 0, &left, &right);
  TemporalCalibrationResult r = CalibrateTime(rig, left, right);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("too few"), std::string::npos) << r.message;
  // Still: the points never move.
  Film(rig, RigTiming(), 3, 0.05, 0, &left, &right);
  for (std::vector<ImageTrack>* tracks : {&left, &right}) {
    for (ImageTrack& track : *tracks) {
      for (Eigen::Vector2d& p : track.pixel) p = track.pixel.front();
    }
  }
  r = CalibrateTime(rig, left, right);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("too little motion"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace stereotrack
