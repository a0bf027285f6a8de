#include "stereotrack/estimate/plane.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "stereotrack/estimate/ransac.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

TEST(Plane, RansacFindsTheWritingPlaneAmongHoverPointsAndOutliers) {
  // 300 points on a tilted plane with 0.1 mm noise, 60 hovering 6 mm above it, 40 anywhere.
  const Eigen::Vector3d normal = Eigen::Vector3d(0.1, -0.8, -0.6).normalized();
  const double d = 250;
  Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  Random random(7);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d on =
        -d * normal + random.Uniform(-80, 80) * u + random.Uniform(-50, 50) * v;
    if (i < 300) {
      points.push_back(on + 0.1 * random.Gaussian() * normal);
    } else if (i < 360) {
      points.push_back(on + 6.0 * normal);
    } else {
      points.push_back(on + random.Uniform(-40, 40) * normal);
    }
  }
  RansacOptions options;
  options.max_residual = 0.5;
  const RansacReport<Plane> report = Ransac(PlaneEstimator(), points, options);
  ASSERT_TRUE(report.success);
  EXPECT_GE(report.num_inliers, 295);
  EXPECT_LE(report.num_inliers, 305);
  const double sign = report.model.normal.dot(normal) > 0 ? 1 : -1;
  EXPECT_LT((sign * report.model.normal - normal).norm(), 2e-3);
  EXPECT_NEAR(sign * report.model.d, d, 0.1);
  // Deterministic for a seed.
  const RansacReport<Plane> again = Ransac(PlaneEstimator(), points, options);
  EXPECT_EQ(again.model.d, report.model.d);
  EXPECT_EQ(again.num_trials, report.num_trials);
}

TEST(Plane, DegenerateInputIsNoPlane) {
  EXPECT_FALSE(PlaneThrough({0, 0, 0}, {1, 1, 1}, {2, 2, 2}));
  EXPECT_FALSE(FitPlane({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}));
  EXPECT_FALSE(Ransac(PlaneEstimator(), {{0, 0, 0}, {1, 0, 0}}, RansacOptions()).success);
}

TEST(Plane, FitOverChosenPointsAndFacingTheOrigin) {
  // z = 1000 for the chosen points; the others far off it.
  std::vector<UncertainPoint> points = {{{0, 0, 1000}, 1},
                                        {{500, 0, 900}, 1},
                                        {{100, 0, 1000}, 2},
                                        {{0, 100, 1000}, 1},
                                        {{0, 0, 3000}, 1},
                                        {{100, 100, 1000}, 4}};
  const std::optional<Plane> plane = FitPlane(points, {0, 2, 3, 5});
  ASSERT_TRUE(plane);
  const Plane facing = FacingOrigin(*plane);
  EXPECT_NEAR(facing.normal.z(), -1, 1e-12);
  EXPECT_NEAR(facing.d, 1000, 1e-9);
  EXPECT_EQ(FacingOrigin(facing).d, facing.d);
  EXPECT_FALSE(FitPlane(points, {0, 2}));
}

}  // namespace
}  // namespace stereotrack
