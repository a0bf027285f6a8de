// Hamming kernels against a bit count; the matcher against OpenCV's BFMatcher; and on the Aloe
// pair (true disparity given), the figure: >= 95 % of >= 1000 matches within 1 px.

#include "stereotrack/detect/hamming_matcher.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <bitset>
#include <filesystem>
#include <iostream>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "stereotrack/detect/binary_features.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/random.h"

namespace stereotrack {
namespace {

cv::Mat RandomDescriptors(int rows, int bytes, Random* random) {
  cv::Mat d(rows, bytes, CV_8U);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < bytes; ++c)
      d.at<uint8_t>(r, c) = static_cast<uint8_t>(random->UniformInt(0, 255));
  }
  return d;
}

int BitCount(const uint8_t* a, const uint8_t* b, int bytes) {
  int bits = 0;
  for (int k = 0; k < bytes; ++k) bits += static_cast<int>(std::bitset<8>(a[k] ^ b[k]).count());
  return bits;
}

TEST(HammingDistance, EveryKernelCountsTheBits) {
  Random random(3);
  for (int bytes : {32, 64}) {
    const cv::Mat query = RandomDescriptors(1, bytes, &random);
    const cv::Mat train = RandomDescriptors(41, bytes, &random);  // odd: the paired kernel's tail
    std::vector<int> index(train.rows);
    for (int k = 0; k < train.rows; ++k) index[k] = (7 * k) % train.rows;
    for (HammingKernel kernel : SupportedHammingKernels()) {
      std::vector<int> out(index.size());
      HammingDistances(
          kernel, query.ptr(), train.ptr(), bytes, index.data(), train.rows, out.data());
      for (int k = 0; k < train.rows; ++k) {
        ASSERT_EQ(out[k], BitCount(query.ptr(), train.ptr(index[k]), bytes))
            << Name(kernel) << " " << bytes << " bytes, train " << index[k];
      }
    }
  }
  EXPECT_FALSE(SupportedHammingKernels().empty());
}

TEST(HammingMatcher, AgreesWithOpenCvsCrossCheckedBruteForce) {
  Random random(5);
  const cv::Mat train = RandomDescriptors(300, 32, &random);
  // Queries: 200 of the train descriptors with a few bits flipped, and 100 unrelated ones.
  cv::Mat query = RandomDescriptors(300, 32, &random);
  for (int r = 0; r < 200; ++r) {
    train.row((r * 13) % 300).copyTo(query.row(r));
    for (int f = 0; f < 6; ++f)
      query.at<uint8_t>(r, random.UniformInt(0, 31)) ^= 1 << random.UniformInt(0, 7);
  }
  HammingMatchOptions options;
  options.max_distance = 256;
  options.ratio = 1;
  std::vector<cv::DMatch> reference;
  cv::BFMatcher(cv::NORM_HAMMING, true).match(query, train, reference);
  std::set<std::pair<int, int>> expected;
  for (const cv::DMatch& m : reference) expected.insert({m.queryIdx, m.trainIdx});
  for (HammingKernel kernel : SupportedHammingKernels()) {
    options.kernel = kernel;
    std::set<std::pair<int, int>> got;
    for (const HammingMatch& m : MatchHamming(query, train, nullptr, options))
      got.insert({m.query, m.train});
    EXPECT_EQ(got, expected) << Name(kernel);
  }
  // With the ratio test, the flipped copies are kept and the unrelated queries go.
  options.ratio = 0.8;
  const std::vector<HammingMatch> strict = MatchHamming(query, train, nullptr, options);
  int copies = 0;
  for (const HammingMatch& m : strict) {
    EXPECT_LT(m.query, 200);
    copies += m.train == (m.query * 13) % 300;
  }
  EXPECT_EQ(copies, 200);
  EXPECT_THROW(MatchHamming(query, train.colRange(0, 16).clone(), nullptr), Error);
}

TEST(HammingMatcher, RowBandCandidatesKeepTheBandAndTheDisparityRange) {
  const std::vector<cv::Point2f> left = {{100, 50}, {300, 200}};
  const std::vector<cv::Point2f> right = {{90, 51}, {90, 54}, {120, 50}, {20, 49.5f}, {250, 201}};
  const auto candidates = RowBandCandidates(left, right, 2, 0, 64);
  EXPECT_EQ(candidates[0], (std::vector<int>{0}));  // 54 is out of the band, 120 behind, 20 too far
  EXPECT_EQ(candidates[1], (std::vector<int>{4}));
}

// An unrectified rig with lens distortion: every true match is a candidate, and the band
// leaves few others among 2000 random right keypoints.
TEST(HammingMatcher, EpipolarBandHoldsTheTrueMatchOfADistortedUnrectifiedRig) {
  const Camera left(1280, 720, {900, 900, 640, 360, -0.2, 0.05, 0.001, -0.001, 0, 0, 0, 0});
  const Camera right(1280, 720, {910, 905, 630, 370, -0.18, 0.04, 0, 0.001, 0, 0, 0, 0});
  const Rigid3d left_from_right(
      Eigen::AngleAxisd(0.06, Eigen::Vector3d::UnitY()).toRotationMatrix() *
          Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()).toRotationMatrix(),
      Eigen::Vector3d(150, 4, -6));
  const StereoRig rig(left, right, left_from_right);
  Random random(21);
  std::vector<cv::Point2f> lp, rp;
  while (lp.size() < 500) {
    const double z = random.Uniform(600, 4000);
    const Eigen::Vector3d p(random.Uniform(-0.5, 0.5) * z, random.Uniform(-0.3, 0.3) * z, z);
    const Eigen::Vector2d l = left.Project(p);
    const Eigen::Vector2d r = right.Project(rig.right_from_left() * p);
    if (l.x() < 0 || l.x() >= 1280 || l.y() < 0 || l.y() >= 720) continue;
    if (r.x() < 0 || r.x() >= 1280 || r.y() < 0 || r.y() >= 720) continue;
    // Keypoints are found to a fraction of a pixel.
    lp.emplace_back(l.x() + random.Uniform(-0.5, 0.5), l.y() + random.Uniform(-0.5, 0.5));
    rp.emplace_back(r.x() + random.Uniform(-0.5, 0.5), r.y() + random.Uniform(-0.5, 0.5));
  }
  while (rp.size() < 2000) rp.emplace_back(random.Uniform(0, 1280), random.Uniform(0, 720));
  const auto candidates = EpipolarBandCandidates(lp, rp, rig, 2.0, 500, 5000);
  size_t total = 0;
  for (size_t i = 0; i < lp.size(); ++i) {
    EXPECT_TRUE(std::binary_search(candidates[i].begin(), candidates[i].end(), static_cast<int>(i)))
        << "left " << i;
    total += candidates[i].size();
  }
  std::cout << "epipolar band: " << static_cast<double>(total) / lp.size()
            << " candidates per left keypoint of 2000\n";
  // A 4 px band over part of a line, among 2000 points: a handful, against 2000 tried.
  EXPECT_LT(static_cast<double>(total) / lp.size(), 40);
  EXPECT_THROW(EpipolarBandCandidates(lp, rp, rig, 2.0, 500, 100), Error);
}

const std::string kAloe = std::string(STEREOTRACK_DATA_DIR) + "/opencv_aloe_stereo/";

struct AloeScore {
  int matches = 0;  // on pixels with a true disparity
  double within_1px = 0;
};

AloeScore ScoreOnAloe(const std::vector<cv::Point2f>& left,
                      const std::vector<cv::Point2f>& right,
                      const std::vector<std::pair<int, int>>& pairs,
                      const cv::Mat& truth) {
  AloeScore score;
  int good = 0;
  for (const auto& [i, j] : pairs) {
    const int u = cvRound(left[i].x), v = cvRound(left[i].y);
    const int disparity = truth.at<uint8_t>(v, u);
    if (disparity == 0) continue;  // unknown
    ++score.matches;
    good +=
        std::abs(left[i].x - right[j].x - disparity) <= 1 && std::abs(left[i].y - right[j].y) <= 1;
  }
  score.within_1px = score.matches > 0 ? static_cast<double>(good) / score.matches : 0;
  return score;
}

TEST(HammingMatcher, AloePairMatchesWithinOnePixelOfTheTrueDisparity) {
  if (!std::filesystem::exists(kAloe)) GTEST_SKIP() << "no data at " << kAloe;
  const cv::Mat left_image = cv::imread(kAloe + "aloeL.jpg", cv::IMREAD_GRAYSCALE);
  const cv::Mat right_image = cv::imread(kAloe + "aloeR.jpg", cv::IMREAD_GRAYSCALE);
  const cv::Mat truth = cv::imread(kAloe + "aloeGT.png", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(left_image.empty() || right_image.empty() || truth.empty());

  BinaryFeatureOptions features;
  features.max_features = 5000;
  const BinaryFeatures left = DetectOrb(left_image, features);
  const BinaryFeatures right = DetectOrb(right_image, features);
  const std::vector<cv::Point2f> lp = left.Points(), rp = right.Points();
  // Rectified: epipolar lines are rows; the scene's disparities lie in 0..256 px.
  const auto candidates = RowBandCandidates(lp, rp, 2, 0, 256);
  std::vector<std::pair<int, int>> ours;
  for (const HammingMatch& m : MatchHamming(left.descriptors, right.descriptors, &candidates)) {
    ours.push_back({m.query, m.train});
  }
  const AloeScore score = ScoreOnAloe(lp, rp, ours, truth);
  EXPECT_GE(score.matches, 1000);
  EXPECT_GE(score.within_1px, 0.95) << score.matches << " matches";

  // The baseline of SOURCE.md: ORB(5000) on 8 levels and a cross-checked BFMatcher: 55 %.
  const cv::Ptr<cv::ORB> orb = cv::ORB::create(5000);
  std::vector<cv::KeyPoint> kl, kr;
  cv::Mat dl, dr;
  orb->detectAndCompute(left_image, cv::noArray(), kl, dl);
  orb->detectAndCompute(right_image, cv::noArray(), kr, dr);
  std::vector<cv::DMatch> reference;
  cv::BFMatcher(cv::NORM_HAMMING, true).match(dl, dr, reference);
  std::vector<cv::Point2f> blp, brp;
  std::vector<std::pair<int, int>> pairs;
  for (const cv::KeyPoint& k : kl) blp.push_back(k.pt);
  for (const cv::KeyPoint& k : kr) brp.push_back(k.pt);
  for (const cv::DMatch& m : reference) pairs.push_back({m.queryIdx, m.trainIdx});
  const AloeScore baseline = ScoreOnAloe(blp, brp, pairs, truth);
  EXPECT_NEAR(baseline.within_1px, 0.55, 0.03);
  std::cout << "Aloe: " << score.matches << " matches, " << 100 * score.within_1px
            << " % within 1 px (OpenCV baseline: " << baseline.matches << ", "
            << 100 * baseline.within_1px << " %)\n";
}

}  // namespace
}  // namespace stereotrack
