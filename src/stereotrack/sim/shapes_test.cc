#include "stereotrack/sim/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stereotrack::sim {
namespace {

Ray MakeRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& towards) {
  return {origin, (towards - origin).normalized()};
}

TEST(Shapes, RectangleHitsInsideOnlyAndFacesTheRay) {
  const Rectangle rect{Eigen::Vector2d(100, 50)};
  const auto hit = rect.Intersect(MakeRay({10, 20, -100}, {30, 40, 0}));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->uv.x(), 30, 1e-9);
  EXPECT_NEAR(hit->uv.y(), 40, 1e-9);
  EXPECT_EQ(hit->normal, Eigen::Vector3d(0, 0, -1));
  EXPECT_FALSE(rect.Intersect(MakeRay({10, 20, -100}, {130, 40, 0})));
  EXPECT_FALSE(rect.Intersect(MakeRay({10, 20, -100}, {10, 20, -200})));  // pointing away
}

TEST(Shapes, SphereNearSideAndNormal) {
  const Sphere sphere{50};
  const auto hit = sphere.Intersect(MakeRay({0, 0, -200}, {0, 0, 0}));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 150, 1e-9);
  EXPECT_LT((hit->normal - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_FALSE(sphere.Intersect(MakeRay({0, 60, -200}, {0, 60, 0})));
  // Grazing at the radius.
  EXPECT_TRUE(sphere.Intersect(MakeRay({0, 49.999, -200}, {0, 49.999, 0})));
}

TEST(Shapes, CylinderSideAndCaps) {
  const Frustum cylinder{5, 5, 100};
  const auto side = cylinder.Intersect(MakeRay({-50, 0, 30}, {0, 0, 30}));
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->t, 45, 1e-9);
  EXPECT_EQ(side->face, 0);
  EXPECT_NEAR(side->uv.y(), 30, 1e-9);
  const auto cap = cylinder.Intersect(MakeRay({1, 1, 200}, {1, 1, 0}));
  ASSERT_TRUE(cap);
  EXPECT_EQ(cap->face, 2);
  EXPECT_NEAR(cap->t, 100, 1e-9);
  EXPECT_FALSE(cylinder.Intersect(MakeRay({-50, 0, 130}, {0, 0, 130})));
}

TEST(Shapes, ConeNarrowsToItsTip) {
  const Frustum cone{10, 0, 20};  // radius 10 at z = 0, tip at z = 20
  const auto mid = cone.Intersect(MakeRay({-50, 0, 10}, {0, 0, 10}));
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->t, 45, 1e-9);  // radius 5 half way up
  // The side normal leans towards +z.
  EXPECT_GT(mid->normal.z(), 0.3);
  EXPECT_FALSE(cone.Intersect(MakeRay({-50, 0, 25}, {0, 0, 25})));  // beyond the tip
}

TEST(Shapes, CubeAsConvexPolyhedron) {
  ConvexPolyhedron cube;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      ConvexPolyhedron::Face face;
      face.normal = Eigen::Vector3d::Zero();
      face.normal[axis] = sign;
      face.offset = 10;
      face.origin = face.normal * 10;
      face.u_axis = Eigen::Vector3d::Unit((axis + 1) % 3);
      face.v_axis = Eigen::Vector3d::Unit((axis + 2) % 3);
      cube.faces.push_back(face);
    }
  }
  cube.bounding_radius_mm = 10 * std::sqrt(3.0);
  const auto hit = cube.Intersect(MakeRay({0, 3, -100}, {0, 3, 0}));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 90, 1e-9);
  EXPECT_EQ(hit->normal, Eigen::Vector3d(0, 0, -1));
  EXPECT_FALSE(cube.Intersect(MakeRay({0, 13, -100}, {0, 13, 0})));
}

}  // namespace
}  // namespace stereotrack::sim
