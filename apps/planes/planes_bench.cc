// stereotrack bench planes: both planes methods on the same pairs, in one process: rendered
// room frames at 1280x720 and their 640x480 centre crops (a camera with the same focal length
// and a narrower view), or the pairs of --input DIR.

#include <fmt/format.h>

#include <memory>
#include <opencv2/core/utility.hpp>

#include "bench/bench_common.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/planes/planes_pipeline.h"
#include "stereotrack/planes/planes_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/stereo_sequence.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"
#include "stereotrack/util/timing.h"

namespace stereotrack::apps {
namespace {

struct PlanesFrames {
  StereoRig rig;
  std::vector<StereoFrame> frames;
};

PlanesFrames LoadPlanesFrames(const BenchArgs& args) {
  PlanesFrames loaded;
  if (args.input.empty()) {
    loaded.rig = sim::DefaultStereoRig();
    const sim::PlanesScene scene(loaded.rig, sim::PlanesSceneOptions());
    loaded.frames = sim::RenderStereoSequence(
        loaded.rig,
        [&](double t) { return scene.SceneAt(t); },
        30.0,
        0,
        args.frames > 0 ? args.frames : 10,
        1);
    return loaded;
  }
  loaded.rig = ReadRig(args.input + "/rig.yaml");
  std::unique_ptr<StereoSource> source =
      OpenStereoSource(args.input + "/left", args.input + "/right");
  StereoFrame frame;
  while ((args.frames == 0 || static_cast<int>(loaded.frames.size()) < args.frames) &&
         source->Read(&frame)) {
    loaded.frames.push_back(frame);
  }
  THROW_CHECK(!loaded.frames.empty(), "bench: no frames in {}", args.input);
  return loaded;
}

// The centre `size` of every frame, and the rig of cameras that see only it.
PlanesFrames CentreCrop(const PlanesFrames& full, cv::Size size) {
  const cv::Size from = full.rig.image_size();
  const cv::Rect window(
      (from.width - size.width) / 2, (from.height - size.height) / 2, size.width, size.height);
  auto crop = [&](const Camera& camera) {
    Camera::Params p = camera.params();
    p[2] -= window.x;
    p[3] -= window.y;
    return Camera(size.width, size.height, p);
  };
  PlanesFrames cropped;
  cropped.rig =
      StereoRig(crop(full.rig.left()), crop(full.rig.right()), full.rig.left_from_right());
  for (const StereoFrame& f : full.frames) {
    StereoFrame c = f;
    c.left = f.left(window).clone();
    c.right = f.right(window).clone();
    cropped.frames.push_back(c);
  }
  return cropped;
}

struct PlanesTimes {
  double fps = 0;
  double matches = 0;
  double planes = 0;
};

// `look_ahead`: each pair's corners are prepared while the pair before it is processed (as
// a stream runs); else one pair at a time.
PlanesTimes TimePlanes(const std::string& method,
                       const PlanesOptions& options,
                       const PlanesFrames& loaded,
                       double min_seconds,
                       bool look_ahead = true) {
  PlanesTimes times;
  double total = 0;
  int processed = 0;
  long matches = 0, planes = 0;
  for (int pass = 0; pass == 0 || total < min_seconds; ++pass) {
    std::unique_ptr<PlanesPipeline> pipeline = CreatePlanesPipeline(method, loaded.rig, options);
    for (size_t k = 0; k < loaded.frames.size(); ++k) {
      const auto start = Clock::now();
      if (look_ahead && k + 1 < loaded.frames.size()) pipeline->Prepare(loaded.frames[k + 1]);
      const PlanesResult result = pipeline->Process(loaded.frames[k]);
      total += SecondsSince(start);
      ++processed;
      matches += static_cast<long>(result.matches.size());
      planes += static_cast<long>(result.planes.size());
    }
  }
  times.fps = processed / total;
  times.matches = static_cast<double>(matches) / processed;
  times.planes = static_cast<double>(planes) / processed;
  return times;
}

// Baseline, default, and default with the epipolar search alternating, `repeats` times;
// medians.
nlohmann::json Compare(const PlanesFrames& loaded, const BenchArgs& args) {
  std::vector<double> baseline_fps, default_fps, single_fps, searched_fps, floor_fps;
  PlanesTimes b, d, u;
  const PlanesOptions options;
  PlanesOptions searched;
  searched.epipolar_search = true;
  TimePlanes("default", options, loaded, 0.2);  // warm-up, untimed
  for (int r = 0; r < args.repeats; ++r) {
    floor_fps.push_back(MemoryFloorFps(loaded.frames));
    b = TimePlanes("baseline", options, loaded, 0);
    d = TimePlanes("default", options, loaded, args.min_seconds);
    single_fps.push_back(TimePlanes("default", options, loaded, args.min_seconds, false).fps);
    u = TimePlanes("default", searched, loaded, args.min_seconds);
    baseline_fps.push_back(b.fps);
    default_fps.push_back(d.fps);
    searched_fps.push_back(u.fps);
  }
  const cv::Size size = loaded.rig.image_size();
  return {{"width", size.width},
          {"height", size.height},
          {"baseline_fps", Median(baseline_fps)},
          {"default_fps", Median(default_fps)},
          {"ratio", Median(default_fps) / Median(baseline_fps)},
          {"default_one_at_a_time_fps", Median(single_fps)},
          {"ratio_one_at_a_time", Median(single_fps) / Median(baseline_fps)},
          {"default_with_search_fps", Median(searched_fps)},
          {"matches_default_with_search", u.matches},
          {"memory_floor_fps", Median(floor_fps)},
          {"matches_default", d.matches},
          {"matches_baseline", b.matches},
          {"planes_default", d.planes},
          {"planes_baseline", b.planes}};
}

}  // namespace

nlohmann::json BenchPlanes(const BenchArgs& args) {
  const PlanesFrames loaded = LoadPlanesFrames(args);
  cv::setNumThreads(args.threads);
  nlohmann::json result = Compare(loaded, args);
  result["pipeline"] = "planes";
  result["frames"] = loaded.frames.size();
  result["threads"] = args.threads;
  result["repeats"] = args.repeats;
  if (args.input.empty()) result["crop_640x480"] = Compare(CentreCrop(loaded, {640, 480}), args);
  return result;
}

std::string PlanesBenchText(const nlohmann::json& r) {
  auto block = [](const nlohmann::json& b) {
    return fmt::format(
        "  {}x{}\n"
        "    baseline      {:10.1f} pairs/s  ({:.0f} matches, {:.1f} planes per pair)\n"
        "    default       {:10.1f} pairs/s  ({:.0f} matches, {:.1f} planes; {:.1f}x the "
        "baseline)\n"
        "    one at a time {:10.1f} pairs/s  (the default without look-ahead; {:.1f}x)\n"
        "    with search   {:10.1f} pairs/s  ({:.0f} matches: the default with "
        "--epipolar-search)\n"
        "    memory floor  {:10.1f} pairs/s  (reading both frames once)\n",
        b["width"].get<int>(),
        b["height"].get<int>(),
        b["baseline_fps"].get<double>(),
        b["matches_baseline"].get<double>(),
        b["planes_baseline"].get<double>(),
        b["default_fps"].get<double>(),
        b["matches_default"].get<double>(),
        b["planes_default"].get<double>(),
        b["ratio"].get<double>(),
        b["default_one_at_a_time_fps"].get<double>(),
        b["ratio_one_at_a_time"].get<double>(),
        b["default_with_search_fps"].get<double>(),
        b["matches_default_with_search"].get<double>(),
        b["memory_floor_fps"].get<double>());
  };
  std::string text =
      fmt::format("planes: {} stereo pairs, {} thread(s) for OpenCV, median of {} runs\n",
                  r["frames"].get<size_t>(),
                  r["threads"].get<int>(),
                  r["repeats"].get<int>());
  text += block(r);
  if (r.contains("crop_640x480")) text += block(r["crop_640x480"]);
  return text;
}

}  // namespace stereotrack::apps
