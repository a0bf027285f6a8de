#pragma once

// ROS camera_info YAML (sensor_msgs/CameraInfo as camera_calibration_parsers writes it):
// image_width, image_height, camera_name, camera_matrix, distortion_model ("plumb_bob" or
// "rational_polynomial"), distortion_coefficients, rectification_matrix, projection_matrix.
// A stereo pair is two files; the right projection carries Tx = -fx' * baseline in metres.

#include <string>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/io/file_storage_reader.h"

namespace stereotrack {

// True if the file's keys look like camera_info (camera_matrix as {rows, cols, data}).
bool IsRosCameraInfo(const FileStorageReader& reader);

Camera ReadRosCamera(const FileStorageReader& reader);
// The rig from the left and right camera_info files (their R and P give the relative pose).
StereoRig ReadRosRig(const FileStorageReader& left, const FileStorageReader& right);

void WriteRosCamera(const std::string& path, const Camera& camera, const std::string& name);
// Writes left and right camera_info with the rectification of Rectify(rig) (alpha 0).
void WriteRosRig(const std::string& left_path, const std::string& right_path, const StereoRig& rig);

}  // namespace stereotrack
