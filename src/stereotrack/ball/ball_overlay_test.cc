// The ball overlay draws where the camera sees things; the overlay video is a readable video of
// every frame; the viewer without a display says what to do instead.

#include "stereotrack/ball/ball_overlay.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <opencv2/videoio.hpp>

#include "stereotrack/util/error.h"
#include "stereotrack/viz/overlay_video.h"
#include "stereotrack/viz/viewer.h"

namespace stereotrack {
namespace {

// A camera 10 m out on the field, 1.2 m up, looking at the goal (goal x into the field, y to
// the left seen from the goal, z up; camera x right, y down, z forward).
struct View {
  Camera camera{1280, 720, {900, 900, 640, 360, 0, 0, 0, 0, 0, 0, 0, 0}};
  GoalDescription goal;
  View() {
    Eigen::Matrix3d goal_from_camera_rotation;
    goal_from_camera_rotation.col(0) = Eigen::Vector3d(0, 1, 0);   // camera x: goal +y
    goal_from_camera_rotation.col(1) = Eigen::Vector3d(0, 0, -1);  // camera y: down
    goal_from_camera_rotation.col(2) = Eigen::Vector3d(-1, 0, 0);  // camera z: to the goal
    goal.goal_from_rig = Rigid3d(goal_from_camera_rotation, Eigen::Vector3d(10000, 0, 1200));
  }
  cv::Point2d Pixel(const Eigen::Vector3d& p_goal) const {
    const Eigen::Vector2d p = camera.Project(goal.goal_from_rig.Inverse() * p_goal);
    return {p.x(), p.y()};
  }
};

TEST(BallOverlay, DrawsTheGoalTheBallAndTheCrossingWhereTheCameraSeesThem) {
  const View view;
  const cv::Mat frame(720, 1280, CV_8UC3, cv::Scalar(40, 90, 40));
  BallOverlay overlay;
  overlay.measured_px = Eigen::Vector2d(300, 500);
  overlay.radius_px = 12;
  overlay.crossing = Eigen::Vector2d(1000, 1500);
  overlay.crossing_sigma = Eigen::Vector2d(50, 50);
  overlay.status = "frame 1";
  const cv::Mat canvas = DrawBallOverlay(frame, view.camera, view.goal, overlay);
  ASSERT_EQ(canvas.size(), frame.size());
  // The middle of the crossbar is white.
  const cv::Point2d bar = view.Pixel({0, 0, view.goal.goal_height_mm});
  EXPECT_EQ(canvas.at<cv::Vec3b>(cvRound(bar.y), cvRound(bar.x)), cv::Vec3b(255, 255, 255));
  // The ball's outline is green 12 px right of its centre; the crossing's cross is red.
  EXPECT_EQ(canvas.at<cv::Vec3b>(500, 312), cv::Vec3b(0, 255, 0));
  const cv::Point2d cross = view.Pixel({0, 1000, 1500});
  EXPECT_EQ(canvas.at<cv::Vec3b>(cvRound(cross.y), cvRound(cross.x)), cv::Vec3b(0, 0, 255));
  // Away from all of it the frame is untouched.
  EXPECT_EQ(canvas.at<cv::Vec3b>(700, 1270), cv::Vec3b(40, 90, 40));
}

TEST(OverlayVideo, WritesEveryFrameAsAReadableVideo) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("overlay_" + std::to_string(getpid()) + ".mp4"))
          .string();
  {
    OverlayVideo video(path, 30);
    for (int k = 0; k < 12; ++k) video.Write(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(20 * k)));
    video.Close();
    EXPECT_EQ(video.frames(), 12);
  }
  cv::VideoCapture capture(path);
  ASSERT_TRUE(capture.isOpened());
  int frames = 0;
  cv::Mat frame;
  while (capture.read(frame)) {
    EXPECT_EQ(frame.size(), cv::Size(320, 240));
    ++frames;
  }
  EXPECT_EQ(frames, 12);
  std::filesystem::remove(path);
  OverlayVideo bad("/no/such/folder/overlay.avi", 30);
  EXPECT_THROW(bad.Write(cv::Mat(24, 32, CV_8UC3)), Error);
}

TEST(Viewer, WithoutADisplaySaysToWriteAVideo) {
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  try {
    Viewer viewer("test");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--overlay"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stereotrack
