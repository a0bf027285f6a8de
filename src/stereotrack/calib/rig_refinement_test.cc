#include "stereotrack/calib/rig_refinement.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <iostream>

#include "stereotrack/util/error.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

// A 1280x720 side-by-side rig, f 1000 px, 100 mm apart, with a little distortion.
StereoRig TrueRig() {
  const Camera left(1280, 720, {1000, 1000, 640, 360, -0.1, 0.05, 0, 0, 0, 0, 0, 0});
  const Camera right(1280, 720, {1005, 1004, 630, 355, -0.12, 0.06, 0, 0, 0, 0, 0, 0});
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return StereoRig(left, right, Rigid3d(r, Eigen::Vector3d(100, 0.5, -1)));
}

// `views` views of points at depths `near`..`far` mm seen by `rig`, 0.1 px of noise, one in
// twenty a mismatch anywhere within 3 px.
std::vector<RigMatch> Matches(const StereoRig& rig, int views, double near, double far, int seed) {
  Random random(seed);
  std::vector<RigMatch> matches;
  const Rigid3d right_from_left = rig.right_from_left();
  for (int view = 0; view < views; ++view) {
    for (int k = 0; k < 300; ++k) {
      const Eigen::Vector2d pixel(random.Uniform(20, 1260), random.Uniform(20, 700));
      const Eigen::Vector3d ray = rig.left().Unproject(pixel);
      const Eigen::Vector3d x = ray / ray.z() * random.Uniform(near, far);
      const Eigen::Vector3d in_right = right_from_left * x;
      Eigen::Vector2d right = rig.right().Project(in_right);
      if (right.x() < 0 || right.x() >= 1280 || right.y() < 0 || right.y() >= 720) continue;
      right += 0.1 * Eigen::Vector2d(random.Gaussian(), random.Gaussian());
      if (k % 20 == 0) right += Eigen::Vector2d(random.Uniform(-3, 3), random.Uniform(-3, 3));
      matches.push_back({pixel, right, view});
    }
  }
  return matches;
}

TEST(RigRefinement, TurnsTheRightCameraBackWhicheverAxisItWasTurnedAbout) {
  const StereoRig truth = TrueRig();
  const std::vector<RigMatch> matches = Matches(truth, 5, 800, 4000, 3);
  for (int axis = 0; axis < 3; ++axis) {
    const StereoRig knocked = TurnRightCamera(truth, 0.3 * Eigen::Vector3d::Unit(axis));
    ASSERT_NEAR(RightRotationDifferenceDeg(knocked, truth), 0.3, 1e-9);
    const RigRefinement refined = RefineRig(knocked, matches);
    ASSERT_TRUE(refined.refused.empty()) << refined.refused;
    const double error = RightRotationDifferenceDeg(refined.rig, truth);
    EXPECT_LT(error, 0.02) << "axis " << axis;
    // The turn found undoes the turn made, each part within its standard deviations.
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(
          refined.rotation_deg(k), k == axis ? -0.3 : 0, 4 * refined.rotation_stddev_deg(k) + 1e-3)
          << "axis " << axis << " part " << k;
    }
    EXPECT_NEAR(refined.rig.BaselineMm(), truth.BaselineMm(), 1e-9);
    // A turn about y moves the pixels mostly along their epipolar lines: 0.38 px before,
    // against several px about x or z.
    EXPECT_GT(refined.epipolar_rms_before_px, 3 * refined.epipolar_rms_after_px);
    // The noise's own epipolar RMS (0.1 px per image, about 0.07 px on the line).
    EXPECT_LT(refined.epipolar_rms_after_px, 0.12);
    EXPECT_GT(refined.inliers, 0.9 * refined.matches);
  }
}

TEST(RigRefinement, TheFocalLengthToo) {
  const StereoRig truth = TrueRig();
  const StereoRig knocked = TurnRightCamera(truth, Eigen::Vector3d::Zero(), 1.005);
  const std::vector<RigMatch> matches = Matches(truth, 5, 800, 4000, 5);
  RigRefinementOptions options;
  const RigRefinement rotation_only = RefineRig(knocked, matches, options);
  options.focal = true;
  const RigRefinement refined = RefineRig(knocked, matches, options);
  ASSERT_TRUE(refined.refused.empty()) << refined.refused;
  EXPECT_NEAR(refined.focal_scale, 1 / 1.005, 4 * refined.focal_scale_stddev + 1e-5);
  EXPECT_LT(refined.epipolar_rms_after_px, 0.12);
  EXPECT_LT(refined.epipolar_rms_after_px, rotation_only.epipolar_rms_after_px);
}

TEST(RigRefinement, RefusesAStaticSceneAndAFarPlane) {
  const StereoRig truth = TrueRig();
  const StereoRig knocked = TurnRightCamera(truth, Eigen::Vector3d(0.3, 0, 0));
  // One view repeated: the same corners in every frame.
  std::vector<RigMatch> once = Matches(truth, 1, 800, 4000, 7), repeated;
  for (int view = 0; view < 10; ++view) {
    for (RigMatch m : once) {
      m.view = view;
      repeated.push_back(m);
    }
  }
  const RigRefinement still = RefineRig(knocked, repeated);
  EXPECT_NE(still.refused.find("1 distinct view"), std::string::npos) << still.refused;
  EXPECT_NEAR(RightRotationDifferenceDeg(still.rig, knocked), 0, 1e-12);
  // Everything 30 m away: the baseline's direction is not seen.
  const RigRefinement far = RefineRig(knocked, Matches(truth, 5, 29000, 31000, 9));
  EXPECT_NE(far.refused.find("do not determine"), std::string::npos) << far.refused;
  EXPECT_NEAR(RightRotationDifferenceDeg(far.rig, knocked), 0, 1e-12);
}

TEST(RigRefinement, HoldsWhatTheFootageLeavesOpenWhereAsked) {
  const StereoRig truth = TrueRig();
  const StereoRig knocked = TurnRightCamera(truth, Eigen::Vector3d(0.3, 0, 0));
  // Everything 30 m away: the rotation is seen, the baseline's direction not.
  RigRefinementOptions options;
  options.only_determined = true;
  const RigRefinement far = RefineRig(knocked, Matches(truth, 5, 29000, 31000, 9), options);
  ASSERT_TRUE(far.refused.empty()) << far.refused;
  ASSERT_EQ(far.held.size(), 2u);
  EXPECT_NE(far.held[0].find("baseline"), std::string::npos) << far.held[0];
  EXPECT_NE(far.held[1].find("baseline"), std::string::npos) << far.held[1];
  EXPECT_EQ(far.direction_deg, Eigen::Vector2d::Zero());
  EXPECT_LT(RightRotationDifferenceDeg(far.rig, truth), 0.02);
}

// A pen's band edges: four points on a segment at 0, 15, 23 and 38 mm from a tip in a 100 mm by
// 60 mm patch 320-380 mm from the rig (a small part of the view, as handwriting is), 0.08 px of
// noise; the distances between neighbours as RigDistance.
std::vector<RigMatch> BandEdges(const StereoRig& rig,
                                int views,
                                int seed,
                                std::vector<RigDistance>* distances) {
  Random random(seed);
  std::vector<RigMatch> matches;
  const std::array<double, 4> along = {0, 15, 23, 38};
  for (int view = 0; view < views; ++view) {
    const Eigen::Vector3d tip(
        random.Uniform(-50, 50), random.Uniform(-30, 30), random.Uniform(320, 380));
    const Eigen::Vector3d axis =
        Eigen::Vector3d(random.Uniform(-1, 1), random.Uniform(-1, -0.3), random.Uniform(-1, 0))
            .normalized();
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d x = tip + along[k] * axis;
      const Eigen::Vector2d noise_left(random.Gaussian(), random.Gaussian());
      const Eigen::Vector2d noise_right(random.Gaussian(), random.Gaussian());
      if (k > 0) {
        const int at = static_cast<int>(matches.size());
        distances->push_back({at - 1, at, along[k] - along[k - 1]});
      }
      matches.push_back({rig.left().Project(x) + 0.08 * noise_left,
                         rig.right().Project(rig.right_from_left() * x) + 0.08 * noise_right,
                         view});
    }
  }
  return matches;
}

TEST(RigRefinement, KnownDistancesGiveTheTurnTheEpipolarLinesHardlyShow) {
  const StereoRig truth = TrueRig();
  std::vector<RigDistance> distances;
  const std::vector<RigMatch> matches = BandEdges(truth, 150, 11, &distances);
  RigRefinementOptions options;
  options.direction = false;
  options.only_determined = true;
  for (int axis = 0; axis < 3; ++axis) {
    const StereoRig knocked = TurnRightCamera(truth, 0.3 * Eigen::Vector3d::Unit(axis));
    // The band edges alone: the turn about y is not determined (held); about x and z it is.
    const RigRefinement alone = RefineRig(knocked, matches, options);
    ASSERT_TRUE(alone.refused.empty()) << alone.refused;
    ASSERT_EQ(alone.held, std::vector<std::string>{"the rotation about y"})
        << axis << ": " << alone.rotation_stddev_deg.transpose();
    // With their spacing: all three, the turn undone.
    const RigRefinement spaced = RefineRig(knocked, matches, options, distances);
    ASSERT_TRUE(spaced.refused.empty()) << spaced.refused;
    EXPECT_TRUE(spaced.held.empty()) << axis;
    const double error = RightRotationDifferenceDeg(spaced.rig, truth);
    std::cout << "turned about "
              << "xyz"[axis] << ": alone " << RightRotationDifferenceDeg(alone.rig, truth)
              << " deg off, with the spacing " << error << " deg; spacing misfit "
              << spaced.distance_rms_before_mm << " -> " << spaced.distance_rms_after_mm << " mm\n";
    EXPECT_LT(error, 0.02) << axis;
    // Some are cut as outliers: a spacing along the line of sight is the noisiest.
    EXPECT_GT(spaced.distances, 0.9 * distances.size());
    if (axis == 1) {
      // Turned about y, the rig misplaces the points in depth: their spacing is off.
      EXPECT_GT(spaced.distance_rms_before_mm, 3 * spaced.distance_rms_after_mm);
      EXPECT_GT(RightRotationDifferenceDeg(alone.rig, truth), 0.25);
    }
  }
  // A distance naming a match not given.
  EXPECT_THROW(RefineRig(truth, matches, options, {{0, static_cast<int>(matches.size()), 15}}),
               Error);
}

}  // namespace
}  // namespace stereotrack
