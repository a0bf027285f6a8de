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

TEST(Plane, TukeyFitIsNotTiltedByTheFewInliersAFewSigmasOff) {
  // A floor patch 2 m away: 80 points with 5 mm noise, and 5 in one corner 3.5-4.5 sigmas
  // above it, all within 5 sigmas of the least-squares plane. Over 20 such draws Tukey's
  // normal and offset errors are well below least squares' (in a single draw they may not be).
  const Eigen::Vector3d normal = Eigen::Vector3d(0, -0.92, -0.38).normalized();
  const double d = 1500, sigma = 5;
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  const auto angle_deg = [&](const Plane& p) {
    return std::acos(std::min(1.0, std::abs(p.normal.dot(normal)))) * 180 / M_PI;
  };
  double squares_deg = 0, tukey_deg = 0, squares_mm = 0, tukey_mm = 0, clean_deg = 0;
  for (int draw = 0; draw < 20; ++draw) {
    Random random(100 + draw);
    std::vector<UncertainPoint> points;
    std::vector<int> all;
    for (int i = 0; i < 85; ++i) {
      const bool off = i >= 80;
      const double a = off ? random.Uniform(450, 600) : random.Uniform(-600, 600);
      const double b = off ? random.Uniform(200, 300) : random.Uniform(-300, 300);
      const double h = sigma * (off ? random.Uniform(3.5, 4.5) : random.Gaussian());
      points.push_back({-d * normal + a * u + b * v + h * normal, sigma});
      all.push_back(i);
    }
    const std::optional<Plane> squares = FitPlane(points, all);
    const std::optional<Plane> tukey = FitPlaneTukey(points, all);
    ASSERT_TRUE(squares && tukey);
    for (int i : all) EXPECT_LE(std::abs(squares->SignedDistance(points[i].x)), 5 * sigma);
    squares_deg += angle_deg(*squares) / 20;
    tukey_deg += angle_deg(*tukey) / 20;
    squares_mm += std::abs(FacingOrigin(*squares).d - d) / 20;
    tukey_mm += std::abs(FacingOrigin(*tukey).d - d) / 20;
    // Without them, the two fits agree to a small part of the noise's own error.
    all.resize(80);
    const std::optional<Plane> clean_squares = FitPlane(points, all);
    const std::optional<Plane> clean_tukey = FitPlaneTukey(points, all);
    ASSERT_TRUE(clean_squares && clean_tukey);
    clean_deg = std::max(
        clean_deg,
        std::acos(std::min(1.0, std::abs(clean_squares->normal.dot(clean_tukey->normal)))) * 180 /
            M_PI);
  }
  EXPECT_GT(squares_deg, 0.3);
  EXPECT_LT(tukey_deg, 0.6 * squares_deg);
  EXPECT_LT(tukey_mm, 0.6 * squares_mm);
  EXPECT_LT(clean_deg, 0.1);
  EXPECT_FALSE(FitPlaneTukey({{{0, 0, 0}, 1}, {{1, 0, 0}, 1}, {{2, 0, 0}, 1}}, {0, 1, 2}));
}

}  // namespace
}  // namespace stereotrack
