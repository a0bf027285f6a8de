// The runner: every frame offline; a replay behind its schedule skips frames (a slow source;
// the real ball pipeline under a replay faster than it is in ball/ball_runner_test.cc); the stop
// flag; errors from either side; bad pairs in a live run dropped and counted; GStreamer's test
// source as a live camera.

#include "stereotrack/runner/runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <set>
#include <thread>

#include "stereotrack/io/fault_injection.h"
#include "stereotrack/io/memory_stereo_source.h"
#include "stereotrack/util/error.h"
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

// A run that drops frames drops a bad pair too, counts it by its fault and goes on; a stall is
// counted with its length; offline, the first unreadable pair ends the run.
TEST(StreamRunner, ADroppingRunCountsBadPairsAndGoesOn) {
  const std::vector<PlannedFault> plan = {{2, FrameFault::kCorrupt, RigSide::kLeft, 0},
                                          {4, FrameFault::kMissing, RigSide::kRight, 0},
                                          {6, FrameFault::kWrongSize, RigSide::kLeft, 0},
                                          {8, FrameFault::kStall, RigSide::kLeft, 0.3},
                                          {9, FrameFault::kTruncate, RigSide::kRight, 0}};
  for (const bool pass_missing : {false, true}) {
    auto source = InjectFaults(std::make_unique<MemoryStereoSource>(NumberedPairs(20, 30)), plan);
    RunnerOptions options;
    options.live = true;
    options.queue_capacity = 100;  // nothing dropped for a full queue
    options.stall_s = 0.2;
    options.pass_missing_side = pass_missing;
    std::vector<int> seen;
    const RunnerStats stats =
        StreamRunner(source.get(), options).Run([&](const StereoFrame& f, StageClock*) {
          seen.push_back(f.index);
        });
    EXPECT_EQ(stats.received, 20);
    EXPECT_EQ(stats.faults.unreadable, 2);
    EXPECT_EQ(stats.faults.missing_side, pass_missing ? 0 : 1);
    EXPECT_EQ(stats.faults.wrong_size, 1);
    EXPECT_EQ(stats.faults.stalls, 1);
    EXPECT_GE(stats.faults.longest_stall_s, 0.3);
    EXPECT_EQ(stats.processed + stats.dropped() + stats.faults.dropped(), 20);
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 2), 0);
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 4), pass_missing ? 1 : 0);
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 8), 1);  // a stall keeps its pair
  }
  auto offline = InjectFaults(std::make_unique<MemoryStereoSource>(NumberedPairs(20, 30)), plan);
  std::vector<int> seen;
  EXPECT_THROW(StreamRunner(offline.get(), {}).Run([&](const StereoFrame& f, StageClock*) {
    seen.push_back(f.index);
  }),
               Error);
  EXPECT_EQ(seen, (std::vector<int>{0, 1}));
}

// A source that only fails (a camera gone for good) ends even a live run, with its Error.
TEST(StreamRunner, ASourceThatOnlyFailsEndsALiveRun) {
  class Gone : public MemoryStereoSource {
   public:
    using MemoryStereoSource::MemoryStereoSource;
    bool ReadPair(StereoFrame*, const BothSides&) override { throw Error("/dev/video0: gone"); }
  };
  Gone source(NumberedPairs(1, 30));
  RunnerOptions options;
  options.live = true;
  options.max_unreadable_in_a_row = 5;
  EXPECT_THROW(StreamRunner(&source, options).Run([](const StereoFrame&, StageClock*) {}), Error);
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
      "gst:videotestsrc num-buffers=60 pattern=ball is-live=true ! "
      "video/x-raw,width=320,height=240,framerate=30/1";
  std::unique_ptr<StereoSource> source = OpenStereoSource(camera, camera);
  RunnerOptions options;
  options.live = true;
  int frames = 0;
  const RunnerStats stats =
      StreamRunner(source.get(), options).Run([&](const StereoFrame& f, StageClock*) {
        EXPECT_EQ(f.left.size(), cv::Size(320, 240));
        EXPECT_EQ(f.right.size(), cv::Size(320, 240));
        ++frames;
        if (f.index % 10 == 5) SleepMs(100);  // now and then 3 frames behind the camera
      });
  // Two live cameras are paired by their stamps: where one started enough before the other
  // (opening a pipeline takes milliseconds here, 0.3 s under the sanitizers with the suite
  // running beside: 17 frames at 60 fps once), its frames until then are dropped to pair the
  // rest; the side that dropped more ran out first.
  int dropped[2] = {0, 0};
  for (const std::string& why : source->dropped()) ++dropped[why.rfind("right", 0) == 0];
  const int paired = 60 - std::max(dropped[0], dropped[1]);
  EXPECT_GE(paired, 45);
  EXPECT_EQ(stats.received, paired);
  EXPECT_EQ(stats.processed, frames);
  EXPECT_EQ(stats.processed + stats.dropped(), paired);
  EXPECT_GT(stats.dropped_queue, 0);
}

}  // namespace
}  // namespace stereotrack
