// The table of fuzz targets (fuzz_target.h): each reads what the program reads, with the
// function the program calls, then checks that what came back is something the program can use.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz_target.h"
#include "stereotrack/ball/goal_file.h"
#include "stereotrack/calib/board.h"
#include "stereotrack/eval/evaluation.h"
#include "stereotrack/io/capture_source.h"
#include "stereotrack/io/csv.h"
#include "stereotrack/io/fault_injection.h"
#include "stereotrack/io/frame_timestamps.h"
#include "stereotrack/io/image_list.h"
#include "stereotrack/io/ipv4_address.h"
#include "stereotrack/io/middlebury_calib.h"
#include "stereotrack/io/pose_csv.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/markerpen/markerpen_file.h"
#include "stereotrack/pen/hershey_font.h"
#include "stereotrack/pen/pen_file.h"
#include "stereotrack/pen/svc_file.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/parse.h"

namespace stereotrack {
namespace {

void ExpectUsable(const Camera& camera) {
  FUZZ_EXPECT(camera.width() > 0 && camera.height() > 0);
  FUZZ_EXPECT(camera.fx() > 0 && camera.fy() > 0);
  for (double p : camera.params()) FUZZ_EXPECT(std::isfinite(p));
}

void ExpectUsable(const StereoRig& rig) {
  ExpectUsable(rig.left());
  ExpectUsable(rig.right());
  FUZZ_EXPECT(rig.left().size() == rig.right().size());
  FUZZ_EXPECT(std::isfinite(rig.BaselineMm()) && rig.BaselineMm() > 0);
  FUZZ_EXPECT(std::abs(rig.left_from_right().rotation.norm() - 1) < 1e-6);
  const RigTiming& timing = rig.timing();
  FUZZ_EXPECT(std::isfinite(timing.time_offset_s) && std::isfinite(timing.clock_drift_ppm));
  FUZZ_EXPECT(timing.readout_left_s >= 0 && timing.readout_right_s >= 0);
}

void ReadCalibration(const std::string& path) {
  const CalibrationFile file = LoadCalibration(path);
  FUZZ_EXPECT(file.rig.has_value() != file.camera.has_value());
  if (file.rig) ExpectUsable(*file.rig);
  if (file.camera) ExpectUsable(*file.camera);
  if (file.rms_px) FUZZ_EXPECT(std::isfinite(*file.rms_px));
}

// The input split at its first line "---8<---" into OpenCV's intrinsics.yml and extrinsics.yml.
void ReadIntrinsicsAndExtrinsics(const std::string& path) {
  std::string text;
  {
    std::ifstream file(path, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  }
  const std::string cut = "\n---8<---\n";
  const size_t at = text.find(cut);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  const std::string intrinsics = folder + "/intrinsics.yml";
  const std::string extrinsics = folder + "/extrinsics.yml";
  std::ofstream(intrinsics, std::ios::binary | std::ios::trunc) << text.substr(0, at);
  std::ofstream(extrinsics, std::ios::binary | std::ios::trunc)
      << (at == std::string::npos ? "" : text.substr(at + cut.size()));
  LoadCalibrationOptions options;
  options.image_size = cv::Size(640, 480);
  ExpectUsable(ReadRig(intrinsics, options));
}

void ReadCsv(const std::string& path) {
  const CsvTable table = CsvTable::Read(path);
  FUZZ_EXPECT(!table.columns().empty());
  for (int row = 0; row < table.NumRows(); ++row) {
    for (const std::string& column : table.columns()) table.Text(row, column);
  }
  if (table.Has("qw") && table.NumRows() > 0) {
    const Rigid3d pose = PoseFromCsvRow(table, 0);
    FUZZ_EXPECT(std::abs(pose.rotation.norm() - 1) < 1e-6);
  }
  if (table.Has("frame") && table.Has("time_s")) Evaluate(table, table);
}

void ReadTimestamps(const std::string& path) {
  const FrameTimestamps stamps = ReadFrameTimestamps(path);
  double last = -INFINITY;
  for (const auto& [frame, time_s] : stamps.time_s) {
    FUZZ_EXPECT(frame >= 0 && std::isfinite(time_s) && time_s > last);
    last = time_s;
  }
  SteadyTimes(stamps.time_s);
}

void ReadMiddlebury(const std::string& path) {
  const MiddleburyCalib calib = ReadMiddleburyCalib(path);
  ExpectUsable(calib.Rig());
}

void ReadSvcFile(const std::string& path) {
  for (const HandwritingSample& sample : ReadSvc(path)) {
    FUZZ_EXPECT(std::isfinite(sample.time_s) && std::isfinite(sample.x_mm) &&
                std::isfinite(sample.y_mm));
  }
}

void ReadFont(const std::string& path) {
  const StrokeFont font = ReadHersheyFont(path);
  for (const auto& [c, glyph] : font.glyphs) {
    FUZZ_EXPECT(glyph.right >= glyph.left);
    for (const auto& stroke : glyph.strokes) FUZZ_EXPECT(!stroke.empty());
  }
}

void ReadBoard(const std::string& text) {
  const BoardSpec board = ParseBoardSpec(text);
  FUZZ_EXPECT(!board.CornerPositions().empty());
  FUZZ_EXPECT(ParseBoardSpec(board.ToString()).ToString() == board.ToString());
}

void ReadCameraSpec(const std::string& text) {
  const CaptureSpec spec = ParseV4l2Spec(text);
  FUZZ_EXPECT(!spec.target.empty());
  FUZZ_EXPECT(spec.width >= 0 && spec.height >= 0 && std::isfinite(spec.fps) && spec.fps >= 0);
}

void ReadHostPort(const std::string& text) {
  const auto [host, port] = ParseHostPort(text, "--tcp-connect");
  Ipv4Address(host, port, "--tcp-connect");
}

}  // namespace

const std::vector<FuzzTarget>& FuzzTargets() {
  static const std::vector<FuzzTarget> targets = {
      {"calibration",
       "rig.yaml",
       "rig and camera files (OpenCV, ROS camera_info)",
       ReadCalibration},
      {"opencv_pair",
       "pair.yml",
       "OpenCV's intrinsics.yml + extrinsics.yml",
       ReadIntrinsicsAndExtrinsics},
      {"middlebury", "calib.txt", "Middlebury calib.txt", ReadMiddlebury},
      {"pen",
       "pen.yaml",
       "pen.yaml",
       [](const std::string& path) { ReadPenFile(path).Check(path); }},
      {"goal",
       "goal.yaml",
       "goal.yaml",
       [](const std::string& path) { ReadGoalFile(path).Check(path); }},
      {"markerpen",
       "markerpen.yaml",
       "markerpen.yaml",
       [](const std::string& path) { ReadMarkerPenFile(path).Check(path); }},
      {"svc", "input.svc", "BDALab .svc handwriting", ReadSvcFile},
      {"hershey", "font.jhf", "Hershey .jhf fonts", ReadFont},
      {"image_list",
       "list.xml",
       "OpenCV image lists",
       [](const std::string& path) {
         for (const std::string& image : ReadImageList(path)) FUZZ_EXPECT(!image.empty());
       }},
      {"csv", "truth.csv", "truth, estimate and pose CSVs (and eval of one)", ReadCsv},
      {"timestamps", "timestamps.csv", "timestamps.csv", ReadTimestamps},
      {"fault_plan",
       "plan.csv",
       "--faults plans",
       [](const std::string& path) {
         for (const PlannedFault& fault : ReadFaultPlan(path)) {
           FUZZ_EXPECT(fault.position >= 0 && fault.seconds >= 0 && fault.seconds <= 60);
           FUZZ_EXPECT(FaultName(fault.fault) != "?");
         }
       }},
      {"board", "", "board strings (chessboard:9x6:25, charuco:...)", ReadBoard},
      {"camera_spec", "", "v4l2:/dev/video0?width=...&height=...&fps=...", ReadCameraSpec},
      {"host_port", "", "HOST:PORT of --tcp-connect, --udp", ReadHostPort},
      {"size",
       "",
       "WIDTHxHEIGHT flag values",
       [](const std::string& text) {
         const auto [width, height] = ParseSize(text, "--size");
         FUZZ_EXPECT(width > 0 && height > 0);
       }},
  };
  return targets;
}

}  // namespace stereotrack
