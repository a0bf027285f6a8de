#include "markerpen_job.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>

#include "stereotrack/io/csv.h"
#include "stereotrack/io/frame_source.h"
#include "stereotrack/io/markerpen_file.h"
#include "stereotrack/io/rig_file.h"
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

nlohmann::json RunMarkerPenTrack(const MarkerPenJob& given) {
  MarkerPenJob job = given;
  std::string frames = job.input;
  if (!job.input.empty() && fs::is_directory(job.input) &&
      fs::exists(fs::path(job.input) / "markerpen.yaml")) {
    if (job.camera.empty()) job.camera = (fs::path(job.input) / "camera.yaml").string();
    if (job.model.empty()) job.model = (fs::path(job.input) / "markerpen.yaml").string();
    frames = (fs::path(job.input) / "cam").string();
  }
  if (frames.empty() || job.camera.empty() || job.model.empty()) {
    throw UsageError(
        "markerpen track: give --input DIR (camera.yaml, markerpen.yaml, cam/), or --input SRC "
        "with --camera and --model");
  }
  if (job.out.empty()) throw UsageError("markerpen track: give --out FILE");
  const Camera camera = ReadCamera(job.camera);
  const MarkerPenModel model = ReadMarkerPenFile(job.model);
  std::unique_ptr<MarkerPenPipeline> pipeline =
      CreateMarkerPenPipeline(job.method, camera, model, job.options);
  FrameSourceOptions source_options;
  source_options.fps = job.fps;
  std::unique_ptr<FrameSource> source = OpenFrameSource(frames, source_options);
  LineOutputs outputs(job.outputs);
  CsvWriter table(job.out, MarkerPenColumns());
  int processed = 0, found = 0, acquisitions = 0;
  double track_seconds = 0;
  Frame frame;
  try {
    while (source->Read(&frame)) {
      const auto start = std::chrono::steady_clock::now();
      const MarkerPenResult result = pipeline->Process(frame);
      track_seconds += SecondsSince(start);
      table.Row(Cells(result));
      outputs.Send(PoseLine(result));
      ++processed;
      found += result.found;
      acquisitions += result.acquired;
    }
  } catch (const Error&) {
    table.Close();  // the rows so far stay
    outputs.Close();
    throw;
  }
  table.Close();
  outputs.Close();
  if (processed > 0 && found == 0) {
    spdlog::warn("markerpen: the pen was not found in any of {} frames (dictionary {}, ids of {})",
                 processed,
                 model.dictionary,
                 job.model);
  }
  return {{"method", job.method},
          {"frames", processed},
          {"found", found},
          {"acquisitions", acquisitions},
          {"track_seconds", track_seconds},
          {"fps", track_seconds > 0 ? processed / track_seconds : 0.0},
          {"output", job.out}};
}

}  // namespace stereotrack::apps
