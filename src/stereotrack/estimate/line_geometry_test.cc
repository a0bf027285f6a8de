#include "stereotrack/estimate/line_geometry.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace stereotrack {
namespace {

TEST(LineGeometry, PlanesThroughTwoCentresMeetInTheLineBothContain) {
  const Line3 truth{Eigen::Vector3d(10, -20, 300), Eigen::Vector3d(0.6, 0.5, 0.3).normalized()};
  const Eigen::Vector3d left(0, 0, 0), right(100, 0, 0);
  // The plane through a centre and the line.
  auto normal = [&](const Eigen::Vector3d& centre) {
    return (truth.point - centre).cross(truth.direction);
  };
  const std::optional<Line3> line =
      IntersectPlanes(left, normal(left), right, normal(right), Eigen::Vector3d(0, 0, 250), 1e-3);
  ASSERT_TRUE(line);
  EXPECT_LT(line->direction.cross(truth.direction).norm(), 1e-12);
  EXPECT_LT((line->point - truth.point).cross(truth.direction).norm(), 1e-9);
  // A line in the epipolar plane (parallel to the baseline through both centres' plane) is
  // degenerate.
  const Line3 flat{Eigen::Vector3d(0, 0, 300), Eigen::Vector3d::UnitX()};
  const Eigen::Vector3d na = (flat.point - left).cross(flat.direction);
  const Eigen::Vector3d nb = (flat.point - right).cross(flat.direction);
  EXPECT_FALSE(IntersectPlanes(left, na, right, nb, Eigen::Vector3d(0, 0, 250), 1e-3));
}

TEST(LineGeometry, RayMeetsTheCylinderOnItsNearSide) {
  const Line3 axis{Eigen::Vector3d(0, 0, 100), Eigen::Vector3d::UnitY()};
  // A ray down the z axis towards the axis at y = 0 enters at z = 95, s = 0.
  std::optional<double> s =
      RayEntersCylinder(axis, 5.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(s);
  EXPECT_NEAR(*s, 0.0, 1e-12);
  // A ray aimed at the axis point y = 10, tilted, enters before reaching the axis: at the
  // entry point, the axial coordinate is smaller than 10 by r·cot(angle).
  const Eigen::Vector3d dir = Eigen::Vector3d(0, 10, 100).normalized();
  s = RayEntersCylinder(axis, 5.0, Eigen::Vector3d::Zero(), dir);
  ASSERT_TRUE(s);
  EXPECT_NEAR(*s, 95.0 * 10 / 100, 1e-9);
  EXPECT_NEAR(*ClosestOnLine(axis, Eigen::Vector3d::Zero(), dir), 10.0, 1e-9);
  EXPECT_FALSE(RayEntersCylinder(axis, 5.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()));
}

}  // namespace
}  // namespace stereotrack
