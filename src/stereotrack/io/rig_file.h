#pragma once

// Rig (stereo) and camera (mono) files, DESIGN.md "Files users exchange":
//  - OpenCV: rig keys M1 D1 M2 D2 R T E F R1 R2 P1 P2 Q image_width image_height rms, with
//    R, T = right_from_left (T in mm), and the optional timing keys time_offset_s,
//    clock_drift_ppm, readout_s or readout_left_s / readout_right_s (core/rig_timing.h;
//    absent = 0); camera keys
//    camera_matrix distortion_coefficients image_width image_height (avg_reprojection_error);
//  - OpenCV's stereo_calib sample pair intrinsics.yml (M1 D1 M2 D2) + extrinsics.yml (R T ...,
//    and the timing keys);
//  - ROS camera_info YAML, one file per camera (translations in metres there, mm here; it has
//    no keys for the timing, which a ROS rig therefore reads as synchronised).

#include <optional>
#include <string>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/stereo_rig.h"

namespace stereotrack {

enum class CalibrationFormat {
  kOpenCv,      ///< One OpenCV FileStorage file (rig or camera).
  kOpenCvPair,  ///< OpenCV's intrinsics.yml + extrinsics.yml.
  kRos,         ///< ROS camera_info YAML (one per camera).
};
const char* CalibrationFormatName(CalibrationFormat format);

// What a calibration file holds: a rig or a single camera.
struct CalibrationFile {
  std::optional<StereoRig> rig;
  std::optional<Camera> camera;
  CalibrationFormat format = CalibrationFormat::kOpenCv;
  /// The stored calibration error (rig: rms; camera: avg_reprojection_error), if any.
  std::optional<double> rms_px;
};

struct LoadCalibrationOptions {
  /// extrinsics.yml for an intrinsics.yml (empty: the sibling file named extrinsics.yml).
  std::string extrinsics_path;
  /// The right camera's ROS camera_info for a stereo ROS pair (empty: mono).
  std::string ros_right_path;
  /// Image size for files that do not store one (OpenCV's intrinsics/extrinsics pair).
  std::optional<cv::Size> image_size;
};

// Reads a rig or camera file in any supported format (detected from its keys). Throws Error
// naming the file and the key for anything malformed or missing.
CalibrationFile LoadCalibration(const std::string& path,
                                const LoadCalibrationOptions& options = {});
// LoadCalibration that requires a rig / a camera (a rig's left camera does not count).
StereoRig ReadRig(const std::string& path, const LoadCalibrationOptions& options = {});
Camera ReadCamera(const std::string& path, const LoadCalibrationOptions& options = {});

// Writes an OpenCV rig file with every key of OpenCV's stereo_calib sample (E, F and the
// rectification R1 R2 P1 P2 Q computed from the rig with alpha 0).
void WriteRig(const std::string& path, const StereoRig& rig, std::optional<double> rms_px = {});
// Writes an OpenCV camera file.
void WriteCamera(const std::string& path,
                 const Camera& camera,
                 std::optional<double> avg_reprojection_error_px = {});

}  // namespace stereotrack
