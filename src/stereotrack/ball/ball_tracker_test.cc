// The ball pipeline on one rendered shot (default realism of `stereotrack simulate ball`): the
// default method's prediction figures, three lost frames, and the baseline beside it.

#include "stereotrack/ball/ball_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "stereotrack/ball/ball_pipeline.h"
#include "stereotrack/ball/ball_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"

namespace stereotrack {
namespace {

struct Shot {
  StereoRig rig = sim::ZedLikeRig();
  std::unique_ptr<sim::BallScene> scene;
  GoalDescription goal;
  std::vector<StereoFrame> frames;  ///< The shot, then one frame with no ball.
};

// One shot of seed 4 (kicked 8.6 m out at 24 m/s), the cameras exposing as `timing` says.
std::unique_ptr<Shot> RenderShot(const RigTiming& timing) {
  auto s = std::make_unique<Shot>();
  s->rig.set_timing(timing);
  sim::BallSceneOptions options;
  options.shots = 1;
  options.seed = 4;
  options.rest_s = 0.15;
  options.gap_s = 0.05;
  s->scene = std::make_unique<sim::BallScene>(options, s->rig);
  s->goal.goal_from_rig = s->scene->GoalFromRig();
  const int frames = static_cast<int>(s->scene->Duration() * 60) + 2;
  s->frames = sim::RenderStereoSequence(
      s->rig, [&](double t) { return s->scene->SceneAt(t); }, 60.0, 0, frames, options.seed);
  return s;
}

// The shot with synchronised global shutters, rendered once per test process.
const Shot& RenderedShot() {
  static const std::unique_ptr<Shot> shot = RenderShot(RigTiming());
  return *shot;
}

struct BallRun {
  std::vector<BallResult> results;
  int first_track_frame = -1;
  int tracks = 0;
};

BallRun RunMethod(const std::string& method,
                  const std::vector<StereoFrame>& frames,
                  const Shot& shot,
                  const std::optional<StereoRig>& rig = std::nullopt) {
  std::unique_ptr<BallPipeline> pipeline =
      CreateBallPipeline(method, rig.value_or(shot.rig), shot.goal);
  BallRun run;
  int last_track = -1;
  for (const StereoFrame& frame : frames) {
    run.results.push_back(pipeline->Process(frame));
    const BallResult& r = run.results.back();
    if (r.tracking && run.first_track_frame < 0) run.first_track_frame = r.frame;
    if (r.tracking && r.track != last_track) ++run.tracks, last_track = r.track;
  }
  return run;
}

// The latest prediction at `before_s` before the true crossing.
const BallResult* LatestBefore(const BallRun& run, const sim::Shot& truth, double before_s) {
  const BallResult* latest = nullptr;
  for (const BallResult& r : run.results) {
    if (r.time_s > truth.kick_time_s + truth.cross_time_s - before_s + 1e-9) break;
    if (r.crossing) latest = &r;
  }
  return latest;
}

// The latest predictions 150 and 100 ms before the crossing: within 2 cm and 5 ms of it.
void ExpectCrossingPredicted(const BallRun& run, const sim::Shot& truth) {
  const double cross_time = truth.kick_time_s + truth.cross_time_s;
  for (double before : {0.15, 0.1}) {
    const BallResult* r = LatestBefore(run, truth, before);
    ASSERT_NE(r, nullptr) << before;
    EXPECT_LT(std::hypot(r->cross_y_mm - truth.cross.y(), r->cross_z_mm - truth.cross.z()), 20)
        << before;
    EXPECT_LT(std::abs(r->cross_time_s - cross_time), 0.005) << before;
    EXPECT_TRUE(r->arm.valid);
  }
}

TEST(BallTracker, PredictsTheCrossingOfARenderedShot) {
  const Shot& shot = RenderedShot();
  const sim::Shot& truth = shot.scene->shots()[0];
  const BallRun run = RunMethod("default", shot.frames, shot);
  // Tracked within 5 frames of the kick (three to see it move), never before it.
  const int kick_frame = static_cast<int>(std::ceil(truth.kick_time_s * 60));
  EXPECT_GE(run.first_track_frame, kick_frame);
  EXPECT_LE(run.first_track_frame, kick_frame + 5);
  EXPECT_EQ(run.tracks, 1);
  ExpectCrossingPredicted(run, truth);
  const double cross_time = truth.kick_time_s + truth.cross_time_s;
  // Measured positions against the truth at each frame's time.
  int measured = 0;
  for (const BallResult& r : run.results) {
    if (!r.found) continue;
    ++measured;
    const sim::BallState state = shot.scene->StateAt(r.time_s);
    EXPECT_LT((r.measured_mm - state.position).norm(), 0.02 * state.position.x() + 20)
        << "frame " << r.frame;
  }
  EXPECT_GE(measured, 15);
  // The resting ball, and the frame after the shot, command nothing.
  for (const BallResult& r : run.results) {
    if (r.time_s < truth.kick_time_s || r.time_s > cross_time) {
      EXPECT_FALSE(r.arm.valid) << "frame " << r.frame;
    }
  }
}

// Three frames in mid-flight without the ball (an occlusion): the track goes on through them on
// its prediction and picks the ball up again where it is.
TEST(BallTracker, SurvivesThreeLostFrames) {
  const Shot& shot = RenderedShot();
  const sim::Shot& truth = shot.scene->shots()[0];
  std::vector<StereoFrame> frames = shot.frames;
  const int kick_frame = static_cast<int>(std::ceil(truth.kick_time_s * 60));
  const int hidden = kick_frame + 12;
  for (int f = hidden; f < hidden + 3; ++f) {
    frames[f].left = shot.frames.back().left.clone();  // no ball in it
    frames[f].right = shot.frames.back().right.clone();
  }
  const BallRun run = RunMethod("default", frames, shot);
  EXPECT_EQ(run.tracks, 1);
  for (int f = hidden; f < hidden + 3; ++f) {
    const BallResult& r = run.results[f];
    EXPECT_FALSE(r.found);
    EXPECT_TRUE(r.tracking);
    EXPECT_LT((r.position_mm - shot.scene->StateAt(r.time_s).position).norm(), 30) << f;
  }
  const BallResult& after = run.results[hidden + 3];
  EXPECT_TRUE(after.found);
  EXPECT_EQ(after.track, run.results[hidden - 1].track);
  EXPECT_LT((after.position_mm - shot.scene->StateAt(after.time_s).position).norm(), 30);
  const BallResult* r = LatestBefore(run, truth, 0.1);
  ASSERT_NE(r, nullptr);
  EXPECT_LT(std::hypot(r->cross_y_mm - truth.cross.y(), r->cross_z_mm - truth.cross.z()), 20);
}

// A ZED-like pair that reads out its rows over 11 ms, the right camera 8 ms behind the left:
// told the timing, the tracker predicts the crossing as from synchronised cameras; not told,
// the right image's ball is 20 cm on and the two do not meet.
TEST(BallTracker, PredictsTheCrossingFromCamerasThatDoNotExposeTogether) {
  RigTiming timing;
  timing.time_offset_s = 0.008;
  timing.readout_left_s = timing.readout_right_s = 0.011;
  const std::unique_ptr<Shot> shot = RenderShot(timing);
  const sim::Shot& truth = shot->scene->shots()[0];
  const BallRun run = RunMethod("default", shot->frames, *shot);
  EXPECT_EQ(run.tracks, 1);
  ExpectCrossingPredicted(run, truth);
  StereoRig untimed = shot->rig;
  untimed.set_timing(RigTiming());
  const BallRun blind = RunMethod("default", shot->frames, *shot, untimed);
  const BallResult* r = LatestBefore(blind, truth, 0.1);
  if (r) {
    EXPECT_GT(std::hypot(r->cross_y_mm - truth.cross.y(), r->cross_z_mm - truth.cross.z()), 20);
  }
}

// The reference method on the same frames: it finds the ball, with the errors of its
// equalised, rectified full frames.
TEST(BallBaseline, FindsTheBallOnTheSameFrames) {
  const Shot& shot = RenderedShot();
  const BallRun run = RunMethod("baseline", shot.frames, shot);
  int measured = 0;
  for (const BallResult& r : run.results) measured += r.found;
  EXPECT_GE(measured, 5);
}

TEST(BallTracker, FramesOfAnotherSizeAreReportedNotUsed) {
  const StereoRig rig = sim::ZedLikeRig();
  GoalDescription goal;
  goal.goal_from_rig = sim::BallScene(sim::BallSceneOptions(), rig).GoalFromRig();
  std::unique_ptr<BallPipeline> pipeline = CreateBallPipeline("default", rig, goal);
  StereoFrame small;
  small.left = cv::Mat(360, 640, CV_8UC3, cv::Scalar::all(0));
  small.right = small.left;
  const BallResult r = pipeline->Process(small);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.message.find("1280x720"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace stereotrack
