// stereotrack bench <pipeline>: the baseline and the default method on the same frames in one
// process, alternating, the median frame rate of each over repeated runs and their ratio
// (DESIGN.md "Performance habits"). Frames come from --input DIR or are rendered in memory.

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include "bench_common.h"
#include "commands.h"
#include "stereotrack/io/pen_file.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/pipeline/pen_baseline.h"
#include "stereotrack/pipeline/pen_tracker.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/pen_scene.h"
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
      f.time_s += pass * duration_s;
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

}  // namespace

void AddBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* command = app.add_subcommand(
      "bench", "Baseline against default method on the same frames, in one process");
  command->add_option("pipeline", args->pipeline, "Pipeline: pen, ball, markerpen or planes")
      ->required()
      ->check(CLI::IsMember({"pen", "ball", "markerpen", "planes"}));
  command->add_option("--input", args->input, "Scene folder (default: render one in memory)");
  command
      ->add_option("--frames",
                   args->frames,
                   "Frames to use (pen: played forwards and back, default 30; ball: default all)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--threads", args->threads, "Threads (2: one camera per thread)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command->add_option("--repeats", args->repeats, "Runs per method; the median is reported")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      ->add_option("--min-seconds", args->min_seconds, "Shortest timed run of the default method")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_flag("--json", args->json, "Print one JSON object on stdout");
  command->callback([args] {
    if (args->pipeline == "ball") {
      const nlohmann::json r = BenchBall(*args);
      std::cout << (args->json ? r.dump(2) + "\n" : BallBenchText(r));
      return;
    }
    if (args->pipeline == "markerpen") {
      const nlohmann::json r = BenchMarkerPen(*args);
      std::cout << (args->json ? r.dump(2) + "\n" : MarkerPenBenchText(r));
      return;
    }
    if (args->pipeline == "planes") {
      const nlohmann::json r = BenchPlanes(*args);
      std::cout << (args->json ? r.dump(2) + "\n" : PlanesBenchText(r));
      return;
    }
    if (args->pipeline != "pen") {
      throw UsageError(fmt::format("bench: the {} pipeline does not exist yet", args->pipeline));
    }
    const nlohmann::json r = BenchPen(*args);
    if (args->json) {
      std::cout << r.dump(2) << std::endl;
      return;
    }
    std::cout << fmt::format(
        "pen: {} stereo pairs of {}x{}, {} thread(s), median of {} runs\n"
        "  baseline      {:10.1f} pairs/s\n"
        "  default       {:10.1f} pairs/s  ({:.1f}x the baseline)\n"
        "    tracking    {:10.1f} pairs/s\n"
        "    acquisition {:10.1f} pairs/s  (full-frame search every frame)\n"
        "  memory floor  {:10.1f} pairs/s  (reading both frames once)\n",
        r["frames"].get<size_t>(),
        r["width"].get<int>(),
        r["height"].get<int>(),
        args->threads,
        args->repeats,
        r["baseline_fps"].get<double>(),
        r["default_fps"].get<double>(),
        r["ratio"].get<double>(),
        r["tracking_fps"].get<double>(),
        r["acquisition_fps"].get<double>(),
        r["memory_floor_fps"].get<double>());
  });
}

}  // namespace stereotrack::apps
