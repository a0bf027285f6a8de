#include "stereotrack/io/ros_camera_info.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <opencv2/core/eigen.hpp>

#include "stereotrack/core/rectification.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

constexpr double kMmPerMetre = 1000.0;

std::string RosMatrix(const std::string& key, const cv::Mat& matrix) {
  cv::Mat m;
  matrix.convertTo(m, CV_64F);
  std::vector<std::string> values;
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) values.push_back(fmt::format("{:.17g}", m.at<double>(r, c)));
  }
  return fmt::format(
      "{}:\n  rows: {}\n  cols: {}\n  data: [{}]\n", key, m.rows, m.cols, fmt::join(values, ", "));
}

std::string CameraInfoText(const Camera& camera,
                           const std::string& name,
                           const cv::Mat& r,
                           const cv::Mat& p) {
  return fmt::format("image_width: {}\nimage_height: {}\ncamera_name: {}\n",
                     camera.width(),
                     camera.height(),
                     name) +
         RosMatrix("camera_matrix", cv::Mat(camera.CameraMatrix())) +
         fmt::format("distortion_model: {}\n",
                     camera.IsRational() ? "rational_polynomial" : "plumb_bob") +
         RosMatrix("distortion_coefficients", camera.DistortionCoeffs()) +
         RosMatrix("rectification_matrix", r) + RosMatrix("projection_matrix", p);
}

}  // namespace

bool IsRosCameraInfo(const FileStorageReader& reader) {
  if (!reader.Has("camera_matrix")) return false;
  const cv::FileNode k = reader.Node("camera_matrix");
  return k.isMap() && k["dt"].empty() && !k["data"].empty();
}

Camera ReadRosCamera(const FileStorageReader& reader) {
  const cv::Size size(reader.Int("image_width"), reader.Int("image_height"));
  if (reader.Has("distortion_model")) {
    const std::string model = reader.String("distortion_model");
    THROW_CHECK(model == "plumb_bob" || model == "rational_polynomial",
                "{}: key 'distortion_model' is '{}'; expected plumb_bob or rational_polynomial",
                reader.path(),
                model);
  }
  return ReadCameraKeys(reader, "camera_matrix", "distortion_coefficients", size);
}

StereoRig ReadRosRig(const FileStorageReader& left, const FileStorageReader& right) {
  Camera left_camera = ReadRosCamera(left);
  Camera right_camera = ReadRosCamera(right);
  Eigen::Matrix3d r1;
  Eigen::Matrix3d r2;
  Eigen::Matrix<double, 3, 4> p2;
  cv::cv2eigen(left.Matrix("rectification_matrix", 3, 3), r1);
  cv::cv2eigen(right.Matrix("rectification_matrix", 3, 3), r2);
  cv::cv2eigen(right.Matrix("projection_matrix", 3, 4), p2);
  // The right rectified camera sits at x_rect_right = x_rect_left + (Tx/fx', Ty/fy', 0).
  const Eigen::Vector3d t_rect(p2(0, 3) / p2(0, 0), p2(1, 3) / p2(1, 1), 0.0);
  THROW_CHECK(t_rect.norm() > 0,
              "{}: projection_matrix has Tx = Ty = 0; expected the right camera of a stereo pair",
              right.path());
  const Rigid3d right_from_left(Eigen::Matrix3d(r2.transpose() * r1),
                                r2.transpose() * t_rect * kMmPerMetre);
  return StereoRig(std::move(left_camera), std::move(right_camera), right_from_left.Inverse());
}

void WriteRosCamera(const std::string& path, const Camera& camera, const std::string& name) {
  cv::Mat p = cv::Mat::zeros(3, 4, CV_64F);
  cv::Mat(camera.CameraMatrix()).copyTo(p.colRange(0, 3));
  WriteTextFile(path, CameraInfoText(camera, name, cv::Mat::eye(3, 3, CV_64F), p));
}

void WriteRosRig(const std::string& left_path,
                 const std::string& right_path,
                 const StereoRig& rig) {
  const Rectification rect = Rectify(rig);
  cv::Mat p2(rect.p2);
  p2.at<double>(0, 3) /= kMmPerMetre;  // ROS keeps Tx = -fx' * baseline in metres
  p2.at<double>(1, 3) /= kMmPerMetre;
  WriteTextFile(left_path, CameraInfoText(rig.left(), "left", cv::Mat(rect.r1), cv::Mat(rect.p1)));
  WriteTextFile(right_path, CameraInfoText(rig.right(), "right", cv::Mat(rect.r2), p2));
}

}  // namespace stereotrack
