#include "stereotrack/pen/pen_time_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "stereotrack/pen/pen_scene.h"
#include "stereotrack/pen/svc_file.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"

namespace stereotrack {
namespace {

// `frames` frames at 30 fps of the pen writing `recording`, the cameras exposing as `timing`
// says; the rig handed back knows nothing of the timing.
std::vector<StereoFrame> Render(const RigTiming& timing,
                                int frames,
                                const std::vector<HandwritingSample>& recording,
                                StereoRig* untimed) {
  StereoRig rig = sim::DefaultStereoRig();
  *untimed = rig;
  rig.set_timing(timing);
  sim::PenSceneOptions options;
  options.seed = 5;
  const sim::PenScene scene(rig, recording, options);
  return sim::RenderStereoSequence(
      rig, [&](double t) { return scene.SceneAt(t); }, 30.0, 0, frames, options.seed);
}

// Four seconds of a real signature (BDALab's tablet recording, ../shared/data), the right
// camera 16 ms late (webcams not triggered together) or 16 ms early: the offset is found within
// 0.45 ms (the 0.3 ms is for 10 s of footage; a mean over 4 s of frames is sqrt(10 / 4)
// times less certain; 10 s measured: README), and the two cameras agree better with it than at
// offset 0, in at least as many frames. (On the built-in loops, whose turns are sharper, the
// estimate is 0.5-0.8 ms off: README, "Camera timing".)
TEST(PenTimeCalibration, FindsTheOffsetFromThePenWriting) {
  const std::string svc = std::string(STEREOTRACK_DATA_DIR) + "/bdalab_handwriting_svc/signal.svc";
  if (!std::filesystem::exists(svc)) GTEST_SKIP() << "no data at " << svc;
  const std::vector<HandwritingSample> signature = ReadSvc(svc);
  for (const double offset : {0.016, -0.016}) {
    RigTiming timing;
    timing.time_offset_s = offset;
    StereoRig rig;
    const std::vector<StereoFrame> frames = Render(timing, 120, signature, &rig);
    const PenTimeCalibrationResult r = CalibratePenTime(rig, sim::PenModel().Description(), frames);
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_NEAR(r.timing.time_offset_s, offset, 0.00045);
    EXPECT_LT(r.offset_sigma_s, 0.0005);
    EXPECT_LT(r.rms_after_mm, r.rms_before_mm);
    EXPECT_GE(r.frames_found, r.frames_before);
    RecordProperty(offset > 0 ? "late_found_ms" : "early_found_ms",
                   std::to_string(1e3 * r.timing.time_offset_s));
  }
}

// A pen that does not move says nothing of the cameras' timing: refused, with why.
TEST(PenTimeCalibration, APenStandingStillIsRefused) {
  std::vector<HandwritingSample> still;
  for (int i = 0; i < 300; ++i) {
    HandwritingSample s;
    s.time_s = i / 100.0;
    s.altitude_deg = 55;
    s.azimuth_deg = 50;
    s.pen_down = true;
    still.push_back(s);
  }
  RigTiming timing;
  timing.time_offset_s = 0.010;
  StereoRig rig;
  const std::vector<StereoFrame> frames = Render(timing, 70, still, &rig);
  const PenTimeCalibrationResult r = CalibratePenTime(rig, sim::PenModel().Description(), frames);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("film the pen writing"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace stereotrack
