#include "stereotrack/sim/hand.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace stereotrack::sim {
namespace {

// A hand on a stick 500 mm in front of the camera: the ray through its palm's centre hits the
// hand, the ray through the stick's axis beyond the finger pads does not; hands of different
// seeds differ in skin and grip.
TEST(Hand, HoldsTheStickAndHidesWhatIsBehindIt) {
  const HandOptions hand = RandomHand(1, 5);
  const Rigid3d camera_from_grip(
      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())),
      Eigen::Vector3d(0, 0, 500));
  Scene scene;
  AddHand(hand, camera_from_grip, &scene);
  ASSERT_GE(scene.objects().size(), 10u);
  for (const Object& object : scene.objects()) EXPECT_EQ(object.name.rfind("hand ", 0), 0u);
  const SceneView view(scene, Rigid3d());
  double t = 0;
  const Eigen::Vector3d palm = camera_from_grip * hand.palm_centre_mm;
  EXPECT_GE(view.FirstHit(palm.normalized(), &t), 0);
  EXPECT_LT(t, palm.norm());
  // 60 mm beyond the grip along the stick: past every pad.
  const Eigen::Vector3d beyond = camera_from_grip * Eigen::Vector3d(0, 0, 60);
  EXPECT_EQ(view.FirstHit(beyond.normalized(), &t), -1);
  const HandOptions other = RandomHand(2, 5);
  EXPECT_NE(other.skin, hand.skin);
  EXPECT_NE(other.finger_reach_mm, hand.finger_reach_mm);
}

}  // namespace
}  // namespace stereotrack::sim
