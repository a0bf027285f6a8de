#include "planes/planes_job.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "common/overlay_sink.h"
#include "common/stream_flags.h"
#include "common/summary_json.h"
#include "stereotrack/core/epipolar_health.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/middlebury_calib.h"
#include "stereotrack/io/ply_file.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/planes/plane_overlay.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

namespace stereotrack::apps {
namespace {

namespace fs = std::filesystem;

// A rectified pair whose rows disagree by more than this somewhere (px) gets a warning: the
// rectification does not fit the images (Middlebury: Playtable 0.50, Motorcycle 0.31, Shelves
// 0.24, Piano 0.21, the perfectly rectified PlaytableP 0.05).
constexpr double kRowWarningPx = 0.3;

void RequireUsage(bool ok, const std::string& message) {
  if (!ok) throw UsageError(message);
}

// Fills the rig and frame paths from --input or --middlebury; checks the flags agree.
PlanesJob ResolveInput(const PlanesJob& given) {
  PlanesJob job = given;
  RequireUsage(job.input.empty() || job.middlebury.empty(),
               "planes: give --input or --middlebury, not both");
  if (!job.input.empty()) {
    THROW_CHECK(fs::is_directory(job.input), "--input {}: not a folder", job.input);
    if (job.rig.empty() && !job.rectified) job.rig = (fs::path(job.input) / "rig.yaml").string();
    if (job.left.empty()) job.left = (fs::path(job.input) / "left").string();
    if (job.right.empty()) job.right = (fs::path(job.input) / "right").string();
  }
  if (!job.middlebury.empty()) {
    THROW_CHECK(fs::is_directory(job.middlebury), "--middlebury {}: not a folder", job.middlebury);
    if (job.left.empty()) job.left = (fs::path(job.middlebury) / "im0.png").string();
    if (job.right.empty()) job.right = (fs::path(job.middlebury) / "im1.png").string();
  }
  if (job.left.empty() || job.right.empty()) {
    throw UsageError(
        "planes: give --input DIR, --middlebury DIR, or --left and --right (with --rig, or "
        "--rectified with --focal-px and --baseline-mm)");
  }
  if (job.middlebury.empty() && job.rig.empty()) {
    RequireUsage(job.rectified,
                 "planes: without --rig, give --rectified with --focal-px and --baseline-mm "
                 "(the pair's focal length in pixels and baseline in mm)");
    RequireUsage(job.focal_px > 0 && job.baseline_mm > 0,
                 fmt::format("planes: --rectified needs --focal-px and --baseline-mm (the "
                             "pair's focal length in pixels and baseline in mm); {}",
                             job.focal_px > 0      ? "--baseline-mm is missing"
                             : job.baseline_mm > 0 ? "--focal-px is missing"
                                                   : "both are missing"));
  }
  if (!job.overlay_image.empty() || !job.overlay_video.empty()) {
    RequireUsage(job.overlay_image.empty() || job.overlay_video.empty(),
                 "planes: give --overlay-image or --overlay-video, not both");
    RequireUsage(job.view || !job.overlay.empty(),
                 "planes: --overlay-image and --overlay-video need --overlay FILE or --view");
  }
  if (job.out.empty()) throw UsageError("planes: give --out FILE");
  RequireUsage(job.save_rig.empty() || job.options.self_calibrate,
               "planes: --save-rig needs --self-calibrate");
  RequireUsage(!job.options.self_calibrate || (!job.rectified && job.middlebury.empty()),
               "planes: --self-calibrate refines the rig of an unrectified pair; a rectified "
               "pair's rows are measured and corrected by --correct-rows");
  RequireUsage(job.save_rig.empty() || job.rig.empty() || !fs::exists(job.save_rig) ||
                   !fs::equivalent(job.save_rig, job.rig),
               "planes: --save-rig may not be the input rig (it is never overwritten)");
  return job;
}

// A rectified rig of `size` made from a focal length and a baseline (no calibration given).
StereoRig RectifiedRig(cv::Size size, double focal_px, double baseline_mm) {
  const Camera camera(size.width,
                      size.height,
                      {focal_px,
                       focal_px,
                       0.5 * (size.width - 1),
                       0.5 * (size.height - 1),
                       0,
                       0,
                       0,
                       0,
                       0,
                       0,
                       0,
                       0});
  return StereoRig(
      camera, camera, Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(baseline_mm, 0, 0)));
}

// The AR picture: a still image, or the next frame of a video (played in a loop).
class Picture {
 public:
  Picture(const std::string& image, const std::string& video) {
    if (!image.empty()) {
      still_ = cv::imread(image, cv::IMREAD_COLOR);
      THROW_CHECK(!still_.empty(), "--overlay-image {}: not an image OpenCV can read", image);
    }
    if (!video.empty()) {
      THROW_CHECK(video_.open(video) && video_.isOpened(),
                  "--overlay-video {}: not a video OpenCV can read",
                  video);
      video_path_ = video;
    }
  }

  cv::Mat Next() {
    if (!video_.isOpened()) return still_;
    cv::Mat frame;
    if (!video_.read(frame)) {
      video_.set(cv::CAP_PROP_POS_FRAMES, 0);
      THROW_CHECK(video_.read(frame), "--overlay-video {}: no frame could be read", video_path_);
    }
    return frame;
  }

 private:
  cv::Mat still_;
  cv::VideoCapture video_;
  std::string video_path_;
};

std::vector<std::string> PlaneCells(const PlanesResult& r, const FoundPlane& p) {
  auto number = [](double v) { return CsvWriter::Format(v); };
  return {std::to_string(r.frame),
          number(r.time_s),
          std::to_string(p.id),
          number(p.plane.normal.x()),
          number(p.plane.normal.y()),
          number(p.plane.normal.z()),
          number(p.plane.d),
          std::to_string(p.inliers),
          number(p.area_mm2),
          p.kind,
          number(p.rms_mm)};
}

PlaneOverlay OverlayOf(const PlanesResult& result) {
  PlaneOverlay overlay;
  for (const StereoMatch& m : result.matches) {
    overlay.points_px.push_back(m.left_px);
    overlay.point_planes.push_back(m.plane);
  }
  for (const FoundPlane& p : result.planes) {
    overlay.planes.push_back({p.id, fmt::format("{} {}", p.id, p.kind), p.plane.normal, p.hull_mm});
  }
  return overlay;
}

void WriteFramePly(const std::string& path, const PlanesResult& result) {
  std::vector<PlyPoint> points;
  for (const StereoMatch& m : result.matches) {
    if (!m.triangulated) continue;
    PlyPoint p;
    p.x = m.point_mm;
    p.label = m.plane >= 0 ? result.planes[m.plane].id : -1;
    const cv::Scalar bgr = m.plane >= 0 ? PlaneColour(p.label) : cv::Scalar(150, 150, 150);
    p.rgb = cv::Vec3b(
        static_cast<uint8_t>(bgr[2]), static_cast<uint8_t>(bgr[1]), static_cast<uint8_t>(bgr[0]));
    points.push_back(p);
  }
  WritePly(path, points);
}

}  // namespace

const std::vector<std::string>& PlanesColumns() {
  static const std::vector<std::string> columns = {"frame",
                                                   "time_s",
                                                   "plane_id",
                                                   "nx",
                                                   "ny",
                                                   "nz",
                                                   "d_mm",
                                                   "inliers",
                                                   "area_mm2",
                                                   "class",
                                                   "rms_mm"};
  return columns;
}

nlohmann::json RowOffsetJson(const RowOffsetFit& fit) {
  return {{"offset_px", fit.model.offset_px},
          {"rotation_px", fit.model.rotation_px},
          {"tilt_px", fit.model.tilt_px},
          {"per_disparity", fit.model.per_disparity},
          {"stddev", {fit.stddev(0), fit.stddev(1), fit.stddev(2), fit.stddev(3)}},
          {"sigma_px", fit.sigma_px},
          {"matches", fit.inliers},
          {"max_px", fit.max_abs_px}};
}

std::string PlanesLine(const PlanesResult& r) {
  nlohmann::json planes = nlohmann::json::array();
  for (const FoundPlane& p : r.planes) {
    planes.push_back({{"id", p.id},
                      {"normal", {p.plane.normal.x(), p.plane.normal.y(), p.plane.normal.z()}},
                      {"d_mm", p.plane.d},
                      {"inliers", p.inliers},
                      {"area_mm2", p.area_mm2},
                      {"class", p.kind}});
  }
  nlohmann::json line = {
      {"frame", r.frame}, {"time_s", r.time_s}, {"matches", r.matches.size()}, {"planes", planes}};
  if (r.row_offset) line["rows"] = RowOffsetJson(*r.row_offset);
  if (!r.matches.empty()) {
    std::vector<double> residuals;
    double sum2 = 0;
    for (const StereoMatch& m : r.matches) {
      residuals.push_back(m.epipolar_px);
      sum2 += m.epipolar_px * m.epipolar_px;
    }
    line["epipolar"] = {{"median_px", Median(residuals)},
                        {"rms_px", std::sqrt(sum2 / residuals.size())}};
  }
  return line.dump();
}

std::string PerFramePath(const std::string& pattern, int frame, std::optional<int> frames) {
  if (frames && *frames == 1) return pattern;
  const fs::path path(pattern);
  return (path.parent_path() /
          fmt::format("{}_{:06d}{}", path.stem().string(), frame, path.extension().string()))
      .string();
}

nlohmann::json RunPlanes(const PlanesJob& given) {
  const PlanesJob job = ResolveInput(given);
  PlanesOptions options = job.options;
  options.triangulation = ParseTriangulationMethod(job.triangulation);
  options.rectified = job.rectified;
  std::optional<StereoRig> rig;
  if (!job.middlebury.empty()) {
    const MiddleburyCalib calib =
        ReadMiddleburyCalib((fs::path(job.middlebury) / "calib.txt").string());
    rig = calib.Rig();
    options.rectified = true;
    // The disparity range the dataset gives, a little wider.
    options.min_depth_mm = calib.DepthMm(std::max<double>(calib.vmax, calib.ndisp) + 2);
    options.max_depth_mm = calib.DepthMm(std::max(calib.vmin - 2, 0.5));
  } else if (!job.rig.empty()) {
    rig = ReadRig(job.rig);
  }
  options.Check();
  FrameSourceOptions source_options;
  source_options.fps = job.fps;
  std::unique_ptr<StereoSource> source =
      PrepareReplay(OpenStereoSource(job.left, job.right, source_options), job.replay);
  const std::optional<int> num_frames = source->NumFrames();
  LineOutputs outputs(job.outputs);
  CsvWriter table(job.out, PlanesColumns());
  std::unique_ptr<CsvWriter> matches_table, points_table;
  if (!job.matches.empty()) {
    matches_table = std::make_unique<CsvWriter>(
        job.matches, std::vector<std::string>{"frame", "xl", "yl", "xr", "yr", "hamming"});
  }
  if (!job.points.empty()) {
    points_table = std::make_unique<CsvWriter>(
        job.points,
        std::vector<std::string>{
            "frame", "x_mm", "y_mm", "z_mm", "sigma_mm", "plane_id", "xl", "yl"});
  }
  Picture picture(job.overlay_image, job.overlay_video);
  OverlaySink pictures("stereotrack planes", job.view, job.overlay, job.fps);
  RateMeter meter;
  std::unique_ptr<PlanesPipeline> pipeline;
  std::optional<EpipolarHealth> health;
  int with_planes = 0, misfits = 0, plane_rows = 0;
  // The rows' model over the run: each coefficient's mean, the largest shift of any frame.
  int rows_fitted = 0;
  // The rig's changes under --self-calibrate, and the rig in use at the end.
  int rig_updates = 0;
  std::optional<StereoRig> refined_rig;
  Eigen::Vector4d rows_sum = Eigen::Vector4d::Zero();
  double rows_max_px = 0;
  long total_matches = 0, total_points = 0;
  std::string first_message;
  RunnerOptions runner_options = job.runner;
  runner_options.live = !num_frames.has_value();
  runner_options.progress_label = "planes";
  if (rig) runner_options.image_size = rig->image_size();
  auto process = [&](const StereoFrame& frame, StageClock* clock) {
    if (!pipeline) {
      if (!rig) rig = RectifiedRig(frame.left.size(), job.focal_px, job.baseline_mm);
      pipeline = CreatePlanesPipeline(job.method, *rig, options);
      health.emplace(*rig);
    }
    const PlanesResult result = pipeline->Process(frame);
    clock->Lap("track");
    for (const FoundPlane& p : result.planes) table.Row(PlaneCells(result, p));
    plane_rows += static_cast<int>(result.planes.size());
    auto number = [](double v) { return CsvWriter::Format(v); };
    for (const StereoMatch& m : result.matches) {
      health->AddResidual(m.left_px, m.epipolar_px);
      if (matches_table) {
        matches_table->Row({std::to_string(result.frame),
                            number(m.left_px.x()),
                            number(m.left_px.y()),
                            number(m.right_px.x()),
                            number(m.right_px.y()),
                            std::to_string(m.hamming)});
      }
      if (points_table && m.triangulated) {
        points_table->Row({std::to_string(result.frame),
                           number(m.point_mm.x()),
                           number(m.point_mm.y()),
                           number(m.point_mm.z()),
                           number(m.sigma_mm),
                           std::to_string(m.plane >= 0 ? result.planes[m.plane].id : -1),
                           number(m.left_px.x()),
                           number(m.left_px.y())});
      }
      total_points += m.triangulated;
    }
    if (result.rig_update) {
      const RigUpdate& u = *result.rig_update;
      spdlog::info(
          "frame {}: the rig refined: the right camera turned {:.4f} deg, the epipolar RMS of {} "
          "recent matches {:.3f} -> {:.3f} px",
          result.frame,
          u.turn_deg,
          u.matches,
          u.epipolar_rms_before_px,
          u.epipolar_rms_after_px);
      refined_rig = u.rig;
      ++rig_updates;
    }
    if (result.row_offset) {
      const RowOffsetFit& fit = *result.row_offset;
      rows_sum += Eigen::Vector4d(
          fit.model.offset_px, fit.model.rotation_px, fit.model.tilt_px, fit.model.per_disparity);
      if (fit.max_abs_px > kRowWarningPx && rows_max_px <= kRowWarningPx) {
        spdlog::warn(
            "frame {}: the pair's rows disagree by up to {:.2f} px (an offset of {:+.2f} px, as if "
            "the right camera had turned {:+.3f} deg about its x axis; rotation {:+.2f}, tilt "
            "{:+.2f} px at the edges, {:+.4f} px per px of disparity): the rectification does not "
            "quite fit these images{}",
            result.frame,
            fit.max_abs_px,
            fit.model.offset_px,
            std::atan(fit.model.offset_px / rig->right().fy()) * 180 / M_PI,
            fit.model.rotation_px,
            fit.model.tilt_px,
            fit.model.per_disparity,
            options.correct_rows ? "; corrected" : " (--correct-rows true corrects it)");
      }
      rows_max_px = std::max(rows_max_px, fit.max_abs_px);
      ++rows_fitted;
    }
    if (!job.ply.empty()) WriteFramePly(PerFramePath(job.ply, result.frame, num_frames), result);
    outputs.Send(PlanesLine(result));
    clock->Lap("write");
    total_matches += static_cast<long>(result.matches.size());
    with_planes += result.found;
    if (!result.found) {
      misfits += result.message.rfind("the images do not fit", 0) == 0;
      if (first_message.empty()) {
        first_message = result.message;
        spdlog::warn("frame {}: {}", result.frame, result.message);
      }
    }
    if (pictures.active()) {
      PlaneOverlay overlay = OverlayOf(result);
      overlay.picture = picture.Next();
      overlay.status = fmt::format("frame {}  {} planes  {} matches  {}",
                                   frame.index,
                                   result.planes.size(),
                                   result.matches.size(),
                                   meter.Text(clock->MsSinceArrival()));
      if (pictures.Show(DrawPlaneOverlay(frame.left, rig->left(), overlay), job.runner.stop) ==
          ViewerAction::kResetTrack) {
        pipeline->Reset();
      }
      clock->Lap("view");
    }
  };
  // The pair waiting behind the one in hand gets its corners found meanwhile.
  auto look_ahead = [&](const StereoFrame& next) {
    if (pipeline) pipeline->Prepare(next);
  };
  RunnerStats stats;
  auto close_all = [&] {
    table.Close();
    if (matches_table) matches_table->Close();
    if (points_table) points_table->Close();
    outputs.Close();
    pictures.Close();
  };
  try {
    stats = StreamRunner(source.get(), runner_options).Run(process, look_ahead);
  } catch (const Error&) {
    close_all();  // the rows so far stay
    throw;
  }
  close_all();
  if (stats.processed > 0 && misfits == stats.processed) {
    throw Error(fmt::format(
        "planes: {} (in every frame; {} written with no planes)", first_message, job.out));
  }
  nlohmann::json summary = {
      {"method", job.method},
      {"triangulation", job.triangulation},
      {"frames", stats.processed},
      {"frames_with_planes", with_planes},
      {"plane_rows", plane_rows},
      {"matches_per_frame", stats.processed > 0 ? double(total_matches) / stats.processed : 0.0},
      {"points_per_frame", stats.processed > 0 ? double(total_points) / stats.processed : 0.0},
      {"seconds", stats.seconds},
      {"fps", stats.seconds > 0 ? stats.processed / stats.seconds : 0.0},
      {"runner", RunnerJson(stats, job.stats)},
      {"outputs", OutputsJson(outputs)},
      {"output", job.out}};
  if (rows_fitted > 0) {
    const Eigen::Vector4d mean = rows_sum / rows_fitted;
    summary["rows"] = {{"frames", rows_fitted},
                       {"corrected", options.correct_rows},
                       {"offset_px", mean(0)},
                       {"rotation_px", mean(1)},
                       {"tilt_px", mean(2)},
                       {"per_disparity", mean(3)},
                       {"max_px", rows_max_px}};
  }
  if (health) summary["epipolar"] = HealthSummary(*health, "planes");
  if (options.self_calibrate && rig) {
    const StereoRig final_rig = refined_rig.value_or(*rig);
    summary["self_calibration"] = {{"updates", rig_updates},
                                   {"turned_deg", RightRotationDifferenceDeg(final_rig, *rig)}};
    if (!job.save_rig.empty()) {
      WriteRig(job.save_rig, final_rig);
      summary["self_calibration"]["saved"] = job.save_rig;
    }
  }
  if (!first_message.empty()) summary["message"] = first_message;
  pictures.AddTo(&summary);
  return summary;
}

}  // namespace stereotrack::apps
