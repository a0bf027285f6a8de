// stereotrack bench ball: both ball methods on the same shots, in one process.

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <opencv2/core/utility.hpp>

#include "bench/bench_common.h"
#include "stereotrack/ball/ball_pipeline.h"
#include "stereotrack/ball/ball_scene.h"
#include "stereotrack/ball/goal_file.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"
#include "stereotrack/util/timing.h"

namespace stereotrack::apps {
namespace {

struct BallFrames {
  StereoRig rig;
  GoalDescription goal;
  std::vector<StereoFrame> frames;
};

BallFrames LoadBallFrames(const BenchArgs& args) {
  BallFrames loaded;
  if (args.input.empty()) {
    loaded.rig = sim::ZedLikeRig();
    sim::BallSceneOptions options;
    options.shots = 1;
    options.rest_s = 0.1;
    options.gap_s = 0.1;
    const sim::BallScene scene(options, loaded.rig);
    loaded.goal.goal_from_rig = scene.GoalFromRig();
    const int frames = static_cast<int>(scene.Duration() * 60);
    loaded.frames = sim::RenderStereoSequence(
        loaded.rig, [&](double t) { return scene.SceneAt(t); }, 60.0, 0, frames, 1);
    return loaded;
  }
  const std::string dir = args.input + "/";
  loaded.rig = ReadRig(dir + "rig.yaml");
  loaded.goal = ReadGoalFile(dir + "goal.yaml");
  FrameSourceOptions source_options;
  source_options.fps = 60;
  std::unique_ptr<StereoSource> source =
      OpenStereoSource(dir + "left", dir + "right", source_options);
  StereoFrame frame;
  while ((args.frames == 0 || static_cast<int>(loaded.frames.size()) < args.frames) &&
         source->Read(&frame)) {
    loaded.frames.push_back(frame);
  }
  THROW_CHECK(!loaded.frames.empty(), "bench: no frames in {}", args.input);
  return loaded;
}

struct BallTimes {
  double fps = 0;
  double tracking_fps = 0;
  double acquisition_fps = 0;
  /// Per frame, and per frame that commanded the arm (ms).
  std::vector<double> latency_ms;
  std::vector<double> command_latency_ms;
  int found = 0;
};

// Fresh pipelines over the whole sequence (each learns its background again), until at least
// `min_seconds` of processing were timed.
BallTimes TimeBall(const std::string& method, const BallFrames& loaded, double min_seconds) {
  BallTimes times;
  double total = 0, tracking = 0, acquisition = 0;
  int processed = 0, tracked = 0, acquired = 0;
  for (int pass = 0; pass == 0 || total < min_seconds; ++pass) {
    std::unique_ptr<BallPipeline> pipeline = CreateBallPipeline(method, loaded.rig, loaded.goal);
    for (const StereoFrame& frame : loaded.frames) {
      const auto start = Clock::now();
      const BallResult result = pipeline->Process(frame);
      const double seconds = SecondsSince(start);
      total += seconds;
      ++processed;
      times.latency_ms.push_back(1000 * seconds);
      if (result.arm.valid) times.command_latency_ms.push_back(1000 * seconds);
      if (result.tracking && !result.acquiring) tracking += seconds, ++tracked;
      if (result.acquiring) acquisition += seconds, ++acquired;
      if (pass == 0) times.found += result.found;
    }
  }
  times.fps = processed / total;
  times.tracking_fps = tracked ? tracked / tracking : 0;
  times.acquisition_fps = acquired ? acquired / acquisition : 0;
  return times;
}

}  // namespace

nlohmann::json BenchBall(const BenchArgs& args) {
  const BallFrames loaded = LoadBallFrames(args);
  cv::setNumThreads(args.threads);
  std::vector<double> baseline_fps, default_fps, tracking_fps, acquisition_fps, floor_fps;
  std::vector<double> latency, command_latency;
  int found_default = 0, found_baseline = 0;
  TimeBall("default", loaded, 0.3);  // warm-up, untimed
  TimeBall("baseline", loaded, 0);
  for (int r = 0; r < args.repeats; ++r) {
    floor_fps.push_back(MemoryFloorFps(loaded.frames));
    const BallTimes b = TimeBall("baseline", loaded, 0);
    const BallTimes d = TimeBall("default", loaded, args.min_seconds);
    baseline_fps.push_back(b.fps);
    default_fps.push_back(d.fps);
    tracking_fps.push_back(d.tracking_fps);
    acquisition_fps.push_back(d.acquisition_fps);
    latency.insert(latency.end(), d.latency_ms.begin(), d.latency_ms.end());
    command_latency.insert(
        command_latency.end(), d.command_latency_ms.begin(), d.command_latency_ms.end());
    found_default = d.found, found_baseline = b.found;
  }
  const cv::Size size = loaded.rig.image_size();
  return {{"pipeline", "ball"},
          {"width", size.width},
          {"height", size.height},
          {"frames", loaded.frames.size()},
          {"threads", args.threads},
          {"repeats", args.repeats},
          {"baseline_fps", Median(baseline_fps)},
          {"default_fps", Median(default_fps)},
          {"ratio", Median(default_fps) / Median(baseline_fps)},
          {"memory_floor_fps", Median(floor_fps)},
          {"tracking_fps", Median(tracking_fps)},
          {"acquisition_fps", Median(acquisition_fps)},
          {"latency_p50_ms", Quantile(latency, 0.5)},
          {"latency_p99_ms", Quantile(latency, 0.99)},
          {"latency_max_ms", Quantile(latency, 1.0)},
          {"command_latency_p50_ms", Quantile(command_latency, 0.5)},
          {"command_latency_p99_ms", Quantile(command_latency, 0.99)},
          {"found_default", found_default},
          {"found_baseline", found_baseline}};
}

std::string BallBenchText(const nlohmann::json& r) {
  return TrackerBenchHead(r) +
         fmt::format(
             "    acquisition {:10.1f} pairs/s  (whole-frame search, no track)\n"
             "    per frame   median {:.3f} ms, 99% {:.3f} ms, max {:.3f} ms\n"
             "    per command median {:.3f} ms, 99% {:.3f} ms (frames that commanded the arm)\n",
             r["acquisition_fps"].get<double>(),
             r["latency_p50_ms"].get<double>(),
             r["latency_p99_ms"].get<double>(),
             r["latency_max_ms"].get<double>(),
             r["command_latency_p50_ms"].get<double>(),
             r["command_latency_p99_ms"].get<double>()) +
         MemoryFloorLine(r);
}

}  // namespace stereotrack::apps
