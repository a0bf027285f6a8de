#pragma once

// The pinhole camera with OpenCV's lens distortion: radial k1 k2 k3 (rational k4 k5 k6 in the
// denominator) and tangential p1 p2, exactly as cv::projectPoints computes it
// (OpenCV docs, "Camera Calibration and 3D Reconstruction"; Brown–Conrady model).
//
// Like COLMAP's and Basalt's camera models, the projection is a template on the scalar type,
// so the same code runs with double and with ceres::Jet (bundle adjustment, calibration).
//
// Parameter layout: fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6.

#include <array>

namespace stereotrack {

struct OpenCvCameraModel {
  static constexpr int kNumParams = 12;
  static constexpr const char* kName = "OPENCV";

  // Applies the distortion to normalised image coordinates (x, y) = (X/Z, Y/Z).
  template <typename T>
  static void Distort(const T* params, const T& x, const T& y, T* x_distorted, T* y_distorted) {
    const T& k1 = params[4];
    const T& k2 = params[5];
    const T& p1 = params[6];
    const T& p2 = params[7];
    const T& k3 = params[8];
    const T& k4 = params[9];
    const T& k5 = params[10];
    const T& k6 = params[11];
    const T r2 = x * x + y * y;
    const T r4 = r2 * r2;
    const T r6 = r4 * r2;
    const T radial = (T(1) + k1 * r2 + k2 * r4 + k3 * r6) / (T(1) + k4 * r2 + k5 * r4 + k6 * r6);
    const T xy2 = T(2) * x * y;
    *x_distorted = x * radial + p1 * xy2 + p2 * (r2 + T(2) * x * x);
    *y_distorted = y * radial + p1 * (r2 + T(2) * y * y) + p2 * xy2;
  }

  // Projects a point in the camera frame (z > 0 expected) to pixel coordinates.
  template <typename T>
  static void ImgFromCam(const T* params, const T* point, T* pixel) {
    const T x = point[0] / point[2];
    const T y = point[1] / point[2];
    T xd;
    T yd;
    Distort(params, x, y, &xd, &yd);
    pixel[0] = params[0] * xd + params[2];
    pixel[1] = params[1] * yd + params[3];
  }

  // The 2x2 Jacobian d(distorted)/d(x, y), row-major, of Distort at (x, y).
  static std::array<double, 4> DistortJacobian(const double* params, double x, double y);

  // Inverts Distort: finds (x, y) with Distort(x, y) = (x_distorted, y_distorted) by Newton's
  // method with a backtracking line search, to machine precision. Returns false if it did not
  // converge (then *x, *y hold the best estimate).
  static bool Undistort(
      const double* params, double x_distorted, double y_distorted, double* x, double* y);
};

}  // namespace stereotrack
