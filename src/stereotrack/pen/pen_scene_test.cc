#include "stereotrack/pen/pen_scene.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/renderer.h"
#include "stereotrack/util/error.h"

namespace stereotrack::sim {
namespace {

class PenSceneTest : public testing::Test {
 protected:
  PenSceneTest()
      : rig_(DefaultStereoRig()), scene_(rig_, BuiltInHandwriting(), PenSceneOptions()) {}
  StereoRig rig_;
  PenScene scene_;
};

TEST_F(PenSceneTest, StateFollowsTheRecording) {
  const std::vector<HandwritingSample> recording = BuiltInHandwriting();
  const PenState down = scene_.StateAt(1.0);
  EXPECT_TRUE(down.pen_down);
  EXPECT_NEAR(down.tip_in_desk.z(), 0.0, 1e-12);
  EXPECT_NEAR(down.axis_in_desk.norm(), 1.0, 1e-12);
  // The axis rises at the altitude angle.
  EXPECT_NEAR(std::asin(down.axis_in_desk.z()) * 180 / M_PI, down.altitude_deg, 1e-9);
  const PenState up = scene_.StateAt(2.0);  // mid-lift in the built-in recording
  EXPECT_FALSE(up.pen_down);
  EXPECT_NEAR(up.tip_in_desk.z(), PenSceneOptions().hover_mm, 1e-9);
  EXPECT_GT(scene_.StateAt(1.83).tip_in_desk.z(), 0.0);  // lifting
  EXPECT_LT(scene_.StateAt(1.83).tip_in_desk.z(), PenSceneOptions().hover_mm);
}

TEST_F(PenSceneTest, TheWritingSitsAtTheConfiguredDistance) {
  const Eigen::Vector3d origin_in_rig = scene_.RigFromDesk() * Eigen::Vector3d::Zero();
  // The right camera sits 100 mm along +x of the left one: the rig's centre is at x = +50.
  EXPECT_NEAR((origin_in_rig - Eigen::Vector3d(50, 0, 0)).norm(), 320.0, 1.0);
  EXPECT_TRUE(scene_.BandsInView(scene_.StateAt(0.5)));
}

TEST_F(PenSceneTest, BandsAppearWhereTheTruthProjectsThem) {
  RenderOptions options;
  options.read_noise_dn = 0;
  options.shot_noise = 0;
  const Renderer renderer(rig_.left(), options);
  const double t = 1.0;
  const cv::Mat image =
      renderer.Render([&](double time) { return scene_.SceneAt(time); }, t, {}, 1);
  cv::Mat hsv;
  cv::cvtColor(image, hsv, cv::COLOR_BGR2HSV);
  // The reference's colour rule: green H 45..90, yellow H 20..30, S 100..255, V 50..255.
  cv::Mat green;
  cv::Mat yellow;
  cv::inRange(hsv, cv::Scalar(45, 100, 50), cv::Scalar(90, 255, 255), green);
  cv::inRange(hsv, cv::Scalar(20, 100, 50), cv::Scalar(30, 255, 255), yellow);
  ASSERT_GT(cv::countNonZero(green), 100);
  ASSERT_GT(cv::countNonZero(yellow), 100);
  // The projection of each band's axis midpoint falls on the band, and the band's centroid
  // lies within the band's projected radius of it (a shaded cylinder's centroid is not on the
  // axis, which is why the pipeline fits a model).
  const PenState state = scene_.StateAt(t);
  const PenModel pen;
  for (const auto& [mask, middle] :
       {std::pair{green, 0.5 * (pen.green_start_mm + pen.green_end_mm)},
        {yellow, 0.5 * (pen.yellow_start_mm + pen.yellow_end_mm)}}) {
    const Eigen::Vector3d in_rig =
        scene_.RigFromDesk() * (state.tip_in_desk + middle * state.axis_in_desk);
    const Eigen::Vector2d projected = rig_.left().Project(in_rig);
    EXPECT_EQ(mask.at<uchar>(static_cast<int>(std::lround(projected.y())),
                             static_cast<int>(std::lround(projected.x()))),
              255);
    const cv::Moments m = cv::moments(mask, true);
    const double radius_px = 0.5 * pen.diameter_mm * rig_.left().fx() / in_rig.z();
    EXPECT_LT(std::hypot(m.m10 / m.m00 - projected.x(), m.m01 / m.m00 - projected.y()), radius_px);
  }
}

TEST(PenScene, RulerLinesAreTwo50mmStrokes) {
  const std::vector<HandwritingSample> ruler = RulerLines();
  std::vector<double> strokes;
  bool down = false;
  for (size_t i = 1; i < ruler.size(); ++i) {
    if (ruler[i].pen_down && !down) strokes.push_back(0);
    if (ruler[i].pen_down && ruler[i - 1].pen_down) {
      strokes.back() +=
          std::hypot(ruler[i].x_mm - ruler[i - 1].x_mm, ruler[i].y_mm - ruler[i - 1].y_mm);
    }
    down = ruler[i].pen_down;
  }
  ASSERT_EQ(strokes.size(), 2u);
  EXPECT_NEAR(strokes[0], 50.0, 1e-9);
  EXPECT_NEAR(strokes[1], 50.0, 1e-9);
}

TEST(PenScene, DistractorsLieOnTheDeskBesideTheWriting) {
  PenSceneOptions options;
  options.distractors = 4;
  const PenScene scene(DefaultStereoRig(), BuiltInHandwriting(), options);
  int patches = 0;
  const Scene at_start = scene.SceneAt(0.0);
  for (const Object& object : at_start.objects()) patches += object.name == "distractor";
  EXPECT_EQ(patches, 4);
  EXPECT_TRUE(scene.BandsInView(scene.StateAt(0.0)));
}

// A tablet's altitude in whole degrees, stepping from 55 to 56 at 1 s (125 Hz): smoothed, the
// rendered pen turns through the step over a few tens of milliseconds (never faster than a
// Gaussian of 40 ms allows: 1 / (0.04 sqrt(2 pi)) = 10 degrees/s) and keeps its level away
// from it; with no smoothing, it turns the whole degree within one sample.
TEST(PenScene, TheTabletsWholeDegreeStepsAreSmoothed) {
  std::vector<HandwritingSample> steps;
  for (int i = 0; i < 250; ++i) {
    HandwritingSample s;
    s.time_s = i / 125.0;
    s.altitude_deg = s.time_s < 1.0 ? 55 : 56;
    s.azimuth_deg = 45;
    s.pen_down = true;
    steps.push_back(s);
  }
  PenSceneOptions options;
  const StereoRig rig = DefaultStereoRig();
  const PenScene smooth(rig, steps, options);
  options.angle_smoothing_s = 0;
  const PenScene raw(rig, steps, options);
  double fastest_smooth = 0, fastest_raw = 0;
  for (double t = 0.5; t < 1.5; t += 0.002) {
    fastest_smooth = std::max(
        fastest_smooth,
        std::abs(smooth.StateAt(t + 0.002).altitude_deg - smooth.StateAt(t).altitude_deg) / 0.002);
    fastest_raw = std::max(
        fastest_raw,
        std::abs(raw.StateAt(t + 0.002).altitude_deg - raw.StateAt(t).altitude_deg) / 0.002);
  }
  EXPECT_LT(fastest_smooth, 10.5);
  EXPECT_GT(fastest_raw, 100);
  EXPECT_NEAR(smooth.StateAt(0.5).altitude_deg, 55, 1e-6);
  EXPECT_NEAR(smooth.StateAt(1.5).altitude_deg, 56, 1e-6);
  EXPECT_NEAR(smooth.StateAt(0.5).azimuth_deg, 45, 1e-9);
}

TEST(PenScene, AWritersHandHidesBandEdgesThatTheBarePenShows) {
  const StereoRig rig = DefaultStereoRig();
  PenSceneOptions options;
  const PenScene bare(rig, BuiltInHandwriting(), options);
  options.hand = true;
  int bare_seen = 0, held_seen = 0, frames = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    options.seed = seed;
    const PenScene held(rig, BuiltInHandwriting(), options);
    for (double t = 0.25; t < 6; t += 0.5, ++frames) {
      const std::array<int, 2> without = bare.EdgesVisible(t);
      const std::array<int, 2> with = held.EdgesVisible(t);
      bare_seen += without[0] + without[1];
      held_seen += with[0] + with[1];
      // The hand only hides: never an edge that the bare pen does not show.
      EXPECT_LE(with[0], without[0]) << "t = " << t;
      EXPECT_LE(with[1], without[1]) << "t = " << t;
      EXPECT_EQ((held.StateAt(t).tip_in_desk - bare.StateAt(t).tip_in_desk).norm(), 0.0);
    }
  }
  // The bare pen shows all four edges to both cameras; fingers 10-45 mm from the tip hide at
  // least the green band's (25-40 mm) in most frames.
  EXPECT_EQ(bare_seen, 8 * frames);
  EXPECT_LT(held_seen, 5 * frames);
  EXPECT_GT(held_seen, 0);
  // The hand is in the scene, in front of the pen somewhere in its picture.
  const Scene scene = PenScene(rig, BuiltInHandwriting(), options).SceneAt(1.0);
  int hand_parts = 0;
  for (const Object& object : scene.objects()) hand_parts += object.name.rfind("hand", 0) == 0;
  EXPECT_GT(hand_parts, 5);
}

TEST(PenModel, ChecksTheOrderOfTheBands) {
  PenModel pen;
  pen.green_end_mm = 50;  // past the yellow start
  EXPECT_THROW(pen.Check(), Error);
}

}  // namespace
}  // namespace stereotrack::sim
