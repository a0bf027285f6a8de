#include "stereotrack/io/rig_file.h"

#include <filesystem>
#include <opencv2/core/eigen.hpp>

#include "stereotrack/core/rectification.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/io/file_storage_reader.h"
#include "stereotrack/io/ros_camera_info.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

std::optional<cv::Size> StoredImageSize(const FileStorageReader& reader) {
  if (!reader.Has("image_width") && !reader.Has("image_height")) return std::nullopt;
  const cv::Size size(reader.Int("image_width"), reader.Int("image_height"));
  THROW_CHECK(size.width > 0 && size.height > 0,
              "{}: image_width and image_height must be positive, got {}x{}",
              reader.path(),
              size.width,
              size.height);
  return size;
}

cv::Size ImageSize(const FileStorageReader& reader, const LoadCalibrationOptions& options) {
  if (auto stored = StoredImageSize(reader)) return *stored;
  THROW_CHECK(options.image_size.has_value(),
              "{}: the file stores no image size (keys image_width, image_height); give it "
              "explicitly, e.g. --image-size 640x480",
              reader.path());
  return *options.image_size;
}

StereoRig ReadRigKeys(const FileStorageReader& intrinsics,
                      const FileStorageReader& extrinsics,
                      cv::Size size) {
  Camera left = ReadCameraKeys(intrinsics, "M1", "D1", size);
  Camera right = ReadCameraKeys(intrinsics, "M2", "D2", size);
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  cv::cv2eigen(extrinsics.Matrix("R", 3, 3), r);
  cv::cv2eigen(extrinsics.Matrix("T", 3, 1), t);
  THROW_CHECK(std::abs(r.determinant() - 1.0) < 1e-3 &&
                  (r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-3,
              "{}: key 'R' is not a rotation matrix",
              extrinsics.path());
  THROW_CHECK(
      t.norm() > 0, "{}: key 'T' is zero; expected the baseline translation", extrinsics.path());
  const Rigid3d right_from_left(r, t);
  return StereoRig(std::move(left), std::move(right), right_from_left.Inverse());
}

std::string SiblingExtrinsics(const std::string& intrinsics_path) {
  const fs::path path(intrinsics_path);
  std::string name = path.filename().string();
  const size_t at = name.find("intrinsics");
  if (at != std::string::npos) {
    name.replace(at, 10, "extrinsics");
  } else {
    name = "extrinsics.yml";
  }
  return (path.parent_path() / name).string();
}

std::optional<double> OptionalReal(const FileStorageReader& reader, const std::string& key) {
  if (!reader.Has(key)) return std::nullopt;
  return reader.Real(key);
}

// The optional timing keys (rig_timing.h): time_offset_s, clock_drift_ppm, and readout_s for
// both cameras or readout_left_s / readout_right_s; absent keys are 0.
RigTiming ReadRigTiming(const FileStorageReader& reader, const std::string& path) {
  RigTiming timing;
  timing.time_offset_s = OptionalReal(reader, "time_offset_s").value_or(0.0);
  timing.clock_drift_ppm = OptionalReal(reader, "clock_drift_ppm").value_or(0.0);
  const std::optional<double> both = OptionalReal(reader, "readout_s");
  const std::optional<double> left = OptionalReal(reader, "readout_left_s");
  const std::optional<double> right = OptionalReal(reader, "readout_right_s");
  THROW_CHECK(!both || (!left && !right),
              "{}: readout_s is both cameras' readout; it cannot stand beside readout_left_s or "
              "readout_right_s",
              path);
  timing.readout_left_s = both.value_or(left.value_or(0.0));
  timing.readout_right_s = both.value_or(right.value_or(0.0));
  timing.Check(path);
  return timing;
}

}  // namespace

const char* CalibrationFormatName(CalibrationFormat format) {
  switch (format) {
    case CalibrationFormat::kOpenCv:
      return "opencv";
    case CalibrationFormat::kOpenCvPair:
      return "opencv intrinsics+extrinsics";
    case CalibrationFormat::kRos:
      return "ros";
  }
  return "?";
}

CalibrationFile LoadCalibration(const std::string& path, const LoadCalibrationOptions& options) {
  const FileStorageReader reader(path);
  CalibrationFile file;
  if (reader.Has("M1")) {
    if (reader.Has("R") || reader.Has("T")) {
      file.rig = ReadRigKeys(reader, reader, ImageSize(reader, options));
      file.rig->set_timing(ReadRigTiming(reader, path));
      file.rms_px = OptionalReal(reader, "rms");
    } else {
      const std::string extrinsics_path =
          options.extrinsics_path.empty() ? SiblingExtrinsics(path) : options.extrinsics_path;
      THROW_CHECK(fs::exists(extrinsics_path),
                  "{}: has intrinsics (M1 D1 M2 D2) but no R, T, and its extrinsics file {} does "
                  "not exist",
                  path,
                  extrinsics_path);
      const FileStorageReader extrinsics(extrinsics_path);
      file.rig = ReadRigKeys(reader, extrinsics, ImageSize(reader, options));
      file.rig->set_timing(ReadRigTiming(extrinsics, extrinsics_path));
      file.format = CalibrationFormat::kOpenCvPair;
    }
  } else if (IsRosCameraInfo(reader)) {
    file.format = CalibrationFormat::kRos;
    if (options.ros_right_path.empty()) {
      file.camera = ReadRosCamera(reader);
    } else {
      file.rig = ReadRosRig(reader, FileStorageReader(options.ros_right_path));
    }
  } else if (reader.Has("camera_matrix")) {
    file.camera = ReadCameraKeys(
        reader, "camera_matrix", "distortion_coefficients", ImageSize(reader, options));
    file.rms_px = OptionalReal(reader, "avg_reprojection_error");
  } else {
    ThrowError(
        "{}: neither a rig nor a camera file: expected the keys M1 D1 M2 D2 R T (OpenCV "
        "stereo), camera_matrix distortion_coefficients (OpenCV camera) or a ROS camera_info",
        path);
  }
  return file;
}

StereoRig ReadRig(const std::string& path, const LoadCalibrationOptions& options) {
  CalibrationFile file = LoadCalibration(path, options);
  THROW_CHECK(file.rig.has_value(),
              "{}: is a single-camera file; expected a stereo rig (keys M1 D1 M2 D2 R T)",
              path);
  return std::move(*file.rig);
}

Camera ReadCamera(const std::string& path, const LoadCalibrationOptions& options) {
  CalibrationFile file = LoadCalibration(path, options);
  THROW_CHECK(file.camera.has_value(),
              "{}: is a stereo rig file; expected a camera file (keys camera_matrix, "
              "distortion_coefficients)",
              path);
  return std::move(*file.camera);
}

void WriteRig(const std::string& path, const StereoRig& rig, std::optional<double> rms_px) {
  const Rigid3d right_from_left = rig.right_from_left();
  cv::Mat r;
  cv::Mat t;
  cv::Mat e;
  cv::Mat f;
  cv::eigen2cv(Eigen::Matrix3d(right_from_left.rotation.toRotationMatrix()), r);
  cv::eigen2cv(right_from_left.translation, t);
  cv::eigen2cv(rig.EssentialMatrix(), e);
  cv::eigen2cv(rig.FundamentalMatrix(), f);
  const Rectification rect = Rectify(rig);
  AtomicFileStorage file(path);
  cv::FileStorage& fs = file.storage();
  fs << "image_width" << rig.image_size().width;
  fs << "image_height" << rig.image_size().height;
  fs << "M1" << cv::Mat(rig.left().CameraMatrix()) << "D1" << rig.left().DistortionCoeffs();
  fs << "M2" << cv::Mat(rig.right().CameraMatrix()) << "D2" << rig.right().DistortionCoeffs();
  fs << "R" << r << "T" << t << "E" << e << "F" << f;
  fs << "R1" << cv::Mat(rect.r1) << "R2" << cv::Mat(rect.r2);
  fs << "P1" << cv::Mat(rect.p1) << "P2" << cv::Mat(rect.p2) << "Q" << cv::Mat(rect.q);
  if (rms_px) fs << "rms" << *rms_px;
  // The timing keys only where they say something, so a synchronised rig's file is as before.
  const RigTiming& timing = rig.timing();
  if (timing.time_offset_s != 0) fs << "time_offset_s" << timing.time_offset_s;
  if (timing.clock_drift_ppm != 0) fs << "clock_drift_ppm" << timing.clock_drift_ppm;
  if (timing.readout_left_s == timing.readout_right_s) {
    if (timing.readout_left_s != 0) fs << "readout_s" << timing.readout_left_s;
  } else {
    fs << "readout_left_s" << timing.readout_left_s << "readout_right_s" << timing.readout_right_s;
  }
  file.Commit();
}

void WriteCamera(const std::string& path,
                 const Camera& camera,
                 std::optional<double> avg_reprojection_error_px) {
  AtomicFileStorage file(path);
  cv::FileStorage& fs = file.storage();
  fs << "image_width" << camera.width() << "image_height" << camera.height();
  fs << "camera_matrix" << cv::Mat(camera.CameraMatrix());
  fs << "distortion_coefficients" << camera.DistortionCoeffs();
  if (avg_reprojection_error_px) fs << "avg_reprojection_error" << *avg_reprojection_error_px;
  file.Commit();
}

}  // namespace stereotrack
