#include "stereotrack/planes/plane_set.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

// Points on a plane n·x + d = 0 seen from the origin, with sigma growing as depth squared.
void AddPlanePoints(const Eigen::Vector3d& normal,
                    double d,
                    const Eigen::Vector3d& centre,
                    double half_size,
                    int count,
                    Random* random,
                    std::vector<UncertainPoint>* points) {
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3d x = centre + random->Uniform(-half_size, half_size) * u +
                        random->Uniform(-half_size, half_size) * v;
    x -= (normal.dot(x) + d) * normal;  // onto the plane
    const double sigma = 2e-6 * x.z() * x.z();
    // The error lies along the viewing ray, as stereo's does.
    points->push_back({x + sigma * random->Gaussian() * x.normalized(), sigma});
  }
}

TEST(PlaneSet, FindsAFloorAndAWallNearAndFarAmongOutliers) {
  Random random(5);
  std::vector<UncertainPoint> points;
  const Eigen::Vector3d floor_n = Eigen::Vector3d(0, -0.85, -0.53).normalized();
  const Eigen::Vector3d wall_n = Eigen::Vector3d(0.2, 0, -1).normalized();
  AddPlanePoints(floor_n, 1300, {0, 800, 2000}, 900, 500, &random, &points);
  AddPlanePoints(wall_n, 4000, {0, -300, 4000}, 800, 250, &random, &points);
  for (int i = 0; i < 150; ++i) {
    const Eigen::Vector3d x(
        random.Uniform(-1500, 1500), random.Uniform(-800, 1200), random.Uniform(800, 5000));
    points.push_back({x, 2e-6 * x.z() * x.z()});
  }
  const std::vector<ExtractedPlane> planes = ExtractPlanes(points);
  ASSERT_GE(planes.size(), 2u);
  EXPECT_LT(PlaneAngleDeg(planes[0].plane, Plane{floor_n, 1300}), 0.5);
  EXPECT_NEAR(planes[0].plane.d, 1300, 5);
  EXPECT_GT(planes[0].plane.normal.dot(floor_n), 0);  // faces the origin as the truth does
  EXPECT_LT(PlaneAngleDeg(planes[1].plane, Plane{wall_n, 4000}), 1.0);
  EXPECT_NEAR(planes[1].plane.d, 4000, 20);
  EXPECT_GE(planes[0].inliers.size(), 480u);
  // Some wall points lie where the floor plane meets the wall and go to the floor.
  EXPECT_GE(planes[1].inliers.size(), 225u);
  // Few outliers taken in: the first 750 points are the planes'.
  int wrong = 0;
  for (const ExtractedPlane& plane : planes) {
    for (int i : plane.inliers) wrong += i >= 750;
  }
  EXPECT_LE(wrong, 15);
}

// Points on the plane y = `height` (the camera's y points down) in a band of depths, each with
// its pixel in a 640x480 pinhole camera (f = 600) and its surface's label.
void AddBand(double height,
             double near_mm,
             double far_mm,
             int count,
             int label,
             Random* random,
             std::vector<UncertainPoint>* points,
             std::vector<Eigen::Vector2d>* pixels,
             std::vector<int>* labels) {
  for (int i = 0; i < count; ++i) {
    const double z = random->Uniform(near_mm, far_mm);
    const Eigen::Vector3d x(random->Uniform(-0.4, 0.4) * z, height, z);
    const double sigma = 2e-6 * z * z;
    points->push_back({x + sigma * random->Gaussian() * x.normalized(), sigma});
    pixels->push_back({600 * x.x() / z + 320, 600 * x.y() / z + 240});
    labels->push_back(label);
  }
}

TEST(PlaneSet, ALinkTestKeepsCoplanarPiecesOfTwoSurfacesApart) {
  // A floor (y = 500: near band and far points) and chair seats 300 mm above it, far away. A
  // plane tilted through the floor's near band and the seats holds more points than the floor
  // does, so plain RANSAC takes it first; the images would say that it crosses the floor
  // between them. The link test here knows the surfaces: links join points of one surface.
  Random random(11);
  std::vector<UncertainPoint> points;
  std::vector<Eigen::Vector2d> pixels;
  std::vector<int> labels;
  AddBand(500, 1700, 1800, 55, 0, &random, &points, &pixels, &labels);
  AddBand(500, 2000, 3000, 45, 0, &random, &points, &pixels, &labels);
  AddBand(200, 2700, 2800, 70, 1, &random, &points, &pixels, &labels);
  const Plane floor{Eigen::Vector3d(0, -1, 0), 500}, seats{Eigen::Vector3d(0, -1, 0), 200};
  PlaneSetOptions options;
  options.min_inlier_fraction = 0;
  const std::vector<ExtractedPlane> plain = ExtractPlanes(points, options);
  ASSERT_FALSE(plain.empty());
  EXPECT_GT(PlaneAngleDeg(plain[0].plane, floor), 5) << "the scene sets no trap";
  const PlaneLinkTest same_surface = [&](const Plane&, int i, int j) {
    return labels[i] == labels[j];
  };
  const std::vector<ExtractedPlane> planes = ExtractPlanes(points, options, &pixels, same_surface);
  ASSERT_GE(planes.size(), 2u);
  EXPECT_LT(PlaneAngleDeg(planes[0].plane, floor), 0.5);
  EXPECT_NEAR(planes[0].plane.d, 500, 5);
  EXPECT_GE(planes[0].inliers.size(), 95u);
  // The seats' band is narrow in depth, so their tilt is loose about it: checked where they are.
  EXPECT_LT(PlaneAngleDeg(planes[1].plane, seats), 1.0);
  EXPECT_LT(std::abs(planes[1].plane.SignedDistance({0, 200, 2750})), 5);
  for (int i : planes[0].inliers) EXPECT_EQ(labels[i], 0);
}

TEST(PlaneSet, ASurfaceSeenOnBothSidesOfSomethingInFrontIsOnePlane) {
  // A floor seen on both sides of a pole in front of it (pixels 380-420, where no floor point
  // is seen): the images link no floor point across the pole, so the floor is two groups, the
  // smaller one too small to be a plane of its own. Their own planes agree: the floor is both.
  Random random(12);
  std::vector<UncertainPoint> points;
  std::vector<Eigen::Vector2d> pixels;
  std::vector<int> labels;
  AddBand(500, 1500, 3000, 180, 0, &random, &points, &pixels, &labels);
  std::vector<UncertainPoint> seen;
  std::vector<Eigen::Vector2d> seen_pixels;
  std::vector<int> side;
  for (size_t i = 0; i < points.size(); ++i) {
    if (pixels[i].x() >= 380 && pixels[i].x() <= 420) continue;
    seen.push_back(points[i]);
    seen_pixels.push_back(pixels[i]);
    side.push_back(pixels[i].x() > 400);
  }
  const int right = static_cast<int>(std::count(side.begin(), side.end(), 1));
  ASSERT_GE(right, 20);
  PlaneSetOptions options;
  options.min_inlier_fraction = 0;
  options.min_inliers = right + 10;
  const PlaneLinkTest across_the_pole = [&](const Plane&, int i, int j) {
    return side[i] == side[j];
  };
  const Plane floor{Eigen::Vector3d(0, -1, 0), 500};
  for (const bool pieces : {true, false}) {
    PlaneSetOptions o = options;
    if (!pieces) o.piece_points = 1000;
    const std::vector<ExtractedPlane> planes =
        ExtractPlanes(seen, o, &seen_pixels, across_the_pole);
    ASSERT_EQ(planes.size(), 1u) << "pieces " << pieces;
    EXPECT_LT(PlaneAngleDeg(planes[0].plane, floor), 0.5);
    int on_the_right = 0;
    for (int i : planes[0].inliers) on_the_right += side[i];
    if (pieces) {
      EXPECT_GE(on_the_right, right - 2);
      EXPECT_GE(planes[0].inliers.size(), seen.size() - 5);
    } else {
      EXPECT_EQ(on_the_right, 0);
    }
  }
}

TEST(PlaneSet, TooFewPointsAreNoPlane) {
  Random random(6);
  std::vector<UncertainPoint> points;
  AddPlanePoints(Eigen::Vector3d::UnitZ(), -1000, {0, 0, 1000}, 300, 20, &random, &points);
  EXPECT_TRUE(ExtractPlanes(points).empty());
  PlaneSetOptions options;
  options.min_inliers = 2;
  EXPECT_THROW(ExtractPlanes(points, options), Error);
}

}  // namespace
}  // namespace stereotrack
