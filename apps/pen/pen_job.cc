#include "pen/pen_job.h"

#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <chrono>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>

#include "common/overlay_sink.h"
#include "common/stream_flags.h"
#include "common/summary_json.h"
#include "stereotrack/estimate/pivot.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/pen/band_spacing_health.h"
#include "stereotrack/pen/pen_colour_tuning.h"
#include "stereotrack/pen/pen_file.h"
#include "stereotrack/pen/pen_overlay.h"
#include "stereotrack/pen/pen_pipeline.h"
#include "stereotrack/pen/pen_self_calibration.h"
#include "stereotrack/pen/stroke_files.h"
#include "stereotrack/pen/writing_surface.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/timing.h"

namespace stereotrack::apps {
namespace {

std::vector<std::string> TraceCells(const HandwritingRow& row) {
  const PenResult& p = row.pen;
  auto number = [](double v) { return CsvWriter::Format(v); };
  const bool known = p.found && row.surface_known;
  return {std::to_string(p.frame),
          number(p.time_s),
          p.found ? "1" : "0",
          p.found ? number(p.tip_mm.x()) : "",
          p.found ? number(p.tip_mm.y()) : "",
          p.found ? number(p.tip_mm.z()) : "",
          known ? number(row.altitude_deg) : "",
          known ? number(row.azimuth_deg) : "",
          row.pen_down ? "1" : "0",
          known ? number(row.height_mm) : "",
          std::to_string(row.stroke),
          p.found ? number(p.axis.x()) : "",
          p.found ? number(p.axis.y()) : "",
          p.found ? number(p.axis.z()) : "",
          p.found ? number(p.tip_spread_mm) : "",
          std::to_string(p.edges_used),
          p.found ? number(p.stereo_disagreement_mm) : "",
          p.acquired ? "1" : "0"};
}

// Fills the rig, pen and frame paths from --input DIR where they were not given.
PenJob ResolveInput(const PenJob& given) {
  PenJob job = given;
  if (!job.input.empty()) {
    const std::filesystem::path input(job.input);
    THROW_CHECK(std::filesystem::is_directory(input), "--input {}: not a folder", job.input);
    if (job.rig.empty()) job.rig = (input / "rig.yaml").string();
    if (job.pen.empty()) job.pen = (input / "pen.yaml").string();
    if (job.left.empty()) job.left = (input / "left").string();
    if (job.right.empty()) job.right = (input / "right").string();
  }
  if (job.rig.empty() || job.left.empty() || job.right.empty()) {
    throw UsageError("pen: give --input DIR, or --rig, --left and --right");
  }
  if (job.out.empty()) throw UsageError("pen: give --out FILE");
  if (!job.save_rig.empty() && !job.self_calibrate) {
    throw UsageError("pen: --save-rig needs --self-calibrate");
  }
  if (!job.save_rig.empty() && std::filesystem::exists(job.save_rig) &&
      std::filesystem::equivalent(job.save_rig, job.rig)) {
    throw UsageError("pen: --save-rig may not be the input rig (it is never overwritten)");
  }
  if (job.self_calibrate && job.method != "default") {
    throw UsageError(fmt::format(
        "pen: --self-calibrate needs --method default (the {} method measures no band edges in "
        "both images)",
        job.method));
  }
  return job;
}

PenDescription ReadPenOrDefault(const PenJob& job) {
  if (!job.pen.empty()) return ReadPenFile(job.pen);
  spdlog::warn("pen: no --pen file; using the default pen description (see README)");
  return PenDescription();
}

std::unique_ptr<StereoSource> OpenFrames(const PenJob& job, const StereoRig& rig) {
  FrameSourceOptions source_options;
  source_options.fps = job.fps;
  // A frame missing on one side is a row with found = 0, at its own number and time.
  source_options.deliver_unpaired = true;
  source_options.steady_times = true;
  std::unique_ptr<StereoSource> source =
      PrepareReplay(OpenStereoSource(job.left, job.right, source_options), job.replay);
  // A right camera that exposes before the left is taken with the left's next frame, after it:
  // on handwriting 16 ms early (10 s) the tip RMS went from 0.40 to 0.2 mm.
  if (rig.timing().time_offset_s < 0) {
    spdlog::info(
        "the right camera exposes {:.1f} ms before the left: each left frame is paired "
        "with the right camera's next",
        -1e3 * rig.timing().time_offset_s);
    source = PairWithNextRight(std::move(source));
  }
  return source;
}

// The plane z = 0 of the first found board pose in a pose CSV (rig frame).
Plane SurfaceFromBoard(const std::string& path) {
  const CsvTable poses = CsvTable::Read(path);
  for (int r = 0; r < poses.NumRows(); ++r) {
    if (poses.Has("found") && poses.Number(r, "found") == 0) continue;
    const Eigen::Quaterniond rotation(
        poses.Number(r, "qw"), poses.Number(r, "qx"), poses.Number(r, "qy"), poses.Number(r, "qz"));
    const Eigen::Vector3d origin(
        poses.Number(r, "x_mm"), poses.Number(r, "y_mm"), poses.Number(r, "z_mm"));
    Plane plane;
    plane.normal = rotation.normalized() * Eigen::Vector3d::UnitZ();
    plane.d = -plane.normal.dot(origin);
    return plane;
  }
  throw Error(fmt::format("--surface {}: no row with found = 1", path));
}

// The run's band spacing against pen.yaml for the summary, its warning (if any) logged.
nlohmann::json SpacingSummary(const BandSpacingHealth& spacing) {
  const BandSpacingReport report = spacing.Report();
  nlohmann::json json = {{"frames", report.frames},
                         {"median_scale_error", report.median_scale_error},
                         {"scale_error_per_deg", report.scale_error_per_deg}};
  const std::string warning = spacing.Warning();
  if (!warning.empty()) {
    spdlog::warn("pen: {}", warning);
    json["warning"] = warning;
  }
  return json;
}

}  // namespace

std::string PenJsonLine(const HandwritingRow& row) {
  const PenResult& p = row.pen;
  nlohmann::json line = {{"frame", p.frame}, {"time_s", p.time_s}, {"found", p.found}};
  if (p.found) {
    line["tip_mm"] = {p.tip_mm.x(), p.tip_mm.y(), p.tip_mm.z()};
    line["axis"] = {p.axis.x(), p.axis.y(), p.axis.z()};
  }
  if (p.found && row.surface_known) {
    line["altitude_deg"] = row.altitude_deg;
    line["azimuth_deg"] = row.azimuth_deg;
    line["height_mm"] = row.height_mm;
    line["surface_mm"] = {row.on_surface_mm.x(), row.on_surface_mm.y()};
  }
  line["pen_down"] = row.pen_down;
  line["stroke"] = row.stroke;
  return line.dump();
}

const std::vector<std::string>& PenTraceColumns() {
  static const std::vector<std::string> columns = {"frame",
                                                   "time_s",
                                                   "found",
                                                   "x_mm",
                                                   "y_mm",
                                                   "z_mm",
                                                   "altitude_deg",
                                                   "azimuth_deg",
                                                   "pen_down",
                                                   "height_mm",
                                                   "stroke",
                                                   "axis_x",
                                                   "axis_y",
                                                   "axis_z",
                                                   "tip_spread_mm",
                                                   "edges",
                                                   "stereo_disagreement_mm",
                                                   "acquired"};
  return columns;
}

nlohmann::json RunPenTune(const PenJob& given, int frames) {
  const PenJob job = ResolveInput(given);
  const StereoRig rig = ReadRig(job.rig);
  const PenDescription pen = ReadPenOrDefault(job);
  std::unique_ptr<StereoSource> source = OpenFrames(job, rig);
  std::vector<StereoFrame> pairs;
  StereoFrame frame;
  while (static_cast<int>(pairs.size()) < frames && source->Read(&frame)) pairs.push_back(frame);
  const PenColourTuning tuning = TunePenColours(rig, pen, pairs);
  WritePenFile(job.out, tuning.pen);
  std::vector<std::string> warnings;
  for (const ColourClash& clash : tuning.clashes) {
    warnings.push_back(clash.Message());
    spdlog::warn("pen tune: {}", warnings.back());
  }
  auto box = [](const HsvBox& b) { return nlohmann::json{{"min", b.min}, {"max", b.max}}; };
  return {{"frames", pairs.size()},
          {"frames_used", tuning.frames_used},
          {"broad_saturation", tuning.broad_saturation},
          {"green_pixels", tuning.green_pixels},
          {"yellow_pixels", tuning.yellow_pixels},
          {"green_hsv", box(tuning.pen.green)},
          {"yellow_hsv", box(tuning.pen.yellow)},
          {"warnings", warnings},
          {"output", job.out}};
}

nlohmann::json RunPenPivot(const PenJob& given) {
  const PenJob job = ResolveInput(given);
  const StereoRig rig = ReadRig(job.rig);
  PenDescription pen = ReadPenOrDefault(job);
  std::unique_ptr<PenPipeline> pipeline = CreatePenPipeline("default", rig, pen);
  std::unique_ptr<StereoSource> source = OpenFrames(job, rig);
  std::vector<Eigen::Vector3d> tips, axes;
  int frames = 0;
  StereoFrame frame;
  while (source->Read(&frame)) {
    const PenResult result = pipeline->Process(frame);
    ++frames;
    if (!result.found) continue;
    tips.push_back(result.tip_mm);
    axes.push_back(result.axis);
  }
  const std::optional<AxisPivotResult> pivot = CalibrateAxisPivot(tips, axes);
  THROW_CHECK(pivot.has_value(),
              "pen pivot: the pen was found in {} of {} frames and its axis must turn by 10 "
              "degrees or more about the still tip; turn it further",
              tips.size(),
              frames);
  pen.tip_offset_mm += pivot->offset_mm;
  WritePenFile(job.out, pen);
  return {{"frames", frames},
          {"frames_used", pivot->frames_used},
          {"tip_offset_mm", pen.tip_offset_mm},
          {"correction_mm", pivot->offset_mm},
          {"pivot_mm", {pivot->pivot.x(), pivot->pivot.y(), pivot->pivot.z()}},
          {"rms_mm", pivot->rms_mm},
          {"axis_spread_deg", pivot->axis_spread_deg},
          {"output", job.out}};
}

nlohmann::json RunPen(const PenJob& given) {
  const PenJob job = ResolveInput(given);
  const StereoRig rig = ReadRig(job.rig);
  const PenDescription pen = ReadPenOrDefault(job);
  std::unique_ptr<PenPipeline> pipeline = CreatePenPipeline(job.method, rig, pen);
  std::unique_ptr<StereoSource> source = OpenFrames(job, rig);
  std::optional<PenSelfCalibration> self_calibration;
  if (job.self_calibrate) self_calibration.emplace(pen);
  StereoRig rig_in_use = rig;
  int rig_updates = 0;

  WritingSurfaceOptions surface_options;
  if (!job.surface.empty()) surface_options.fixed_plane = SurfaceFromBoard(job.surface);
  CsvWriter trace(job.out, PenTraceColumns());
  WritingSurface surface(surface_options);
  // The overlay is drawn when a row is released (the surface may hold rows back at the start),
  // so the frames wait beside their rows.
  OverlaySink pictures("stereotrack pen", job.view, job.overlay, job.fps);
  std::map<int, cv::Mat> overlay_frames;
  std::deque<Eigen::Vector3d> trail;
  std::vector<Stroke> strokes;
  int found = 0, pen_down = 0;
  RateMeter meter;
  double latency_ms = 0;  // of the frame in hand
  auto draw = [&](const HandwritingRow& row) {
    const auto image = overlay_frames.find(row.pen.frame);
    if (image == overlay_frames.end()) return;
    if (row.pen.found) trail.push_back(row.pen.tip_mm);
    if (trail.size() > 90 || (!trail.empty() && !row.pen.found)) trail.pop_front();
    PenOverlay picture;
    picture.found = row.pen.found;
    picture.pen_down = row.pen_down;
    picture.tip = row.pen.tip_mm;
    picture.axis = row.pen.axis;
    picture.trail.assign(trail.begin(), trail.end());
    picture.status = fmt::format("frame {}  {:.2f} s  {}  {}",
                                 row.pen.frame,
                                 row.pen.time_s,
                                 job.method,
                                 meter.Text(latency_ms));
    const cv::Mat canvas = DrawPenOverlay(image->second, rig.left(), pen, picture);
    overlay_frames.erase(image);
    if (pictures.Show(canvas, job.runner.stop) == ViewerAction::kResetTrack) pipeline->Reset();
  };
  LineOutputs outputs(job.outputs);
  // Each frame's tip as the two images place it, against the rig's epipolar geometry.
  EpipolarHealth health(rig);
  // And how far apart it places the bands: a turn about y, which the epipolar lines hardly show.
  BandSpacingHealth spacing(rig, pen);
  auto write = [&](const std::vector<HandwritingRow>& rows) {
    for (const HandwritingRow& row : rows) {
      trace.Row(TraceCells(row));
      outputs.Send(PenJsonLine(row));
      if (pictures.active()) draw(row);
      found += row.pen.found;
      if (row.pen.measured_in_both) {
        health.Add(row.pen.tip_px_by_view[0], row.pen.tip_px_by_view[1]);
        spacing.Add(row.pen);
      }
      pen_down += row.pen_down;
      if (row.stroke < 0) continue;
      if (static_cast<int>(strokes.size()) <= row.stroke) strokes.resize(row.stroke + 1);
      HandwritingSample sample;
      sample.time_s = row.pen.time_s;
      sample.x_mm = row.on_surface_mm.x();
      sample.y_mm = row.on_surface_mm.y();
      sample.pen_down = true;
      sample.altitude_deg = row.altitude_deg;
      sample.azimuth_deg = row.azimuth_deg;
      strokes[row.stroke].push_back(sample);
    }
  };
  RunnerOptions runner_options = job.runner;
  runner_options.live = !source->NumFrames().has_value();
  runner_options.progress_label = "pen";
  runner_options.image_size = rig.image_size();
  runner_options.pass_missing_side = true;  // a row with found = 0
  bool first = true;
  auto process = [&](const StereoFrame& frame, StageClock* clock) {
    if (first && !frame.left.empty()) {
      THROW_CHECK(frame.left.size() == rig.image_size(),
                  "{}: frames are {}x{} but {} is for {}x{} images",
                  frame.left_name,
                  frame.left.cols,
                  frame.left.rows,
                  job.rig,
                  rig.image_size().width,
                  rig.image_size().height);
      first = false;
    }
    if (pictures.active()) {
      overlay_frames[frame.index] = frame.left.empty()
                                        ? cv::Mat(rig.image_size(), CV_8UC3, cv::Scalar::all(0))
                                        : frame.left.clone();
    }
    const PenResult result = pipeline->Process(frame);
    clock->Lap("track");
    if (self_calibration) {
      if (const std::optional<RigUpdate> update = self_calibration->Observe(result, rig_in_use)) {
        spdlog::info(
            "frame {}: the rig refined: the right camera turned {:.4f} deg, the epipolar RMS of "
            "{} recent band edges {:.3f} -> {:.3f} px",
            frame.index,
            update->turn_deg,
            update->matches,
            update->epipolar_rms_before_px,
            update->epipolar_rms_after_px);
        rig_in_use = update->rig;
        pipeline = CreatePenPipeline(job.method, rig_in_use, pen);
        ++rig_updates;
      }
      clock->Lap("self-calibrate");
    }
    latency_ms = clock->MsSinceArrival();
    if (!result.found && result.message != "pen not found") {
      spdlog::warn("frame {}: {}", frame.index, result.message);
    }
    write(surface.Add(result));
    clock->Lap("write");
  };
  RunnerStats stats;
  try {
    stats = StreamRunner(source.get(), runner_options).Run(process);
  } catch (const Error&) {
    // Keep what was captured: release the held rows before reporting the error.
    write(surface.Flush());
    trace.Close();
    outputs.Close();
    pictures.Close();
    throw;
  }
  write(surface.Flush());
  trace.Close();
  outputs.Close();
  pictures.Close();
  const double seconds = stats.seconds;
  nlohmann::json summary = {{"method", job.method},
                            {"frames", stats.processed},
                            {"found", found},
                            {"pen_down_frames", pen_down},
                            {"strokes", strokes.size()},
                            {"trace", job.out},
                            {"seconds", seconds}};
  if (!surface.plane() && found > 0) summary["no_surface"] = surface.WhyNoPlane();
  if (surface.plane()) {
    summary["surface"] = {
        {"normal",
         {surface.plane()->normal.x(), surface.plane()->normal.y(), surface.plane()->normal.z()}},
        {"d_mm", surface.plane()->d}};
  }
  summary["runner"] = RunnerJson(stats, job.stats);
  summary["outputs"] = OutputsJson(outputs);
  summary["epipolar"] = HealthSummary(health, "pen: the tip as the two images place it");
  summary["band_spacing"] = SpacingSummary(spacing);
  if (self_calibration) {
    summary["self_calibration"] = {{"updates", rig_updates},
                                   {"turned_deg", RightRotationDifferenceDeg(rig_in_use, rig)}};
    if (!job.save_rig.empty()) {
      WriteRig(job.save_rig, rig_in_use);
      summary["self_calibration"]["saved"] = job.save_rig;
    }
  }
  pictures.AddTo(&summary);
  if (!job.svg.empty()) {
    WriteStrokesSvg(job.svg, strokes);
    summary["svg"] = job.svg;
  }
  if (!job.inkml.empty()) {
    WriteStrokesInkml(job.inkml, strokes);
    summary["inkml"] = job.inkml;
  }
  for (const std::string& name : source->unpaired()) spdlog::warn("unpaired frame: {}", name);
  return summary;
}

}  // namespace stereotrack::apps
