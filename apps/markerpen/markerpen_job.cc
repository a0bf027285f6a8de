#include "markerpen/markerpen_job.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "common/overlay_sink.h"
#include "common/summary_json.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/frame_source.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/markerpen/marker_layout_adjustment.h"
#include "stereotrack/markerpen/marker_pose.h"
#include "stereotrack/markerpen/markerpen_file.h"
#include "stereotrack/markerpen/markerpen_overlay.h"
#include "stereotrack/markerpen/markerpen_readout.h"
#include "stereotrack/markerpen/markerpen_rig_tracker.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/timing.h"

namespace stereotrack::apps {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Cells(const MarkerPenResult& r) {
  auto number = [](double v) { return CsvWriter::Format(v); };
  auto when = [&](double v) { return r.found ? number(v) : std::string(); };
  const Rigid3d& p = r.cam_from_pen;
  return {std::to_string(r.frame),
          number(r.time_s),
          r.found ? "1" : "0",
          when(p.translation.x()),
          when(p.translation.y()),
          when(p.translation.z()),
          when(p.rotation.w()),
          when(p.rotation.x()),
          when(p.rotation.y()),
          when(p.rotation.z()),
          when(r.tip_mm.x()),
          when(r.tip_mm.y()),
          when(r.tip_mm.z()),
          std::to_string(r.markers),
          when(r.rms_px),
          when(r.tip_sigma_mm.x()),
          when(r.tip_sigma_mm.y()),
          when(r.tip_sigma_mm.z()),
          r.acquired ? "1" : "0"};
}

std::string PoseLine(const MarkerPenResult& r) {
  const Rigid3d& p = r.cam_from_pen;
  return nlohmann::json{
      {"frame", r.frame},
      {"time_s", r.time_s},
      {"found", r.found},
      {"position_mm", {p.translation.x(), p.translation.y(), p.translation.z()}},
      {"quaternion", {p.rotation.w(), p.rotation.x(), p.rotation.y(), p.rotation.z()}},
      {"tip_mm", {r.tip_mm.x(), r.tip_mm.y(), r.tip_mm.z()}},
      {"markers", r.markers}}
      .dump();
}

}  // namespace

const std::vector<std::string>& MarkerPenColumns() {
  static const std::vector<std::string> columns = {"frame",
                                                   "time_s",
                                                   "found",
                                                   "x_mm",
                                                   "y_mm",
                                                   "z_mm",
                                                   "qw",
                                                   "qx",
                                                   "qy",
                                                   "qz",
                                                   "tip_x_mm",
                                                   "tip_y_mm",
                                                   "tip_z_mm",
                                                   "markers",
                                                   "rms_px",
                                                   "tip_sigma_x_mm",
                                                   "tip_sigma_y_mm",
                                                   "tip_sigma_z_mm",
                                                   "acquired"};
  return columns;
}

// Fills the camera, model and frame paths from --input DIR where they were not given; returns
// the frame source. Throws UsageError where any is missing, or --out where `needs_out`.
std::string ResolveInput(MarkerPenJob* job, const std::string& command, bool needs_out = true) {
  std::string frames = job->input;
  if (!job->input.empty() && fs::is_directory(job->input) &&
      fs::exists(fs::path(job->input) / "markerpen.yaml")) {
    if (job->camera.empty()) job->camera = (fs::path(job->input) / "camera.yaml").string();
    if (job->model.empty()) job->model = (fs::path(job->input) / "markerpen.yaml").string();
    frames = (fs::path(job->input) / "cam").string();
  }
  if (frames.empty() || job->camera.empty() || job->model.empty()) {
    throw UsageError(fmt::format(
        "markerpen {}: give --input DIR (camera.yaml, markerpen.yaml, cam/), or --input SRC "
        "with --camera and --model",
        command));
  }
  if (needs_out && job->out.empty()) {
    throw UsageError(fmt::format("markerpen {}: give --out FILE", command));
  }
  return frames;
}

namespace {

// The frames of one or two cameras, one call per instant, and the tracker for them.
struct TrackInput {
  std::vector<Camera> cameras;
  /// Per camera: from the first camera's frame, in which the poses are.
  std::vector<Rigid3d> cam_from_ref;
  std::function<bool(std::vector<Frame>*)> read;
  std::function<MarkerPenResult(const std::vector<Frame>&)> process;
  std::function<void()> reset;
  /// Two cameras: their rig.
  std::optional<StereoRig> rig;
};

// `command` (track, calibrate-geometry) names the command in messages.
TrackInput OpenTrackInput(MarkerPenJob* job, MarkerPenModel* model, const std::string& command) {
  const bool rig_folder = job->rig.empty() && !job->input.empty() &&
                          fs::exists(fs::path(job->input) / "rig.yaml") &&
                          fs::exists(fs::path(job->input) / "markerpen.yaml");
  FrameSourceOptions source_options;
  source_options.fps = job->fps;
  TrackInput input;
  if (!job->rig.empty() || rig_folder) {
    if (rig_folder) {
      job->rig = (fs::path(job->input) / "rig.yaml").string();
      if (job->left.empty()) job->left = (fs::path(job->input) / "left").string();
      if (job->right.empty()) job->right = (fs::path(job->input) / "right").string();
      if (job->model.empty()) job->model = (fs::path(job->input) / "markerpen.yaml").string();
    }
    if (job->left.empty() || job->right.empty() || job->model.empty()) {
      throw UsageError(
          fmt::format("markerpen {} --rig: give --left, --right and --model too", command));
    }
    if (job->method != "default") {
      throw UsageError(
          fmt::format("markerpen {} --rig: only the default method uses two cameras, not '{}'",
                      command,
                      job->method));
    }
    if (job->out.empty()) throw UsageError(fmt::format("markerpen {}: give --out FILE", command));
    const StereoRig rig = ReadRig(job->rig);
    input.rig = rig;
    input.cameras = {rig.left(), rig.right()};
    input.cam_from_ref = {Rigid3d(), rig.right_from_left()};
    *model = ReadMarkerPenFile(job->model);
    auto tracker = std::make_shared<MarkerPenRigTracker>(
        input.cameras, input.cam_from_ref, *model, job->options);
    std::shared_ptr<StereoSource> source = OpenStereoSource(job->left, job->right, source_options);
    input.read = [source](std::vector<Frame>* frames) {
      StereoFrame pair;
      if (!source->Read(&pair)) return false;
      *frames = {Frame{pair.index, pair.time_s, pair.left, pair.left_name},
                 Frame{pair.index, pair.time_s, pair.right, pair.right_name}};
      return true;
    };
    input.process = [tracker](const std::vector<Frame>& frames) {
      return tracker->Process(frames);
    };
    input.reset = [tracker] { tracker->Reset(); };
    return input;
  }
  const std::string frames = ResolveInput(job, command);
  input.cameras = {ReadCamera(job->camera)};
  input.cam_from_ref = {Rigid3d()};
  *model = ReadMarkerPenFile(job->model);
  std::shared_ptr<MarkerPenPipeline> pipeline =
      CreateMarkerPenPipeline(job->method, input.cameras[0], *model, job->options);
  std::shared_ptr<FrameSource> source = OpenFrameSource(frames, source_options);
  input.read = [source](std::vector<Frame>* frames) {
    frames->resize(1);
    return source->Read(&frames->front());
  };
  input.process = [pipeline](const std::vector<Frame>& frames) {
    return pipeline->Process(frames[0]);
  };
  input.reset = [pipeline] { pipeline->Reset(); };
  return input;
}

// With two cameras: how many of the `found` frames both cameras saw the pen in (`together`),
// in the summary, and a warning where they never did (each pose is then one camera's alone).
void SayWhetherSeenTogether(const std::string& command,
                            int found,
                            int together,
                            nlohmann::json* summary) {
  (*summary)["frames_seen_by_both"] = together;
  if (found == 0 || together > 0) return;
  const std::string warning = fmt::format(
      "the two cameras never saw the pen together (in none of the {} frames it was found in): "
      "each pose is one camera's alone; check that both face the pen and that --left and "
      "--right are the rig's cameras",
      found);
  spdlog::warn("markerpen {}: {}", command, warning);
  (*summary)["warning"] = warning;
}

}  // namespace

nlohmann::json RunMarkerPenTrack(const MarkerPenJob& given) {
  MarkerPenJob job = given;
  MarkerPenModel model;
  TrackInput input = OpenTrackInput(&job, &model, "track");
  const Camera& camera = input.cameras[0];
  LineOutputs outputs(job.outputs);
  CsvWriter table(job.out, MarkerPenColumns());
  OverlaySink pictures("stereotrack markerpen", job.view, job.overlay, job.fps);
  RateMeter meter;
  // Two cameras: the markers' corners both saw, against the rig's epipolar geometry.
  std::optional<EpipolarHealth> health;
  if (input.rig) health.emplace(*input.rig);
  int processed = 0, found = 0, acquisitions = 0, together = 0;
  double track_seconds = 0;
  std::vector<Frame> frames;
  try {
    while (!(job.stop && job.stop->load()) && input.read(&frames)) {
      const Frame& frame = frames[0];
      const auto start = std::chrono::steady_clock::now();
      const MarkerPenResult result = input.process(frames);
      track_seconds += SecondsSince(start);
      table.Row(Cells(result));
      outputs.Send(PoseLine(result));
      if (health) {
        for (const auto& [first, second] : result.corner_matches) health->Add(first, second);
      }
      if (pictures.active()) {
        MarkerPenOverlay picture;
        picture.found = result.found;
        picture.cam_from_pen = result.cam_from_pen;
        picture.tip_in_pen = model.tip_mm;
        picture.status = fmt::format("frame {}  {} markers  {}",
                                     frame.index,
                                     result.markers,
                                     meter.Text(1000 * SecondsSince(start)));
        if (pictures.Show(DrawMarkerPenOverlay(frame.image, camera, picture), job.stop) ==
            ViewerAction::kResetTrack) {
          input.reset();
        }
      }
      ++processed;
      found += result.found;
      together += result.found && !result.corner_matches.empty();
      acquisitions += result.acquired;
    }
  } catch (const Error&) {
    table.Close();  // the rows so far stay
    outputs.Close();
    pictures.Close();
    throw;
  }
  table.Close();
  outputs.Close();
  pictures.Close();
  if (processed > 0 && found == 0) {
    spdlog::warn("markerpen: the pen was not found in any of {} frames (dictionary {}, ids of {})",
                 processed,
                 model.dictionary,
                 job.model);
  }
  nlohmann::json summary = {{"method", job.method},
                            {"cameras", input.cameras.size()},
                            {"frames", processed},
                            {"found", found},
                            {"acquisitions", acquisitions},
                            {"track_seconds", track_seconds},
                            {"fps", track_seconds > 0 ? processed / track_seconds : 0.0},
                            {"output", job.out}};
  if (health) summary["epipolar"] = HealthSummary(*health, "markerpen: the markers' corners");
  if (input.rig) SayWhetherSeenTogether("track", found, together, &summary);
  pictures.AddTo(&summary);
  return summary;
}

nlohmann::json RunMarkerPenGeometry(const MarkerPenJob& given) {
  MarkerPenJob job = given;
  job.method = "default";
  MarkerPenModel model;
  TrackInput input = OpenTrackInput(&job, &model, "calibrate-geometry");
  const std::string frames = job.rig.empty() ? job.input : job.left + " and " + job.right;
  const ArucoDetector detector(model.dictionary, true);
  std::vector<Rigid3d> poses;
  std::vector<LayoutObservation> observations;
  int processed = 0, together = 0;
  std::vector<Frame> views;
  while (input.read(&views)) {
    ++processed;
    input.reset();  // every frame on its own: the layout's errors must not carry over
    const MarkerPenResult result = input.process(views);
    if (!result.found || result.markers < 2) continue;
    std::vector<bool> seen(views.size(), false);
    for (size_t c = 0; c < views.size(); ++c) {
      cv::Mat grey = views[c].image;
      if (grey.channels() == 3) cv::cvtColor(views[c].image, grey, cv::COLOR_BGR2GRAY);
      const MarkerDetections found = DetectMarkers(
          detector, grey, cv::Rect(0, 0, grey.cols, grey.rows), input.cameras[c], true);
      for (size_t d = 0; d < found.ids.size(); ++d) {
        const std::optional<int> m = model.IndexOf(found.ids[d]);
        if (!m) continue;
        LayoutObservation o;
        o.frame = static_cast<int>(poses.size());
        o.marker = *m;
        o.camera = static_cast<int>(c);
        for (int k = 0; k < 4; ++k) {
          o.corners_px[k] = {found.corners[d][k].x, found.corners[d][k].y};
        }
        observations.push_back(o);
        seen[c] = true;
      }
    }
    together += std::all_of(seen.begin(), seen.end(), [](bool b) { return b; });
    poses.push_back(result.cam_from_pen);
  }
  const LayoutAdjustmentResult r =
      AdjustMarkerLayout(input.cameras, input.cam_from_ref, model, poses, observations);
  if (!r.success) throw Error(fmt::format("{}: {}", frames, r.message));
  WriteMarkerPenFile(job.out, r.model);
  int kept_nominal = 0;
  for (int n : r.frames_per_marker) kept_nominal += n < 3;
  nlohmann::json summary = {{"frames", processed},
                            {"cameras", input.cameras.size()},
                            {"frames_used", poses.size()},
                            {"marker_views", r.observations},
                            {"oblique_views", r.oblique_views},
                            {"rms_px_before", r.rms_px_before},
                            {"rms_px_after", r.rms_px_after},
                            {"markers_kept_nominal", kept_nominal},
                            {"frames_per_marker", r.frames_per_marker},
                            {"output", job.out}};
  if (input.rig) {
    SayWhetherSeenTogether(
        "calibrate-geometry", static_cast<int>(poses.size()), together, &summary);
  }
  return summary;
}

nlohmann::json RunMarkerPenReadout(const MarkerPenJob& given) {
  MarkerPenJob job = given;
  const std::string frames = ResolveInput(&job, "calibrate-readout", false);
  const Camera camera = ReadCamera(job.camera);
  const MarkerPenModel model = ReadMarkerPenFile(job.model);
  const ArucoDetector detector(model.dictionary, true);
  FrameSourceOptions source_options;
  source_options.fps = job.fps;
  std::unique_ptr<FrameSource> source = OpenFrameSource(frames, source_options);
  std::vector<StampedBoardView> views;
  int processed = 0;
  Frame frame;
  while (source->Read(&frame)) {
    ++processed;
    CheckFrameSize(frame, camera);
    cv::Mat grey = frame.image;
    if (grey.channels() == 3) cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);
    const MarkerDetections found =
        DetectMarkers(detector, grey, cv::Rect(0, 0, grey.cols, grey.rows), camera, true);
    StampedBoardView view = MarkerPenView(found, model, frame.time_s);
    if (!view.ids.empty()) views.push_back(std::move(view));
  }
  ReadoutCalibrationOptions options;
  options.max_readout_s = job.max_readout_s;
  const ReadoutCalibrationResult r =
      CalibrateReadout(camera, MarkerPenCornerPositions(model), views, options);
  if (!r.success) {
    throw Error(fmt::format(
        "{}: {} (markers found in {} of {} frames)", frames, r.message, views.size(), processed));
  }
  return {{"frames", processed},
          {"frames_with_markers", views.size()},
          {"views_used", r.views},
          {"readout_s", r.readout_s},
          {"readout_sigma_s", r.sigma_s},
          {"rms_px_global", r.rms_global_px},
          {"rms_px", r.rms_px}};
}

}  // namespace stereotrack::apps
