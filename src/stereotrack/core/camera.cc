#include "stereotrack/core/camera.h"

#include <cmath>

#include "stereotrack/util/error.h"

namespace stereotrack {

std::array<double, 4> OpenCvCameraModel::DistortJacobian(const double* params, double x, double y) {
  const double k1 = params[4];
  const double k2 = params[5];
  const double p1 = params[6];
  const double p2 = params[7];
  const double k3 = params[8];
  const double k4 = params[9];
  const double k5 = params[10];
  const double k6 = params[11];
  const double r2 = x * x + y * y;
  const double r4 = r2 * r2;
  const double numerator = 1 + k1 * r2 + k2 * r4 + k3 * r2 * r4;
  const double denominator = 1 + k4 * r2 + k5 * r4 + k6 * r2 * r4;
  const double radial = numerator / denominator;
  const double d_numerator = k1 + 2 * k2 * r2 + 3 * k3 * r4;
  const double d_denominator = k4 + 2 * k5 * r2 + 3 * k6 * r4;
  // d radial / d r2, and d r2 / dx = 2x.
  const double d_radial =
      (d_numerator * denominator - numerator * d_denominator) / (denominator * denominator);
  return {radial + 2 * x * x * d_radial + 2 * p1 * y + 6 * p2 * x,
          2 * x * y * d_radial + 2 * p1 * x + 2 * p2 * y,
          2 * x * y * d_radial + 2 * p1 * x + 2 * p2 * y,
          radial + 2 * y * y * d_radial + 6 * p1 * y + 2 * p2 * x};
}

bool OpenCvCameraModel::Undistort(
    const double* params, double x_distorted, double y_distorted, double* x, double* y) {
  // Newton's method on F(p) = Distort(p) - p_distorted, starting at the distorted point. The
  // fixed-point iteration OpenCV uses contracts slowly (or not at all) in the image corners of
  // strongly distorting lenses; Newton converges quadratically there, and the line search keeps
  // it from stepping past the root into the region where the polynomial folds back.
  constexpr int kMaxIterations = 50;
  constexpr double kTolerance = 1e-15;
  auto residual = [&](double px, double py, double* rx, double* ry) {
    Distort(params, px, py, rx, ry);
    *rx -= x_distorted;
    *ry -= y_distorted;
    return std::sqrt(*rx * *rx + *ry * *ry);  // no overflow here; hypot is 5x slower
  };
  double px = x_distorted;
  double py = y_distorted;
  double rx;
  double ry;
  double error = residual(px, py, &rx, &ry);
  for (int i = 0; i < kMaxIterations && error > kTolerance; ++i) {
    const std::array<double, 4> j = DistortJacobian(params, px, py);
    const double det = j[0] * j[3] - j[1] * j[2];
    if (!std::isfinite(det) || std::abs(det) < 1e-300) break;
    const double dx = -(j[3] * rx - j[1] * ry) / det;
    const double dy = -(-j[2] * rx + j[0] * ry) / det;
    double step = 1.0;
    bool improved = false;
    for (int halvings = 0; halvings < 30; ++halvings, step *= 0.5) {
      double nrx;
      double nry;
      const double new_error = residual(px + step * dx, py + step * dy, &nrx, &nry);
      if (new_error < error) {
        px += step * dx;
        py += step * dy;
        rx = nrx;
        ry = nry;
        error = new_error;
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  *x = px;
  *y = py;
  // Converged if the residual is at the level of double rounding of the inputs.
  return error <= 1e-12 * (1 + std::hypot(x_distorted, y_distorted));
}

Camera::Camera(int width, int height, const Params& params)
    : width_(width), height_(height), params_(params) {
  THROW_CHECK(
      width > 0 && height > 0, "camera: image size must be positive, got {}x{}", width, height);
  THROW_CHECK(
      params[0] > 0 && params[1] > 0 && std::isfinite(params[0]) && std::isfinite(params[1]),
      "camera: focal lengths must be positive, got fx={} fy={}",
      params[0],
      params[1]);
  for (double p : params) THROW_CHECK(std::isfinite(p), "camera: parameter is not finite");
}

Camera Camera::FromOpenCv(const cv::Matx33d& camera_matrix,
                          const cv::Mat& distortion,
                          cv::Size image_size) {
  THROW_CHECK(std::abs(camera_matrix(0, 1)) < 1e-9,
              "camera matrix has a skew term {} that this model does not carry",
              camera_matrix(0, 1));
  Params params{};
  params[0] = camera_matrix(0, 0);
  params[1] = camera_matrix(1, 1);
  params[2] = camera_matrix(0, 2);
  params[3] = camera_matrix(1, 2);
  cv::Mat d;
  if (!distortion.empty()) distortion.reshape(1, 1).convertTo(d, CV_64F);
  const int n = d.empty() ? 0 : d.cols;
  THROW_CHECK(n == 0 || n == 4 || n == 5 || n == 8 || n == 12 || n == 14,
              "distortion vector has {} coefficients; expected 4, 5, 8, 12 or 14",
              n);
  // OpenCV's order: k1 k2 p1 p2 [k3 [k4 k5 k6 [s1 s2 s3 s4 [tx ty]]]].
  const int ours[8] = {4, 5, 6, 7, 8, 9, 10, 11};
  for (int i = 0; i < std::min(n, 8); ++i) params[ours[i]] = d.at<double>(0, i);
  for (int i = 8; i < n; ++i) {
    THROW_CHECK(d.at<double>(0, i) == 0.0,
                "distortion coefficient {} (thin prism or tilt) is {}; this model supports "
                "k1 k2 p1 p2 k3 k4 k5 k6 only",
                i,
                d.at<double>(0, i));
  }
  return Camera(image_size.width, image_size.height, params);
}

bool Camera::IsRational() const {
  return params_[9] != 0.0 || params_[10] != 0.0 || params_[11] != 0.0;
}

cv::Matx33d Camera::CameraMatrix() const { return {fx(), 0, cx(), 0, fy(), cy(), 0, 0, 1}; }

cv::Mat Camera::DistortionCoeffs() const {
  const int n = IsRational() ? 8 : 5;
  cv::Mat d(1, n, CV_64F);
  for (int i = 0; i < n; ++i) d.at<double>(0, i) = params_[4 + i];
  return d;
}

Eigen::Vector2d Camera::Project(const Eigen::Vector3d& point_in_cam) const {
  Eigen::Vector2d pixel;
  OpenCvCameraModel::ImgFromCam(params_.data(), point_in_cam.data(), pixel.data());
  return pixel;
}

Eigen::Vector2d Camera::UndistortPoint(const Eigen::Vector2d& pixel) const {
  const double xd = (pixel.x() - cx()) / fx();
  const double yd = (pixel.y() - cy()) / fy();
  Eigen::Vector2d normalized;
  OpenCvCameraModel::Undistort(params_.data(), xd, yd, &normalized.x(), &normalized.y());
  return normalized;
}

Eigen::Vector2d Camera::UndistortPixel(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d normalized = UndistortPoint(pixel);
  return {fx() * normalized.x() + cx(), fy() * normalized.y() + cy()};
}

Eigen::Vector3d Camera::Unproject(const Eigen::Vector2d& pixel) const {
  return UndistortPoint(pixel).homogeneous().normalized();
}

}  // namespace stereotrack
