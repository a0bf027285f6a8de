// bench pen: the baseline and the default method on the same pairs (rendered handwriting or
// the pairs of --input DIR, played forwards and back), with the tracking and acquisition rates.

#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include "bench/bench_common.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/pen/pen_baseline.h"
#include "stereotrack/pen/pen_file.h"
#include "stereotrack/pen/pen_scene.h"
#include "stereotrack/pen/pen_tracker.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"
#include "stereotrack/util/timing.h"

namespace stereotrack::apps {
namespace {

struct PenFrames {
  StereoRig rig;
  PenDescription pen;
  std::vector<StereoFrame> frames;
};

int PenFrameCount(const BenchArgs& args) { return args.frames > 0 ? args.frames : 30; }

PenFrames LoadPenFrames(const BenchArgs& args) {
  PenFrames loaded;
  std::vector<StereoFrame> frames;
  if (args.input.empty()) {
    loaded.rig = sim::DefaultStereoRig();
    const sim::PenScene scene(loaded.rig, sim::BuiltInHandwriting(), sim::PenSceneOptions());
    frames = sim::RenderStereoSequence(
        loaded.rig, [&](double t) { return scene.SceneAt(t); }, 30.0, 0, PenFrameCount(args), 1);
  } else {
    const std::string dir = args.input + "/";
    loaded.rig = ReadRig(dir + "rig.yaml");
    loaded.pen = ReadPenFile(dir + "pen.yaml");
    std::unique_ptr<StereoSource> source = OpenStereoSource(dir + "left", dir + "right");
    StereoFrame frame;
    while (static_cast<int>(frames.size()) < PenFrameCount(args) && source->Read(&frame)) {
      frames.push_back(frame);
    }
    THROW_CHECK(!frames.empty(), "bench: no frames in {}", args.input);
  }
  loaded.frames = sim::ForwardsAndBack(frames, 30.0);
  return loaded;
}

struct RunTimes {
  double fps = 0;
  /// Frames per second over the frames that were tracked (not searched in full).
  double tracking_fps = 0;
  /// Found in the sequence's first pass.
  int found = 0;
};

// Runs the sequence once, then again (times running on, so tracking never jumps) until at
// least `min_seconds` have passed: a run of a few milliseconds is mostly the processor waking
// up (on this machine the default method's rate climbed 70 % over its first eight passes).
RunTimes TimePipeline(PenPipeline& pipeline,
                      const std::vector<StereoFrame>& frames,
                      bool reset_each_frame,
                      double min_seconds) {
  pipeline.Reset();
  RunTimes times;
  double tracked_seconds = 0;
  int tracked = 0, processed = 0;
  const double duration_s = frames.size() / 30.0;
  const auto start = Clock::now();
  for (int pass = 0; pass == 0 || SecondsSince(start) < min_seconds; ++pass) {
    for (const StereoFrame& original : frames) {
      StereoFrame f = original;
      f.index += pass * static_cast<int>(frames.size());
      f.Restamp(f.time_s + pass * duration_s);
      const auto frame_start = Clock::now();
      if (reset_each_frame) pipeline.Reset();
      const PenResult result = pipeline.Process(f);
      if (!result.acquired) tracked_seconds += SecondsSince(frame_start), ++tracked;
      if (pass == 0) times.found += result.found;
      ++processed;
    }
  }
  times.fps = processed / SecondsSince(start);
  times.tracking_fps = tracked > 0 ? tracked / tracked_seconds : 0;
  return times;
}

}  // namespace

nlohmann::json BenchPen(const BenchArgs& args) {
  const PenFrames loaded = LoadPenFrames(args);
  cv::setNumThreads(args.threads);
  PenTrackerOptions options;
  options.parallel_cameras = args.threads >= 2;
  PenTracker tracker(loaded.rig, loaded.pen, options);
  PenBaseline baseline(loaded.rig, loaded.pen);
  std::vector<double> baseline_fps, default_fps, tracking_fps, acquisition_fps, floor_fps;
  int found_default = 0, found_baseline = 0;
  // A warm-up pass of each, untimed.
  TimePipeline(tracker, loaded.frames, false, 0.3);
  TimePipeline(baseline, loaded.frames, false, 0);
  for (int r = 0; r < args.repeats; ++r) {
    floor_fps.push_back(MemoryFloorFps(loaded.frames));
    const RunTimes b = TimePipeline(baseline, loaded.frames, false, 0);
    const RunTimes d = TimePipeline(tracker, loaded.frames, false, args.min_seconds);
    const RunTimes a = TimePipeline(tracker, loaded.frames, true, args.min_seconds);
    baseline_fps.push_back(b.fps);
    default_fps.push_back(d.fps);
    tracking_fps.push_back(d.tracking_fps);
    acquisition_fps.push_back(a.fps);
    found_default = d.found, found_baseline = b.found;
  }
  const cv::Size size = loaded.rig.image_size();
  const double ratio = Median(default_fps) / Median(baseline_fps);
  return {{"pipeline", "pen"},
          {"width", size.width},
          {"height", size.height},
          {"frames", loaded.frames.size()},
          {"threads", args.threads},
          {"repeats", args.repeats},
          {"baseline_fps", Median(baseline_fps)},
          {"default_fps", Median(default_fps)},
          {"ratio", ratio},
          {"memory_floor_fps", Median(floor_fps)},
          {"tracking_fps", Median(tracking_fps)},
          {"acquisition_fps", Median(acquisition_fps)},
          {"found_default", found_default},
          {"found_baseline", found_baseline}};
}

std::string PenBenchText(const nlohmann::json& r) {
  return TrackerBenchHead(r) +
         fmt::format("    acquisition {:10.1f} pairs/s  (full-frame search every frame)\n",
                     r["acquisition_fps"].get<double>()) +
         MemoryFloorLine(r);
}

}  // namespace stereotrack::apps
