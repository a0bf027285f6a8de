#include "stereotrack/sim/clutter.h"

#include <gtest/gtest.h>

namespace stereotrack::sim {
namespace {

TEST(Clutter, FillsItsRegionWithHalfDistractors) {
  ClutterOptions options;
  options.count = 10;
  options.distractor_colours = {Colour(0.1f, 0.7f, 0.2f)};
  Scene scene;
  const Rigid3d world_from_region(Eigen::Quaterniond::Identity(), Eigen::Vector3d(100, 0, 500));
  AddClutter(options, world_from_region, Eigen::Vector3d(200, 200, 100), &scene);
  ASSERT_EQ(scene.objects().size(), 10u);
  int distractors = 0;
  for (const Object& object : scene.objects()) {
    const Eigen::Vector3d& p = object.world_from_object.translation;
    EXPECT_GE(p.x(), 100);
    EXPECT_LE(p.x(), 300);
    EXPECT_GE(p.z(), 500);
    EXPECT_LE(p.z(), 600);
    distractors += object.texture(LocalHit{}).isApprox(options.distractor_colours[0]);
  }
  EXPECT_EQ(distractors, 5);
  // The same seed places the same objects.
  Scene again;
  AddClutter(options, world_from_region, Eigen::Vector3d(200, 200, 100), &again);
  EXPECT_EQ(again.objects()[3].world_from_object.translation,
            scene.objects()[3].world_from_object.translation);
}

}  // namespace
}  // namespace stereotrack::sim
