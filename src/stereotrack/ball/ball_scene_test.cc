#include "stereotrack/ball/ball_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stereotrack/sim/default_rig.h"
#include "stereotrack/sim/renderer.h"

namespace stereotrack::sim {
namespace {

class BallSceneTest : public testing::Test {
 protected:
  BallSceneTest() : rig_(ZedLikeRig()), scene_(BallSceneOptions(), rig_) {}
  StereoRig rig_;
  BallScene scene_;
};

TEST_F(BallSceneTest, FlightsObeyGravityAndDrag) {
  const BallSceneOptions options;
  const double k =
      0.5 * 1.2 * options.drag_coefficient * M_PI * 0.11 * 0.11 / options.ball_mass_kg / 1000;
  for (const Shot& shot : scene_.shots()) {
    const double speed = shot.velocities.front().norm() / 1000;
    EXPECT_GE(speed, options.min_speed_m_s - 1e-9);
    EXPECT_LE(speed, options.max_speed_m_s + 1e-9);
    // Central differences of the interpolated flight against g - k|v|v, early in the flight
    // (before any bounce).
    const double h = 0.002;
    const double t = shot.kick_time_s + 0.05;
    const Eigen::Vector3d a = (scene_.StateAt(t + h).position - 2 * scene_.StateAt(t).position +
                               scene_.StateAt(t - h).position) /
                              (h * h);
    const Eigen::Vector3d v = scene_.StateAt(t).velocity;
    const Eigen::Vector3d expected = Eigen::Vector3d(0, 0, -9810) - k * v.norm() * v;
    EXPECT_LT((a - expected).norm(), 0.01 * expected.norm())
        << a.transpose() << " vs " << expected.transpose();
    // The crossing is where the centre meets the goal plane.
    EXPECT_NEAR(scene_.StateAt(shot.kick_time_s + shot.cross_time_s).position.x(), 0.0, 1.0);
  }
}

TEST(BallSceneMagnusTest, SpinBendsTheFlightByTheMagnusLift) {
  BallSceneOptions options;
  options.shots = 4;
  options.magnus = true;
  const BallScene curving(options, ZedLikeRig());
  options.magnus = false;
  const BallScene straight(options, ZedLikeRig());
  const double k =
      0.5 * 1.2 * options.drag_coefficient * M_PI * 0.11 * 0.11 / options.ball_mass_kg / 1000;
  const double c = MagnusCoefficient(options);
  EXPECT_NEAR(c, 0.5 * 1.2 * M_PI * std::pow(0.11, 3) / 0.43, 1e-12);
  for (int s = 0; s < options.shots; ++s) {
    const Shot& shot = curving.shots()[s];
    // The same draws with and without lift: the spin is the shot's, not the option's.
    EXPECT_EQ(shot.spin_axis, straight.shots()[s].spin_axis);
    EXPECT_EQ(shot.spin_rad_s, straight.shots()[s].spin_rad_s);
    const double h = 0.002;
    const double t = shot.kick_time_s + 0.05;
    const Eigen::Vector3d a = (curving.StateAt(t + h).position - 2 * curving.StateAt(t).position +
                               curving.StateAt(t - h).position) /
                              (h * h);
    const Eigen::Vector3d v = curving.StateAt(t).velocity;
    const Eigen::Vector3d lift = c * shot.spin_rad_s * shot.spin_axis.cross(v);
    const Eigen::Vector3d expected = Eigen::Vector3d(0, 0, -9810) - k * v.norm() * v + lift;
    // The lift is there (not just drag and gravity) and is the modelled one.
    EXPECT_LT((a - expected).norm(), 0.01 * expected.norm() + 0.05 * lift.norm())
        << a.transpose() << " vs " << expected.transpose();
    EXPECT_GT((a - (expected - lift)).norm(), 0.5 * lift.norm()) << "lift " << lift.norm();
  }
}

TEST_F(BallSceneTest, TheRestingBallWaitsOnItsSpot) {
  const Shot& first = scene_.shots().front();
  const BallState rest = scene_.StateAt(0.5 * first.kick_time_s);
  EXPECT_EQ(rest.shot, 0);
  EXPECT_FALSE(rest.in_flight);
  EXPECT_EQ(rest.velocity.norm(), 0.0);
  EXPECT_LT((rest.position - first.spot).norm(), 1e-9);
  EXPECT_TRUE(scene_.StateAt(first.kick_time_s + 0.02).in_flight);
}

// From a rig on a pole 3 m behind the goal line and 3.2 m up, the second of seed 33's shots
// flies along the crossbar's image: in both images, yet behind the bar for many of its frames;
// from the default place (0.5 m behind, 1.3 m up) the same shot is never hidden.
TEST(BallScene, ABallBehindTheCrossbarIsHiddenThoughInView) {
  BallSceneOptions options;
  options.seed = 33;
  options.shots = 6;
  const BallScene at_goal(options, ZedLikeRig());
  options.rig_position_mm = Eigen::Vector3d(-3000, 0, 3200);
  const double zone_mm = 0.5 * (options.min_distance_mm + options.max_distance_mm);
  options.rig_pitch_deg = std::atan2(3200 - 1000, zone_mm + 3000) * 180 / M_PI;
  const BallScene on_pole(options, ZedLikeRig());
  const Shot& shot = on_pole.shots()[1];
  int in_view = 0, hidden = 0, hidden_at_goal = 0;
  for (double t = shot.kick_time_s; t < shot.kick_time_s + shot.cross_time_s; t += 1 / 60.0) {
    if (!on_pole.BallInView(on_pole.StateAt(t))) continue;
    ++in_view;
    hidden += on_pole.BallHidden(t);
    hidden_at_goal += at_goal.BallHidden(t);
  }
  EXPECT_GE(in_view, 30);
  EXPECT_GE(hidden, 10);
  EXPECT_EQ(hidden_at_goal, 0);
}

TEST_F(BallSceneTest, TheBallIsRenderedWhereItsTruthProjects) {
  const Shot& shot = scene_.shots().front();
  const double t = shot.kick_time_s + 0.5 * shot.cross_time_s;
  const BallState state = scene_.StateAt(t);
  ASSERT_TRUE(scene_.BallInView(state));
  RenderOptions options;
  options.supersampling = 1;
  options.read_noise_dn = 0;
  options.shot_noise = 0;
  const cv::Mat image = Renderer(rig_.left(), options)
                            .Render([&](double time) { return scene_.SceneAt(time); }, t, {}, 1);
  const Eigen::Vector2d centre =
      rig_.left().Project(scene_.GoalFromRig().Inverse() * state.position);
  const cv::Vec3b pixel = image.at<cv::Vec3b>(static_cast<int>(std::lround(centre.y())),
                                              static_cast<int>(std::lround(centre.x())));
  // The ball is grey (black or white panels), the grass green.
  EXPECT_LT(std::abs(int(pixel[1]) - int(pixel[2])), 12) << pixel;
  const cv::Vec3b grass = image.at<cv::Vec3b>(700, 640);
  EXPECT_GT(int(grass[1]) - int(grass[2]), 20) << grass;
}

}  // namespace
}  // namespace stereotrack::sim
