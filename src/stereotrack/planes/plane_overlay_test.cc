// The AR picture lands where the camera sees the plane's extent.

#include "stereotrack/planes/plane_overlay.h"

#include <gtest/gtest.h>

namespace stereotrack {
namespace {

TEST(PlaneOverlay, DrawsThePictureOntoTheFirstPlanesExtent) {
  const Camera camera(640, 480, {500, 500, 320, 240, 0, 0, 0, 0, 0, 0, 0, 0});
  // A square 400 mm wide, 2 m ahead, facing the camera.
  PlaneOutline square;
  square.id = 0;
  square.label = "0 wall";
  square.normal = -Eigen::Vector3d::UnitZ();
  square.hull_mm = {{-200, -200, 2000}, {200, -200, 2000}, {200, 200, 2000}, {-200, 200, 2000}};
  const std::optional<std::vector<Eigen::Vector3d>> rectangle = ExtentRectangle(square);
  ASSERT_TRUE(rectangle);
  for (const Eigen::Vector3d& corner : *rectangle) {
    EXPECT_NEAR(std::abs(corner.x()), 200, 1e-3);
    EXPECT_NEAR(std::abs(corner.y()), 200, 1e-3);
    EXPECT_NEAR(corner.z(), 2000, 1e-3);
  }
  PlaneOverlay overlay;
  overlay.planes = {square};
  overlay.picture = cv::Mat(60, 80, CV_8UC3, cv::Scalar(0, 0, 255));
  const cv::Mat canvas =
      DrawPlaneOverlay(cv::Mat(480, 640, CV_8UC3, cv::Scalar(50, 50, 50)), camera, overlay);
  // The square spans pixels 270..370 x 190..290: red inside, the frame outside.
  EXPECT_EQ(canvas.at<cv::Vec3b>(240, 300), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(canvas.at<cv::Vec3b>(215, 350), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(canvas.at<cv::Vec3b>(100, 100), cv::Vec3b(50, 50, 50));
  EXPECT_EQ(canvas.at<cv::Vec3b>(240, 420), cv::Vec3b(50, 50, 50));
  EXPECT_FALSE(ExtentRectangle(PlaneOutline()));
}

}  // namespace
}  // namespace stereotrack
