// The runner: every frame offline; a replay faster than the processing drops frames, counts
// them and keeps latency bounded (with the real ball pipeline on a rendered shot, and with a
// slow source); the stop flag; errors from either side; GStreamer's test source as a live camera.

#include "stereotrack/pipeline/runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <set>
#include <thread>

#include "stereotrack/io/memory_stereo_source.h"
#include "stereotrack/pipeline/ball_pipeline.h"
#include "stereotrack/sim/ball_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"
#include "stereotrack/util/timing.h"

namespace stereotrack {
namespace {

// `count` small pairs at `fps`, each image filled with its index.
std::vector<StereoFrame> NumberedPairs(int count, double fps) {
  std::vector<StereoFrame> frames(count);
  for (int k = 0; k < count; ++k) {
    frames[k].index = k;
    frames[k].time_s = k / fps;
    frames[k].left = cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(k % 256));
    frames[k].right = frames[k].left.clone();
  }
  return frames;
}

void SleepMs(double ms) {
  std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(ms));
}

TEST(StreamRunner, OfflineProcessesEveryFrameInOrder) {
  MemoryStereoSource source(NumberedPairs(50, 30));
  std::vector<int> seen;
  const RunnerStats stats =
      StreamRunner(&source, {}).Run([&](const StereoFrame& f, StageClock* clock) {
        seen.push_back(f.index);
        clock->Lap("process");
      });
  ASSERT_EQ(seen.size(), 50u);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(seen[k], k);
  EXPECT_EQ(stats.received, 50);
  EXPECT_EQ(stats.processed, 50);
  EXPECT_EQ(stats.dropped(), 0);
  EXPECT_FALSE(stats.stopped);
  EXPECT_EQ(stats.latency_ms.count(), 50);
  EXPECT_EQ(stats.stage_ms.at("process").count(), 50);
  EXPECT_EQ(stats.stage_ms.at("read").count(), 50);
}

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

// With a processing slower than the source, each frame waits behind the one in hand: the
// look-ahead sees frame k + 1 just before frame k is processed (the very first may be taken
// before the second arrives). A live run, which may drop the frame waiting, shows none.
TEST(StreamRunner, LookAheadShowsTheFrameWaitingBehindTheOneInHand) {
  for (const bool live : {false, true}) {
    MemoryStereoSource source(NumberedPairs(20, 30));
    RunnerOptions options;
    options.live = live;
    std::vector<int> processed;
    int seen = 0;
    StreamRunner(&source, options)
        .Run(
            [&](const StereoFrame& f, StageClock*) {
              processed.push_back(f.index);
              SleepMs(5);
            },
            [&](const StereoFrame& next) {
              ++seen;
              EXPECT_EQ(next.index, static_cast<int>(processed.size()) + 1) << "out of turn";
            });
    if (live) {
      EXPECT_EQ(seen, 0);
    } else {
      EXPECT_EQ(processed.size(), 20u);
      EXPECT_GE(seen, 15) << "of 19 frames behind another";
    }
  }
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

// A source whose decoding takes longer than a frame period, as PNG reading can.
class SlowSource : public MemoryStereoSource {
 public:
  using MemoryStereoSource::MemoryStereoSource;
  bool ReadPair(StereoFrame* frame, const BothSides& both) override {
    SleepMs(25);
    return MemoryStereoSource::ReadPair(frame, both);
  }
};

TEST(StreamRunner, ReplayBehindItsScheduleSkipsFramesInsteadOfFallingBehind) {
  SlowSource source(NumberedPairs(100, 100));  // due every 10 ms, read in 25 ms
  RunnerOptions options;
  options.realtime = true;
  std::vector<int> seen;
  const RunnerStats stats =
      StreamRunner(&source, options).Run([&](const StereoFrame& f, StageClock*) {
        seen.push_back(f.index);
      });
  EXPECT_EQ(stats.received, 100);
  EXPECT_GE(stats.dropped_late, 40);
  EXPECT_EQ(stats.processed + stats.dropped(), 100);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  // Reading all 100 in turn would leave the last 1.5 s behind its time.
  EXPECT_LT(stats.latency_ms.max(), 150);
}

TEST(StreamRunner, StopFlagEndsTheRunAfterTheFrameInHand) {
  MemoryStereoSource source(NumberedPairs(1000, 30));
  std::atomic<bool> stop = false;
  RunnerOptions options;
  options.stop = &stop;
  int processed = 0;
  const RunnerStats stats =
      StreamRunner(&source, options).Run([&](const StereoFrame& f, StageClock*) {
        ++processed;
        if (f.index == 10) stop = true;
      });
  EXPECT_TRUE(stats.stopped);
  EXPECT_EQ(stats.processed, processed);
  EXPECT_LE(processed, 10 + 1 + options.queue_capacity + 1);
}

// Notes which thread did each camera's part of each read.
class ThreadNotingSource : public MemoryStereoSource {
 public:
  using MemoryStereoSource::MemoryStereoSource;
  bool ReadPair(StereoFrame* frame, const BothSides& both) override {
    both([&] { left_threads.insert(std::this_thread::get_id()); },
         [&] { right_threads.insert(std::this_thread::get_id()); });
    return MemoryStereoSource::ReadPair(frame, both);
  }
  std::set<std::thread::id> left_threads, right_threads;
};

TEST(StreamRunner, EachCameraIsReadOnItsOwnThread) {
  ThreadNotingSource source(NumberedPairs(20, 30));
  StreamRunner(&source, {}).Run([](const StereoFrame&, StageClock*) {});
  ASSERT_EQ(source.left_threads.size(), 1u);
  ASSERT_EQ(source.right_threads.size(), 1u);
  EXPECT_NE(*source.left_threads.begin(), *source.right_threads.begin());
  EXPECT_NE(*source.left_threads.begin(), std::this_thread::get_id());
  // A plain Read() does both parts on the caller's thread.
  ThreadNotingSource plain(NumberedPairs(1, 30));
  StereoFrame frame;
  plain.Read(&frame);
  EXPECT_EQ(plain.left_threads, plain.right_threads);
}

// An error in one camera's part reaches the caller after the other part has finished.
TEST(StreamRunner, ACameraErrorComesThroughItsThread) {
  class BrokenLeft : public MemoryStereoSource {
   public:
    using MemoryStereoSource::MemoryStereoSource;
    bool ReadPair(StereoFrame* frame, const BothSides& both) override {
      both([] { throw Error("left.png: not an image"); }, [&] { right_done = true; });
      return MemoryStereoSource::ReadPair(frame, both);
    }
    bool right_done = false;
  };
  BrokenLeft source(NumberedPairs(3, 30));
  StreamRunner runner(&source, {});
  try {
    runner.Run([](const StereoFrame&, StageClock*) {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("left.png"), std::string::npos);
  }
  EXPECT_TRUE(source.right_done);
}

class FailingSource : public MemoryStereoSource {
 public:
  using MemoryStereoSource::MemoryStereoSource;
  bool ReadPair(StereoFrame* frame, const BothSides& both) override {
    if (++reads_ == 4) throw Error("frame 3: cannot decode broken.png");
    return MemoryStereoSource::ReadPair(frame, both);
  }

 private:
  int reads_ = 0;
};

TEST(StreamRunner, SourceErrorComesAfterTheFramesAlreadyRead) {
  FailingSource source(NumberedPairs(10, 30));
  std::vector<int> seen;
  StreamRunner runner(&source, {});
  EXPECT_THROW(runner.Run([&](const StereoFrame& f, StageClock*) { seen.push_back(f.index); }),
               Error);
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2}));
}

TEST(StreamRunner, ProcessingErrorStopsTheCapture) {
  MemoryStereoSource source(NumberedPairs(1000, 30));
  StreamRunner runner(&source, {});
  EXPECT_THROW(runner.Run([&](const StereoFrame& f, StageClock*) {
    if (f.index == 5) throw Error("bad frame");
  }),
               Error);
}

TEST(StreamRunner, BadOptionsAreUsageErrors) {
  MemoryStereoSource source(NumberedPairs(1, 30));
  RunnerOptions options;
  options.speed = 0;
  EXPECT_THROW(StreamRunner(&source, options), UsageError);
  options.speed = 2;  // without realtime
  EXPECT_THROW(StreamRunner(&source, options), UsageError);
  options.speed = 1;
  options.queue_capacity = 0;
  EXPECT_THROW(StreamRunner(&source, options), UsageError);
}

TEST(StreamRunner, GstreamerTestSourceRunsAsALiveCamera) {
  const std::string camera =
      "gst:videotestsrc num-buffers=40 pattern=ball is-live=true ! "
      "video/x-raw,width=320,height=240,framerate=60/1";
  std::unique_ptr<StereoSource> source = OpenStereoSource(camera, camera);
  RunnerOptions options;
  options.live = true;
  int frames = 0;
  const RunnerStats stats =
      StreamRunner(source.get(), options).Run([&](const StereoFrame& f, StageClock*) {
        EXPECT_EQ(f.left.size(), cv::Size(320, 240));
        EXPECT_EQ(f.right.size(), cv::Size(320, 240));
        ++frames;
        if (f.index % 10 == 5) SleepMs(100);  // now and then 6 frames behind the camera
      });
  EXPECT_EQ(stats.received, 40);
  EXPECT_EQ(stats.processed, frames);
  EXPECT_EQ(stats.processed + stats.dropped(), 40);
  EXPECT_GT(stats.dropped_queue, 0);
}

}  // namespace
}  // namespace stereotrack
