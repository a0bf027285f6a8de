#pragma once

// A calibrated camera: image size and OpenCvCameraModel parameters, with the operations the
// pipelines need on single points (project, unproject to a ray, undistort), so that only the
// few points found are undistorted rather than whole frames.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <opencv2/core.hpp>

#include "stereotrack/core/opencv_camera_model.h"

namespace stereotrack {

class Camera {
 public:
  using Params = std::array<double, OpenCvCameraModel::kNumParams>;

  Camera() = default;
  // params: fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6. Throws Error unless the size is positive and
  // fx, fy > 0.
  Camera(int width, int height, const Params& params);

  // From OpenCV's camera matrix and distortion vector (4, 5, 8, 12 or 14 coefficients; the
  // thin-prism s1..s4 and tilt tau terms must be zero, since this model does not carry them).
  static Camera FromOpenCv(const cv::Matx33d& camera_matrix,
                           const cv::Mat& distortion,
                           cv::Size image_size);

  int width() const { return width_; }
  int height() const { return height_; }
  cv::Size size() const { return {width_, height_}; }
  const Params& params() const { return params_; }
  double fx() const { return params_[0]; }
  double fy() const { return params_[1]; }
  double cx() const { return params_[2]; }
  double cy() const { return params_[3]; }

  // True if any of the rational coefficients k4 k5 k6 is non-zero.
  bool IsRational() const;
  // OpenCV's camera matrix K.
  cv::Matx33d CameraMatrix() const;
  // OpenCV's distortion vector: 1x5 (k1 k2 p1 p2 k3), or 1x8 when rational.
  cv::Mat DistortionCoeffs() const;

  // Pixel of a point in the camera frame (mm, z > 0), as cv::projectPoints.
  Eigen::Vector2d Project(const Eigen::Vector3d& point_in_cam) const;
  // Normalised undistorted coordinates (X/Z, Y/Z) of a raw pixel, as cv::undistortPoints
  // with no R and P, but iterated to convergence (see OpenCvCameraModel::Undistort).
  Eigen::Vector2d UndistortPoint(const Eigen::Vector2d& pixel) const;
  // The same point in ideal (distortion-free) pixels: K * UndistortPoint(pixel).
  Eigen::Vector2d UndistortPixel(const Eigen::Vector2d& pixel) const;
  // Unit viewing ray in the camera frame through a raw pixel.
  Eigen::Vector3d Unproject(const Eigen::Vector2d& pixel) const;

 private:
  int width_ = 0;
  int height_ = 0;
  Params params_{};
};

}  // namespace stereotrack
