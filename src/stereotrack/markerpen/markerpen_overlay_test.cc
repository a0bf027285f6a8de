// The pen's axes and tip land where the camera sees them.

#include "stereotrack/markerpen/markerpen_overlay.h"

#include <gtest/gtest.h>

namespace stereotrack {
namespace {

TEST(MarkerPenOverlay, DrawsTheTipWhereTheCameraSeesIt) {
  const Camera camera(640, 480, {500, 500, 320, 240, 0, 0, 0, 0, 0, 0, 0, 0});
  MarkerPenOverlay o;
  o.found = true;
  o.cam_from_pen = Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 500));
  o.tip_in_pen = Eigen::Vector3d(0, 100, 0);  // 100 px below the centre
  const cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(40, 40, 40));
  const cv::Mat canvas = DrawMarkerPenOverlay(frame, camera, o);
  // The tip circle's rim (radius 6) and the centre-to-tip line are yellow; far away untouched.
  EXPECT_EQ(canvas.at<cv::Vec3b>(340 + 6, 320), cv::Vec3b(0, 255, 255));
  EXPECT_EQ(canvas.at<cv::Vec3b>(300, 320), cv::Vec3b(0, 255, 255));
  EXPECT_EQ(canvas.at<cv::Vec3b>(50, 600), cv::Vec3b(40, 40, 40));
  // The x axis (red) runs right from the centre.
  const cv::Vec3b x_axis = canvas.at<cv::Vec3b>(240, 340);
  EXPECT_GT(x_axis[2], 200);
  EXPECT_LT(x_axis[0], 50);
}

}  // namespace
}  // namespace stereotrack
