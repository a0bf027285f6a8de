// stereotrack rig: read a rig or camera file in any supported format, summarise, convert.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "calibrate/rig_refine_command.h"
#include "commands.h"
#include "common/summary_json.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/ros_camera_info.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/parse.h"

namespace stereotrack::apps {
namespace {

using nlohmann::json;

struct RigArgs {
  std::string file;
  std::string right;
  std::string extrinsics;
  std::string image_size;
  std::string to;
  std::string out;
  bool json = false;
};

json CameraSummary(const Camera& camera) {
  const cv::Mat d = camera.DistortionCoeffs();
  return {{"width", camera.width()},
          {"height", camera.height()},
          {"fx", camera.fx()},
          {"fy", camera.fy()},
          {"cx", camera.cx()},
          {"cy", camera.cy()},
          {"distortion", std::vector<double>(d.begin<double>(), d.end<double>())},
          {"horizontal_fov_deg", 2 * std::atan(camera.width() / (2 * camera.fx())) * 180 / M_PI}};
}

constexpr double kMinPlausibleBaselineMm = 10;
constexpr double kMaxPlausibleBaselineMm = 5000;

json Summary(const CalibrationFile& file, const std::string& path) {
  json summary = {{"file", path}, {"format", CalibrationFormatName(file.format)}};
  if (file.rms_px) summary["rms_px"] = *file.rms_px;
  if (file.camera) {
    summary["kind"] = "camera";
    summary["camera"] = CameraSummary(*file.camera);
    return summary;
  }
  const StereoRig& rig = *file.rig;
  const Eigen::AngleAxisd rotation(rig.left_from_right().rotation);
  summary["kind"] = "rig";
  summary["left"] = CameraSummary(rig.left());
  summary["right"] = CameraSummary(rig.right());
  summary["baseline_mm"] = rig.BaselineMm();
  summary["left_from_right_rotation_deg"] = rotation.angle() * 180 / M_PI;
  const Eigen::Vector3d t = rig.left_from_right().translation;
  summary["left_from_right_translation_mm"] = {t.x(), t.y(), t.z()};
  summary["rectification"] = RectificationJson(rig);
  summary["timing"] = {{"time_offset_s", rig.timing().time_offset_s},
                       {"clock_drift_ppm", rig.timing().clock_drift_ppm},
                       {"readout_left_s", rig.timing().readout_left_s},
                       {"readout_right_s", rig.timing().readout_right_s}};
  // A stereo rig's cameras stand a centimetre to a few metres apart: outside that, T is in
  // other units than stereotrack's millimetres (OpenCV's samples calibrate with a square of 1,
  // so T comes out in board squares).
  summary["warnings"] = json::array();
  if (rig.BaselineMm() < kMinPlausibleBaselineMm || rig.BaselineMm() > kMaxPlausibleBaselineMm) {
    summary["warnings"].push_back(fmt::format(
        "a baseline of {:.3f} mm is implausible for a stereo rig ({} to {} mm): the file's T is "
        "probably in other units (board squares, where the calibration took a square of 1, as "
        "OpenCV's samples do; metres); stereotrack's files are in mm",
        rig.BaselineMm(),
        kMinPlausibleBaselineMm,
        kMaxPlausibleBaselineMm));
  }
  return summary;
}

std::string Describe(const json& s) {
  std::string text = fmt::format("{}: {} file ({})\n",
                                 s["file"].get<std::string>(),
                                 s["kind"].get<std::string>(),
                                 s["format"].get<std::string>());
  if (s.contains("warnings")) {
    for (const json& warning : s["warnings"]) {
      text += fmt::format("warning: {}\n", warning.get<std::string>());
    }
  }
  auto camera = [](const std::string& name, const json& c) {
    return fmt::format(
        "  {}: {}x{}, fx {:.2f} fy {:.2f}, cx {:.2f} cy {:.2f}, "
        "horizontal FOV {:.1f} deg, distortion [{:.5f}]\n",
        name,
        c["width"].get<int>(),
        c["height"].get<int>(),
        c["fx"].get<double>(),
        c["fy"].get<double>(),
        c["cx"].get<double>(),
        c["cy"].get<double>(),
        c["horizontal_fov_deg"].get<double>(),
        fmt::join(c["distortion"].get<std::vector<double>>(), ", "));
  };
  if (s["kind"] == "camera") {
    text += camera("camera", s["camera"]);
  } else {
    text += camera("left", s["left"]) + camera("right", s["right"]);
    const json& r = s["rectification"];
    text += fmt::format(
        "  baseline {:.3f} mm, cameras {:.3f} deg apart\n  rectification: turns left {:.3f} deg, "
        "right {:.3f} deg; rectified focal {:.2f} px; {:.0f}% of the rectified image valid when "
        "keeping all pixels (alpha 1)\n",
        s["baseline_mm"].get<double>(),
        s["left_from_right_rotation_deg"].get<double>(),
        r["left_rotation_deg"].get<double>(),
        r["right_rotation_deg"].get<double>(),
        r["rectified_focal_px"].get<double>(),
        100 * r["valid_area_fraction_alpha1"].get<double>());
    const json& timing = s["timing"];
    const double offset = timing["time_offset_s"].get<double>();
    const double drift = timing["clock_drift_ppm"].get<double>();
    const double readout_left = timing["readout_left_s"].get<double>();
    const double readout_right = timing["readout_right_s"].get<double>();
    const std::string drifting =
        drift == 0
            ? std::string()
            : fmt::format(" at stamp 0, {:+.1f} ms more every 100 s (clock drift {:.1f} ppm)",
                          1e-1 * drift,
                          drift);
    text += offset == 0 && drift == 0 && readout_left == 0 && readout_right == 0
                ? "  timing: synchronised global shutters (no timing keys)\n"
                : fmt::format(
                      "  timing: the right camera exposes {:.3f} ms after the left{}; readout "
                      "(rolling shutter, top to bottom) left {:.3f} ms, right {:.3f} ms\n",
                      1e3 * offset,
                      drifting,
                      1e3 * readout_left,
                      1e3 * readout_right);
  }
  if (s.contains("rms_px"))
    text += fmt::format("  stored RMS {:.4f} px\n", s["rms_px"].get<double>());
  return text;
}

// Writes the file in the requested format; returns the paths written.
std::vector<std::string> Convert(const CalibrationFile& file, const RigArgs& args) {
  if (args.to == "opencv") {
    if (file.rig) {
      WriteRig(args.out, *file.rig, file.rms_px);
    } else {
      WriteCamera(args.out, *file.camera, file.rms_px);
    }
    return {args.out};
  }
  if (file.camera) {
    WriteRosCamera(args.out, *file.camera, std::filesystem::path(args.out).stem().string());
    return {args.out};
  }
  // A ROS stereo pair is two files: <stem>_left.yaml and <stem>_right.yaml.
  const std::filesystem::path out(args.out);
  const std::string stem = (out.parent_path() / out.stem()).string();
  const std::string left = stem + "_left.yaml";
  const std::string right = stem + "_right.yaml";
  WriteRosRig(left, right, *file.rig);
  if (!file.rig->timing().Synchronised()) {
    spdlog::warn(
        "rig: ROS camera_info has no keys for the timing (time_offset_s, readout); {} "
        "and {} leave it out",
        left,
        right);
  }
  return {left, right};
}

void RunRig(const RigArgs& args) {
  if (!args.to.empty() && args.out.empty()) throw UsageError("rig: --to needs --out FILE");
  if (args.to.empty() && !args.out.empty()) throw UsageError("rig: --out needs --to opencv|ros");
  LoadCalibrationOptions options;
  options.extrinsics_path = args.extrinsics;
  options.ros_right_path = args.right;
  if (!args.image_size.empty()) {
    try {
      const auto [w, h] = ParseSize(args.image_size, "--image-size");
      options.image_size = cv::Size(w, h);
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
  }
  const CalibrationFile file = LoadCalibration(args.file, options);
  json summary = Summary(file, args.file);
  if (!args.to.empty()) summary["written"] = Convert(file, args);
  if (args.json) {
    std::cout << summary.dump(2) << std::endl;
    return;
  }
  std::cout << Describe(summary);
  if (summary.contains("written")) {
    for (const auto& path : summary["written"])
      std::cout << "wrote " << path.get<std::string>() << "\n";
  }
}

}  // namespace

void AddRigCommand(CLI::App& app) {
  auto args = std::make_shared<RigArgs>();
  CLI::App* command = app.add_subcommand(
      "rig",
      "Summarise a rig or camera file (OpenCV, OpenCV intrinsics+extrinsics, ROS) and "
      "convert between formats");
  command->add_option("file", args->file, "Rig or camera file");
  command->add_option("--right", args->right, "ROS: the right camera_info of a stereo pair");
  command->add_option("--extrinsics",
                      args->extrinsics,
                      "OpenCV pair: extrinsics.yml (default: beside the intrinsics file)");
  command->add_option("--image-size",
                      args->image_size,
                      "WIDTHxHEIGHT for files that store no size (OpenCV's intrinsics.yml)");
  command->add_option("--to", args->to, "Convert to this format")
      ->check(CLI::IsMember({"opencv", "ros"}));
  command->add_option(
      "--out", args->out, "Converted file (ROS rig: <stem>_left.yaml and <stem>_right.yaml)");
  command->add_flag("--json", args->json, "Print the summary as JSON");
  AddRigRefineCommand(command);
  command->require_subcommand(0, 1);
  command->callback([args, command] {
    if (command->get_subcommands().empty()) {
      if (args->file.empty()) throw UsageError("rig: give a rig or camera file (or: rig refine)");
      RunRig(*args);
    }
  });
}

}  // namespace stereotrack::apps
