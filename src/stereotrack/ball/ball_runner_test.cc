// The runner with a real pipeline: a replay of a rendered ball shot at twice the ball
// pipeline's rate drops frames, counts them and keeps latency bounded.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "stereotrack/ball/ball_pipeline.h"
#include "stereotrack/ball/ball_scene.h"
#include "stereotrack/io/memory_stereo_source.h"
#include "stereotrack/runner/runner.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"
#include "stereotrack/util/median.h"
#include "stereotrack/util/timing.h"

namespace stereotrack {
namespace {

// A rendered ball shot, repeated to `count` frames (re-indexed and re-timed at 60 fps).
std::vector<StereoFrame> BallFrames(int count, StereoRig* rig, GoalDescription* goal) {
  *rig = sim::ZedLikeRig();
  sim::BallSceneOptions options;
  options.shots = 1;
  options.seed = 4;
  options.rest_s = 0.05;
  const sim::BallScene scene(options, *rig);
  goal->goal_from_rig = scene.GoalFromRig();
  const std::vector<StereoFrame> shot = sim::RenderStereoSequence(
      *rig, [&](double t) { return scene.SceneAt(t); }, 60.0, 6, 24, options.seed);
  std::vector<StereoFrame> frames(count);
  for (int k = 0; k < count; ++k) {
    frames[k] = shot[k % shot.size()];
    frames[k].index = k;
    frames[k].time_s = k / 60.0;
  }
  return frames;
}

TEST(StreamRunner, ReplayAtTwiceThePipelinesRateDropsFramesAndBoundsLatency) {
  StereoRig rig;
  GoalDescription goal;
  const std::vector<StereoFrame> frames = BallFrames(120, &rig, &goal);
  // What the pipeline (the reference algorithm, the slower one) can do on these frames.
  std::unique_ptr<BallPipeline> pipeline = CreateBallPipeline("baseline", rig, goal);
  std::vector<double> cost_s;
  for (int k = 0; k < 24; ++k) {
    const auto start = std::chrono::steady_clock::now();
    pipeline->Process(frames[k]);
    cost_s.push_back(SecondsSince(start));
  }
  // The rate from the fastest frame (a load on the machine only ever slows one down, so the
  // frames come at least twice as fast as they are processed, whatever load comes and goes);
  // the latency bound from the median.
  const double cost = Median(cost_s);
  const double fastest = *std::min_element(cost_s.begin(), cost_s.end());
  pipeline = CreateBallPipeline("baseline", rig, goal);
  MemoryStereoSource source(frames);
  RunnerOptions options;
  options.realtime = true;
  options.speed = 2.0 / (fastest * 60.0);
  const RunnerStats stats =
      StreamRunner(&source, options).Run([&](const StereoFrame& f, StageClock* clock) {
        pipeline->Process(f);
        clock->Lap("process");
      });
  EXPECT_EQ(stats.received, 120);
  EXPECT_EQ(stats.processed + stats.dropped(), stats.received);
  EXPECT_GE(stats.dropped(), 30) << "processing at " << 1 / cost << " pairs/s";
  EXPECT_GE(stats.processed, 20);
  // Waiting in line, a frame would be 60 processing times late by the end; bounded by the
  // queue, at most the queue's two frames, the one in hand and its own (plus scheduling slack).
  EXPECT_LT(stats.latency_ms.max(), 1000 * (5 * cost) + 50) << "cost " << 1000 * cost << " ms";
}

}  // namespace
}  // namespace stereotrack
