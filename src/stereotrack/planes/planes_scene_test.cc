#include "stereotrack/planes/planes_scene.h"

#include <gtest/gtest.h>

#include "stereotrack/sim/default_rig.h"

namespace stereotrack::sim {
namespace {

TEST(PlanesScene, PlanesInTheRigFrameHoldTheirPoints) {
  const StereoRig rig = DefaultStereoRig();
  const PlanesScene scene(rig, PlanesSceneOptions());
  for (double t : {0.0, 1.7}) {
    const Rigid3d rig_from_room = scene.RigFromRoom(t);
    // A point on each plane (room frame) satisfies n·x + d = 0 in the rig frame.
    const std::vector<Eigen::Vector3d> points = {
        {1000, 2000, 0}, {1500, 0, 900}, {0, 2500, 1200}, {1200, 900, 750}};
    for (const TruthPlane& plane : scene.planes()) {
      Eigen::Vector3d n;
      double d;
      scene.PlaneInRig(plane, t, &n, &d);
      EXPECT_NEAR(n.norm(), 1.0, 1e-12);
      EXPECT_GT(d, 0.0);
      EXPECT_NEAR(n.dot(rig_from_room * points[plane.id]) + d, 0.0, 1e-6) << plane.name;
    }
  }
}

TEST(PlanesScene, EveryPlaneIsInView) {
  const PlanesScene scene(DefaultStereoRig(), PlanesSceneOptions());
  double total = 0;
  const std::vector<double> fractions = scene.VisibleFractions(0.0);
  ASSERT_EQ(fractions.size(), scene.planes().size());
  for (size_t p = 0; p < fractions.size(); ++p) {
    EXPECT_GT(fractions[p], 0.03) << scene.planes()[p].name;
    total += fractions[p];
  }
  EXPECT_LE(total, 1.0);
  EXPECT_GT(total, 0.9);  // the room fills the view
}

}  // namespace
}  // namespace stereotrack::sim
