#include "stereotrack/core/camera.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// Lenses calibrated from real images in ../shared/data: OpenCV's stereo sample (left camera,
// 5 coefficients), the same camera with OpenCV's stereo_calib rational model, and the ChArUco
// tutorial camera, whose k3 = 2.95 makes the corners the hardest to invert.
std::vector<Camera> RealLenses() {
  return {
      Camera(640,
             480,
             {532.80992,
              532.93346,
              342.49522,
              233.88793,
              -0.281325576,
              0.0291130406,
              0.0012123433,
              -0.000140825372,
              0.154865844,
              0,
              0,
              0}),
      Camera(640,
             480,
             {533.98796,
              528.71083,
              328.38648,
              236.84273,
              -0.25896589,
              -0.12618469,
              0,
              0,
              0,
              0,
              0,
              -0.39963519}),
      Camera(640,
             480,
             {452.5107,
              456.7671,
              317.7030,
              277.7516,
              0.121369,
              -1.085466,
              0.000117868,
              -0.000462407,
              2.954259,
              0,
              0,
              0}),
  };
}

// A grid of pixels over the whole image, the four corner pixels included.
std::vector<Eigen::Vector2d> PixelGrid(const Camera& camera, int steps) {
  std::vector<Eigen::Vector2d> pixels;
  for (int i = 0; i <= steps; ++i) {
    for (int j = 0; j <= steps; ++j) {
      pixels.emplace_back((camera.width() - 1) * double(i) / steps,
                          (camera.height() - 1) * double(j) / steps);
    }
  }
  return pixels;
}

TEST(Camera, ProjectAgreesWithOpenCv) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-250, 250);
  std::uniform_real_distribution<double> z(300, 1500);
  for (const Camera& camera : RealLenses()) {
    std::vector<cv::Point3d> points;
    for (int i = 0; i < 200; ++i) points.emplace_back(xy(rng), xy(rng), z(rng));
    std::vector<cv::Point2d> expected;
    cv::projectPoints(points,
                      cv::Vec3d(0, 0, 0),
                      cv::Vec3d(0, 0, 0),
                      camera.CameraMatrix(),
                      camera.DistortionCoeffs(),
                      expected);
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector2d pixel = camera.Project({points[i].x, points[i].y, points[i].z});
      EXPECT_NEAR(pixel.x(), expected[i].x, 1e-6);
      EXPECT_NEAR(pixel.y(), expected[i].y, 1e-6);
    }
  }
}

TEST(Camera, UndistortAgreesWithOpenCvIteratedToConvergence) {
  // OpenCV's default criteria stop after 5 fixed-point steps; given enough iterations it
  // converges wherever the fixed point contracts, and there both must agree to 1e-6 px.
  const cv::TermCriteria converge(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 10000, 1e-14);
  for (const Camera& camera : RealLenses()) {
    int compared = 0;
    for (const Eigen::Vector2d& pixel : PixelGrid(camera, 24)) {
      std::vector<cv::Point2d> in = {{pixel.x(), pixel.y()}};
      std::vector<cv::Point2d> out;
      cv::undistortPoints(in,
                          out,
                          camera.CameraMatrix(),
                          camera.DistortionCoeffs(),
                          cv::noArray(),
                          cv::noArray(),
                          converge);
      const Eigen::Vector3d opencv_point(out[0].x, out[0].y, 1.0);
      if ((camera.Project(opencv_point) - pixel).norm() > 1e-9) continue;  // OpenCV diverged
      const Eigen::Vector2d ours = camera.UndistortPoint(pixel);
      EXPECT_NEAR(ours.x() * camera.fx(), out[0].x * camera.fx(), 1e-6);
      EXPECT_NEAR(ours.y() * camera.fy(), out[0].y * camera.fy(), 1e-6);
      ++compared;
    }
    EXPECT_GT(compared, 500);
  }
}

TEST(Camera, UndistortConvergesOverTheWholeImage) {
  for (const Camera& camera : RealLenses()) {
    double worst_px = 0;
    for (const Eigen::Vector2d& pixel : PixelGrid(camera, 64)) {
      const Eigen::Vector3d ray = camera.Unproject(pixel);
      EXPECT_NEAR(ray.norm(), 1.0, 1e-12);
      worst_px = std::max(worst_px, (camera.Project(ray) - pixel).norm());
    }
    EXPECT_LT(worst_px, 1e-6);
  }
}

TEST(Camera, OpenCvDefaultUndistortIsFarOffInTheCorners) {
  // Why we iterate to convergence: cv::undistortPoints with its default criteria leaves
  // several pixels of error in the corners of the ChArUco tutorial lens.
  const Camera camera = RealLenses()[2];
  const std::vector<cv::Point2d> corner = {{0, 0}};
  std::vector<cv::Point2d> out;
  cv::undistortPoints(corner, out, camera.CameraMatrix(), camera.DistortionCoeffs());
  const double opencv_error =
      (camera.Project({out[0].x, out[0].y, 1}) - Eigen::Vector2d(0, 0)).norm();
  const double our_error =
      (camera.Project(camera.Unproject({0, 0})) - Eigen::Vector2d(0, 0)).norm();
  EXPECT_GT(opencv_error, 1.0);
  EXPECT_LT(our_error, 1e-6);
}

TEST(Camera, UndistortPixelAppliesTheCameraMatrix) {
  const Camera camera = RealLenses()[0];
  const Eigen::Vector2d pixel(600, 30);
  const Eigen::Vector2d normalized = camera.UndistortPoint(pixel);
  const Eigen::Vector2d ideal = camera.UndistortPixel(pixel);
  EXPECT_NEAR(ideal.x(), camera.fx() * normalized.x() + camera.cx(), 1e-12);
  EXPECT_NEAR(ideal.y(), camera.fy() * normalized.y() + camera.cy(), 1e-12);
}

TEST(Camera, FromOpenCvReadsEveryVectorLength) {
  const cv::Matx33d k(500, 0, 320, 0, 510, 240, 0, 0, 1);
  const Camera five =
      Camera::FromOpenCv(k, (cv::Mat_<double>(1, 5) << 0.1, 0.2, 0.3, 0.4, 0.5), {640, 480});
  EXPECT_FALSE(five.IsRational());
  EXPECT_EQ(five.DistortionCoeffs().cols, 5);
  EXPECT_DOUBLE_EQ(five.params()[8], 0.5);
  cv::Mat fourteen = cv::Mat::zeros(14, 1, CV_64F);
  fourteen.at<double>(7) = -0.4;  // k6
  const Camera rational = Camera::FromOpenCv(k, fourteen, {640, 480});
  EXPECT_TRUE(rational.IsRational());
  EXPECT_DOUBLE_EQ(rational.params()[11], -0.4);
  fourteen.at<double>(9) = 0.01;  // s2: not carried by this model
  EXPECT_THROW(Camera::FromOpenCv(k, fourteen, {640, 480}), Error);
  EXPECT_THROW(Camera::FromOpenCv(k, cv::Mat::zeros(1, 6, CV_64F), {640, 480}), Error);
  EXPECT_THROW(Camera::FromOpenCv(k, cv::Mat(), {0, 480}), Error);
}

}  // namespace
}  // namespace stereotrack
