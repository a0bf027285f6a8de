// The camera model is a template so that Ceres can differentiate it: checks the Jets' derivatives
// against central differences (as Basalt does for every analytic Jacobian) and the analytic
// distortion Jacobian that Undistort's Newton steps use.

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "stereotrack/core/opencv_camera_model.h"

namespace stereotrack {
namespace {

constexpr double kParams[12] = {452.5,
                                456.8,
                                317.7,
                                277.8,
                                0.121369,
                                -1.085466,
                                0.000117868,
                                -0.000462407,
                                2.954259,
                                0.01,
                                -0.02,
                                0.03};

TEST(OpenCvCameraModel, JetDerivativesMatchCentralDifferences) {
  using Jet = ceres::Jet<double, 3>;
  const double point[3] = {80.0, -45.0, 400.0};
  Jet jet_point[3];
  Jet jet_params[12];
  for (int i = 0; i < 3; ++i) jet_point[i] = Jet(point[i], i);
  for (int i = 0; i < 12; ++i) jet_params[i] = Jet(kParams[i]);
  Jet pixel[2];
  OpenCvCameraModel::ImgFromCam(jet_params, jet_point, pixel);
  for (int i = 0; i < 3; ++i) {
    const double h = 1e-4;
    double plus[3] = {point[0], point[1], point[2]};
    double minus[3] = {point[0], point[1], point[2]};
    plus[i] += h;
    minus[i] -= h;
    double pixel_plus[2];
    double pixel_minus[2];
    OpenCvCameraModel::ImgFromCam(kParams, plus, pixel_plus);
    OpenCvCameraModel::ImgFromCam(kParams, minus, pixel_minus);
    for (int r = 0; r < 2; ++r) {
      EXPECT_NEAR(pixel[r].v[i], (pixel_plus[r] - pixel_minus[r]) / (2 * h), 1e-6);
    }
  }
}

TEST(OpenCvCameraModel, DistortJacobianMatchesJets) {
  using Jet = ceres::Jet<double, 2>;
  Jet params[12];
  for (int i = 0; i < 12; ++i) params[i] = Jet(kParams[i]);
  for (const auto& [x, y] : {std::pair{0.3, -0.2}, {-0.6, 0.5}, {0.01, 0.7}}) {
    Jet xd;
    Jet yd;
    OpenCvCameraModel::Distort(params, Jet(x, 0), Jet(y, 1), &xd, &yd);
    const std::array<double, 4> j = OpenCvCameraModel::DistortJacobian(kParams, x, y);
    EXPECT_NEAR(j[0], xd.v[0], 1e-12);
    EXPECT_NEAR(j[1], xd.v[1], 1e-12);
    EXPECT_NEAR(j[2], yd.v[0], 1e-12);
    EXPECT_NEAR(j[3], yd.v[1], 1e-12);
  }
}

}  // namespace
}  // namespace stereotrack
