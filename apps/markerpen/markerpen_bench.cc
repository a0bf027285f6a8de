// stereotrack bench markerpen: the marker pen's methods on the same rendered frames (free
// motion at 0.6 m, 1920x1200), in one process: the baseline (with and without its dense
// refinement), the default method tracking
// frame to frame, the default method acquiring every frame (the whole image searched), and the
// default method without the border-line corners; each with its tip error against the truth.

#include <fmt/format.h>

#include <memory>
#include <opencv2/core/utility.hpp>

#include "bench/bench_common.h"
#include "stereotrack/markerpen/markerpen_pipeline.h"
#include "stereotrack/markerpen/markerpen_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/renderer.h"
#include "stereotrack/util/median.h"
#include "stereotrack/util/random.h"
#include "stereotrack/util/timing.h"

namespace stereotrack::apps {
namespace {

struct Variant {
  std::string name;
  std::string method;
  MarkerPenOptions options;
  /// Forget the pen before every frame (each one an acquisition).
  bool acquire_every_frame = false;
};

struct Timed {
  double fps = 0;
  double tip_rms_mm = 0;
  double rotation_rms_deg = 0;
};

Timed TimeVariant(const Variant& v,
                  const Camera& camera,
                  const MarkerPenModel& model,
                  const std::vector<Frame>& frames,
                  const std::vector<Rigid3d>& truth,
                  double min_seconds) {
  Timed t;
  double total = 0, tip = 0, rotation = 0;
  int processed = 0, scored = 0;
  for (int pass = 0; pass == 0 || total < min_seconds; ++pass) {
    std::unique_ptr<MarkerPenPipeline> pipeline =
        CreateMarkerPenPipeline(v.method, camera, model, v.options);
    for (size_t f = 0; f < frames.size(); ++f) {
      if (v.acquire_every_frame) pipeline->Reset();
      const auto start = Clock::now();
      const MarkerPenResult r = pipeline->Process(frames[f]);
      total += SecondsSince(start);
      ++processed;
      if (pass > 0 || !r.found) continue;
      tip += (r.tip_mm - truth[f] * model.tip_mm).squaredNorm();
      rotation +=
          std::pow(r.cam_from_pen.rotation.angularDistance(truth[f].rotation) * 180 / M_PI, 2);
      ++scored;
    }
  }
  t.fps = processed / total;
  t.tip_rms_mm = scored ? std::sqrt(tip / scored) : 0;
  t.rotation_rms_deg = scored ? std::sqrt(rotation / scored) : 0;
  return t;
}

}  // namespace

nlohmann::json BenchMarkerPen(const BenchArgs& args) {
  const Camera camera = sim::MarkerPenCamera();
  sim::MarkerPenSceneOptions scene_options;
  const sim::MarkerPenScene scene(camera, scene_options);
  const MarkerPenModel model = scene.glued().Model();
  const sim::Renderer renderer(camera, sim::RenderOptions());
  std::vector<Frame> frames;
  std::vector<Rigid3d> truth;
  const int count = args.frames > 0 ? args.frames : 10;
  for (int f = 0; f < count; ++f) {
    Frame frame;
    frame.index = f;
    frame.time_s = f / 30.0;
    frame.image = renderer.Render([&](double t) { return scene.SceneAt(t); },
                                  frame.time_s,
                                  {},
                                  Random::Mix(scene_options.seed, f));
    frames.push_back(frame);
    truth.push_back(scene.CamFromPen(frame.time_s));
  }
  cv::setNumThreads(args.threads);
  MarkerPenOptions no_edges;
  no_edges.edge_refinement = false;
  const std::vector<Variant> variants = {{"baseline", "baseline", {}, false},
                                         {"baseline_ape", "baseline-ape", {}, false},
                                         {"default", "default", {}, false},
                                         {"acquisition", "default", {}, true},
                                         {"default_without_edges", "default", no_edges, false}};
  std::map<std::string, std::vector<double>> fps;
  std::map<std::string, Timed> last;
  for (int r = 0; r < args.repeats; ++r) {
    for (const Variant& v : variants) {
      const Timed t = TimeVariant(
          v, camera, model, frames, truth, v.method == "default" ? args.min_seconds : 0);
      fps[v.name].push_back(t.fps);
      last[v.name] = t;
    }
  }
  nlohmann::json result = {{"pipeline", "markerpen"},
                           {"width", camera.width()},
                           {"height", camera.height()},
                           {"frames", frames.size()},
                           {"threads", args.threads},
                           {"repeats", args.repeats}};
  for (const Variant& v : variants) {
    result[v.name + "_fps"] = Median(fps[v.name]);
    result[v.name + "_tip_rms_mm"] = last[v.name].tip_rms_mm;
    result[v.name + "_rotation_rms_deg"] = last[v.name].rotation_rms_deg;
  }
  result["ratio"] = Median(fps["default"]) / Median(fps["baseline"]);
  result["acquisition_ms"] = 1000 / Median(fps["acquisition"]);
  std::vector<StereoFrame> as_pairs;
  for (const Frame& f : frames) {
    StereoFrame pair;
    pair.index = f.index;
    pair.time_s = f.time_s;
    pair.left = pair.right = f.image;
    as_pairs.push_back(pair);
  }
  result["memory_floor_fps"] = 2 * MemoryFloorFps(as_pairs);
  return result;
}

std::string MarkerPenBenchText(const nlohmann::json& r) {
  std::string text = fmt::format("markerpen: {} frames of {}x{}, {} thread(s), median of {} runs\n",
                                 r["frames"].get<size_t>(),
                                 r["width"].get<int>(),
                                 r["height"].get<int>(),
                                 r["threads"].get<int>(),
                                 r["repeats"].get<int>());
  for (const char* name :
       {"baseline", "baseline_ape", "default", "acquisition", "default_without_edges"}) {
    const std::string n = name;
    text += fmt::format("  {:<22} {:8.1f} frames/s  tip RMS {:.3f} mm, rotation RMS {:.3f} deg\n",
                        n,
                        r[n + "_fps"].get<double>(),
                        r[n + "_tip_rms_mm"].get<double>(),
                        r[n + "_rotation_rms_deg"].get<double>());
  }
  text += fmt::format("  default / baseline {:.1f}x; acquisition {:.1f} ms per frame\n",
                      r["ratio"].get<double>(),
                      r["acquisition_ms"].get<double>());
  return text;
}

}  // namespace stereotrack::apps
