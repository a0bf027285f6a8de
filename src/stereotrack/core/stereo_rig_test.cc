#include "stereotrack/core/stereo_rig.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "stereotrack/core/rectification.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// A rig like OpenCV's stereo sample: 640x480, ~3 squares of baseline, slightly turned.
StereoRig SampleRig() {
  const Camera left(
      640, 480, {534.0, 528.7, 328.4, 236.8, -0.259, -0.126, 0.001, -0.0005, 0, 0, 0, 0});
  const Camera right(
      640, 480, {534.0, 528.7, 313.8, 241.9, -0.263, -0.012, 0.0, 0.0002, 0.01, 0, 0, 0});
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.012, Eigen::Vector3d(0.3, 1.0, -0.4).normalized()).toRotationMatrix();
  const Rigid3d right_from_left(r, Eigen::Vector3d(-83.6, 1.2, 0.9));
  return StereoRig(left, right, right_from_left.Inverse());
}

TEST(StereoRig, ProjectionsOfOnePointLieOnEachOthersEpipolarLine) {
  const StereoRig rig = SampleRig();
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(-100, 50, 600),
                                   Eigen::Vector3d(120, -90, 900),
                                   Eigen::Vector3d(10, 10, 3000)}) {
    const Eigen::Vector2d l = rig.left().Project(x);
    const Eigen::Vector2d r = rig.right().Project(rig.right_from_left() * x);
    EXPECT_LT(rig.EpipolarDistancePx(l, r), 1e-6);
    // Moving the right point off the line by 3 ideal pixels (near the centre, where the lens
    // barely distorts) gives about 1.5 px per image.
    EXPECT_GT(rig.EpipolarDistancePx(l, r + Eigen::Vector2d(0, 3)), 1.0);
  }
  EXPECT_NEAR(rig.BaselineMm(), Eigen::Vector3d(-83.6, 1.2, 0.9).norm(), 1e-9);
}

TEST(StereoRig, EssentialMatrixAgreesWithOpenCvsFundamental) {
  const StereoRig rig = SampleRig();
  const Eigen::Matrix3d f = rig.FundamentalMatrix();
  const Eigen::Vector3d x(30, -20, 700);
  const Eigen::Vector2d l = rig.left().UndistortPixel(rig.left().Project(x));
  const Eigen::Vector2d r =
      rig.right().UndistortPixel(rig.right().Project(rig.right_from_left() * x));
  EXPECT_NEAR(r.homogeneous().dot(f * l.homogeneous()), 0.0, 1e-9);
}

TEST(StereoRig, RejectsMismatchedSizes) {
  const Camera left(640, 480, {500, 500, 320, 240, 0, 0, 0, 0, 0, 0, 0, 0});
  const Camera right(800, 600, {500, 500, 400, 300, 0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_THROW(StereoRig(left, right, Rigid3d()), Error);
  EXPECT_THROW(StereoRig(left, left, Rigid3d()), Error);  // zero baseline
}

TEST(Rectification, RowsAlignAfterRectifying) {
  const StereoRig rig = SampleRig();
  const Rectification rect = Rectify(rig);
  for (const Eigen::Vector3d& x :
       {Eigen::Vector3d(-100, 50, 600), Eigen::Vector3d(120, -90, 900)}) {
    const Eigen::Vector2d l = rig.left().Project(x);
    const Eigen::Vector2d r = rig.right().Project(rig.right_from_left() * x);
    std::vector<cv::Point2d> lr;
    std::vector<cv::Point2d> rr;
    cv::undistortPoints(
        std::vector<cv::Point2d>{{l.x(), l.y()}},
        lr,
        rig.left().CameraMatrix(),
        rig.left().DistortionCoeffs(),
        rect.r1,
        rect.p1,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-14));
    cv::undistortPoints(
        std::vector<cv::Point2d>{{r.x(), r.y()}},
        rr,
        rig.right().CameraMatrix(),
        rig.right().DistortionCoeffs(),
        rect.r2,
        rect.p2,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-14));
    EXPECT_NEAR(lr[0].y, rr[0].y, 1e-6);
    // Depth from disparity: z = f * b / d.
    const double disparity = lr[0].x - rr[0].x;
    EXPECT_NEAR(rect.p1(0, 0) * rig.BaselineMm() / disparity,
                (rect.r1 * cv::Vec3d(x.x(), x.y(), x.z()))[2],
                1e-6);
  }
  EXPECT_LT(rect.LeftRotationDeg(), 2.0);
  EXPECT_GT(rect.ValidAreaFraction(), 0.5);
  EXPECT_LE(rect.ValidAreaFraction(), 1.0);
}

TEST(Rectification, FixedPointMapsPointAtTheRawPixel) {
  const StereoRig rig = SampleRig();
  const Rectification rect = Rectify(rig);
  const RectifyMaps maps = MakeRectifyMaps(rig, rect);
  ASSERT_EQ(maps.left_map1.type(), CV_16SC2);
  ASSERT_EQ(maps.left_map2.type(), CV_16UC1);
  cv::Mat map_x;
  cv::Mat map_y;
  cv::convertMaps(maps.left_map1, maps.left_map2, map_x, map_y, CV_32FC1);
  // The rectified pixel (u, v) maps back to the raw pixel that the left camera sees there.
  for (const cv::Point& uv : {cv::Point(100, 80), cv::Point(320, 240), cv::Point(560, 400)}) {
    const cv::Vec3d ray = rect.r1.t() * cv::Vec3d((uv.x - rect.p1(0, 2)) / rect.p1(0, 0),
                                                  (uv.y - rect.p1(1, 2)) / rect.p1(1, 1),
                                                  1.0);
    const Eigen::Vector2d raw = rig.left().Project({ray[0], ray[1], ray[2]});
    EXPECT_NEAR(map_x.at<float>(uv), raw.x(), 1.0 / 32 + 1e-3);
    EXPECT_NEAR(map_y.at<float>(uv), raw.y(), 1.0 / 32 + 1e-3);
  }
}

}  // namespace
}  // namespace stereotrack
