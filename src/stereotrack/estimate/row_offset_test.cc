#include "stereotrack/estimate/row_offset.h"

#include <gtest/gtest.h>

#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

// Matches of a 680x463 pair with disparities 15-60 px whose rows follow `truth`, with 0.1 px
// of noise, and `outliers` of every ten anywhere within 2 px.
void MakeMatches(const RowOffset& truth,
                 int count,
                 int outliers,
                 uint64_t seed,
                 std::vector<Eigen::Vector2d>* left,
                 std::vector<Eigen::Vector2d>* right) {
  Random random(seed);
  for (int i = 0; i < count; ++i) {
    // y before x: the order gcc drew them in, the same matches whichever compiler builds this.
    const double y = random.Uniform(0, 463);
    const Eigen::Vector2d l(random.Uniform(0, 680), y);
    const double d = random.Uniform(15, 60);
    const double dy =
        i % 10 < outliers ? random.Uniform(-2, 2) : truth.At(l, d) + 0.1 * random.Gaussian();
    left->push_back(l);
    right->push_back({l.x() - d, l.y() + dy});
  }
}

TEST(RowOffset, RecoversEachTermWithinItsStandardDeviationsAmongMismatches) {
  const RowOffset truth{0.45, 0.11, 0.03, -0.0086, {340, 231.5}};
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    std::vector<Eigen::Vector2d> left, right;
    MakeMatches(truth, 400, 2, seed, &left, &right);
    const std::optional<RowOffsetFit> fit = FitRowOffset(left, right, 680, 463);
    ASSERT_TRUE(fit) << seed;
    const Eigen::Vector4d expected(0.45, 0.11, 0.03, -0.0086);
    const Eigen::Vector4d found(
        fit->model.offset_px, fit->model.rotation_px, fit->model.tilt_px, fit->model.per_disparity);
    for (int k = 0; k < 4; ++k) {
      EXPECT_LE(std::abs(found(k) - expected(k)), 4 * fit->stddev(k)) << seed << " term " << k;
      EXPECT_GT(fit->stddev(k), 0);
    }
    // The mismatches (a fifth) left out, the scatter the noise's.
    EXPECT_NEAR(fit->inliers, 320, 25) << seed;
    EXPECT_NEAR(fit->sigma_px, 0.1, 0.03) << seed;
    // The largest shift: the right edge, the bottom, the smallest disparity (0.46 px).
    EXPECT_NEAR(fit->max_abs_px, 0.45 + 0.11 + 0.03 - 0.0086 * 15, 0.05) << seed;
  }
}

TEST(RowOffset, APerfectRectificationGivesAModelNearZero) {
  std::vector<Eigen::Vector2d> left, right;
  MakeMatches(RowOffset{0, 0, 0, 0, {340, 231.5}}, 400, 1, 9, &left, &right);
  const std::optional<RowOffsetFit> fit = FitRowOffset(left, right, 680, 463);
  ASSERT_TRUE(fit);
  EXPECT_LT(fit->max_abs_px, 0.06);
}

TEST(RowOffset, NoFitFromTooFewMatchesOrFromOneSpot) {
  std::vector<Eigen::Vector2d> left, right;
  MakeMatches(RowOffset{0.3, 0, 0, 0, {340, 231.5}}, 40, 0, 3, &left, &right);
  EXPECT_FALSE(FitRowOffset(left, right, 680, 463));
  left.assign(100, {100, 100});
  right.assign(100, {80, 100.3});
  EXPECT_FALSE(FitRowOffset(left, right, 680, 463));
}

}  // namespace
}  // namespace stereotrack
