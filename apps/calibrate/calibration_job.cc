#include "calibrate/calibration_job.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <tuple>

#include "common/summary_json.h"
#include "stereotrack/calib/board_detector.h"
#include "stereotrack/calib/board_time_tracks.h"
#include "stereotrack/calib/coverage.h"
#include "stereotrack/calib/moving_board_calibration.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/frame_source.h"
#include "stereotrack/io/pose_csv.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/progress_bar.h"
#include "stereotrack/viz/coverage_image.h"

namespace stereotrack::apps {
namespace {

using nlohmann::json;

// Every detection of one camera: the views with a board and the names of images without.
struct Detections {
  std::vector<CalibrationView> views;
  std::vector<BoardObservation> observations;
  /// Frame index and time of each view.
  std::vector<std::pair<int, double>> frames;
  std::vector<std::string> not_found;
  /// The first image without the board (for a guess at the board the user meant).
  cv::Mat first_not_found;
};

struct StereoDetections {
  Detections left;
  Detections right;
  std::vector<StereoCalibrationView> stereo;
};

// All images of one run must be of one size.
class ImageSizeCheck {
 public:
  void Check(const cv::Mat& image, const std::string& name) {
    if (!size_) {
      size_ = image.size();
      first_ = name;
    }
    THROW_CHECK(image.size() == *size_,
                "{} is {}x{} but {} is {}x{}; all calibration images "
                "must be of one size",
                name,
                image.cols,
                image.rows,
                first_,
                size_->width,
                size_->height);
  }
  cv::Size size() const { return size_.value_or(cv::Size()); }

 private:
  std::optional<cv::Size> size_;
  std::string first_;
};

void Add(const BoardDetector& detector,
         const cv::Mat& image,
         const std::string& name,
         int frame,
         double time_s,
         Detections* detections) {
  BoardObservation found = detector.Detect(image);
  if (!found.found) {
    if (detections->not_found.empty()) detections->first_not_found = image.clone();
    detections->not_found.push_back(name);
    return;
  }
  detections->views.push_back(MakeView(name, detector.CornerPositions(), found));
  detections->observations.push_back(std::move(found));
  detections->frames.emplace_back(frame, time_s);
}

// `count` of `items` spread evenly over them (all where there are no more).
template <typename T>
std::vector<T> Spread(const std::vector<T>& items, int count) {
  if (static_cast<int>(items.size()) <= count) return items;
  std::vector<T> kept;
  for (int i = 0; i < count; ++i) {
    kept.push_back(items[std::lround(double(i) * (items.size() - 1) / (count - 1))]);
  }
  return kept;
}

// Keeps `max_views` of the views spread evenly over them (0: all), with their observations and
// frames; returns how many there were.
int Thin(int max_views, Detections* detections) {
  const int found = static_cast<int>(detections->views.size());
  if (max_views == 0) return found;
  detections->views = Spread(detections->views, max_views);
  detections->observations = Spread(detections->observations, max_views);
  detections->frames = Spread(detections->frames, max_views);
  return found;
}

// The warning for views thinned by Thin (each: how many were found, how many calibrate, of
// what), or none.
std::vector<std::string> ThinningWarning(
    const std::vector<std::tuple<int, size_t, std::string>>& thinned) {
  std::vector<std::string> parts;
  for (const auto& [found, used, what] : thinned) {
    if (found != static_cast<int>(used)) {
      parts.push_back(fmt::format("{} of the {} {}", used, found, what));
    }
  }
  if (parts.empty()) return {};
  return {
      fmt::format("{} found calibrate, spread evenly over them (--max-views; OpenCV's solver "
                  "takes time with the cube of the count; 0 uses all)",
                  fmt::join(parts, ", "))};
}

// The board pose of every kept view in the (left) camera, as a trajectory CSV that
// `stereotrack eval` compares with a simulated scene's truth.
void WritePoses(const std::string& path,
                const Detections& detections,
                const MonoCalibration& calibration) {
  CsvWriter poses(path, PoseCsvColumns());
  size_t k = 0;
  for (size_t v = 0; v < calibration.views.size(); ++v) {
    if (calibration.views[v].rejected) continue;
    poses.Row(PoseCsvRow(detections.frames[v].first,
                         detections.frames[v].second,
                         calibration.cam_from_board.at(k++),
                         true));
  }
  poses.Close();
}

// What to tell a user whose board was not found in an image: the chessboard count that image
// shows where one near the given count finds it (FindChessboardSizeNear), else how counts go.
std::string BoardHint(const Detections& detections, const BoardSpec& board) {
  if (board.type == BoardSpec::Type::kChessboard && !detections.first_not_found.empty()) {
    if (const std::optional<cv::Size> seen =
            FindChessboardSizeNear(detections.first_not_found, board.InnerCorners())) {
      return fmt::format(
          "{} shows a chessboard of {}x{} inner corners: --board chessboard:{}x{}:{}",
          detections.not_found.front(),
          seen->width,
          seen->height,
          seen->width,
          seen->height,
          board.square_mm);
    }
  }
  return "check the board string (a chessboard counts inner corners: a board of 10x7 squares "
         "is chessboard:9x6:SIZE)";
}

void RequireBoard(const Detections& detections,
                  int num_images,
                  const BoardSpec& board,
                  const std::string& side) {
  THROW_CHECK(!detections.views.empty(),
              "{}no board {} found in any of the {} image(s); {}",
              side,
              board.ToString(),
              num_images,
              BoardHint(detections, board));
}

// A warning where the board was missed in most images (a wrong board string calibrates from the
// few where a part of the board happens to match): empty otherwise.
std::vector<std::string> BoardWarnings(const Detections& detections,
                                       int num_images,
                                       const BoardSpec& board,
                                       const std::string& side) {
  if (2 * detections.not_found.size() <= static_cast<size_t>(num_images)) return {};
  return {fmt::format("{}the board {} was found in only {} of {} images; {}",
                      side,
                      board.ToString(),
                      num_images - detections.not_found.size(),
                      num_images,
                      BoardHint(detections, board))};
}

json ViewsJson(const std::vector<ViewReport>& reports) {
  json views = json::array();
  for (const ViewReport& view : reports) {
    views.push_back({{"name", view.name},
                     {"rms_px", view.rms_px},
                     {"points", view.num_points},
                     {"rejected", view.rejected}});
  }
  return views;
}

json CameraJson(const MonoCalibration& calibration,
                const std::vector<CalibrationView>& views,
                cv::Size size) {
  const Camera& camera = calibration.camera;
  const cv::Mat d = camera.DistortionCoeffs();
  std::vector<double> distortion(d.begin<double>(), d.end<double>());
  std::vector<double> distortion_std(calibration.std_dev.begin() + 4,
                                     calibration.std_dev.begin() + 4 + distortion.size());
  return {{"fx", camera.fx()},
          {"fy", camera.fy()},
          {"cx", camera.cx()},
          {"cy", camera.cy()},
          {"distortion", distortion},
          {"std",
           {{"fx", calibration.std_dev[0]},
            {"fy", calibration.std_dev[1]},
            {"cx", calibration.std_dev[2]},
            {"cy", calibration.std_dev[3]},
            {"distortion", distortion_std}}},
          {"rms_px", calibration.rms_px},
          {"views_used", calibration.NumKeptViews()},
          {"coverage", CornerCoverage(views, calibration.views, size).Fraction()},
          {"views", ViewsJson(calibration.views)}};
}

std::string CoveragePath(const CalibrationJob& job) {
  if (!job.coverage.empty()) return job.coverage;
  if (job.out.empty()) return "";
  const std::filesystem::path out(job.out);
  return (out.parent_path() / (out.stem().string() + "_coverage.png")).string();
}

// The stereo summary, with the rig file and the coverage picture written where the job asks.
json StereoSummary(const CalibrationJob& job,
                   const BoardSpec& board,
                   const StereoCalibration& result,
                   const std::vector<CalibrationView>& left_views,
                   const std::vector<CalibrationView>& right_views,
                   cv::Size size) {
  json summary = {{"mode", "stereo"},
                  {"board", board.ToString()},
                  {"image_width", size.width},
                  {"image_height", size.height},
                  {"rms_px", result.rms_px},
                  {"epipolar_px", result.epipolar_px},
                  {"baseline_mm", result.rig.BaselineMm()},
                  {"rectification", RectificationJson(result.rig)},
                  {"views", ViewsJson(result.views)},
                  {"left", CameraJson(result.left, left_views, size)},
                  {"right", CameraJson(result.right, right_views, size)}};
  if (!job.out.empty()) {
    WriteRig(job.out, result.rig, result.rms_px);
    summary["output"] = job.out;
  }
  if (const std::string coverage = CoveragePath(job); !coverage.empty()) {
    cv::Mat picture;
    cv::hconcat(DrawCoverage(left_views, result.left.views, size, "left"),
                DrawCoverage(right_views, result.right.views, size, "right"),
                picture);
    WriteImageFile(coverage, picture);
    summary["coverage_png"] = coverage;
  }
  return summary;
}

json RunMono(const CalibrationJob& job, const BoardDetector& detector) {
  FrameSourceOptions source_options;
  source_options.grayscale = true;
  std::unique_ptr<FrameSource> source = OpenFrameSource(job.images, source_options);
  ProgressBar progress("detecting", source->NumFrames().value_or(0));
  Detections detections;
  ImageSizeCheck size;
  int num_images = 0;
  Frame frame;
  while (source->Read(&frame)) {
    size.Check(frame.image, frame.name);
    Add(detector, frame.image, frame.name, frame.index, frame.time_s, &detections);
    ++num_images;
    progress.Step();
  }
  progress.Finish();
  RequireBoard(detections, num_images, detector.spec(), "");
  std::vector<std::string> warnings = BoardWarnings(detections, num_images, detector.spec(), "");
  const int found = Thin(job.MaxViews(), &detections);
  for (std::string& w : ThinningWarning({{found, detections.views.size(), "views"}})) {
    warnings.push_back(std::move(w));
  }
  const MonoCalibration result = CalibrateMono(detections.views, size.size(), job.calibration.mono);
  json summary = {{"mode", "mono"},
                  {"board", detector.spec().ToString()},
                  {"image_width", size.size().width},
                  {"image_height", size.size().height},
                  {"images", num_images},
                  {"not_found", detections.not_found},
                  {"warnings", warnings},
                  {"rms_px", result.rms_px},
                  {"camera", CameraJson(result, detections.views, size.size())}};
  if (!job.out.empty()) {
    WriteCamera(job.out, result.camera, result.rms_px);
    summary["output"] = job.out;
  }
  if (!job.poses.empty()) {
    WritePoses(job.poses, detections, result);
    summary["poses"] = job.poses;
  }
  if (const std::string coverage = CoveragePath(job); !coverage.empty()) {
    WriteImageFile(coverage, DrawCoverage(detections.views, result.views, size.size(), "camera"));
    summary["coverage_png"] = coverage;
  }
  return summary;
}

json RunStereo(const CalibrationJob& job, const BoardDetector& detector) {
  FrameSourceOptions source_options;
  source_options.grayscale = true;
  std::unique_ptr<StereoSource> source = job.list.empty()
                                             ? OpenStereoSource(job.left, job.right, source_options)
                                             : OpenStereoSource(job.list, "", source_options);
  ProgressBar progress("detecting", source->NumFrames().value_or(0));
  StereoDetections detections;
  ImageSizeCheck size;
  int num_pairs = 0;
  StereoFrame frame;
  while (source->Read(&frame)) {
    size.Check(frame.left, frame.left_name);
    size.Check(frame.right, frame.right_name);
    const size_t left_before = detections.left.views.size();
    const size_t right_before = detections.right.views.size();
    Add(detector, frame.left, frame.left_name, frame.index, frame.time_s, &detections.left);
    Add(detector, frame.right, frame.right_name, frame.index, frame.time_s, &detections.right);
    if (detections.left.views.size() > left_before &&
        detections.right.views.size() > right_before) {
      detections.stereo.push_back(MakeStereoView(frame.left_name + " + " + frame.right_name,
                                                 detector.CornerPositions(),
                                                 detections.left.observations.back(),
                                                 detections.right.observations.back()));
    }
    ++num_pairs;
    progress.Step();
  }
  progress.Finish();
  RequireBoard(detections.left, num_pairs, detector.spec(), "left camera: ");
  RequireBoard(detections.right, num_pairs, detector.spec(), "right camera: ");
  std::vector<std::string> warnings =
      BoardWarnings(detections.left, num_pairs, detector.spec(), "left camera: ");
  for (std::string& w :
       BoardWarnings(detections.right, num_pairs, detector.spec(), "right camera: ")) {
    warnings.push_back(std::move(w));
  }
  const int max_views = job.MaxViews();
  const int found_left = Thin(max_views, &detections.left);
  const int found_right = Thin(max_views, &detections.right);
  const int found_pairs = static_cast<int>(detections.stereo.size());
  if (max_views > 0) detections.stereo = Spread(detections.stereo, max_views);
  for (std::string& w :
       ThinningWarning({{found_left, detections.left.views.size(), "left views"},
                        {found_right, detections.right.views.size(), "right views"},
                        {found_pairs, detections.stereo.size(), "pairs"}})) {
    warnings.push_back(std::move(w));
  }
  const StereoCalibration result = CalibrateStereo(detections.left.views,
                                                   detections.right.views,
                                                   detections.stereo,
                                                   size.size(),
                                                   job.calibration);
  std::vector<std::string> not_found = detections.left.not_found;
  not_found.insert(
      not_found.end(), detections.right.not_found.begin(), detections.right.not_found.end());
  json summary = StereoSummary(
      job, detector.spec(), result, detections.left.views, detections.right.views, size.size());
  summary["pairs"] = num_pairs;
  summary["unpaired"] = source->unpaired();
  summary["not_found"] = not_found;
  summary["warnings"] = warnings;
  if (!job.poses.empty()) {
    WritePoses(job.poses, detections.left, result.left);
    summary["poses"] = job.poses;
  }
  return summary;
}

// A stereo rig, its timing too, from a video of a moving board (calib/moving_board_calibration.h).
json RunStereoVideo(const CalibrationJob& job, const BoardDetectorOptions& detector_options) {
  FrameSourceOptions source_options;
  source_options.grayscale = true;
  source_options.fps = job.fps;
  source_options.deliver_unpaired = true;
  source_options.steady_times = true;
  std::unique_ptr<StereoSource> source = OpenStereoSource(job.left, job.right, source_options);
  const BoardSpec board = ParseBoardSpec(job.board);
  BoardTimeTracks tracks(board, detector_options);
  ProgressBar progress("detecting", source->NumFrames().value_or(0));
  ImageSizeCheck size;
  StereoFrame frame;
  while (source->Read(&frame)) {
    if (!frame.left.empty()) size.Check(frame.left, frame.left_name);
    if (!frame.right.empty()) size.Check(frame.right, frame.right_name);
    tracks.Add(frame);
    progress.Step();
  }
  progress.Finish();
  const int found_left = static_cast<int>(tracks.Views(RigSide::kLeft).size());
  const int found_right = static_cast<int>(tracks.Views(RigSide::kRight).size());
  const std::string seen = fmt::format("the board {} found in {} left and {} right of {} frames",
                                       board.ToString(),
                                       found_left,
                                       found_right,
                                       tracks.frames());
  MovingBoardCalibrationOptions options;
  options.calibration = job.calibration;
  options.rolling = job.rolling;
  options.max_views = job.MaxViews();
  MovingBoardCalibration result;
  try {
    result = CalibrateMovingBoard(tracks.detector().CornerPositions(),
                                  tracks.Views(RigSide::kLeft),
                                  tracks.Views(RigSide::kRight),
                                  size.size(),
                                  options);
  } catch (const Error& e) {
    throw Error(fmt::format("calibrate --time: {} ({}){}",
                            e.what(),
                            seen,
                            job.out.empty() ? "" : fmt::format("; {} not written", job.out)));
  }
  json summary =
      StereoSummary(job, board, result.stereo, result.left_views, result.right_views, size.size());
  const RigTiming& timing = result.stereo.rig.timing();
  summary["pairs"] = tracks.frames();
  summary["unpaired"] = source->unpaired();
  summary["not_found"] = json::array();
  summary["warnings"] = json::array();
  summary["timing"] = {{"time_offset_s", timing.time_offset_s},
                       {"time_offset_sigma_s", result.time.offset_sigma_s},
                       {"rolling", job.rolling},
                       {"readout_left_s", timing.readout_left_s},
                       {"readout_right_s", timing.readout_right_s},
                       {"readout_left_sigma_s", result.readout_left_sigma_s},
                       {"readout_right_sigma_s", result.readout_right_sigma_s},
                       {"epipolar_rms_before_px", result.time.rms_before_px},
                       {"epipolar_rms_after_px", result.time.rms_after_px},
                       {"points", result.time.points},
                       {"frames", tracks.frames()},
                       {"found_left", found_left},
                       {"found_right", found_right},
                       {"rotation_change_deg", result.rotation_change_deg},
                       {"translation_change_mm", result.translation_change_mm}};
  return summary;
}

std::string DescribeCamera(const std::string& name, const json& camera) {
  std::string text = fmt::format(
      "{}: fx {:.2f} ± {:.2f}  fy {:.2f} ± {:.2f}  cx {:.2f} ± {:.2f}  cy {:.2f} ± {:.2f}\n",
      name,
      camera["fx"].get<double>(),
      camera["std"]["fx"].get<double>(),
      camera["fy"].get<double>(),
      camera["std"]["fy"].get<double>(),
      camera["cx"].get<double>(),
      camera["std"]["cx"].get<double>(),
      camera["cy"].get<double>(),
      camera["std"]["cy"].get<double>());
  text += fmt::format("  distortion [{:.5f}]\n",
                      fmt::join(camera["distortion"].get<std::vector<double>>(), ", "));
  text += fmt::format("  RMS {:.4f} px over {} views, corners cover {:.0f}% of the image\n",
                      camera["rms_px"].get<double>(),
                      camera["views_used"].get<int>(),
                      100 * camera["coverage"].get<double>());
  // Each view's RMS (file names without their folder), then the rejected ones in full.
  std::vector<std::string> errors;
  for (const json& view : camera["views"]) {
    errors.push_back(
        fmt::format("{} {:.3f}{}",
                    std::filesystem::path(view["name"].get<std::string>()).filename().string(),
                    view["rms_px"].get<double>(),
                    view["rejected"].get<bool>() ? " (rejected)" : ""));
  }
  if (!errors.empty()) text += fmt::format("  per view (px): {}\n", fmt::join(errors, ", "));
  for (const json& view : camera["views"]) {
    if (view["rejected"].get<bool>()) {
      text += fmt::format("  rejected view {} ({:.3f} px, {} corners)\n",
                          view["name"].get<std::string>(),
                          view["rms_px"].get<double>(),
                          view["points"].get<int>());
    }
  }
  return text;
}

std::string DescribeTiming(const json& timing) {
  std::string text =
      fmt::format("timing: the right camera exposes {:.3f} +- {:.3f} ms after the left",
                  1e3 * timing["time_offset_s"].get<double>(),
                  1e3 * timing["time_offset_sigma_s"].get<double>());
  if (timing["rolling"].get<bool>()) {
    text += fmt::format("; readouts {:.2f} +- {:.2f} (left) and {:.2f} +- {:.2f} ms (right)",
                        1e3 * timing["readout_left_s"].get<double>(),
                        1e3 * timing["readout_left_sigma_s"].get<double>(),
                        1e3 * timing["readout_right_s"].get<double>(),
                        1e3 * timing["readout_right_sigma_s"].get<double>());
  }
  text += fmt::format(
      "\n  epipolar RMS {:.3f} -> {:.3f} px over {} corner sightings; the board found in {} "
      "left and {} right of {} frames; moving the views to one instant turned the pose by "
      "{:.3f} deg and moved the baseline by {:.3f} mm\n",
      timing["epipolar_rms_before_px"].get<double>(),
      timing["epipolar_rms_after_px"].get<double>(),
      timing["points"].get<int>(),
      timing["found_left"].get<int>(),
      timing["found_right"].get<int>(),
      timing["frames"].get<int>(),
      timing["rotation_change_deg"].get<double>(),
      timing["translation_change_mm"].get<double>());
  return text;
}

}  // namespace

void CalibrationJob::Check() const {
  const int sources = (!images.empty()) + (!left.empty() || !right.empty()) + (!list.empty());
  if (sources != 1) {
    throw UsageError(
        "calibrate: give exactly one of --images SRC (mono), --left SRC --right "
        "SRC (stereo) or --list FILE (stereo image list)");
  }
  if (left.empty() != right.empty()) {
    throw UsageError("calibrate: --left and --right go together");
  }
  if (time && (left.empty() || !list.empty())) {
    throw UsageError(
        "calibrate --time: give the video's two cameras as --left SRC --right SRC (image "
        "folders with timestamps.csv, or videos)");
  }
  if (rolling && !time) throw UsageError("calibrate: --rolling goes with --time");
  if (time && !poses.empty()) {
    throw UsageError(
        "calibrate: --poses is not written with --time (a video's views are moved "
        "to one instant, not the frames' own poses)");
  }
  if (max_views != -1 && (max_views < 3 && !(max_views == 0 && !time))) {
    throw UsageError(fmt::format(
        "--max-views: expected 3 or more{}, got {}", time ? "" : " (or 0: all)", max_views));
  }
  if (subpix_window < 1) {
    throw UsageError(
        fmt::format("--subpix-window: expected a positive half window, got {}", subpix_window));
  }
}

json RunCalibration(const CalibrationJob& job) {
  job.Check();
  BoardDetectorOptions detector_options;
  detector_options.subpix_window = job.subpix_window;
  if (job.time) return RunStereoVideo(job, detector_options);
  const BoardDetector detector(ParseBoardSpec(job.board), detector_options);
  return job.IsStereo() ? RunStereo(job, detector) : RunMono(job, detector);
}

std::string DescribeCalibration(const json& summary) {
  std::string text;
  for (const std::string& warning : summary["warnings"].get<std::vector<std::string>>()) {
    text += fmt::format("warning: {}\n", warning);
  }
  if (summary["mode"] == "mono") {
    text += fmt::format("mono calibration, {} images, board {}\n",
                        summary["images"].get<int>(),
                        summary["board"].get<std::string>());
    text += DescribeCamera("camera", summary["camera"]);
  } else {
    text += fmt::format("stereo calibration, {} pairs, board {}\n",
                        summary["pairs"].get<int>(),
                        summary["board"].get<std::string>());
    text += DescribeCamera("left", summary["left"]);
    text += DescribeCamera("right", summary["right"]);
    text += fmt::format(
        "stereo: RMS {:.4f} px, mean epipolar error {:.4f} px per image, baseline {:.3f} mm\n",
        summary["rms_px"].get<double>(),
        summary["epipolar_px"].get<double>(),
        summary["baseline_mm"].get<double>());
    if (summary.contains("timing")) text += DescribeTiming(summary["timing"]);
    for (const json& view : summary["views"]) {
      if (view["rejected"].get<bool>()) {
        text += fmt::format("  rejected pair {} ({:.3f} px)\n",
                            view["name"].get<std::string>(),
                            view["rms_px"].get<double>());
      }
    }
  }
  if (!summary["not_found"].empty()) {
    text += fmt::format("no board in: {}\n",
                        fmt::join(summary["not_found"].get<std::vector<std::string>>(), ", "));
  }
  if (summary.contains("output")) {
    text += fmt::format("wrote {}\n", summary["output"].get<std::string>());
  }
  if (summary.contains("coverage_png")) {
    text += fmt::format("wrote {}\n", summary["coverage_png"].get<std::string>());
  }
  return text;
}

}  // namespace stereotrack::apps
