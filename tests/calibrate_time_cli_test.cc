// stereotrack calibrate-time end to end: a ball run whose right camera is 6 ms late (its
// timestamps jittering by 0.2 ms), its offset found from the footage alone, and the ball tracked
// with the calibrated rig (which a rig without the timing cannot do at all); the same for the
// pen writing; a waved board's offset and readouts, a drifting clock's offset and drift, and
// `calibrate --time`'s rig and timing from one video of it; footage that cannot say is refused
// and nothing is written.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_binary.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

TEST(CalibrateTimeCli, FindsTheOffsetOfABallRunAndTheTrackerUsesIt) {
  TestFolder folder;
  const std::string scene = folder / "shots";
  ASSERT_EQ(RunStereotrack("simulate ball --shots 3 --seed 33 --time-offset-s 0.006 "
                           "--timestamp-jitter-s 0.0002 --out " +
                           scene)
                .exit_code,
            0);
  const RunResult r = RunStereotrack("calibrate-time --input " + scene + " --out " +
                                     (folder / "rig.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["time_offset_s"].get<double>(), 0.006, 0.0003) << r.out;
  EXPECT_LT(j["time_offset_sigma_s"].get<double>(), 0.0003);
  EXPECT_LT(j["epipolar_rms_after_px"].get<double>(),
            0.5 * j["epipolar_rms_before_px"].get<double>());
  // The written rig is the input's with the timing keys.
  const StereoRig calibrated = ReadRig(folder / "rig.yaml");
  EXPECT_NEAR(calibrated.timing().time_offset_s, 0.006, 0.0003);
  EXPECT_NEAR(calibrated.BaselineMm(), ReadRig(scene + "/rig.yaml").BaselineMm(), 1e-9);
  // The ball tracked with it: every shot predicted 100 ms ahead, within 10 cm. (Not within the
  // 2 cm a synchronised rig gets: README "Camera timing" says what a tenth of a millisecond
  // costs at 8 m.)
  const RunResult tracked =
      RunStereotrack("ball --input " + scene + " --rig " + (folder / "rig.yaml") + " --out " +
                     (folder / "balls.csv") + " --json");
  ASSERT_EQ(tracked.exit_code, 0) << tracked.err;
  const RunResult scored = RunStereotrack("eval --truth " + scene + "/truth.csv --estimate " +
                                          (folder / "balls.csv") + " --json");
  ASSERT_EQ(scored.exit_code, 0) << scored.err;
  const nlohmann::json eval = nlohmann::json::parse(scored.out);
  EXPECT_EQ(eval["ball"]["shots"].get<int>(), 3) << scored.out;
  bool seen = false;
  for (const nlohmann::json& h : eval["ball"]["horizons"]) {
    if (std::abs(h["before_crossing_s"].get<double>() - 0.1) > 1e-9) continue;
    seen = true;
    EXPECT_EQ(h["predicted"].get<int>(), 3) << h.dump();
    EXPECT_LT(h["point_p95_mm"].get<double>(), 100) << h.dump();
  }
  EXPECT_TRUE(seen);
}

// The pen writing (four seconds of a real signature), the right camera 16 ms late: the scene's
// pen.yaml is used, the offset found (the library's test measures how well; this one the
// command), and the pen tracked with the written rig in more frames than without it.
TEST(CalibrateTimeCli, FindsTheOffsetOfThePenWritingAndThePenUsesIt) {
  TestFolder folder;
  const std::string scene = folder / "writing";
  const std::string svc = std::string(STEREOTRACK_DATA_DIR) + "/bdalab_handwriting_svc/signal.svc";
  if (!fs::exists(svc)) GTEST_SKIP() << "no data at " << svc;
  ASSERT_EQ(RunStereotrack("simulate pen --trajectory " + svc +
                           " --frames 120 --seed 2 --time-offset-s 0.016 --out " + scene)
                .exit_code,
            0);
  const RunResult r = RunStereotrack("calibrate-time --pipeline pen --input " + scene + " --out " +
                                     (folder / "rig.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["time_offset_s"].get<double>(), 0.016, 0.00045) << r.out;
  EXPECT_LT(j["disagreement_rms_after_mm"].get<double>(),
            j["disagreement_rms_before_mm"].get<double>());
  EXPECT_GT(j["found_after"].get<int>(), j["found_before"].get<int>());
  EXPECT_NEAR(
      ReadRig(folder / "rig.yaml").timing().time_offset_s, j["time_offset_s"].get<double>(), 1e-9);
  const RunResult untimed =
      RunStereotrack("pen --input " + scene + " --out " + (folder / "untimed.csv") + " --json");
  const RunResult timed =
      RunStereotrack("pen --input " + scene + " --rig " + (folder / "rig.yaml") + " --out " +
                     (folder / "timed.csv") + " --json");
  ASSERT_EQ(untimed.exit_code, 0) << untimed.err;
  ASSERT_EQ(timed.exit_code, 0) << timed.err;
  EXPECT_GT(nlohmann::json::parse(timed.out)["found"].get<int>(),
            nlohmann::json::parse(untimed.out)["found"].get<int>());
}

// A board waved for three seconds in front of a rig whose right camera exposes 21 ms before
// the left, the two reading out in 18 and 12 ms, the stamps jittering by 0.3 ms: the offset and
// each readout found from the footage alone, within the 0.3 ms and 10 % (measured here:
// README "Camera timing").
TEST(CalibrateTimeCli, FindsTheOffsetAndReadoutsOfAWavedBoard) {
  TestFolder folder;
  const std::string scene = folder / "waved";
  ASSERT_EQ(RunStereotrack("simulate calibration --wave-s 0.7 --frames 90 --seed 4 "
                           "--time-offset-s -0.021 --readout-left-s 0.018 --readout-right-s 0.012 "
                           "--timestamp-jitter-s 0.0003 --out " +
                           scene)
                .exit_code,
            0);
  const RunResult r = RunStereotrack("calibrate-time --pipeline board --rolling --input " + scene +
                                     " --out " + (folder / "rig.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["time_offset_s"].get<double>(), -0.021, 0.0003) << r.out;
  EXPECT_NEAR(j["readout_left_s"].get<double>(), 0.018, 0.0018) << r.out;
  EXPECT_NEAR(j["readout_right_s"].get<double>(), 0.012, 0.0012) << r.out;
  EXPECT_LT(j["epipolar_rms_after_px"].get<double>(),
            0.5 * j["epipolar_rms_before_px"].get<double>());
  const RigTiming written = ReadRig(folder / "rig.yaml").timing();
  EXPECT_NEAR(written.readout_left_s, j["readout_left_s"].get<double>(), 1e-9);
  EXPECT_NEAR(written.readout_right_s, j["readout_right_s"].get<double>(), 1e-9);
}

// A right clock 800 ppm fast whose driver reports nominal times: over the five seconds the
// offset grows from 8 to 12 ms. --drift follows it; one constant offset lands in the middle.
TEST(CalibrateTimeCli, FindsTheDriftOfAClockThatRunsFast) {
  TestFolder folder;
  const std::string scene = folder / "waved";
  ASSERT_EQ(RunStereotrack("simulate calibration --wave-s 0.7 --frames 150 --seed 4 "
                           "--time-offset-s 0.008 --clock-drift-ppm 800 --out " +
                           scene)
                .exit_code,
            0);
  const RunResult r = RunStereotrack("calibrate-time --pipeline board --drift --input " + scene +
                                     " --out " + (folder / "rig.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["time_offset_s"].get<double>(), 0.008, 0.0003) << r.out;
  EXPECT_NEAR(j["clock_drift_ppm"].get<double>(), 800, 80) << r.out;
  EXPECT_GT(j["clock_drift_sigma_ppm"].get<double>(), 0) << r.out;
  const RigTiming written = ReadRig(folder / "rig.yaml").timing();
  EXPECT_NEAR(written.clock_drift_ppm, j["clock_drift_ppm"].get<double>(), 1e-9);
  EXPECT_NE(RunStereotrack("rig " + (folder / "rig.yaml")).out.find("clock drift"),
            std::string::npos);
  const RunResult constant = RunStereotrack("calibrate-time --pipeline board --input " + scene +
                                            " --out " + (folder / "constant.yaml") + " --json");
  ASSERT_EQ(constant.exit_code, 0) << constant.err;
  const nlohmann::json c = nlohmann::json::parse(constant.out);
  EXPECT_GT(std::abs(c["time_offset_s"].get<double>() - 0.008), 0.001) << constant.out;
  EXPECT_GT(c["epipolar_rms_after_px"].get<double>(), 2 * j["epipolar_rms_after_px"].get<double>());
  // The pen's calibration tracks under one offset per trial: it keeps a rig's drift, finds none.
  const RunResult pen = RunStereotrack("calibrate-time --pipeline pen --drift --input " + scene +
                                       " --out " + (folder / "pen.yaml"));
  EXPECT_EQ(pen.exit_code, 2) << pen.err;
  EXPECT_NE(pen.err.find("--drift is for --pipeline ball or board"), std::string::npos) << pen.err;
  EXPECT_FALSE(fs::exists(folder / "pen.yaml"));
}

double RotationBetweenDeg(const StereoRig& a, const StereoRig& b) {
  return a.left_from_right().rotation.angularDistance(b.left_from_right().rotation) * 180 / M_PI;
}

// `calibrate --time` on a four-second video of a waved board whose right camera exposes 14 ms
// after the left, both reading out in 20 ms, the stamps jittering by 0.3 ms: the rig and its
// timing from the one video. The same frames calibrated as photographs (every tenth) are what
// a user got before: the board's motion over the offset and the rows taken for one instant
// (measured here: rotation 0.88 deg, baseline 8.3 mm, fx 31 px off; with --time 0.05 deg,
// 0.48 mm, 0.6 px).
TEST(CalibrateTimeCli, CalibrateTimeGivesARigAndItsTimingFromAVideoOfAWavedBoard) {
  TestFolder folder;
  const std::string scene = folder / "waved";
  ASSERT_EQ(RunStereotrack("simulate calibration --wave-s 0.5 --frames 120 --seed 5 "
                           "--time-offset-s 0.014 --readout-s 0.02 --timestamp-jitter-s 0.0003 "
                           "--out " +
                           scene)
                .exit_code,
            0);
  const RunResult r =
      RunStereotrack("calibrate --left " + scene + "/left --right " + scene +
                     "/right --time --rolling --json --out " + (folder / "rig.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json timing = nlohmann::json::parse(r.out)["timing"];
  EXPECT_NEAR(timing["time_offset_s"].get<double>(), 0.014, 0.0003) << r.out;
  EXPECT_NEAR(timing["readout_left_s"].get<double>(), 0.020, 0.002) << r.out;
  EXPECT_NEAR(timing["readout_right_s"].get<double>(), 0.020, 0.002) << r.out;
  const StereoRig truth = ReadRig(scene + "/rig.yaml");
  const StereoRig calibrated = ReadRig(folder / "rig.yaml");
  EXPECT_NEAR(calibrated.timing().time_offset_s, timing["time_offset_s"].get<double>(), 1e-9);
  const RunResult plain = RunStereotrack("calibrate --left '" + scene + "/left/*0.png' --right '" +
                                         scene + "/right/*0.png' --out " + (folder / "plain.yaml"));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const StereoRig photos = ReadRig(folder / "plain.yaml");
  auto baseline_error = [&truth](const StereoRig& rig) {
    return (rig.left_from_right().translation - truth.left_from_right().translation).norm();
  };
  EXPECT_LT(RotationBetweenDeg(calibrated, truth), 0.15);
  EXPECT_LT(baseline_error(calibrated), 1.0);
  EXPECT_LT(std::abs(calibrated.left().fx() - truth.left().fx()), 2.0);
  EXPECT_LT(std::abs(calibrated.right().fx() - truth.right().fx()), 2.0);
  EXPECT_GT(RotationBetweenDeg(photos, truth), 4 * RotationBetweenDeg(calibrated, truth));
  EXPECT_GT(baseline_error(photos), 4 * baseline_error(calibrated));
  EXPECT_GT(timing["rotation_change_deg"].get<double>(), 0.1) << r.out;
}

TEST(CalibrateTimeCli, CalibrateTimeRefusesWhatItCannotDo) {
  TestFolder folder;
  RunResult r = RunStereotrack("calibrate --images x --time");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("calibrate --time: give the video's two cameras as --left SRC --right SRC"),
            std::string::npos)
      << r.err;
  r = RunStereotrack("calibrate --left a --right b --rolling");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--rolling goes with --time"), std::string::npos) << r.err;
  // A board held all but still: the offset cannot be seen, and nothing is written.
  const std::string still = folder / "board";
  ASSERT_EQ(RunStereotrack("simulate calibration --wave-s 1000 --frames 20 --time-offset-s 0.01 "
                           "--out " +
                           still)
                .exit_code,
            0);
  r = RunStereotrack("calibrate --left " + still + "/left --right " + still +
                     "/right --time --out " + (folder / "rig.yaml"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the time offset: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("found in 20 left and 20 right of 20 frames"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rig.yaml not written"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder / "rig.yaml"));
}

TEST(CalibrateTimeCli, FootageThatCannotSayIsRefusedAndNothingIsWritten) {
  TestFolder folder;
  const std::string scene = folder / "still";
  // The ball only lies on its spot: nothing moves.
  ASSERT_EQ(
      RunStereotrack("simulate ball --shots 1 --rest-s 5 --frames 20 --out " + scene).exit_code, 0);
  RunResult r =
      RunStereotrack("calibrate-time --input " + scene + " --out " + (folder / "rig.yaml"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("too few"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not written"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder / "rig.yaml"));
  // No board in it.
  r = RunStereotrack("calibrate-time --input " + scene + " --pipeline board --out " +
                     (folder / "rig.yaml"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("found in 0 left and 0 right of 20 frames"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder / "rig.yaml"));
  // A board held all but still: neither the readout nor the offset can be seen.
  const std::string still = folder / "board";
  ASSERT_EQ(RunStereotrack("simulate calibration --wave-s 1000 --frames 20 --time-offset-s 0.01 "
                           "--readout-s 0.02 --out " +
                           still)
                .exit_code,
            0);
  r = RunStereotrack("calibrate-time --input " + still + " --pipeline board --rolling --out " +
                     (folder / "rig.yaml"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("readout is not determined"), std::string::npos) << r.err;
  r = RunStereotrack("calibrate-time --input " + still + " --pipeline board --out " +
                     (folder / "rig.yaml"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("too little motion"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder / "rig.yaml"));
  EXPECT_EQ(RunStereotrack("calibrate-time --input " + scene).exit_code, 2);  // no --out
}

}  // namespace
}  // namespace stereotrack
