// stereotrack bench markerpen: the marker pen's methods on the same rendered frames (free
// motion at 0.6 m, 1920x1200), in one process: the baseline (with and without its dense
// refinement), the default method tracking
// frame to frame, the default method acquiring every frame (the whole image searched), and the
// default method without the border-line corners; each with its tip error against the truth.
// With --rig, beside them the rig tracker on both views of a second camera 250 mm to the right.

#include <fmt/format.h>

#include <memory>
#include <opencv2/core/utility.hpp>

#include "bench/bench_common.h"
#include "stereotrack/markerpen/markerpen_pipeline.h"
#include "stereotrack/markerpen/markerpen_rig_tracker.h"
#include "stereotrack/markerpen/markerpen_scene.h"
#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/renderer.h"
#include "stereotrack/util/median.h"
#include "stereotrack/util/random.h"
#include "stereotrack/util/timing.h"

namespace stereotrack::apps {
namespace {

/// The second camera of `--rig` (the two cameras 250 mm apart).
constexpr double kRigBaselineMm = 250;

struct Variant {
  std::string name;
  std::string method;
  MarkerPenOptions options;
  /// Forget the pen before every frame (each one an acquisition).
  bool acquire_every_frame = false;
  /// Both cameras of the rig (the default method's rig tracker), not the first alone.
  bool two_cameras = false;
};

// The frames of one camera or two (the second `right_from_left` of the first), their truth.
struct BenchFrames {
  std::vector<Camera> cameras;
  std::vector<Rigid3d> cam_from_ref;
  /// Per instant: one frame per camera.
  std::vector<std::vector<Frame>> views;
  std::vector<Rigid3d> truth;
};

struct Timed {
  double fps = 0;
  double tip_rms_mm = 0;
  double rotation_rms_deg = 0;
};

Timed TimeVariant(const Variant& v,
                  const BenchFrames& frames,
                  const MarkerPenModel& model,
                  double min_seconds) {
  const std::vector<Rigid3d>& truth = frames.truth;
  Timed t;
  double total = 0, tip = 0, rotation = 0;
  int processed = 0, scored = 0;
  for (int pass = 0; pass == 0 || total < min_seconds; ++pass) {
    std::unique_ptr<MarkerPenPipeline> pipeline =
        v.two_cameras ? nullptr
                      : CreateMarkerPenPipeline(v.method, frames.cameras[0], model, v.options);
    std::unique_ptr<MarkerPenRigTracker> rig =
        v.two_cameras ? std::make_unique<MarkerPenRigTracker>(
                            frames.cameras, frames.cam_from_ref, model, v.options)
                      : nullptr;
    for (size_t f = 0; f < frames.views.size(); ++f) {
      if (v.acquire_every_frame) pipeline ? pipeline->Reset() : rig->Reset();
      const auto start = Clock::now();
      const MarkerPenResult r =
          pipeline ? pipeline->Process(frames.views[f][0]) : rig->Process(frames.views[f]);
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
  BenchFrames frames;
  frames.cameras = {camera};
  frames.cam_from_ref = {Rigid3d()};
  if (args.rig) {
    frames.cameras.push_back(camera);
    frames.cam_from_ref.push_back(
        sim::SecondCameraLeftFromRight(kRigBaselineMm, scene_options.distance_mm).Inverse());
  }
  const int count = args.frames > 0 ? args.frames : 10;
  for (int f = 0; f < count; ++f) {
    std::vector<Frame> views;
    for (size_t c = 0; c < frames.cameras.size(); ++c) {
      Frame frame;
      frame.index = f;
      frame.time_s = f / 30.0;
      frame.image = renderer.Render([&](double t) { return scene.SceneAt(t); },
                                    frame.time_s,
                                    frames.cam_from_ref[c].Inverse(),
                                    Random::Mix(scene_options.seed + c, f));
      views.push_back(frame);
    }
    frames.views.push_back(views);
    frames.truth.push_back(scene.CamFromPen(f / 30.0));
  }
  cv::setNumThreads(args.threads);
  MarkerPenOptions no_edges;
  no_edges.edge_refinement = false;
  std::vector<Variant> variants = {{"baseline", "baseline", {}, false},
                                   {"baseline_ape", "baseline-ape", {}, false},
                                   {"default", "default", {}, false},
                                   {"acquisition", "default", {}, true},
                                   {"default_without_edges", "default", no_edges, false}};
  if (args.rig) {
    variants.push_back({"rig", "default", {}, false, true});
    variants.push_back({"rig_acquisition", "default", {}, true, true});
  }
  std::map<std::string, std::vector<double>> fps;
  std::map<std::string, Timed> last;
  for (int r = 0; r < args.repeats; ++r) {
    for (const Variant& v : variants) {
      const Timed t = TimeVariant(v, frames, model, v.method == "default" ? args.min_seconds : 0);
      fps[v.name].push_back(t.fps);
      last[v.name] = t;
    }
  }
  nlohmann::json result = {{"pipeline", "markerpen"},
                           {"width", camera.width()},
                           {"height", camera.height()},
                           {"frames", frames.views.size()},
                           {"cameras", frames.cameras.size()},
                           {"threads", args.threads},
                           {"repeats", args.repeats}};
  for (const Variant& v : variants) {
    result[v.name + "_fps"] = Median(fps[v.name]);
    result[v.name + "_tip_rms_mm"] = last[v.name].tip_rms_mm;
    result[v.name + "_rotation_rms_deg"] = last[v.name].rotation_rms_deg;
  }
  result["ratio"] = Median(fps["default"]) / Median(fps["baseline"]);
  result["acquisition_ms"] = 1000 / Median(fps["acquisition"]);
  if (args.rig) {
    result["rig_baseline_mm"] = kRigBaselineMm;
    result["rig_ratio"] = Median(fps["rig"]) / Median(fps["default"]);
    result["rig_acquisition_ms"] = 1000 / Median(fps["rig_acquisition"]);
  }
  std::vector<StereoFrame> as_pairs;
  for (const std::vector<Frame>& views : frames.views) {
    StereoFrame pair;
    pair.index = views[0].index;
    pair.time_s = views[0].time_s;
    pair.left = pair.right = views[0].image;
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
  for (const char* name : {"baseline",
                           "baseline_ape",
                           "default",
                           "acquisition",
                           "default_without_edges",
                           "rig",
                           "rig_acquisition"}) {
    const std::string n = name;
    if (!r.contains(n + "_fps")) continue;
    text += fmt::format("  {:<22} {:8.1f} frames/s  tip RMS {:.3f} mm, rotation RMS {:.3f} deg\n",
                        n,
                        r[n + "_fps"].get<double>(),
                        r[n + "_tip_rms_mm"].get<double>(),
                        r[n + "_rotation_rms_deg"].get<double>());
  }
  text += fmt::format("  default / baseline {:.1f}x; acquisition {:.1f} ms per frame\n",
                      r["ratio"].get<double>(),
                      r["acquisition_ms"].get<double>());
  if (r.contains("rig_ratio")) {
    text += fmt::format(
        "  two cameras {:g} mm apart / one: {:.2f}x the rate; acquisition {:.1f} ms per pair\n",
        r["rig_baseline_mm"].get<double>(),
        r["rig_ratio"].get<double>(),
        r["rig_acquisition_ms"].get<double>());
  }
  return text;
}

}  // namespace stereotrack::apps
