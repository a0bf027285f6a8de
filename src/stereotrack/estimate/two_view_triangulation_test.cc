// The four triangulation methods: exact on exact matches, DLT as OpenCV's triangulatePoints,
// the optimal method's points reproject closest to the noisy matches; and the comparison that
// README's planes table quotes (printed).

#include "stereotrack/estimate/two_view_triangulation.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iostream>
#include <opencv2/calib3d.hpp>
#include <vector>

#include "stereotrack/util/error.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

constexpr TriangulationMethod kMethods[] = {TriangulationMethod::kMidpoint,
                                            TriangulationMethod::kDlt,
                                            TriangulationMethod::kIterativeDlt,
                                            TriangulationMethod::kOptimal};

// A rig like the planes scenes': 120 mm baseline, the right camera turned in by 2 degrees.
Rigid3d RightFromLeft() {
  return Rigid3d(Eigen::AngleAxisd(-0.035, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                 Eigen::Vector3d(-120, 0.8, 1.5));
}

// A wide verged rig: 800 mm baseline, the right camera turned in by 40 degrees (its axis
// crosses the left one's 0.95 m ahead).
Rigid3d WideVergedRightFromLeft() {
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(40 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return Rigid3d(r, -r * Eigen::Vector3d(800, 0, 0));
}

Eigen::Vector2d Project(const Eigen::Vector3d& p) { return p.hnormalized(); }

TEST(TwoViewTriangulation, EveryMethodIsExactOnExactMatches) {
  const Rigid3d right_from_left = RightFromLeft();
  for (const Eigen::Vector3d& point :
       {Eigen::Vector3d(-300, 200, 900), Eigen::Vector3d(500, -100, 2800)}) {
    for (TriangulationMethod method : kMethods) {
      const auto x =
          Triangulate(method, Project(point), Project(right_from_left * point), right_from_left);
      ASSERT_TRUE(x.has_value()) << Name(method);
      EXPECT_LT((*x - point).norm(), 1e-6) << Name(method);
    }
  }
  // Behind the cameras: nothing.
  const Eigen::Vector3d behind(0, 0, -1000);
  for (TriangulationMethod method : kMethods) {
    EXPECT_FALSE(
        Triangulate(method, Project(behind), Project(right_from_left * behind), right_from_left))
        << Name(method);
  }
  EXPECT_EQ(ParseTriangulationMethod("optimal"), TriangulationMethod::kOptimal);
  EXPECT_THROW(ParseTriangulationMethod("best"), UsageError);
}

struct NoisyMatch {
  Eigen::Vector3d truth;
  Eigen::Vector2d left, right;
};

std::vector<NoisyMatch> NoisyMatches(int count,
                                     double sigma_px,
                                     double focal_px,
                                     const Rigid3d& right_from_left = RightFromLeft()) {
  Random random(9);
  std::vector<NoisyMatch> matches;
  while (static_cast<int>(matches.size()) < count) {
    const double z = random.Uniform(500, 3000);
    const Eigen::Vector3d p(random.Uniform(-0.4, 0.4) * z, random.Uniform(-0.3, 0.3) * z, z);
    const Eigen::Vector2d noise_l(random.Gaussian(), random.Gaussian());
    const Eigen::Vector2d noise_r(random.Gaussian(), random.Gaussian());
    matches.push_back({p,
                       Project(p) + sigma_px / focal_px * noise_l,
                       Project(right_from_left * p) + sigma_px / focal_px * noise_r});
  }
  return matches;
}

double ReprojectionPx(const Eigen::Vector3d& x,
                      const NoisyMatch& m,
                      double focal_px,
                      const Rigid3d& right_from_left) {
  const Eigen::Vector2d el = Project(x) - m.left;
  const Eigen::Vector2d er = Project(right_from_left * x) - m.right;
  return focal_px * std::sqrt(0.5 * (el.squaredNorm() + er.squaredNorm()));
}

TEST(TwoViewTriangulation, DltIsOpenCvsTriangulatePoints) {
  const Rigid3d right_from_left = RightFromLeft();
  const std::vector<NoisyMatch> matches = NoisyMatches(50, 0.5, 700);
  cv::Matx34d p0 = cv::Matx34d::eye(), p1;
  const Eigen::Matrix3d r = right_from_left.rotation.toRotationMatrix();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p1(i, j) = r(i, j);
    p1(i, 3) = right_from_left.translation(i);
  }
  cv::Mat l(2, 50, CV_64F), rr(2, 50, CV_64F), homogeneous;
  for (int k = 0; k < 50; ++k) {
    l.at<double>(0, k) = matches[k].left.x();
    l.at<double>(1, k) = matches[k].left.y();
    rr.at<double>(0, k) = matches[k].right.x();
    rr.at<double>(1, k) = matches[k].right.y();
  }
  cv::triangulatePoints(p0, p1, l, rr, homogeneous);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d opencv(homogeneous.at<double>(0, k) / homogeneous.at<double>(3, k),
                                 homogeneous.at<double>(1, k) / homogeneous.at<double>(3, k),
                                 homogeneous.at<double>(2, k) / homogeneous.at<double>(3, k));
    const auto ours =
        Triangulate(TriangulationMethod::kDlt, matches[k].left, matches[k].right, right_from_left);
    ASSERT_TRUE(ours.has_value());
    EXPECT_LT((*ours - opencv).norm(), 1e-6 * opencv.norm()) << k;
  }
}

// On the planes scenes' rig and on a wide verged one.
void CompareMethods(const char* rig, const Rigid3d& right_from_left) {
  constexpr double kFocal = 700, kSigma = 0.5;
  const std::vector<NoisyMatch> matches = NoisyMatches(4000, kSigma, kFocal, right_from_left);
  struct Score {
    double sum_sq_error_mm = 0, sum_reprojection_px = 0;
    int failed = 0, beaten = 0;
  };
  Score scores[4];
  for (const NoisyMatch& m : matches) {
    double best_other = 1e300;
    double optimal = 1e300;
    for (int k = 0; k < 4; ++k) {
      const auto x = Triangulate(kMethods[k], m.left, m.right, right_from_left);
      if (!x) {
        ++scores[k].failed;
        continue;
      }
      const double reprojection = ReprojectionPx(*x, m, kFocal, right_from_left);
      scores[k].sum_sq_error_mm += (*x - m.truth).squaredNorm();
      scores[k].sum_reprojection_px += reprojection;
      if (kMethods[k] == TriangulationMethod::kOptimal) {
        optimal = reprojection;
      } else {
        best_other = std::min(best_other, reprojection);
      }
    }
    // Another method's point reprojecting closer than the optimal one's by more than rounding.
    scores[3].beaten += best_other < optimal - 1e-9;
  }
  std::cout << fmt::format(
      "{} matches at 0.5..3 m, f {} px, {}, {} px noise:\n", matches.size(), kFocal, rig, kSigma);
  for (int k = 0; k < 4; ++k) {
    const int n = static_cast<int>(matches.size()) - scores[k].failed;
    std::cout << fmt::format("  {:<14} 3D RMS {:.2f} mm, mean reprojection {:.4f} px, failed {}\n",
                             Name(kMethods[k]),
                             std::sqrt(scores[k].sum_sq_error_mm / n),
                             scores[k].sum_reprojection_px / n,
                             scores[k].failed);
    EXPECT_EQ(scores[k].failed, 0) << Name(kMethods[k]);
  }
  EXPECT_EQ(scores[3].beaten, 0);
  // The optimal method's mean reprojection is the least, and below DLT's.
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(scores[3].sum_reprojection_px, scores[k].sum_reprojection_px) << Name(kMethods[k]);
  }
}

TEST(TwoViewTriangulation, TheOptimalPointReprojectsClosestAndTheMethodsCompare) {
  CompareMethods("120 mm baseline, turned in by 2 degrees", RightFromLeft());
  CompareMethods("800 mm baseline, turned in by 40 degrees", WideVergedRightFromLeft());
}

}  // namespace
}  // namespace stereotrack
